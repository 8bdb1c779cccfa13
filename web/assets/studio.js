// cdsp's studio page: the viewer (viewer.js) with an edit form generated
// from the edit table, a brush for the region and the fixed vertices, and
// the solve's progress, all through cdsp_studio's API (web/studio.h).
(function (global) {
  'use strict';
  const {element, formatNumber} = global.CdspViewer;

  // The API's answer as JSON; a refusal throws its message.
  async function api(path, options) {
    const response = await fetch(path, options);
    const text = await response.text();
    let body = null;
    try { body = JSON.parse(text); } catch (e) { body = {error: text}; }
    if (!response.ok) {
      throw new Error(body && body.error ? body.error :
                      'HTTP ' + response.status);
    }
    return body;
  }

  function post(path, body, type) {
    return api(path, {method: 'POST', body,
                      headers: {'X-Cdsp': '1',
                                'Content-Type': type || 'application/json'}});
  }

  const kMarks = {
    region: {label: 'edit region', color: '#e0a000'},
    fixed: {label: 'fixed vertices', color: '#2a9d3f'},
  };
  const kDownloads = ['result.ply', 'result.obj', 'result.off', 'result.stl',
                      'report.json', 'page.html', 'region.txt', 'fixed.txt'];

  class Studio {
    constructor(container) {
      this.viewer = new global.CdspViewer.Viewer(container);
      this.selection = {region: new Set(), fixed: new Set()};
      this.generation = null;
      this.shownSolve = null;
      this.buildControls();
      this.listenToBrush();
    }

    buildControls() {
      const box = element('div', {class: 'cdsp-studio'});
      const fieldset = (legend, children) => element('fieldset', {},
          [element('legend', {text: legend}), ...children]);
      this.inputName = element('span', {id: 'cdsp-input-name'});
      this.upload = element('input', {type: 'file', id: 'cdsp-upload',
                                      accept: '.obj,.off,.ply,.stl'});
      this.upload.addEventListener('change', () => this.uploadMesh());
      this.editMenu = element('select', {id: 'cdsp-edit'});
      this.editMenu.addEventListener('change', () => this.showParameters());
      this.summary = element('p', {class: 'cdsp-help', id: 'cdsp-edit-summary'});
      this.parameters = element('div', {id: 'cdsp-params'});
      this.whichMenu = element('select', {id: 'cdsp-which'});
      this.scaleInput = element('input', {id: 'cdsp-scale', type: 'number',
                                          step: 'any', min: '0', value: '0'});
      const brushes = ['turn', 'region', 'fixed', 'erase'].map((name) => {
        const radio = element('input', {type: 'radio', name: 'cdsp-brush',
                                         id: 'cdsp-brush-' + name,
                                         value: name});
        radio.checked = name === 'turn';
        radio.addEventListener('change', () => this.setBrush(name));
        return element('label', {}, [radio, element('span', {text: name})]);
      });
      this.brushSize = element('input', {type: 'range', id: 'cdsp-brush-size',
                                         min: '1', max: '40', value: '8'});
      const clear = (name) => {
        const button = element('button', {id: 'cdsp-clear-' + name,
                                          text: 'clear ' + name});
        button.addEventListener('click', () => {
          this.selection[name].clear();
          this.showSelection();
        });
        return button;
      };
      this.runButton = element('button', {id: 'cdsp-run', text: 'Run'});
      this.runButton.addEventListener('click', () => this.run());
      this.stopButton = element('button', {id: 'cdsp-stop', text: 'Stop'});
      this.stopButton.disabled = true;
      this.stopButton.addEventListener('click', () => this.stop());
      this.progress = element('progress', {id: 'cdsp-progress', max: '1',
                                           value: '0'});
      this.message = element('div', {id: 'cdsp-message'});
      this.downloads = element('div', {id: 'cdsp-downloads'});
      const row = (label, control) => element('label', {class: 'cdsp-param'},
          [element('span', {text: label}), control]);
      for (const node of [
             fieldset('mesh', [this.inputName, this.upload]),
             fieldset('edit', [row('edit', this.editMenu), this.summary,
                               this.parameters, row('which', this.whichMenu),
                               row('scale (one-ring radii)', this.scaleInput)]),
             fieldset('brush', [...brushes, row('size', this.brushSize),
                                clear('region'), clear('fixed')]),
             fieldset('solve', [this.runButton, this.stopButton,
                                this.progress, this.message, this.downloads])])
        box.appendChild(node);
      this.viewer.extra.appendChild(box);
    }

    say(text, error) {
      this.message.textContent = text;
      this.message.classList.toggle('cdsp-error', Boolean(error));
    }

    fillEdits() {
      for (const edit of this.table.edits)
        this.editMenu.appendChild(element('option', {value: edit.name,
                                                     text: edit.name}));
      for (const which of this.table.which)
        this.whichMenu.appendChild(element('option', {value: which,
                                                      text: which}));
      this.whichMenu.value = this.table.which_default;
      this.showParameters();
    }

    // One input per parameter of the chosen edit, at its default.
    showParameters() {
      const edit = this.table.edits.find((e) => e.name === this.editMenu.value);
      this.summary.textContent = edit.summary;
      this.parameters.innerHTML = '';
      for (const name of edit.parameters) {
        const p = this.table.parameters[name];
        const input = element('input', {id: 'cdsp-param-' + name,
                                        type: 'number', step: p.integer ? '1' : 'any',
                                        title: p.help + ' (' + p.accepts + ')'});
        if (p.default === null) input.placeholder = 'none';
        else input.value = String(p.default);
        this.parameters.appendChild(element('label', {class: 'cdsp-param',
                                                      title: input.title},
            [element('span', {text: name}), input]));
        this.parameters.appendChild(element('div', {
          class: 'cdsp-help', id: 'cdsp-param-help-' + name,
          text: p.help + ' (' + p.accepts + ')'}));
      }
    }

    // The request the form and the brush describe.
    request() {
      const edit = this.table.edits.find((e) => e.name === this.editMenu.value);
      const body = {op: edit.name, which: this.whichMenu.value,
                    scale: Number(this.scaleInput.value || 0)};
      for (const name of edit.parameters) {
        const text = document.getElementById('cdsp-param-' + name).value.trim();
        if (text === '' && this.table.parameters[name].default === null) {
          body[name] = null;
        } else if (text === '' || !isFinite(Number(text))) {
          throw new Error(name + ': \'' + text + '\' is not a number (' +
                          this.table.parameters[name].accepts + ')');
        } else {
          body[name] = Number(text);
        }
      }
      body.region = [...this.selection.region].sort((a, b) => a - b);
      body.fixed = [...this.selection.fixed].sort((a, b) => a - b);
      return body;
    }

    setBrush(name) {
      this.brush = name;
      this.viewer.controls.enabled = name === 'turn';
      this.viewer.canvas.style.cursor = name === 'turn' ? '' : 'crosshair';
    }

    listenToBrush() {
      this.brush = 'turn';
      let painting = false;
      const canvas = this.viewer.canvas;
      canvas.addEventListener('pointerdown', (e) => {
        if (this.brush === 'turn') return;
        painting = true;
        canvas.setPointerCapture(e.pointerId);
        this.paint(e);
      });
      canvas.addEventListener('pointermove', (e) => { if (painting) this.paint(e); });
      canvas.addEventListener('pointerup', () => { painting = false; });
    }

    paint(event) {
      const hit = this.viewer.pick(event.clientX, event.clientY);
      if (!hit) return;
      const radius = this.viewer.radius * Number(this.brushSize.value) / 100;
      for (const v of this.viewer.verticesNear(hit.side, hit.point, radius)) {
        if (this.brush === 'erase') {
          this.selection.region.delete(v);
          this.selection.fixed.delete(v);
        } else {
          this.selection[this.brush].add(v);
        }
      }
      this.showSelection();
    }

    showSelection() {
      for (const name in kMarks)
        this.viewer.setMark({name, label: kMarks[name].label,
                             color: kMarks[name].color,
                             vertices: [...this.selection[name]]});
    }

    async loadInput() {
      const data = await api('/api/input');
      this.generation = data.generation;
      this.shownSolve = null;
      this.selection.region.clear();
      this.selection.fixed.clear();
      this.viewer.load(data);
      this.showSelection();
      this.inputName.textContent = data.title + ': ' + data.before.vertices +
                                   ' vertices';
      this.downloads.innerHTML = '';
    }

    async uploadMesh() {
      const file = this.upload.files[0];
      if (!file) return;
      try {
        this.say('uploading ' + file.name + '…');
        await post('/api/input?name=' + encodeURIComponent(file.name), file,
                   'application/octet-stream');
        await this.loadInput();
        this.say('loaded ' + file.name);
      } catch (e) {
        this.say(file.name + ': ' + e.message, true);
      }
      this.upload.value = '';
    }

    async run() {
      try {
        const answer = await post('/api/solve', JSON.stringify(this.request()));
        this.say('solve ' + answer.solve + ' started');
      } catch (e) {
        this.say(e.message, true);
      }
    }

    async stop() {
      try {
        await post('/api/stop', '{}');
        this.say('stopping at the next iteration…');
      } catch (e) {
        this.say(e.message, true);
      }
    }

    // Follows the server's status (long polls): every outer iteration of a
    // solve, whichever tab started it.
    async follow() {
      let version = -1;
      for (;;) {
        try {
          const status = await api('/api/status?after=' + version);
          version = status.version;
          await this.showStatus(status);
        } catch (e) {
          this.say('no answer from the studio: ' + e.message, true);
          await new Promise((resolve) => setTimeout(resolve, 2000));
        }
      }
    }

    async showStatus(status) {
      if (status.generation !== this.generation) await this.loadInput();
      const solve = status.solve;
      const running = Boolean(solve) && solve.state === 'running';
      this.runButton.disabled = running;
      this.stopButton.disabled = !running;
      if (!solve) {
        this.container().dataset.state = 'idle';
        return;
      }
      const sigmas = solve.events.map((e) => e.sigma);
      this.progress.value = solve.progress;
      const last = solve.events[solve.events.length - 1];
      if (running) {
        this.viewer.setSigmaSeries(sigmas);
        this.say('solve ' + solve.id + ' running' +
                 (last ? ': outer ' + last.outer + ', σ ' +
                         formatNumber(last.sigma, 4) : '') +
                 ', ' + solve.lm_iterations + ' LM iterations, ' +
                 formatNumber(solve.seconds, 1) + ' s' +
                 (solve.seconds_left >= 0 ? ' (about ' +
                  formatNumber(solve.seconds_left, 0) + ' s left)' : ''));
      } else if (solve.state === 'failed') {
        this.say('solve ' + solve.id + ' failed: ' + solve.message, true);
      } else if (this.shownSolve !== solve.id) {
        await this.showResult(solve);
      }
      // Last, so that a finished state means its result is shown.
      this.container().dataset.state = solve.state;
    }

    async showResult(solve) {
      const data = await api('/api/result');
      this.shownSolve = solve.id;
      this.viewer.load(data);
      this.showSelection();
      const report = data.report;
      this.say('solve ' + solve.id + (solve.state === 'stopped' ?
               ' stopped; the best shape so far' : ' done') + ': σ ' +
               formatNumber(report.sigma, 4) + ' after ' +
               report.outer_iterations + ' outer iterations');
      this.downloads.innerHTML = '';
      for (const file of kDownloads)
        this.downloads.appendChild(element('a', {
          href: '/download/' + file, download: '', id: 'cdsp-download-' +
              file.replace('.', '-'), text: file}));
      const keep = element('button', {id: 'cdsp-keep',
                                      text: 'edit this result further'});
      keep.addEventListener('click', () => this.keepResult());
      this.downloads.appendChild(keep);
      // The input's slivers held the solve: a remeshed copy of the input is
      // what to edit instead.
      if (report.stalled_by_triangles) {
        const remesh = element('button', {id: 'cdsp-remesh',
                                          text: 'remesh the input'});
        remesh.addEventListener('click', () => this.remeshInput());
        this.downloads.appendChild(remesh);
      }
    }

    // A well-shaped copy of the input becomes the input.
    async remeshInput() {
      try {
        const answer = await post('/api/remesh', '{}');
        await this.loadInput();
        this.say('editing ' + answer.name + ', a remeshed copy of the ' +
                 'input (' + answer.vertices + ' vertices)');
      } catch (e) {
        this.say(e.message, true);
      }
    }

    // The result becomes the input of the next edit.
    async keepResult() {
      try {
        const answer = await post('/api/keep', '{}');
        await this.loadInput();
        this.say('editing ' + answer.name + ', the last result');
      } catch (e) {
        this.say(e.message, true);
      }
    }

    container() { return this.viewer.container; }

    async start() {
      try {
        this.table = await api('/api/edits');
        this.fillEdits();
        await this.loadInput();
      } catch (e) {
        this.say('the studio did not answer: ' + e.message, true);
        return;
      }
      this.container().dataset.ready = '1';
      this.follow();
    }
  }

  function start(container) {
    const studio = new Studio(container);
    global.cdspStudio = studio;
    global.cdspViewer = studio.viewer;
    studio.start();
    return studio;
  }

  global.CdspStudio = {Studio, start};
})(window);
