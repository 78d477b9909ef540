// The teleomap report page: reads window.TELEOMAP_REPORT (from data.js, see
// docs/report-format.md) and draws the summary, the 3D animation, the path projections and the
// time plots of the selected scenario. Everything optional in the format may be missing.
import './report.css';
import { createArmView, COLORS } from './armview.js';
import { createPlot } from './plot.js';

const DEG = 180 / Math.PI;
// Colour-blind-friendly palette (Okabe-Ito, plus two) for per-joint series.
const PALETTE = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#E69F00', '#56B4E9', '#7f3fbf', '#8c564b'];
const hex = (c) => `#${c.toString(16).padStart(6, '0')}`;
// The safety levels the simulator and serve write (docs/report-format.md); a blind rig is a
// level of its own, above stop, never a gap in the plot.
const STATUS_LEVEL = { free: 0, caution: 1, stop: 2, partly_blind: 3, blind: 4 };
const STATUS_LABEL = { caution: 'caution', stop: 'stop', partly_blind: 'partly blind', blind: 'blind' };
const STATUS_COLOR = {
  caution: 'rgba(240, 180, 0, 0.22)', stop: 'rgba(220, 40, 40, 0.22)',
  partly_blind: 'rgba(130, 60, 210, 0.22)', blind: 'rgba(80, 20, 140, 0.35)',
};

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) if (c !== null && c !== undefined) e.append(c);
  return e;
}

function fmt(v) {
  if (v === null || v === undefined) return 'n/a';  // undefined metrics are never shown as numbers
  if (typeof v !== 'number') return String(v);
  if (!Number.isFinite(v)) return String(v);
  if (Number.isInteger(v)) return String(v);
  const a = Math.abs(v);
  if (a >= 100) return v.toFixed(0);
  if (a >= 10) return v.toFixed(1);
  if (a >= 0.01) return v.toPrecision(3);
  if (a === 0) return '0';
  return v.toExponential(2);
}

const isArr = Array.isArray;

/**
 * Checks one scenario against "time". A wrong required array (the arms) means the scenario cannot
 * be shown: returns {fatal}. A wrong optional per-frame array (paths, joints, safety parts) is left
 * out of a copy of the scenario and named in {dropped}, so the rest is still shown.
 */
function checkScenario(s) {
  const fatal = [];
  const dropped = [];
  const n = isArr(s.time) ? s.time.length : 0;
  if (!n) fatal.push('no "time" entries');
  const bad = (arr) => arr !== undefined && arr !== null && (!isArr(arr) || arr.length !== n);
  const why = (name, arr) => `"${name}" has ${isArr(arr) ? arr.length : 'no'} entries, "time" has ${n}`;
  for (const [name, arr] of [['human.frames', s.human?.frames], ['slave.frames', s.slave?.frames]]) {
    if (!isArr(arr) || bad(arr)) fatal.push(why(name, arr));
  }
  if (fatal.length) return { fatal, dropped, scenario: s };
  const c = { ...s, joints: s.joints ? { ...s.joints } : undefined, safety: s.safety ? { ...s.safety } : undefined,
    gripper: s.gripper ? { ...s.gripper } : undefined, skeleton: s.skeleton ? { ...s.skeleton } : undefined,
    coverage: s.coverage ? { ...s.coverage } : undefined };
  const optional = [
    ['hand_path', c, 'hand_path'], ['ee_path', c, 'ee_path'],
    ['joints.human', c.joints, 'human'], ['joints.slave_target', c.joints, 'slave_target'],
    ['joints.slave_command', c.joints, 'slave_command'], ['safety.min_distance', c.safety, 'min_distance'],
    ['safety.scale', c.safety, 'scale'], ['safety.status', c.safety, 'status'], ['safety.fired', c.safety, 'fired'],
    ['safety.fired_positions', c.safety, 'fired_positions'], ['sensor_positions', c, 'sensor_positions'],
    ['gripper.command', c.gripper, 'command'], ['gripper.aperture', c.gripper, 'aperture'], ['gripper.mode', c.gripper, 'mode'],
    ['skeleton.frames', c.skeleton, 'frames'], ['coverage.rotations', c.coverage, 'rotations'],
  ];
  for (const [name, obj, key] of optional) {
    if (obj && bad(obj[key])) { dropped.push(why(name, obj[key])); delete obj[key]; }
  }
  return { fatal, dropped, scenario: c };
}

function column(rows, j, scale = 1) {
  return rows.map((r) => (isArr(r) && Number.isFinite(r[j]) ? r[j] * scale : null));
}

function intervals(time, status) {
  // Contiguous runs of caution/stop for shading the time plots.
  const out = [];
  let cur = null;
  for (let i = 0; i < status.length; i++) {
    const st = status[i];
    if (cur && cur.level !== st) { cur.x1 = time[i]; out.push(cur); cur = null; }
    if (!cur && STATUS_COLOR[st]) cur = { level: st, x0: time[i], x1: time[i], color: STATUS_COLOR[st] };
  }
  if (cur) { cur.x1 = time[time.length - 1]; out.push(cur); }
  return out;
}

/** Line segments where the scene's planes cut a projection plane (walls seen edge-on). */
function planeTraces(scene, ax, ay) {
  const out = [];
  for (const o of scene || []) {
    if (o.type !== 'plane' || !isArr(o.normal) || !isArr(o.point)) continue;
    const n = o.normal;
    const len = Math.hypot(n[0], n[1], n[2]) || 1;
    const other = [0, 1, 2].find((k) => k !== ax && k !== ay);
    if (Math.abs(n[other]) / len > 0.05) continue; // not edge-on in this view
    const half = (o.size || 3) / 2;
    // Direction in the projection plane perpendicular to the projected normal.
    const d = [-n[ay], n[ax]];
    const dl = Math.hypot(d[0], d[1]) || 1;
    const c = [o.point[ax], o.point[ay]];
    out.push({ a: [c[0] - (d[0] / dl) * half, c[1] - (d[1] / dl) * half], b: [c[0] + (d[0] / dl) * half, c[1] + (d[1] / dl) * half] });
  }
  return out;
}

function renderSummary(root, data, onPick) {
  const sec = el('section', { class: 'card', id: 'summary' }, el('h2', { text: 'Summary' }));
  const sm = data.summary;
  if (!sm || !isArr(sm.columns) || !isArr(sm.rows) || !sm.rows.length) {
    sec.append(el('p', { class: 'muted', text: 'No summary table in this report.' }));
    root.append(sec);
    return () => {};
  }
  const table = el('table', { class: 'summary-table' });
  table.append(el('thead', {}, el('tr', {}, ...sm.columns.map((c) => el('th', { text: c })))));
  const body = el('tbody');
  const rowEls = [];
  for (const r of sm.rows) {
    const tr = el('tr', {}, ...r.map((v, j) => el('td', { class: typeof v === 'number' || v === null ? 'num' : '', text: j === 0 ? String(v) : fmt(v) })));
    const target = findScenarioForRow(data.scenarios || [], r);
    if (target >= 0) { tr.classList.add('clickable'); tr.title = 'Show this scenario'; tr.addEventListener('click', () => onPick(target)); }
    rowEls.push([tr, target]);
    body.append(tr);
  }
  table.append(body);
  sec.append(el('div', { class: 'table-wrap' }, table));
  sec.append(el('p', { class: 'muted small', text: 'Direction cosine: mean cosine between the palm\'s and the tool\'s displacement over 50 ms windows in which the palm moves (1 = the tool goes where the hand goes, negative = against it); reversed windows: the share going the opposite way; intuitive distance: the paths compared with scale and translation only, so that left must stay left (0 = same path, 1 = nothing in common); shape distance: after the best rotation too (Procrustes). Mapped target first, then the command (after velocity limits and safety). n/a = undefined. Click a row to show that scenario.' }));
  root.append(sec);
  return (index) => { for (const [tr, t] of rowEls) tr.classList.toggle('current', t === index); };
}

function findScenarioForRow(scenarios, row) {
  const [name, mapping] = row;
  let i = scenarios.findIndex((s) => s.name === name && (mapping === undefined || s.mapping === undefined || s.mapping === mapping));
  if (i < 0) i = scenarios.findIndex((s) => s.name === `${name}_${mapping}`);
  if (i < 0) i = scenarios.findIndex((s) => s.name === name);
  return i;
}

function metricsList(m) {
  if (!m) return null;
  // What the operator feels first (docs/mapping.md, "Metrics"); null = undefined, shown as n/a.
  const names = {
    direction_cosine: ['direction cosine (palm vs tool)', ''], reversed_share: ['reversed windows', ''],
    intuitive_distance: ['intuitive distance', ''],
    direction_cosine_command: ['direction cosine, command', ''], intuitive_distance_command: ['intuitive distance, command', ''],
    upper_arm_error_deg: ['upper-arm posture error', '°'], forearm_error_deg: ['forearm posture error', '°'],
    longest_freeze_s: ['longest freeze', 's'], lag_s: ['lag', 's'],
    shape_distance: ['shape distance, command', ''],
    peak_joint_speed: ['peak joint speed', 'rad/s'], ik_failures: ['IK failures', ''],
    time_per_frame_us: ['time per frame', 'µs'], min_obstacle_distance: ['min obstacle distance', 'm'],
  };
  const dl = el('dl', { class: 'metrics' });
  // The JSON's keys come sorted; show what the operator feels first, in the order of `names`.
  const order = Object.keys(names);
  const entries = Object.entries(m).sort((a, b) => {
    const ia = order.indexOf(a[0]), ib = order.indexOf(b[0]);
    return (ia < 0 ? order.length : ia) - (ib < 0 ? order.length : ib);
  });
  for (const [k, v] of entries) {
    const [label, unit] = names[k] || [k.replaceAll('_', ' '), ''];
    dl.append(el('div', {}, el('dt', { text: label }), el('dd', { text: `${fmt(v)}${unit && v !== null ? ` ${unit}` : ''}` })));
  }
  return dl;
}

function legend3d(coverage = false) {
  const item = (color, text, kind = 'line') => el('span', { class: 'legend-item' },
    el('span', { class: kind === 'dot' ? 'legend-dot' : 'legend-swatch', style: kind === 'dot' ? `background:${color}` : `border-top:4px solid ${color}` }), text);
  return el('div', { class: 'plot-legend legend-3d' },
    item(hex(COLORS.human), 'operator arm'), item(hex(COLORS.handPath), 'hand (palm) path'),
    item(hex(COLORS.slave), 'slave arm'), item(hex(COLORS.eePath), 'end-effector path'),
    item(hex(COLORS.scene), 'obstacles'), item(hex(COLORS.fired), 'sensor seeing an obstacle', 'dot'),
    coverage ? item(hex(COLORS.blind), 'blind region: where the largest unseen obstacle (the rig\'s size or more) can touch', 'dot') : null,
    coverage ? item(hex(COLORS.blindSmall), 'only smaller obstacles unseen (see "Sensor coverage")', 'dot') : null,
    el('span', { class: 'legend-item muted', text: 'axes: red x forward, green y left, blue z up; grid 0.1 m; drag to rotate, wheel to zoom' }));
}

function chainLength(points) {
  let sum = 0;
  for (let i = 1; i < (points || []).length; i++) {
    const a = points[i - 1];
    const b = points[i];
    if (isArr(a) && isArr(b)) sum += Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  return sum;
}

/** The 3D view, or a note and a do-nothing stand-in where the browser has no WebGL. */
function makeView(holder, options) {
  try {
    return createArmView(holder, options);
  } catch (e) {
    holder.classList.add('no-webgl');
    holder.append(el('p', { class: 'muted', text: `The 3D view needs WebGL, which this browser did not provide (${e.message}). The plots below do not need it.` }));
    const nothing = () => {};
    return { setFrame: nothing, setPaths: nothing, appendPaths: nothing, setProgress: nothing, setTime: nothing, render: nothing, resize: nothing, dispose: nothing };
  }
}

/** Angle [deg] between two 3-vectors, null when either is missing or zero. */
function angleDeg(a, b) {
  if (!isArr(a) || !isArr(b)) return null;
  const na = Math.hypot(...a);
  const nb = Math.hypot(...b);
  if (!(na > 0) || !(nb > 0)) return null;
  const c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb);
  return Math.acos(Math.max(-1, Math.min(1, c))) * DEG;
}
const sub = (a, b) => (isArr(a) && isArr(b) ? [a[0] - b[0], a[1] - b[1], a[2] - b[2]] : null);

/**
 * The import check: the recording's skeleton (grey, dashed bones, its joints as rings) over the
 * model arm the decomposed angles drive (the 3D view's arm colour), for the current frame, in
 * three projections of the shoulder frame at one scale. Right import: the two arms coincide in
 * direction (the skeleton is scaled to the model's arm length; the hand may differ in length).
 */
function createOverlay(root, s) {
  const names = s.skeleton.points || [];
  const at = (k, name) => { const i = names.indexOf(name); return i >= 0 ? s.skeleton.frames[k]?.[i] : null; };
  const bones = [['torso', 'clavicle'], ['torso', 'other_shoulder'], ['clavicle', 'shoulder'], ['shoulder', 'elbow'],
    ['elbow', 'wrist'], ['wrist', 'hand_end'], ['wrist', 'thumb_tip'], ['wrist', 'index_tip']];
  const sec = el('section', { class: 'card', id: 'import-check' }, el('h2', { text: 'Import check: the recording\'s skeleton over the model arm' }),
    el('p', { class: 'muted small', text: 'The skeleton\'s own joints (grey, dashed; rings) in the model\'s shoulder frame (x forward, y left, z up), scaled to the model\'s arm length, over the model arm driven by the decomposed angles q1..q7 (solid: shoulder, elbow, wrist, palm) at the current frame. If the import is right, upper arm and forearm point the same way in all three views.' }));
  const grid = el('div', { class: 'grid3' });
  const caption = el('p', { class: 'overlay-caption', id: 'overlay-caption' });
  sec.append(grid, caption);
  root.append(sec);
  const views = [[0, 1, 'x–y (top view)'], [0, 2, 'x–z (side view, from the right)'], [1, 2, 'y–z (from behind: the operator\'s left on the left)']];
  const canvases = views.map(([, , title]) => {
    const cv = el('canvas', { class: 'overlay-canvas', width: '320', height: '280' });
    grid.append(el('figure', { class: 'overlay-fig' }, cv, el('figcaption', { class: 'small muted', text: title })));
    return cv;
  });
  // One scale for every frame: the largest extent of both arms over the clip.
  let reach = 0.1;
  for (const f of s.skeleton.frames || []) for (const p of f || []) if (isArr(p)) reach = Math.max(reach, Math.hypot(...p));
  for (const f of s.human?.frames || []) for (const p of f || []) if (isArr(p)) reach = Math.max(reach, Math.hypot(...p));
  const humanColor = hex(COLORS.human);
  function draw(k) {
    const model = s.human?.frames?.[k] || [];
    views.forEach(([ax, ay], v) => {
      const cv = canvases[v];
      const g = cv.getContext('2d');
      const w = cv.width;
      const h = cv.height;
      const sc = (0.45 * Math.min(w, h)) / reach;
      // Screen x: the first axis (y left -> screen left, as seen from behind); screen up: the second.
      const flip = ax === 1 ? -1 : 1;
      const px = (p) => [w / 2 + flip * p[ax] * sc, h / 2 - p[ay] * sc];
      g.clearRect(0, 0, w, h);
      g.fillStyle = '#ffffff';
      g.fillRect(0, 0, w, h);
      g.strokeStyle = '#d8dde3';
      g.lineWidth = 1;
      g.beginPath(); g.moveTo(0, h / 2); g.lineTo(w, h / 2); g.moveTo(w / 2, 0); g.lineTo(w / 2, h); g.stroke();
      // model arm
      g.strokeStyle = humanColor;
      g.lineWidth = 6;
      g.lineCap = 'round';
      g.beginPath();
      model.forEach((p, i) => { if (!isArr(p)) return; const [x, y] = px(p); if (i === 0) g.moveTo(x, y); else g.lineTo(x, y); });
      g.stroke();
      g.fillStyle = humanColor;
      for (const p of model) if (isArr(p)) { const [x, y] = px(p); g.beginPath(); g.arc(x, y, 4.5, 0, 2 * Math.PI); g.fill(); }
      // skeleton
      g.strokeStyle = '#2b2f36';
      g.lineWidth = 2;
      g.setLineDash([6, 4]);
      for (const [a, b] of bones) {
        const pa = at(k, a);
        const pb = at(k, b);
        if (!isArr(pa) || !isArr(pb)) continue;
        const [x0, y0] = px(pa);
        const [x1, y1] = px(pb);
        g.beginPath(); g.moveTo(x0, y0); g.lineTo(x1, y1); g.stroke();
      }
      g.setLineDash([]);
      for (const name of names) {
        const p = at(k, name);
        if (!isArr(p)) continue;
        const [x, y] = px(p);
        g.beginPath(); g.arc(x, y, 3.5, 0, 2 * Math.PI); g.stroke();
      }
    });
    const ua = angleDeg(sub(at(k, 'elbow'), at(k, 'shoulder')), sub(model[1], model[0]));
    const fa = angleDeg(sub(at(k, 'wrist'), at(k, 'elbow')), sub(model[2], model[1]));
    const f = (v) => (v === null ? '—' : `${v.toFixed(1)}°`);
    caption.textContent = `Frame ${k} (t = ${fmt(s.time[k])} s): the model's upper arm is ${f(ua)} and its forearm ${f(fa)} from the skeleton's.`;
    caption.dataset.upperArmDeg = ua === null ? '' : ua.toFixed(3);
    caption.dataset.forearmDeg = fa === null ? '' : fa.toFixed(3);
  }
  return { draw };
}

class ScenarioView {
  constructor(root, s) {
    this.s = s;
    this.n = s.time.length;
    this.index = 0;
    this.playing = false;
    this.speed = 1;
    this.plots = [];
    this.root = root;
    const t = s.time;
    const duration = t[this.n - 1] - t[0];

    // --- header
    const head = el('section', { class: 'card' });
    head.append(el('h2', { text: s.name || 'scenario' }));
    if (s.description) head.append(el('p', { text: s.description }));
    const facts = [`mapping: ${s.mapping || '—'}`, `${this.n} frames`, `${fmt(duration)} s`];
    if (Number.isFinite(s.rate)) facts.push(`control rate ${fmt(s.rate)} Hz`);
    facts.push(s.scene?.length ? `${s.scene.length} obstacle(s)` : 'no scene');
    head.append(el('p', { class: 'muted', text: facts.join(' · ') }));
    const ml = metricsList(s.metrics);
    if (ml) head.append(ml);
    if (s.__dropped?.length) {
      head.append(el('p', { class: 'banner warn dropped', text: `Left out of this scenario because their length does not match "time": ${s.__dropped.join('; ')}.` }));
    }
    root.append(head);

    // --- 3D view and controls
    const vsec = el('section', { class: 'card', id: 'view3d' }, el('h2', { text: 'Both arms, animated' }));
    const holder = el('div', { class: 'arm-view' });
    const cov = s.coverage && isArr(s.coverage.links) ? s.coverage : null;
    vsec.append(holder, legend3d(!!cov));
    const play = el('button', { type: 'button', class: 'play', id: 'play', text: '▶ Play' });
    const slider = el('input', { type: 'range', min: '0', max: String(this.n - 1), value: '0', step: '1', id: 'scrub', 'aria-label': 'frame' });
    const clock = el('span', { class: 'clock', id: 'clock' });
    const status = el('span', { class: 'status-chip', id: 'status-chip' });
    const speed = el('select', { id: 'speed', 'aria-label': 'playback speed' },
      ...[0.25, 0.5, 1, 2].map((v) => { const o = el('option', { value: String(v), text: `${v}×` }); if (v === 1) o.selected = true; return o; }));
    const blindToggle = el('input', { type: 'checkbox', id: 'show-blind' });
    blindToggle.checked = true;
    vsec.append(el('div', { class: 'controls' }, play, slider, clock, el('label', {}, 'speed ', speed),
      cov ? el('label', {}, blindToggle, ' blind regions') : null, status));
    root.append(vsec);
    blindToggle.addEventListener('change', () => { this.view.showCoverage?.(blindToggle.checked); this.show(this.index); });
    if (s.coverage) this.coverageCard(root, s.coverage);
    this.play = play; this.slider = slider; this.clock = clock; this.statusChip = status;
    play.addEventListener('click', () => this.toggle());
    slider.addEventListener('input', () => { this.pause(); this.show(Number(slider.value)); });
    speed.addEventListener('change', () => { this.speed = Number(speed.value); });

    const safety = s.safety || null;
    const extentSlave = [];
    for (const f of s.slave?.frames || []) for (const p of f || []) extentSlave.push(p);
    for (const o of s.scene || []) for (const k of ['center', 'a', 'b']) if (isArr(o[k])) extentSlave.push(o[k]);
    const extentHuman = [];
    for (const f of s.human?.frames || []) for (const p of f || []) extentHuman.push(p);
    this.view = makeView(holder, {
      scene: s.scene || [],
      slaveRadius: s.slave?.radius || 0.05,
      sensors: safety?.sensors || [],
      humanPointCount: s.human?.points?.length || s.human?.frames?.[0]?.length || 4,
      slavePointCount: s.slave?.points?.length || s.slave?.frames?.[0]?.length || 7,
      extent: { human: extentHuman, slave: extentSlave },
      reach: { human: chainLength(s.human?.frames?.[0]), slave: chainLength(s.slave?.frames?.[0]) },
      pathCapacity: this.n,
      coverage: cov ? cov.links.map((l) => ({ spots: isArr(l.spots) ? l.spots : [], large: l.largest >= cov.obstacle_size - 1e-12 })) : [],
    });
    this.view.setPaths(s.hand_path || [], s.ee_path || []);
    this.overlay = s.skeleton && isArr(s.skeleton.frames) ? createOverlay(root, s) : null;

    // --- paths
    const psec = el('section', { class: 'card', id: 'paths' }, el('h2', { text: 'Hand path and end-effector path' }),
      el('p', { class: 'muted small', text: 'Projections of the palm centre (operator, shoulder frame) and of the slave\'s end effector (base frame) onto the three coordinate planes, equal scale on both axes, as in the paper\'s Figs. 6–8. Both frames point the same way (x forward, y left, z up). Rings: start; dots: current frame.' }));
    const pgrid = el('div', { class: 'grid3' });
    psec.append(pgrid);
    root.append(psec);
    const hand = s.hand_path || [];
    const ee = s.ee_path || [];
    const projections = [[0, 1, 'x–y (top view)'], [0, 2, 'x–z (side view, from the right)'], [1, 2, 'y–z (front view, facing the operator)']];
    const axisName = ['x', 'y', 'z'];
    for (const [ax, ay, name] of projections) {
      const traces = planeTraces(s.scene, ax, ay).map((g, i) => ({ ...g, color: '#8f9aa6', label: i === 0 ? 'wall / plane (edge-on)' : undefined }));
      // Keep the walls in view: include the point of each wall trace nearest to the paths' centre.
      const cx = column(ee, ax).concat(column(hand, ax)).filter(Number.isFinite);
      const cy = column(ee, ay).concat(column(hand, ay)).filter(Number.isFinite);
      const mid = [cx.reduce((a, b) => a + b, 0) / (cx.length || 1), cy.reduce((a, b) => a + b, 0) / (cy.length || 1)];
      const near = traces.map((g) => {
        const d = [g.b[0] - g.a[0], g.b[1] - g.a[1]];
        const l2 = d[0] * d[0] + d[1] * d[1] || 1;
        const u = Math.max(0, Math.min(1, ((mid[0] - g.a[0]) * d[0] + (mid[1] - g.a[1]) * d[1]) / l2));
        return [g.a[0] + u * d[0], g.a[1] + u * d[1]];
      });
      this.plots.push(createPlot(pgrid, {
        title: `Paths in ${name}`, xLabel: `${axisName[ax]} [m]`, yLabel: `${axisName[ay]} [m]`, equalAspect: true, cursor: 'points',
        height: 300,
        series: [
          { label: 'hand (operator)', color: hex(COLORS.handPath), x: column(hand, ax), y: column(hand, ay), marker: true, width: 2.2 },
          { label: 'end effector (slave)', color: hex(COLORS.eePath), x: column(ee, ax), y: column(ee, ay), marker: true, width: 2.2 },
        ],
        segments: traces,
        rangePoints: { x: near.map((p) => p[0]), y: near.map((p) => p[1]) },
      }));
    }

    // --- time plots (a click or drag on one moves the animation to that time)
    const seek = (time) => { this.pause(); this.show(this.frameAt(time)); };
    const tsec = el('section', { class: 'card', id: 'timeplots' }, el('h2', { text: 'Over time' }));
    const tgrid = el('div', { class: 'grid2' });
    tsec.append(tgrid);
    root.append(tsec);
    const bands = safety && isArr(safety.status) ? intervals(t, safety.status) : [];
    const bandLevels = new Set(bands.map((b) => b.level));
    const bandLegend = bands.length
      ? Object.keys(STATUS_LABEL).filter((l) => l === 'caution' || l === 'stop' || bandLevels.has(l)).map((l) => ({ label: STATUS_LABEL[l], color: STATUS_COLOR[l] }))
      : [];
    const j = s.joints || {};
    if (isArr(j.human)) {
      const names = j.human_names || j.human[0].map((_, k) => `q${k + 1}`);
      this.plots.push(createPlot(tgrid, {
        title: 'Operator joint angles', xLabel: 'time [s]', yLabel: 'angle [deg]', cursor: 'vline', onPick: seek,
        series: names.map((nm, k) => ({ label: nm, color: PALETTE[k % PALETTE.length], x: t, y: column(j.human, k, DEG) })),
      }));
    }
    if (isArr(j.slave_command) || isArr(j.slave_target)) {
      const first = (j.slave_command || j.slave_target)[0] || [];
      const names = j.slave_names || first.map((_, k) => `joint ${k + 1}`);
      const series = [];
      names.forEach((nm, k) => {
        const color = PALETTE[k % PALETTE.length];
        if (isArr(j.slave_command)) series.push({ label: `${nm}`, color, x: t, y: column(j.slave_command, k, DEG) });
        if (isArr(j.slave_target)) series.push({ label: isArr(j.slave_command) ? null : nm, color, dash: [5, 4], width: 1.4, x: t, y: column(j.slave_target, k, DEG) });
      });
      const p = createPlot(tgrid, {
        title: isArr(j.slave_command) && isArr(j.slave_target) ? 'Slave joint angles: command (solid) vs mapped target (dashed)' : 'Slave joint angles',
        xLabel: 'time [s]', yLabel: 'angle [deg]', cursor: 'vline', onPick: seek, series, bands, bandLegend,
      });
      this.plots.push(p);
    }
    // The gripper: the operator's aperture and the command as an opening (0 closed, 1 open).
    const g = s.gripper;
    if (g && isArr(g.command) && g.command.length === this.n) {
      const span = (g.open - g.closed) || 1;
      const opening = g.command.map((v) => (Number.isFinite(v) ? (v - g.closed) / span : null));
      const ap = isArr(g.aperture) && g.aperture.length === this.n ? g.aperture : [];
      const held = isArr(g.mode) ? g.mode.map((m) => (String(m).startsWith('hold') ? 'caution' : 'free')) : [];
      const unit = g.type === 'revolute' ? 'rad' : 'm';
      const series = [{ label: `gripper '${g.joint}' opening (${fmt(g.closed)}..${fmt(g.open)} ${unit})`, color: '#1f77b4', x: t, y: opening, width: 2 }];
      if (ap.some((v) => v !== null)) series.push({ label: 'operator aperture (thumb–index)', color: '#ff7f0e', dash: [5, 4], width: 1.6, x: t, y: ap });
      const box = el('div', { class: 'gripper-plot', id: 'gripper-plot' });
      tgrid.append(box);
      this.plots.push(createPlot(box, {
        title: 'Grasp: operator aperture and gripper opening (0 closed, 1 open; shaded: holding)', xLabel: 'time [s]', yLabel: 'opening [–]',
        cursor: 'vline', onPick: seek, yRange: [-0.05, 1.05], series,
        bands: held.length ? intervals(t, held) : [], bandLegend: held.includes('caution') ? [{ label: 'holding', color: STATUS_COLOR.caution }] : [],
      }));
      box.append(el('p', { class: 'muted small', id: 'grip-source', text: `aperture source: ${g.source || '—'}` }));
    }
    if (safety) {
      if (isArr(safety.min_distance)) {
        const z = safety.zones || {};
        const hlines = [];
        if (Number.isFinite(z.caution)) hlines.push({ y: z.caution, label: `caution zone starts (${fmt(z.caution)} m)`, color: '#c99400' });
        if (Number.isFinite(z.stop)) hlines.push({ y: z.stop, label: `stop margin (${fmt(z.stop)} m)`, color: '#cc2222' });
        this.plots.push(createPlot(tgrid, {
          title: 'Smallest sensed obstacle distance', xLabel: 'time [s]', yLabel: 'distance [m]', cursor: 'vline', onPick: seek,
          series: [{ label: 'min over all sensors (gap = nothing in range)', color: '#7a2ea0', x: t, y: safety.min_distance, width: 2 }],
          hlines, bands, bandLegend,
        }));
      }
      if (isArr(safety.scale)) {
        const names = j.slave_names || (safety.scale[0] || []).map((_, k) => `joint ${k + 1}`);
        this.plots.push(createPlot(tgrid, {
          title: 'Increment scale factor per slave joint (1 = free, 0 = stopped)', xLabel: 'time [s]', yLabel: 'scale [–]', cursor: 'vline', onPick: seek,
          yRange: [-0.05, 1.1], bands, bandLegend,
          series: names.map((nm, k) => ({ label: nm, color: PALETTE[k % PALETTE.length], x: t, y: column(safety.scale, k), step: true, width: 2 - k * 0.15 })),
        }));
      }
      if (isArr(safety.status) || isArr(s.alarms)) {
        const level = isArr(safety.status) ? safety.status.map((v) => STATUS_LEVEL[v] ?? null) : [];
        const blindSeen = level.some((v) => v !== null && v >= 3) || (s.alarms || []).some((a) => String(a.level).endsWith('blind'));
        const events = (s.alarms || []).filter((a) => Number.isFinite(a.t)).map((a) => ({
          x: a.t, y: a.event === 'clear' ? 0 : STATUS_LEVEL[a.level] ?? 1, color: a.event === 'clear' ? '#2a9d3a' : a.level === 'stop' ? '#cc2222' : String(a.level).endsWith('blind') ? '#6a2aa8' : '#c99400',
        }));
        const series = level.length ? [{ label: 'safety status', color: '#1f4e9a', x: t, y: level, step: true, width: 2 }] : [];
        this.plots.push(createPlot(tgrid, {
          title: 'Safety status and alarm events (▲ raise or clear)', xLabel: 'time [s]', yLabel: 'status', cursor: 'vline', onPick: seek,
          xRange: [t[0], t[this.n - 1]], yRange: [-0.3, blindSeen ? 4.4 : 2.4],
          yTicks: [{ v: 0, label: 'free' }, { v: 1, label: 'caution' }, { v: 2, label: 'stop' },
            ...(blindSeen ? [{ v: 3, label: 'partly blind' }, { v: 4, label: 'blind' }] : [])],
          series, events, bands, bandLegend,
        }));
      }
    } else {
      tgrid.append(el('p', { class: 'muted note', text: 'No scene in this scenario: no obstacle distance, scale factors or alarms to show.' }));
    }

    // --- alarms table
    if (isArr(s.alarms)) {
      const asec = el('section', { class: 'card', id: 'alarms' }, el('h2', { text: `Alarms (${s.alarms.length})` }));
      if (!s.alarms.length) asec.append(el('p', { class: 'muted', text: 'No alarm was raised.' }));
      else {
        const cols = ['t [s]', 'level', 'event', 'sensor', 'link', 'distance [m]', 'place on the operator\'s arm'];
        const keys = ['t', 'level', 'event', 'sensor', 'link', 'distance', 'human_place'];
        const table = el('table', { class: 'alarm-table' }, el('thead', {}, el('tr', {}, ...cols.map((c) => el('th', { text: c })))));
        const body = el('tbody');
        for (const a of s.alarms) {
          const tr = el('tr', { class: `level-${a.level}` }, ...keys.map((k) => el('td', { text: fmt(a[k]) })));
          tr.addEventListener('click', () => { this.pause(); this.show(this.frameAt(a.t)); });
          body.append(tr);
        }
        table.append(body);
        asec.append(el('div', { class: 'table-wrap scroll' }, table));
      }
      root.append(asec);
    }

    this.show(0);
  }

  /** The rig's blind regions per link (sim::analyseCoverage; docs/safety.md, "Sensor coverage"). */
  coverageCard(root, c) {
    const sec = el('section', { class: 'card', id: 'coverage' }, el('h2', { text: `Sensor coverage: where the rig "${c.rig || '?'}" is blind` }));
    if (!isArr(c.links)) {
      sec.append(el('p', { class: 'muted', text: `Not analysed: ${c.note || 'no coverage data'}.` }));
      root.append(sec);
      return;
    }
    const S = c.obstacle_size;
    const blindLinks = c.links.filter((l) => l.blind > 0).length;
    sec.append(el('p', { id: 'coverage-verdict', class: c.sees_all ? '' : 'banner warn', text: c.sees_all
      ? `${c.sensors} sensors, ${c.rays} rays: every probe of ${fmt(S)} m (sphere, box edge, box corner) is seen in time on every link.`
      : `${c.sensors} sensors, ${c.rays} rays: blind to obstacles of ${fmt(S)} m on ${blindLinks} of ${c.links.length} links (below, and drawn on the slave in the 3D view).` }));
    const size = (v) => {
      if (!(v > 0)) return '—';
      return v >= 8 * S - 1e-9 ? `≥ ${fmt(v)}` : fmt(v);
    };
    const cols = ['link', 'v_link [m/s]', 'c_req [m]', 'probes', `blind at ${fmt(S)} m`, 'largest blind sphere [m]', 'edge [m]', 'corner [m]', 'drawn points'];
    const table = el('table', { class: 'coverage-table' }, el('thead', {}, el('tr', {}, ...cols.map((h) => el('th', { text: h })))));
    const body = el('tbody');
    for (const l of c.links) {
      const cells = [l.link, fmt(l.speed), fmt(l.required_clearance), fmt(l.probes), fmt(l.blind), size(l.blind_sphere), size(l.blind_edge), size(l.blind_corner), fmt(isArr(l.spots) ? l.spots.length : 0)];
      body.append(el('tr', { class: l.blind > 0 ? 'blind' : '' }, ...cells.map((v, k) => el('td', { class: k ? 'num' : '', text: v }))));
    }
    table.append(body);
    sec.append(el('div', { class: 'table-wrap' }, table));
    sec.append(el('p', { class: 'muted small', text: `Probes on a grid over each moving link's capsule (2 cm along, 24 around, the rounded ends too), each coming straight in along the surface normal at the zero pose from the stop margin down to c_req (two cycles at v_link, the fastest the link moves at the velocity limits): a sphere of the size, a cube edge-on (three edge directions) and corner-on. Blind = no simulated reading within the caution distance on the way. Largest: over the sizes ${fmt(S / 4)} … ${fmt(8 * S)} m (≥: blind even at the largest tried). The 3D view draws, on each link as it moves, every point where the largest blind probe of that link can touch unseen: purple where it is the declared size or larger, pale where only smaller obstacles are unseen. The analysis is static and necessary, not sufficient: an arm that moves sideways onto an edge is what the random-scene test checks.` }));
    root.append(sec);
  }

  frameAt(time) {
    const t = this.s.time;
    let lo = 0;
    let hi = this.n - 1;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (t[mid] <= time) lo = mid; else hi = mid - 1; }
    return lo;
  }

  show(i) {
    const s = this.s;
    this.index = Math.max(0, Math.min(this.n - 1, i));
    const k = this.index;
    const fired = s.safety?.fired?.[k] || [];
    const firedPos = s.safety?.fired_positions?.[k] || (isArr(s.sensor_positions) ? fired.map((f) => s.sensor_positions[k]?.[f]) : null);
    const g = s.gripper;
    if (g && isArr(g.command) && this.view.setGripper) {
      const opening = Number.isFinite(g.command[k]) ? (g.command[k] - g.closed) / ((g.open - g.closed) || 1) : null;
      this.view.setGripper(opening);
    }
    this.view.setFrame(s.human?.frames?.[k], s.slave?.frames?.[k], fired, firedPos);
    const cov = s.coverage;
    if (cov && isArr(cov.links) && this.view.setCoverage) {
      // Each link's pose at this frame: its origin (slave.frames, every link) and orientation.
      const rot = cov.rotations?.[k];
      this.view.setCoverage(cov.links.map((l, i) => {
        const p = s.slave?.frames?.[k]?.[l.index];
        const q = rot?.[i];
        return isArr(p) && isArr(q) ? [...p, ...q] : null;
      }));
    }
    this.view.setProgress(k);
    this.view.setTime(s.time[k]);
    this.slider.value = String(k);
    const t = s.time[k];
    this.clock.textContent = `t = ${t.toFixed(2)} s / ${s.time[this.n - 1].toFixed(2)} s`;
    const st = s.safety?.status?.[k];
    this.statusChip.textContent = st ? `${st}${fired.length ? ` · ${fired.length} sensor(s) firing` : ''}` : '';
    this.statusChip.className = `status-chip ${st ? `status-${st}` : 'hidden'}`;
    const gm = s.gripper?.mode?.[k];
    if (gm) this.statusChip.textContent += `${this.statusChip.textContent ? ' · ' : ''}gripper ${gm}`;
    if (gm && !st) this.statusChip.className = 'status-chip status-free';
    for (const p of this.plots) p.setCursor(t, k);
    if (this.overlay) this.overlay.draw(k);
  }

  toggle() { if (this.playing) this.pause(); else this.start(); }

  start() {
    if (this.index >= this.n - 1) this.show(0);
    this.playing = true;
    this.play.textContent = '❚❚ Pause';
    const t0 = this.s.time[this.index];
    let wall0 = null;
    const step = (now) => {
      if (!this.playing) return;
      if (wall0 === null) wall0 = now;
      const target = t0 + ((now - wall0) / 1000) * this.speed;
      const i = this.frameAt(target);
      if (i !== this.index) this.show(i);
      if (i >= this.n - 1) { this.pause(); return; }
      this.raf = requestAnimationFrame(step);
    };
    this.raf = requestAnimationFrame(step);
  }

  pause() {
    this.playing = false;
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.play.textContent = '▶ Play';
  }

  dispose() { this.pause(); this.view.dispose(); }
}

function main() {
  const app = document.getElementById('app');
  const data = window.TELEOMAP_REPORT;
  if ((!data || typeof data !== 'object') && location.protocol.startsWith('http')) {
    // Served by `teleomap serve --viewer`: no data.js, but a live feed (see docs/report-format.md).
    startLive(app).catch(() => noData(app));
    return;
  }
  if (!data || typeof data !== 'object') {
    noData(app);
    return;
  }
  report(app, data);
}

function noData(app) {
  app.append(el('div', { class: 'banner error', text: 'No report data: data.js is missing next to index.html, or it does not set window.TELEOMAP_REPORT. Run `teleomap demo --out DIR` or `teleomap sim SCENARIO --out DIR` to write a report folder.' }));
  window.TELEOMAP_READY = true;
}

/** The live viewer: the same 3D view, fed from the runtime's HTTP server (config + events). */
async function startLive(app) {
  const res = await fetch('config', { cache: 'no-store' });
  if (!res.ok) throw new Error(`config: HTTP ${res.status}`);
  const cfg = await res.json();
  document.title = 'teleomap live';
  app.append(el('header', { class: 'page-header' }, el('h1', { text: cfg.title || 'teleomap live viewer' }),
    el('span', { class: 'muted', text: 'the operator\'s arm and the slave, as the running loop commands them' })));
  const sec = el('section', { class: 'card', id: 'view3d' });
  const holder = el('div', { class: 'arm-view' });
  const conn = el('span', { class: 'status-chip status-caution', id: 'live-connection', text: 'connecting' });
  const clock = el('span', { class: 'clock', id: 'clock', text: 't = —' });
  const state = el('span', { class: 'muted', id: 'live-state' });
  const chip = el('span', { class: 'status-chip hidden', id: 'status-chip' });
  const angles = el('div', { class: 'live-angles muted small', id: 'live-angles' });
  sec.append(holder, legend3d(), el('div', { class: 'controls' }, conn, clock, state, chip), angles);
  app.append(sec);
  const view = makeView(holder, {
    scene: cfg.scene || [], slaveRadius: cfg.slave_radius || 0.05, sensors: cfg.sensors || [],
    humanPointCount: (cfg.human_points || []).length || 4, slavePointCount: (cfg.slave_points || []).length || 7,
    reach: cfg.reach || { human: 0.65, slave: 1.4 },
    extent: cfg.extent, pathCapacity: 1024, pathLimit: 20000,
  });
  window.TELEOMAP_VIEW = { view };
  let frames = 0;
  const deg = (q) => (isArr(q) ? q.map((v) => (Number.isFinite(v) ? (v * DEG).toFixed(1) : '—')).join(', ') : '—');
  const source = new EventSource('events');
  source.onopen = () => { conn.textContent = 'live'; conn.className = 'status-chip status-free'; };
  source.onerror = () => { conn.textContent = 'disconnected, retrying'; conn.className = 'status-chip status-stop'; };
  source.onmessage = (e) => {
    let s;
    try { s = JSON.parse(e.data); } catch { return; }
    if (!s || !Number.isFinite(s.t)) return;
    frames++;
    view.setFrame(s.human, s.slave, s.fired || [], s.fired_positions || null);
    view.appendPaths(isArr(s.human) ? s.human[s.human.length - 1] : null, isArr(s.slave) ? s.slave[s.slave.length - 1] : null);
    clock.textContent = `t = ${s.t.toFixed(2)} s`;
    state.textContent = `${s.state || ''}${Number.isFinite(s.min_distance) ? ` · nearest obstacle ${s.min_distance.toFixed(3)} m` : ''}`;
    chip.textContent = s.safety || '';
    chip.className = `status-chip ${s.safety ? `status-${s.safety}` : 'hidden'}`;
    angles.textContent = `operator [deg]: ${deg(s.q_human)}   ·   slave command [deg]: ${deg(s.q_command)}`;
    window.TELEOMAP_LIVE_FRAMES = frames;
  };
  window.TELEOMAP_READY = true;
}

function report(app, data) {
  document.title = data.title || 'teleomap report';
  const header = el('header', { class: 'page-header' }, el('h1', { text: data.title || 'teleomap report' }));
  if (data.generated) header.append(el('span', { class: 'muted', text: `generated ${data.generated}` }));
  app.append(header);
  if (data.complete === false) {
    app.append(el('div', { class: 'banner warn', id: 'incomplete-banner', text: 'This report is INCOMPLETE: the run that writes it had not finished (or failed) when this page was written. Numbers and plots may be missing or partial.' }));
  }
  const scenarios = isArr(data.scenarios) ? [...data.scenarios] : [];
  let current = null;
  const picker = el('select', { id: 'scenario-select', 'aria-label': 'scenario' });
  const markRow = renderSummary(app, data, (i) => pick(i, true));
  const bar = el('nav', { class: 'card scenario-bar' }, el('label', { for: 'scenario-select', text: 'Scenario ' }), picker);
  app.append(bar);
  const holder = el('div', { id: 'scenario' });
  app.append(holder);
  const valid = [];
  scenarios.forEach((s, i) => {
    const checked = checkScenario(s || {});
    if (checked.fatal.length) {
      app.insertBefore(el('div', { class: 'banner warn', text: `Scenario "${s?.name ?? i}" cannot be shown: ${checked.fatal.join('; ')}.` }), bar);
      return;
    }
    scenarios[i] = checked.scenario;
    scenarios[i].__dropped = checked.dropped;
    valid.push(i);
    picker.append(el('option', { value: String(i), text: `${s.name || `scenario ${i + 1}`}${s.mapping ? ` (${s.mapping})` : ''}` }));
  });
  if (!valid.length) {
    holder.append(el('p', { class: 'muted', text: 'This report has no scenario to show.' }));
    window.TELEOMAP_READY = true;
    return;
  }
  function pick(i, scroll) {
    if (!valid.includes(i)) return;
    if (current) current.dispose();
    holder.replaceChildren();
    picker.value = String(i);
    markRow(i);
    current = new ScenarioView(holder, scenarios[i]);
    window.TELEOMAP_VIEW = current;
    if (scroll) bar.scrollIntoView({ behavior: 'instant', block: 'start' });
  }
  picker.addEventListener('change', () => pick(Number(picker.value), false));
  document.addEventListener('keydown', (e) => {
    if (!current || e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    if (e.key === ' ') { e.preventDefault(); current.toggle(); }
    if (e.key === 'ArrowRight') { current.pause(); current.show(current.index + 1); }
    if (e.key === 'ArrowLeft') { current.pause(); current.show(current.index - 1); }
  });
  let resizeTimer = 0;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(() => { if (current) { for (const p of current.plots) p.redraw(); current.show(current.index); } }, 150);
  });
  const fromHash = Number(new URLSearchParams(location.hash.slice(1)).get('scenario'));
  pick(Number.isInteger(fromHash) && valid.includes(fromHash) ? fromHash : valid[0], false);
  // For tests and scripts: select a scenario by index.
  window.TELEOMAP_PICK = (i) => pick(i, false);
  window.TELEOMAP_READY = true;
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
else main();
