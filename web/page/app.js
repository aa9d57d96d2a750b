// The splinepace page: the data points live here; every change runs the real `splinepace
// sample` command on them, through the npm package (its classic-script build,
// splinepace.global.js: the library compiled to WebAssembly), and draws what it returns.
// Plain script (no modules): the page also works opened from disk.
/* global splinepace */
'use strict';

(() => {
  const $ = (id) => document.getElementById(id);
  const SVG_NS = 'http://www.w3.org/2000/svg';
  const CURVE_SAMPLES = 400;  // exact uniform samples that draw the curve itself
  const W = 800, H = 560, MARGIN = 40;

  const state = {
    module: null,
    points: [],             // [{x, y, z, t, c, b}] (z only for a 3D path)
    dimension: 2,           // 3 for a 3D path: an orthographic view you turn by dragging
    turn: { azimuth: 0.6, elevation: 0.45 },
    selected: -1,
    view: null,             // {scale, cx, cy}: data -> screen
    curve: null,            // the drawn curve's samples
    run: null,              // {samples, summary} of the chosen rule and method
    paper: null,            // {samples} or {error} of the paper's method on the same rule
    error: '',
    frame: 0,
    playing: false,
    timer: 0,
    updates: 0,             // how many times the samples were recomputed (for tests)
  };

  // ---- the WebAssembly command line -------------------------------------------------------
  function fs() { return state.module.FS; }
  function writeFile(path, text) { fs().writeFile(path, text); }
  function readFile(path) { return fs().readFile(path, { encoding: 'utf8' }); }

  /** Runs `splinepace ARGS`; returns stdout, or throws the command's one-line error. */
  function command(args) {
    const r = state.module.run(args);
    if (r.status !== 0) throw new Error(r.stderr.trim() || `splinepace exited with status ${r.status}`);
    return r.stdout;
  }

  function value(id) { return $(id).value.trim(); }
  function isBezier() { return value('curve') === 'bezier'; }
  function isTcb() { return value('curve') === 'kochanek-bartels'; }

  function pointsCsv() {
    const tcb = isTcb(), three = state.dimension === 3;
    const rows = [(three ? 'x,y,z' : 'x,y') + (tcb ? ',tension,continuity,bias' : '')];
    for (const p of state.points) rows.push((three ? `${p.x},${p.y},${p.z}` : `${p.x},${p.y}`) + (tcb ? `,${p.t},${p.c},${p.b}` : ''));
    return rows.join('\n') + '\n';
  }

  /** The frame options (3D; a 2D path has none drawn): --frame MODE with its vectors. */
  function frameArgs() {
    const mode = value('frame-mode');
    return state.dimension === 3 && mode !== 'none' ? ['--frame', mode, '--frame-vectors'] : [];
  }

  /** The spline options of the form, as command-line arguments. */
  function splineArgs() {
    const curve = value('curve');
    const args = ['--in', '/work/points.csv', '--curve', curve, '--threads', '1'];
    if (curve === 'catmull-rom' || curve === 'kochanek-bartels') args.push('--alpha', value('alpha'));
    const closed = curve !== 'bezier' && value('end') === 'periodic';
    if (curve !== 'bezier') args.push('--end', value('end'));
    if (!closed) args.push('--extra', value('extra'));
    if (curve === 'natural') {
      args.push('--param', value('param'));
      if (value('end') === 'clamped') args.push('--start-tangent', value('start-tangent'), '--end-tangent', value('end-tangent'));
    }
    return args;
  }

  /** The rule of the form and its parameters. */
  function ruleArgs() {
    const rule = value('rule');
    const args = ['--rule', rule];
    if (rule === 'accel') args.push('--v0', value('v0'), '--v1', value('v1'));
    if (rule === 'ease') args.push('--ease', value('ease'));
    if (rule === 'speed') args.push('--speed-expr', value('speed-expr'));
    if (rule === 'curvature') {
      args.push('--measure', value('measure'));
      if (value('floor') !== '') args.push('--floor', value('floor'));
    }
    if (rule === 'increments') args.push('--increments-expr', value('increments-expr'));
    if (rule === 'limits') {
      args.push('--v-max', value('v-max'), '--a-max', value('a-max'));
      if (value('a-normal') !== '') args.push('--a-normal', value('a-normal'));
      if (value('j-max') !== '') args.push('--j-max', value('j-max'));
      if (value('axis-v-max').trim() !== '') args.push('--axis-v-max', value('axis-v-max').trim());
    }
    return args;
  }

  /** Count and time axis: one sample per frame, so M samples last (M - 1) / fps seconds. A
   *  spacing (the uniform rule's) replaces the count: the command finds M and the duration. */
  function timeArgs() {
    const count = value('count'), fps = Number(value('fps'));
    if (value('rule') === 'limits') return ['--fps', String(fps)];  // the limits give the duration, so M
    if (value('rule') === 'uniform' && value('spacing') !== '') {
      const args = ['--spacing', value('spacing')];
      if (Number.isFinite(fps) && fps > 0) args.push('--fps', String(fps));
      return args;
    }
    const args = ['--count', count];
    if (Number.isFinite(fps) && fps > 0 && Number(count) >= 2) args.push('--duration', String((Number(count) - 1) / fps), '--fps', String(fps));
    return args;
  }

  function methodArgs(method) {
    const args = ['--method', method];
    if (method === 'fast') args.push('--tolerance', value('tolerance'));
    return args;
  }

  function sampleJson(args) {
    command(['sample', ...args, '--format', 'json', '--out', '/work/out.json']);
    return JSON.parse(readFile('/work/out.json'));
  }

  // ---- recomputation ----------------------------------------------------------------------
  // Changes that arrive together (a drag's pointer moves) share one recomputation. A timer,
  // not requestAnimationFrame: a page without visual change may get no frame for a while.
  let pending = false;
  function schedule() {
    if (pending) return;
    pending = true;
    setTimeout(() => { pending = false; recompute(); }, 0);
  }

  function recompute() {
    if (!state.module) return;
    state.error = '';
    state.curve = state.run = state.paper = null;
    try {
      writeFile('/work/points.csv', pointsCsv());
      const spline = splineArgs();
      state.curve = sampleJson([...spline, '--rule', 'uniform', '--count', String(CURVE_SAMPLES), '--method', 'exact']).samples;
      const method = value('method');
      state.run = sampleJson([...spline, ...ruleArgs(), ...timeArgs(), ...methodArgs(method), ...frameArgs()]);
      if (method === 'paper') {
        state.paper = { samples: state.run.samples };
      } else {
        try {
          state.paper = { samples: sampleJson([...spline, ...ruleArgs(), ...timeArgs(), '--method', 'paper']).samples };
        } catch (e) {
          state.paper = { error: e.message };
        }
      }
    } catch (e) {
      state.error = e.message;
      state.curve = state.run = state.paper = null;
    }
    state.updates += 1;
    state.frame = Math.min(state.frame, state.run ? state.run.samples.length - 1 : 0);
    draw();
  }

  // ---- view: data coordinates (y up) to the drawing's pixels --------------------------------
  /** A 3D point in the turned view's plane (x right, y up); a 2D point as it is. */
  function projected(x, y, z) {
    if (state.dimension !== 3) return [x, y];
    const a = state.turn.azimuth, e = state.turn.elevation;
    return [-Math.sin(a) * x + Math.cos(a) * y,
            -Math.sin(e) * Math.cos(a) * x - Math.sin(e) * Math.sin(a) * y + Math.cos(e) * z];
  }
  function fitView() {
    let pts = state.points.map((p) => projected(p.x, p.y, p.z));
    if (state.curve) pts = pts.concat(state.curve.map((s) => projected(s.x, s.y, s.z)));
    if (pts.length === 0) pts = [[0, 0]];
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    const span = Math.max(x1 - x0, y1 - y0, 1e-300);
    const scale = Math.min((W - 2 * MARGIN) / Math.max(x1 - x0, span * 1e-3), (H - 2 * MARGIN) / Math.max(y1 - y0, span * 1e-3));
    state.view = { scale, cx: (x0 + x1) / 2, cy: (y0 + y1) / 2 };
  }
  function toScreen(x, y, z) {
    const v = state.view;
    const [u, w] = projected(x, y, z);
    return [W / 2 + (u - v.cx) * v.scale, H / 2 - (w - v.cy) * v.scale];
  }
  function toData(px, py) {
    const v = state.view;
    return [v.cx + (px - W / 2) / v.scale, v.cy - (py - H / 2) / v.scale];
  }
  /** Pointer position in the drawing's own pixels (it may be scaled by CSS). */
  function pointerPixels(event) {
    const svg = $('drawing');
    const m = svg.getScreenCTM().inverse();
    const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(m);
    return [p.x, p.y];
  }

  // ---- drawing ----------------------------------------------------------------------------
  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG_NS, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
    if (parent) parent.appendChild(e);
    return e;
  }
  function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); }
  function fmt(x) { return Number.isFinite(x) ? Number(x.toPrecision(4)).toString() : String(x); }

  /** Speed colours: slow blue to fast orange. */
  function speedColour(f) {
    const t = Math.max(0, Math.min(1, f));
    const r = Math.round(40 + 200 * t), g = Math.round(90 + 60 * (1 - Math.abs(2 * t - 1))), b = Math.round(220 - 190 * t);
    return `rgb(${r},${g},${b})`;
  }

  function draw() {
    if (!state.view) fitView();
    const err = $('error');
    err.hidden = !state.error;
    err.textContent = state.error;

    const curvePath = $('curve-path');
    if (state.curve) {
      curvePath.setAttribute('d', state.curve.map((s, i) => {
        const [px, py] = toScreen(s.x, s.y, s.z);
        return `${i ? 'L' : 'M'}${px.toFixed(2)},${py.toFixed(2)}`;
      }).join(' '));
    } else {
      curvePath.setAttribute('d', '');
    }

    const polygon = $('polygon-layer');
    clear(polygon);
    if (isBezier() && state.points.length > 1) {
      for (let i = 0; i + 1 < state.points.length; ++i) {
        if (i % 3 === 1) continue;  // P0-C1 and C2-P1 are the handles; C1-C2 is not drawn
        const [ax, ay] = toScreen(state.points[i].x, state.points[i].y, state.points[i].z);
        const [bx, by] = toScreen(state.points[i + 1].x, state.points[i + 1].y, state.points[i + 1].z);
        el('line', { x1: ax, y1: ay, x2: bx, y2: by, stroke: '#9aa5b4', 'stroke-dasharray': '4 3' }, polygon);
      }
    }

    const samples = $('sample-layer');
    clear(samples);
    const run = state.run ? state.run.samples : [];
    const speeds = run.map((s) => s.speed).filter(Number.isFinite);
    const vmin = Math.min(...speeds), vmax = Math.max(...speeds);
    for (const s of run) {
      const [px, py] = toScreen(s.x, s.y, s.z);
      const f = vmax > vmin ? (s.speed - vmin) / (vmax - vmin) : 0.5;
      el('circle', { cx: px.toFixed(2), cy: py.toFixed(2), r: 4, fill: speedColour(f), stroke: '#222222', 'stroke-width': 0.5,
                     class: 'sample' }, samples);
    }
    $('drawing').dataset.samples = String(run.length);

    drawPoints();
    drawMover();
    drawSummary();
    drawSpeedPlot();
    drawErrorPlot();
    showSelected();
  }

  /** The data points. Their elements are kept and updated, not rebuilt, so that the element
   *  under the pointer survives a redraw (a double click needs both clicks on one element). */
  function drawPoints() {
    const layer = $('point-layer');
    while (layer.childNodes.length > state.points.length) layer.lastChild.remove();
    const open = isBezier() || value('end') !== 'periodic';
    const extra = open && value('extra') === 'last' ? state.points.length - 1 : -1;
    state.points.forEach((p, i) => {
      const [px, py] = toScreen(p.x, p.y, p.z);
      const control = isBezier() && i % 3 !== 0;  // Bézier control points are squares
      const tag = control ? 'rect' : 'circle';
      let e = layer.childNodes[i];
      if (!e || e.tagName !== tag) {
        const fresh = el(tag, { class: 'point', 'stroke-width': 2 });
        el('title', {}, fresh);
        if (e) layer.replaceChild(fresh, e); else layer.appendChild(fresh);
        e = fresh;
      }
      const attrs = control ? { x: px - 5, y: py - 5, width: 10, height: 10 } : { cx: px, cy: py, r: 5.5 };
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v.toFixed ? v.toFixed(2) : String(v));
      e.setAttribute('fill', i === extra ? '#ffffff' : (i === state.selected ? '#ffd166' : '#263445'));
      e.setAttribute('stroke', i === state.selected ? '#e4572e' : '#263445');
      e.dataset.index = String(i);
      e.firstChild.textContent = `point ${i + 1}${i === extra ? ' (the paper\'s additional point, not on the curve)' : ''}: ` +
                                 `${fmt(p.x)}, ${fmt(p.y)}`;
    });
  }

  function drawMover() {
    const mover = $('mover');
    const run = state.run ? state.run.samples : [];
    if (!run.length) {
      mover.setAttribute('visibility', 'hidden');
      clear($('mover-axes'));
      $('frame').textContent = 'frame 0';
      return;
    }
    const s = run[Math.min(state.frame, run.length - 1)];
    const [px, py] = toScreen(s.x, s.y, s.z);
    mover.setAttribute('cx', px.toFixed(2));
    mover.setAttribute('cy', py.toFixed(2));
    mover.setAttribute('visibility', 'visible');
    // A 3D run with frames: the object's axes, tangent red, up green, side blue.
    const axes = $('mover-axes');
    clear(axes);
    if (s.tx !== undefined) {
      const size = 60 / state.view.scale;
      const side = [s.ty * s.uz - s.tz * s.uy, s.tz * s.ux - s.tx * s.uz, s.tx * s.uy - s.ty * s.ux];
      for (const [d, colour] of [[[s.tx, s.ty, s.tz], '#d62728'], [[s.ux, s.uy, s.uz], '#2ca02c'], [side, '#1f77b4']]) {
        const [qx, qy] = toScreen(s.x + size * d[0], s.y + size * d[1], s.z + size * d[2]);
        el('line', { x1: px.toFixed(2), y1: py.toFixed(2), x2: qx.toFixed(2), y2: qy.toFixed(2), stroke: colour, 'stroke-width': 3,
                     class: 'frame-axis' }, axes);
      }
    }
    $('frame').textContent = `frame ${state.frame + 1} / ${run.length}`;
  }

  function drawSummary() {
    const out = $('summary');
    if (!state.run) { out.textContent = ''; return; }
    const s = state.run.summary;
    const parts = [`${s.count} samples`, `length ${fmt(s.length)}`, `method ${s.method}`];
    if (s.max_rel_step_error !== undefined) parts.push(`max |s − L| / step ${fmt(s.max_rel_step_error)}`);
    if (s.fast) parts.push(`estimated bound ${fmt(s.fast.estimated_error_bound_rel_step)} of a step`);
    if (s.paper) parts.push(`spacing error max ${fmt(s.paper.max_rel_spacing_error)}, RMS ${fmt(s.paper.rms_rel_spacing_error)} of a step`);
    if (s.time) parts.push(`${fmt(s.time.duration)} s at ${fmt(s.time.fps)} fps`);
    if (s.limits && s.limits.free_traversal_time !== undefined)
      parts.push(`within the limits and the jerk limit: ${fmt(s.limits.traversal_time)} s (without it ${fmt(s.limits.free_traversal_time)} s)`);
    else if (s.limits) parts.push(`fastest within the limits: ${fmt(s.limits.traversal_time)} s (optimum ≥ ${fmt(s.limits.optimum_lower_bound)} s)`);
    out.textContent = parts.join(' · ');
  }

  /** A small line plot: axes with their ranges, one polyline (and a second one, `over`, drawn
   *  thin on top in its own colour: the limit curve). */
  function linePlot(svg, xs, ys, { xLabel, yLabel, colour, message, over }) {
    clear(svg);
    const w = 390, h = 170, l = 56, r = 10, t = 10, b = 34;
    el('rect', { x: 0, y: 0, width: w, height: h, fill: '#ffffff' }, svg);
    if (message) {
      const m = el('text', { x: w / 2, y: h / 2, 'text-anchor': 'middle', 'font-size': 12, fill: '#8a1f0c' }, svg);
      m.textContent = message.length > 60 ? message.slice(0, 57) + '…' : message;
      return;
    }
    if (!xs.length) return;
    let x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    if (over) { y0 = Math.min(y0, ...over.ys); y1 = Math.max(y1, ...over.ys); }
    if (x1 === x0) x1 = x0 + 1;
    if (y1 === y0) { y0 -= Math.abs(y0) * 0.1 + 1e-300; y1 += Math.abs(y1) * 0.1 + 1e-300; }
    const X = (x) => l + (x - x0) / (x1 - x0) * (w - l - r), Y = (y) => h - b - (y - y0) / (y1 - y0) * (h - t - b);
    el('line', { x1: l, y1: h - b, x2: w - r, y2: h - b, stroke: '#444444' }, svg);
    el('line', { x1: l, y1: t, x2: l, y2: h - b, stroke: '#444444' }, svg);
    const label = (x, y, text, anchor) => {
      const e = el('text', { x, y, 'text-anchor': anchor, 'font-size': 11, fill: '#333333' }, svg);
      e.textContent = text;
    };
    label(l - 4, Y(y1) + 4, fmt(y1), 'end');
    label(l - 4, Y(y0) + 4, fmt(y0), 'end');
    label(X(x0), h - b + 14, fmt(x0), 'start');
    label(X(x1), h - b + 14, fmt(x1), 'end');
    label((l + w - r) / 2, h - 4, xLabel, 'middle');
    const yl = el('text', { x: 12, y: (t + h - b) / 2, 'text-anchor': 'middle', 'font-size': 11, fill: '#333333',
                            transform: `rotate(-90 12 ${(t + h - b) / 2})` }, svg);
    yl.textContent = yLabel;
    if (y0 < 0 && y1 > 0) el('line', { x1: l, y1: Y(0), x2: w - r, y2: Y(0), stroke: '#bbbbbb', 'stroke-dasharray': '3 3' }, svg);
    const line = (vs, attributes) =>
      el('polyline', { points: xs.map((x, i) => `${X(x).toFixed(1)},${Y(vs[i]).toFixed(1)}`).join(' '), fill: 'none', ...attributes }, svg);
    if (!over) {
      line(ys, { stroke: colour, 'stroke-width': 1.5 });
      return;
    }
    line(ys, { stroke: colour, 'stroke-width': 3, class: 'speed' });
    line(over.ys, { stroke: over.colour, 'stroke-width': 1, class: 'limit' });
  }

  function drawSpeedPlot() {
    const run = state.run ? state.run.samples : [];
    const ok = run.length && run.every((s) => Number.isFinite(s.speed));
    const limit = ok && run.every((s) => Number.isFinite(s.v_limit)) ? { ys: run.map((s) => s.v_limit), colour: '#d62728' } : null;
    linePlot($('speed-plot'), ok ? run.map((s) => s.s) : [], ok ? run.map((s) => s.speed) : [],
             { xLabel: 'arc length s', yLabel: 'speed', colour: '#4a6fa5', message: state.error ? 'no samples' : '', over: limit });
  }

  function drawErrorPlot() {
    const p = state.paper;
    if (!p || p.error) {
      linePlot($('error-plot'), [], [], { message: p ? p.error.replace('splinepace: error: ', 'paper method: ') : 'no samples' });
      return;
    }
    linePlot($('error-plot'), p.samples.map((s) => s.k), p.samples.map((s) => s.s - s.L),
             { xLabel: 'sample k', yLabel: 's − L', colour: '#e4572e' });
  }

  // ---- the selected point -----------------------------------------------------------------
  function showSelected() {
    const box = $('selected');
    const p = state.points[state.selected];
    box.hidden = !p;
    if (!p) return;
    $('selected-index').textContent = `#${state.selected + 1}`;
    const set = (id, v) => { if (document.activeElement !== $(id)) $(id).value = String(v); };
    set('sel-x', p.x); set('sel-y', p.y); set('sel-t', p.t); set('sel-c', p.c); set('sel-b', p.b);
  }

  function editSelected() {
    const p = state.points[state.selected];
    if (!p) return;
    const num = (id, fallback) => { const v = Number($(id).value); return $(id).value.trim() !== '' && Number.isFinite(v) ? v : fallback; };
    p.x = num('sel-x', p.x); p.y = num('sel-y', p.y);
    p.t = num('sel-t', p.t); p.c = num('sel-c', p.c); p.b = num('sel-b', p.b);
    schedule();
  }

  function removePoint(i) {
    if (i < 0 || i >= state.points.length) return;
    if (isBezier()) {
      // A Bézier path is P0 (C C P)*: remove the whole segment the point belongs to.
      const segments = (state.points.length - 1) / 3;
      if (segments <= 1) { state.error = 'splinepace: a Bézier path needs at least one segment (4 control points)'; draw(); return; }
      const seg = Math.max(1, Math.ceil(i / 3));
      state.points.splice(3 * seg - 2, 3);
    } else {
      state.points.splice(i, 1);
    }
    state.selected = -1;
    schedule();
  }

  /** Click on the empty canvas: a new point on the segment of the nearest curve sample, or for
   *  a Bézier path a new straight segment from the last point to the click. */
  function addPoint(x, y) {
    const p = { x, y, t: 0, c: 0, b: 0 };
    if (isBezier()) {
      const last = state.points[state.points.length - 1] || p;
      state.points.push({ x: last.x + (x - last.x) / 3, y: last.y + (y - last.y) / 3, t: 0, c: 0, b: 0 },
                        { x: last.x + 2 * (x - last.x) / 3, y: last.y + 2 * (y - last.y) / 3, t: 0, c: 0, b: 0 }, p);
      state.selected = state.points.length - 1;
      schedule();
      return;
    }
    let at = state.points.length;
    if (state.curve && state.curve.length) {
      let best = Infinity, seg = 0;
      for (const s of state.curve) {
        const d = (s.x - x) ** 2 + (s.y - y) ** 2;
        if (d < best) { best = d; seg = s.segment; }
      }
      const endDistance = (q) => (q.x - x) ** 2 + (q.y - y) ** 2;
      const first = state.points[0], last = state.points[state.points.length - 1];
      // Near an open end: extend the path there; else split the nearest segment.
      if (value('end') !== 'periodic' && endDistance(first) < best) at = 0;
      else if (value('end') !== 'periodic' && endDistance(last) < best) at = state.points.length;
      else at = seg;  // segment k (1-based) runs from point k to point k + 1
    }
    state.points.splice(at, 0, p);
    state.selected = at;
    schedule();
  }

  // ---- pointer interaction ----------------------------------------------------------------
  let drag = null;
  let lastDown = { index: -1, time: 0 };
  const DOUBLE_CLICK_MS = 400;
  function onPointerDown(event) {
    const target = event.target;
    const [px, py] = pointerPixels(event);
    if (target.classList && target.classList.contains('point')) {
      const i = Number(target.dataset.index);
      // A second press on the same point soon after the first removes it. Counted here, not
      // from dblclick: the pointer capture of a drag sends the clicks to the drawing itself.
      if (lastDown.index === i && event.timeStamp - lastDown.time < DOUBLE_CLICK_MS) {
        lastDown = { index: -1, time: 0 };
        removePoint(i);
        event.preventDefault();
        return;
      }
      lastDown = { index: i, time: event.timeStamp };
      state.selected = i;
      drag = { index: i };
      $('drawing').setPointerCapture(event.pointerId);
      draw();
      event.preventDefault();
      return;
    }
    if (state.dimension === 3) {  // the empty canvas of a 3D path: drag to turn the view
      drag = { turn: [px, py, state.turn.azimuth, state.turn.elevation] };
      $('drawing').setPointerCapture(event.pointerId);
      event.preventDefault();
      return;
    }
    const [x, y] = toData(px, py);
    addPoint(x, y);
  }
  function onPointerMove(event) {
    if (!drag) return;
    const [px, py] = pointerPixels(event);
    if (drag.turn) {
      const [x0, y0, a0, e0] = drag.turn;
      state.turn = { azimuth: a0 - (px - x0) * 0.01, elevation: Math.max(-1.5, Math.min(1.5, e0 + (py - y0) * 0.01)) };
      fitView();
      draw();
      return;
    }
    if (state.dimension === 3) return;  // 3D points are selected, edited in the form, not dragged
    const [x, y] = toData(px, py);
    const p = state.points[drag.index];
    p.x = x; p.y = y;
    schedule();
  }
  function onPointerUp() { drag = null; }

  // ---- play -------------------------------------------------------------------------------
  function stop() {
    state.playing = false;
    clearInterval(state.timer);
    $('play').textContent = 'Play';
  }
  function play() {
    if (state.playing) { stop(); return; }
    const run = state.run ? state.run.samples : [];
    if (!run.length) return;
    state.playing = true;
    $('play').textContent = 'Pause';
    if (state.frame >= run.length - 1) state.frame = 0;
    const fps = Math.max(1, Number(value('fps')) || 24);
    state.timer = setInterval(() => {
      const n = state.run ? state.run.samples.length : 0;
      if (!n) { stop(); return; }
      state.frame += 1;
      if (state.frame >= n) state.frame = 0;  // loop
      drawMover();
    }, 1000 / fps);
  }

  // ---- downloads --------------------------------------------------------------------------
  function download(name, type, text) {
    const url = URL.createObjectURL(new Blob([text], { type }));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }
  function samplesCsv() {
    writeFile('/work/points.csv', pointsCsv());
    const columns = value('csv-columns') === '' ? [] : ['--columns', value('csv-columns')];
    command(['sample', ...splineArgs(), ...ruleArgs(), ...timeArgs(), ...methodArgs(value('method')), ...columns,
             '--out', '/work/samples.csv']);
    return readFile('/work/samples.csv');
  }
  function drawingSvg() {
    const copy = $('drawing').cloneNode(true);
    copy.removeAttribute('id');
    for (const e of copy.querySelectorAll('[id]')) e.removeAttribute('id');
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(copy) + '\n';
  }

  // ---- inputs -----------------------------------------------------------------------------
  /** Takes the points the command's reader returns (a points file, an SVG file or path data). */
  function usePoints(r) {
    if (r.error) { state.error = r.error; draw(); return false; }
    const d = r.dimension;
    const pts = [];
    for (let i = 0; i * d < r.points.length; ++i) {
      pts.push({ x: r.points[d * i], y: r.points[d * i + 1], z: d === 3 ? r.points[d * i + 2] : undefined,
                 t: r.tension ? r.tension[i] : 0, c: r.continuity ? r.continuity[i] : 0, b: r.bias ? r.bias[i] : 0 });
    }
    state.dimension = d;
    $('drawing').dataset.dimension = String(d);
    stop();
    state.points = pts;
    state.selected = -1;
    state.frame = 0;
    if (r.bezier) { $('curve').value = 'bezier'; $('extra').value = 'reflect'; }
    else if (r.tension && isBezier()) $('curve').value = 'kochanek-bartels';
    else if (isBezier()) $('curve').value = 'natural';
    showOptions();
    state.view = null;
    recompute();
    fitView();
    draw();
    return true;
  }

  function loadFigureEight() {
    writeFile('/work/figure8.csv', state.module.figureEightCsv());
    $('curve').value = 'natural';
    $('extra').value = 'last';
    usePoints(state.module.readInput({ in: '/work/figure8.csv' }));
  }

  function openFile(file) {
    const reader = new FileReader();
    reader.onload = () => {
      const name = /\.(svg|json|csv)$/i.test(file.name) ? file.name.replace(/[^A-Za-z0-9._-]/g, '_') : 'upload.csv';
      const path = `/work/${name}`;
      writeFile(path, reader.result);
      if (!/\.svg$/i.test(name) && isBezier()) $('curve').value = 'natural';
      usePoints(state.module.readInput({ in: path }));
    };
    reader.readAsText(file);
  }

  /** Shows the fields (and enables the options) that belong to the chosen curve (data-for),
   *  end condition (data-end; a Bézier path counts as natural: it is open), rule (data-rule)
   *  and method (data-method). */
  function showOptions() {
    const curve = value('curve');
    const applies = (e) => {
      const d = e.dataset;
      const end = curve === 'bezier' ? 'natural' : value('end');
      return (!d.for || d.for.split(' ').includes(curve)) && (!d.end || d.end.split(' ').includes(end)) &&
             (!d.rule || d.rule.split(' ').includes(value('rule'))) && (!d.method || d.method === value('method'));
    };
    for (const e of document.querySelectorAll('option[data-for]')) e.disabled = !applies(e);
    // A choice the curve does not take falls back to one it does.
    if ($('end').selectedOptions[0].disabled) $('end').value = 'natural';
    if ($('extra').selectedOptions[0].disabled) $('extra').value = 'reflect';
    for (const e of document.querySelectorAll('label[data-for], label[data-end], label[data-rule], label[data-method]')) {
      e.hidden = !applies(e);
    }
  }

  function wire() {
    for (const e of $('controls').querySelectorAll('input:not([type=file]):not([id^=sel-]), select')) {
      e.addEventListener('input', () => { showOptions(); schedule(); });
      e.addEventListener('change', () => { showOptions(); schedule(); });
    }
    for (const id of ['sel-x', 'sel-y', 'sel-t', 'sel-c', 'sel-b']) $(id).addEventListener('input', editSelected);
    $('delete-point').addEventListener('click', () => removePoint(state.selected));
    $('use-path').addEventListener('click', () => usePoints(state.module.readInput({ svgPath: $('svg-path').value })));
    $('file').addEventListener('change', (e) => { if (e.target.files[0]) openFile(e.target.files[0]); });
    $('reset').addEventListener('click', loadFigureEight);
    $('fit-view').addEventListener('click', () => { fitView(); draw(); });
    $('play').addEventListener('click', play);
    $('download-csv').addEventListener('click', () => {
      try { download('samples.csv', 'text/csv', samplesCsv()); } catch (e) { state.error = e.message; draw(); }
    });
    $('download-svg').addEventListener('click', () => download('splinepace.svg', 'image/svg+xml', drawingSvg()));
    const svg = $('drawing');
    svg.addEventListener('pointerdown', onPointerDown);
    svg.addEventListener('pointermove', onPointerMove);
    svg.addEventListener('pointerup', onPointerUp);
    svg.addEventListener('pointercancel', onPointerUp);
    document.addEventListener('keydown', (e) => {
      if ((e.key === 'Delete' || e.key === 'Backspace') && state.selected >= 0 && !/INPUT|TEXTAREA|SELECT/.test(document.activeElement.tagName)) {
        removePoint(state.selected);
      }
    });
  }

  // For tests and the console: the state and a way to wait for the module.
  window.splinepacePage = {
    state,
    ready: splinepace().then((sp) => {
      state.module = { FS: sp.fs, run: (args) => sp.command(args), readInput: (source) => sp.readInput(source),
                       figureEightCsv: () => sp.figureEightCsv() };
      sp.fs.mkdir('/work');
      wire();
      showOptions();
      loadFigureEight();
      return state;
    }),
    samplesCsv: () => samplesCsv(),
    drawingSvg: () => drawingSvg(),
  };
  window.splinepacePage.ready.catch((e) => {
    $('error').hidden = false;
    $('error').textContent = `splinepace: the WebAssembly module did not start: ${e}`;
  });
})();
