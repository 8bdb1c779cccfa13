// cdsp's viewer: the input and the result of a reconstruction side by side
// under one camera (or one of them), colored by a per-vertex field, with
// marked vertices, σ per outer iteration and the report's key figures. The
// page's data is what ViewerData (web/viewer_page.h) writes; the studio
// (studio.js) drives the same viewer through its methods.
(function (global) {
  'use strict';

  function decode(base64, Type) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return new Type(bytes.buffer);
  }

  function element(tag, attributes, children) {
    const node = document.createElement(tag);
    for (const key in attributes || {}) {
      if (key === 'text') node.textContent = attributes[key];
      else node.setAttribute(key, attributes[key]);
    }
    for (const child of children || []) node.appendChild(child);
    return node;
  }

  // The diverging scale of the renders (DivergingColor), t in [−1, 1].
  function colorAt(stops, t) {
    if (!(t === t)) t = 0;
    t = Math.min(1, Math.max(-1, t));
    const position = (t + 1) * 2;
    const stop = Math.min(3, Math.floor(position));
    const w = position - stop;
    return [0, 1, 2].map(
        (c) => ((1 - w) * stops[stop][c] + w * stops[stop + 1][c]) / 255);
  }

  function formatNumber(value, digits) {
    if (value === null || value === undefined) return '–';
    if (Math.abs(value) >= 1e5 || (value !== 0 && Math.abs(value) < 1e-3))
      return value.toExponential(3);
    return value.toFixed(digits);
  }

  // What the figures table shows of the report: key, label, digits, scale.
  const kFigures = [
    ['sigma', 'σ', 4, 1],
    ['sigma_bound', 'σ bound', 4, 1],
    ['outer_iterations', 'outer iterations', 0, 1],
    ['lm_iterations', 'LM iterations', 0, 1],
    ['rejected_lm_steps', 'rejected LM steps', 0, 1],
    ['factorizations', 'factorizations', 0, 1],
    ['fixed_vertices', 'fixed vertices', 0, 1],
    ['smallest_angle_degrees', 'smallest angle (°)', 2, 1],
    ['max_stretch_contrast', 'largest stretch contrast', 2, 1],
    ['max_displacement_roughness', 'largest roughness', 2, 1],
    ['flagged_vertices', 'flagged vertices', 0, 1],
    ['max_displacement_relative', 'largest move (% of diagonal)', 2, 100],
    ['total_seconds', 'time (s)', 1, 1],
  ];

  class Viewer {
    constructor(container) {
      this.container = container;
      this.buildPage();
      this.renderer = new THREE.WebGLRenderer(
          {canvas: this.canvas, antialias: true, preserveDrawingBuffer: true});
      this.renderer.setPixelRatio(global.devicePixelRatio || 1);
      this.camera = new THREE.PerspectiveCamera(30, 1, 1e-3, 1e3);
      this.controls = new THREE.OrbitControls(this.camera, this.canvas);
      this.controls.addEventListener('change', () => this.render());
      global.addEventListener('resize', () => this.render());
      this.layout = 'split';
      this.sides = [];
    }

    buildPage() {
      const view = element('div', {class: 'cdsp-view'});
      this.canvas = element('canvas', {id: 'cdsp-canvas'});
      this.sideLabels = [element('div', {class: 'cdsp-side-label'}),
                         element('div', {class: 'cdsp-side-label'})];
      view.appendChild(this.canvas);
      for (const label of this.sideLabels) view.appendChild(label);
      this.panel = element('aside', {class: 'cdsp-panel'});
      this.titleNode = element('h1', {id: 'cdsp-title'});
      this.fieldMenu = element('select', {id: 'cdsp-field'});
      this.fieldMenu.addEventListener(
          'change', () => this.setField(this.fieldMenu.value));
      this.layoutMenu = element('select', {id: 'cdsp-layout'});
      this.layoutMenu.addEventListener(
          'change', () => this.setLayout(this.layoutMenu.value));
      this.colorBar = element('canvas', {id: 'cdsp-colorbar', width: 240,
                                         height: 14});
      this.rangeInput = element('input', {id: 'cdsp-range', type: 'number',
                                          step: 'any', min: '0'});
      this.rangeInput.addEventListener('change', () => {
        const value = parseFloat(this.rangeInput.value);
        if (value > 0 && this.field) this.applyField(this.field, value);
      });
      this.rangeLabels = element('div', {class: 'cdsp-range-labels'});
      this.fieldHelp = element('p', {class: 'cdsp-help', id: 'cdsp-field-help'});
      this.marksNode = element('div', {id: 'cdsp-marks'});
      this.sigmaPlot = element('div', {id: 'cdsp-sigma-plot'});
      this.figures = element('table', {id: 'cdsp-figures'});
      this.warning = element('p', {id: 'cdsp-warning', class: 'cdsp-warning'});
      this.extra = element('div', {id: 'cdsp-extra'});
      const row = (label, control) => element('label', {class: 'cdsp-row'},
          [element('span', {text: label}), control]);
      for (const node of [
             this.titleNode, this.extra, row('color by', this.fieldMenu),
             row('show', this.layoutMenu), this.colorBar, this.rangeLabels,
             row('range', this.rangeInput), this.fieldHelp,
             element('h2', {text: 'marked vertices'}), this.marksNode,
             element('h2', {text: 'σ per outer iteration'}), this.sigmaPlot,
             element('h2', {text: 'report'}), this.warning, this.figures])
        this.panel.appendChild(node);
      this.container.classList.add('cdsp-app');
      this.container.appendChild(view);
      this.container.appendChild(this.panel);
      this.view = view;
    }

    // Shows `data` (ViewerData): meshes, fields, marks and report.
    load(data) {
      this.data = data;
      this.titleNode.textContent = data.title;
      const faces = decode(data.before.faces, Uint32Array);
      this.sides = [this.makeSide('before', data.before, faces)];
      if (data.after) this.sides.push(this.makeSide('after', data.after, faces));
      this.fields = {};
      this.fieldMenu.innerHTML = '';
      this.fieldMenu.appendChild(element('option', {value: '', text: 'shaded'}));
      for (const field of data.fields) {
        this.fields[field.name] = field;
        this.fieldMenu.appendChild(
            element('option', {value: field.name, text: field.label}));
      }
      this.layoutMenu.innerHTML = '';
      const layouts = data.after ?
          [['split', 'before | after'], ['before', 'before'],
           ['after', 'after']] : [['before', 'input']];
      for (const [value, text] of layouts)
        this.layoutMenu.appendChild(element('option', {value, text}));
      this.marks = {};
      this.marksNode.innerHTML = '';
      for (const mark of data.marks) this.setMark(mark);
      this.showReport(data.report || {});
      const first = data.fields.length ? data.fields[0].name : '';
      this.setField(this.field && this.fields[this.field.name] ?
                        this.field.name : first);
      this.setLayout(data.after ? 'split' : 'before');
      this.frame();
    }

    makeSide(name, mesh, faces) {
      const positions = decode(mesh.positions, Float32Array);
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position',
                            new THREE.BufferAttribute(positions, 3));
      geometry.setIndex(new THREE.BufferAttribute(faces, 1));
      geometry.computeVertexNormals();
      geometry.computeBoundingSphere();
      const colors = new Float32Array(positions.length).fill(0.8);
      geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
      const material = new THREE.MeshPhongMaterial({
        vertexColors: THREE.VertexColors, shininess: 15,
        specular: 0x181818, side: THREE.DoubleSide, polygonOffset: true,
        polygonOffsetFactor: 1, polygonOffsetUnits: 1});
      const scene = new THREE.Scene();
      scene.background = new THREE.Color(0xffffff);
      const mesh3d = new THREE.Mesh(geometry, material);
      scene.add(mesh3d);
      scene.add(new THREE.AmbientLight(0xffffff, 0.35));
      const light = new THREE.DirectionalLight(0xffffff, 0.75);
      scene.add(light);
      return {name, positions, geometry, colors, scene, mesh: mesh3d, light,
              points: {}};
    }

    // The camera at the input's bounding sphere, which fills the narrower
    // side of a viewport.
    frame() {
      const sphere = this.sides[0].geometry.boundingSphere;
      this.radius = sphere.radius;
      this.controls.target.copy(sphere.center);
      const [, , width] = this.viewports()[0];
      const aspect = Math.min(1, width / Math.max(1, this.view.clientHeight));
      const half = Math.atan(Math.tan(Math.PI * 15 / 180) * aspect);
      const distance = sphere.radius / Math.sin(half) * 1.02;
      // The renders turn the model about y, then about x: the camera turns
      // the other way.
      const view = this.data.view || {};
      const degrees = Math.PI / 180;
      const offset = new THREE.Vector3(0, 0, distance)
          .applyAxisAngle(new THREE.Vector3(1, 0, 0),
                          -(view.elevation_degrees || 0) * degrees)
          .applyAxisAngle(new THREE.Vector3(0, 1, 0),
                          -(view.azimuth_degrees || 0) * degrees);
      this.camera.position.copy(sphere.center).add(offset);
      this.camera.near = distance / 100;
      this.camera.far = distance * 10;
      this.camera.updateProjectionMatrix();
      this.controls.update();
    }

    // Colors both sides by field `name` ('' : shaded).
    setField(name) {
      this.fieldMenu.value = name;
      const field = name ? this.fields[name] : null;
      this.field = field;
      this.applyField(field, field ? field.half_range : 1);
    }

    applyField(field, halfRange) {
      const stops = this.data.color_stops;
      for (const side of this.sides) {
        const encoded = field ? field[side.name] : null;
        const values = encoded ? decode(encoded, Float32Array) : null;
        for (let v = 0; v < side.colors.length / 3; ++v) {
          let rgb = [0.8, 0.8, 0.8];
          if (values) {
            const t = values[v] / halfRange;
            rgb = colorAt(stops, field.signed ? t : Math.min(1, Math.max(0, t)));
          }
          side.colors.set(rgb, 3 * v);
        }
        side.geometry.attributes.color.needsUpdate = true;
      }
      this.halfRange = halfRange;
      this.rangeInput.value = field ? String(Number(halfRange.toPrecision(4))) : '';
      this.rangeInput.disabled = !field;
      this.fieldHelp.textContent = field ? field.help : 'the surface shaded';
      this.drawColorBar(field, halfRange);
      this.render();
    }

    drawColorBar(field, halfRange) {
      const context = this.colorBar.getContext('2d');
      const width = this.colorBar.width;
      for (let x = 0; x < width; ++x) {
        let t = -1 + 2 * (x + 0.5) / width;
        if (field && !field.signed) t = (x + 0.5) / width;
        const rgb = field ? colorAt(this.data.color_stops, t) : [0.8, 0.8, 0.8];
        context.fillStyle = 'rgb(' + rgb.map((c) => Math.round(255 * c)) + ')';
        context.fillRect(x, 0, 1, this.colorBar.height);
      }
      const low = field ? (field.signed ? -halfRange : 0) : null;
      const labels = field ?
          [formatNumber(low, 3), field.signed ? '0' : '',
           formatNumber(halfRange, 3)] : ['', '', ''];
      this.rangeLabels.innerHTML = '';
      labels.forEach((text, i) => this.rangeLabels.appendChild(
          element('span', {text, id: 'cdsp-range-' + ['low', 'mid', 'high'][i]})));
    }

    // Adds or replaces the dots of `mark` {name, label, color, vertices}.
    setMark(mark) {
      const old = this.marks[mark.name];
      const visible = old ? old.visible : true;
      for (const side of this.sides) {
        if (side.points[mark.name]) side.scene.remove(side.points[mark.name]);
        const positions = new Float32Array(3 * mark.vertices.length);
        mark.vertices.forEach((v, i) => positions.set(
            side.positions.subarray(3 * v, 3 * v + 3), 3 * i));
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position',
                              new THREE.BufferAttribute(positions, 3));
        const points = new THREE.Points(geometry, new THREE.PointsMaterial(
            {color: mark.color, size: 5, sizeAttenuation: false}));
        points.visible = visible;
        side.points[mark.name] = points;
        side.scene.add(points);
      }
      this.marks[mark.name] = {mark, visible};
      this.showMarks();
      this.render();
    }

    showMarks() {
      this.marksNode.innerHTML = '';
      for (const name in this.marks) {
        const {mark, visible} = this.marks[name];
        const box = element('input', {type: 'checkbox',
                                       id: 'cdsp-mark-' + name});
        box.checked = visible;
        box.addEventListener('change', () => {
          this.marks[name].visible = box.checked;
          for (const side of this.sides) side.points[name].visible = box.checked;
          this.render();
        });
        const swatch = element('span', {class: 'cdsp-swatch'});
        swatch.style.background = mark.color;
        this.marksNode.appendChild(element('label', {class: 'cdsp-mark'}, [
          box, swatch,
          element('span', {text: mark.label + ' (' + mark.vertices.length + ')',
                           id: 'cdsp-mark-count-' + name})]));
      }
    }

    setLayout(layout) {
      if (!this.data.after) layout = 'before';
      this.layout = layout;
      this.layoutMenu.value = layout;
      this.render();
    }

    // The viewports of the shown sides: [side, x, width] in CSS pixels.
    viewports() {
      const width = this.view.clientWidth;
      if (this.layout === 'split' && this.sides.length > 1) {
        const half = Math.floor(width / 2);
        return [[this.sides[0], 0, half], [this.sides[1], half, width - half]];
      }
      const side = this.sides.find((s) => s.name === this.layout) ||
                   this.sides[0];
      return [[side, 0, width]];
    }

    render() {
      if (!this.sides.length) return;
      const width = this.view.clientWidth;
      const height = this.view.clientHeight;
      this.renderer.setSize(width, height, false);
      this.renderer.setScissorTest(true);
      this.sideLabels.forEach((label) => { label.style.display = 'none'; });
      this.viewports().forEach(([side, x, w], i) => {
        this.renderer.setViewport(x, 0, w, height);
        this.renderer.setScissor(x, 0, w, height);
        this.camera.aspect = w / height;
        this.camera.updateProjectionMatrix();
        side.light.position.copy(this.camera.position);
        side.light.target.position.copy(this.controls.target);
        side.light.target.updateMatrixWorld();
        this.renderer.render(side.scene, this.camera);
        const label = this.sideLabels[i];
        label.textContent = side.name === 'before' ?
            (this.data.after ? 'before' : 'input') : 'after';
        label.style.left = (x + 8) + 'px';
        label.style.display = 'block';
      });
      this.container.dataset.rendered =
          String(Number(this.container.dataset.rendered || 0) + 1);
    }

    showReport(report) {
      this.figures.innerHTML = '';
      this.showWarning(report);
      for (const [key, label, digits, scale] of kFigures) {
        if (!(key in report)) continue;
        const raw = report[key];
        const value = Array.isArray(raw) ? raw.length :
                      (raw === null ? null : raw * scale);
        this.figures.appendChild(element('tr', {'data-key': key}, [
          element('th', {text: label}),
          element('td', {text: formatNumber(value, digits),
                         'data-scale': String(scale)})]));
      }
      this.setSigmaSeries(report.sigma_per_outer_iteration || []);
    }

    // A line above the figures where the solve fell short of its targets
    // (docs/solver.md, "A solve that falls short") or the shape sanity found
    // what σ cannot see: spikes, flung vertices ("Spikes").
    showWarning(report) {
      const limits = this.data.sanity || {};
      const contrast = report.max_stretch_contrast;
      const roughness = report.max_displacement_roughness;
      let text = '';
      if (contrast > limits.spike_level || roughness > limits.spike_level) {
        text = 'warning: the result has spikes or flung vertices (stretch ' +
               'contrast ' + formatNumber(contrast, 1) + ', roughness ' +
               formatNumber(roughness, 1) + ', past ' + limits.spike_level +
               '): see the flagged vertices';
      } else if (report.new_crease_share > limits.crease_share_limit) {
        text = 'warning: the result has ' + report.new_creases +
               ' new creases (' +
               formatNumber(100 * report.new_crease_share, 2) +
               ' % of the edges): shards, facets or torn rims; see the ' +
               'flagged vertices';
      } else if (report.stretched_edges > 0 || report.rough_vertices > 0 ||
                 report.new_creases > 0) {
        text = 'note: ' + (report.flagged_vertices || []).length +
               ' vertices flagged by the shape sanity, below the spike level';
      }
      if (report.shortfall) {
        text = 'warning: the solve fell short: ' + report.shortfall +
               (text ? '. ' + text : '');
      }
      this.warning.textContent = text;
      this.warning.style.display = text ? 'block' : 'none';
      this.warning.classList.toggle('cdsp-spikes', text.startsWith('warning'));
    }

    // The σ plot: one point per outer iteration.
    setSigmaSeries(values) {
      // A σ that is 0/0 comes as null: no point.
      const series = values.map((s) => (s === null ? NaN : s));
      const width = 240, height = 110, left = 34, bottom = 18, top = 8;
      const low = Math.min(0, ...series.filter((s) => isFinite(s)));
      const n = Math.max(series.length, 1);
      const x = (i) => left + (width - left - 8) * (n === 1 ? 0.5 : i / (n - 1));
      const y = (s) => top + (height - top - bottom) * (1 - (s - low) / (1 - low));
      let svg = '<svg xmlns="http://www.w3.org/2000/svg" width="' + width +
                '" height="' + height + '">';
      svg += '<line x1="' + left + '" y1="' + y(1) + '" x2="' + left +
             '" y2="' + y(low) + '" stroke="#888"/>';
      svg += '<line x1="' + left + '" y1="' + y(low) + '" x2="' + (width - 4) +
             '" y2="' + y(low) + '" stroke="#888"/>';
      for (const tick of [low, 1])
        svg += '<text x="' + (left - 4) + '" y="' + (y(tick) + 4) +
               '" text-anchor="end" font-size="10">' + tick.toFixed(1) +
               '</text>';
      svg += '<text x="' + ((width + left) / 2) + '" y="' + (height - 4) +
             '" text-anchor="middle" font-size="10">outer iteration (' +
             series.length + ')</text>';
      const points = series.map((s, i) => (isFinite(s) ? x(i) + ',' + y(s) : ''))
          .filter((p) => p).join(' ');
      if (series.length)
        svg += '<polyline fill="none" stroke="#b40426" stroke-width="1.5" ' +
               'points="' + points + '"/>';
      series.forEach((s, i) => {
        if (!isFinite(s)) return;
        svg += '<circle cx="' + x(i) + '" cy="' + y(s) +
               '" r="2.5" fill="#b40426"><title>' + (i + 1) + ': σ ' +
               s.toFixed(4) + '</title></circle>';
      });
      this.sigmaPlot.innerHTML = svg + '</svg>';
      this.sigmaPlot.dataset.points = String(series.length);
    }

    // The surface point under the pointer: {side, point} or null.
    pick(clientX, clientY) {
      const rect = this.canvas.getBoundingClientRect();
      const px = clientX - rect.left, py = clientY - rect.top;
      for (const [side, x, w] of this.viewports()) {
        if (px < x || px >= x + w) continue;
        const ndc = new THREE.Vector2((px - x) / w * 2 - 1,
                                      -(py / rect.height) * 2 + 1);
        this.camera.aspect = w / rect.height;
        this.camera.updateProjectionMatrix();
        const caster = new THREE.Raycaster();
        caster.setFromCamera(ndc, this.camera);
        const hits = caster.intersectObject(side.mesh);
        return hits.length ? {side, point: hits[0].point} : null;
      }
      return null;
    }

    // The vertices of `side` within `radius` of `point`.
    verticesNear(side, point, radius) {
      const found = [];
      const p = side.positions, r2 = radius * radius;
      for (let v = 0; v < p.length / 3; ++v) {
        const dx = p[3 * v] - point.x, dy = p[3 * v + 1] - point.y,
              dz = p[3 * v + 2] - point.z;
        if (dx * dx + dy * dy + dz * dz <= r2) found.push(v);
      }
      return found;
    }
  }

  function start(container, data) {
    const viewer = new Viewer(container);
    viewer.load(data);
    global.cdspViewer = viewer;
    container.dataset.ready = '1';
    return viewer;
  }

  global.CdspViewer = {Viewer, start, formatNumber, element};
})(window);
