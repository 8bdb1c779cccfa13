window.CdspStudio = {start: function () {}};
