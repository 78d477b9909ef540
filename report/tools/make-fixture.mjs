// Writes a realistic report data.js (docs/report-format.md) without the C++ side, for developing
// the page and for the browser test. The motions are the paper's (wrist wrestling, lucky-cat wave,
// kite, kite against a wall); the kinematics follow docs/conventions.md (human right arm with
// H = 1.70 m, the assumed Lingxi 5-DOF slave), the mapping is Table 1, and a simple stand-in for
// the safety layer (Eq. 2 joint selection by finite differences, Eq. 3 step scaling) produces
// distances, scale factors, fired sensors and alarms. It is a fixture, not the library's result.
//
// usage: node make-fixture.mjs [--out data.js] [--incomplete] [--minimal]
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';

const args = process.argv.slice(2);
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : undefined; };
const out = resolve(opt('--out') || 'data.js');
const incomplete = args.includes('--incomplete');
const minimal = args.includes('--minimal');

// ---- small rotation algebra (3x3 as arrays of rows)
const mul = (A, B) => A.map((r) => [0, 1, 2].map((j) => r[0] * B[0][j] + r[1] * B[1][j] + r[2] * B[2][j]));
const apply = (A, v) => A.map((r) => r[0] * v[0] + r[1] * v[1] + r[2] * v[2]);
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const rx = (t) => [[1, 0, 0], [0, Math.cos(t), -Math.sin(t)], [0, Math.sin(t), Math.cos(t)]];
const ry = (t) => [[Math.cos(t), 0, Math.sin(t)], [0, 1, 0], [-Math.sin(t), 0, Math.cos(t)]];
const rz = (t) => [[Math.cos(t), -Math.sin(t), 0], [Math.sin(t), Math.cos(t), 0], [0, 0, 1]];
let seed = 12345;
const rand = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
const r6 = (v) => Math.round(v * 1e6) / 1e6;
const round = (x) => (Array.isArray(x) ? x.map(round) : typeof x === 'number' ? r6(x) : x);

// ---- human right arm (conventions.md): axes q1 -y, q2 -z, q3 -x, q4 -y, q5 +x, q6 -y, q7 -z
const H = 1.7;
const UPPER = 0.186 * H;
const FORE = 0.146 * H;
const PALM = 0.108 * H * 0.5;
function humanFk(q) {
  let R = mul(mul(ry(-q[0]), rz(-q[1])), rx(-q[2]));
  const shoulder = [0, 0, 0];
  const elbow = apply(R, [UPPER, 0, 0]);
  R = mul(R, ry(-q[3]));
  const wrist = add(elbow, apply(R, [FORE, 0, 0]));
  R = mul(mul(mul(R, rx(q[4])), ry(-q[5])), rz(-q[6]));
  const palm = add(wrist, apply(R, [PALM, 0, 0]));
  return [shoulder, elbow, wrist, palm];
}

// ---- slave (lingxi5, assumed): yaw -z at base; shoulder at z 0.2; pitches -y; roll +x
const SLAVE_LINKS = ['base_link', 'turret_link', 'upper_arm_link', 'forearm_link', 'wrist_link', 'gripper_link', 'tool_link'];
function slaveFk(q) {
  let R = rz(-q[0]);
  const base = [0, 0, 0];
  const shoulder = [0, 0, 0.2];
  R = mul(R, ry(-q[1]));
  const elbow = add(shoulder, apply(R, [0.6, 0, 0]));
  R = mul(R, ry(-q[2]));
  const wrist = add(elbow, apply(R, [0.55, 0, 0]));
  R = mul(R, ry(-q[3]));
  const gripper = add(wrist, apply(R, [0.08, 0, 0]));
  R = mul(R, rx(q[4]));
  const tool = add(gripper, apply(R, [0.15, 0, 0]));
  return { points: [base, base, shoulder, elbow, wrist, gripper, tool], R };
}

// ---- Table 1 (radians); "elbow above shoulder" judged from the elbow height with hysteresis
function table1(q, state) {
  const elbowZ = humanFk(q)[1][2];
  if (state.above && elbowZ < -0.01) state.above = false;
  if (!state.above && elbowZ > 0.01) state.above = true;
  const t = [0, 0, 0, 0, 0];
  if (state.above) t[1] += q[0]; else t[2] += -2 * q[0];
  t[0] += q[1];
  const q3 = q[2];
  // fixture: d = 1 of the first shoulder-roll row is left out (and 1 taken off the second) so
  // that the zero pose maps to straight ahead and the pictures are easy to read
  if (q3 <= Math.PI / 4) { t[0] += -0.9 * q3; t[1] += -0.374 * q3; } else { t[0] += -0.374 * (q3 - 0.785) - 0.707; t[1] += -0.9 * (q3 - 0.785) + 0.707 - 1; }
  t[2] += q[3];
  t[4] += q[4];
  t[3] += 2 * q[5];
  t[0] += 0.127 * q[6];
  return t;
}

// ---- sensors: both ends and the middle of every link, 4 around the cross-section, plus 3 along
// the tool axis (so that an obstacle straight ahead of the gripper is seen)
const SEGMENTS = [[2, 3, 'upper_arm_link'], [3, 4, 'forearm_link'], [4, 6, 'wrist_link']];
const RADIUS = 0.05;
function sensorsOf(q) {
  const { points, R } = slaveFk(q);
  const list = [];
  for (const [a, b, link] of SEGMENTS) {
    const A = points[a];
    const B = points[b];
    const d = [B[0] - A[0], B[1] - A[1], B[2] - A[2]];
    const len = Math.hypot(...d);
    const u = d.map((v) => v / len);
    // Two directions perpendicular to the link.
    const ref = Math.abs(u[2]) < 0.9 ? [0, 0, 1] : [0, 1, 0];
    const n1 = [u[1] * ref[2] - u[2] * ref[1], u[2] * ref[0] - u[0] * ref[2], u[0] * ref[1] - u[1] * ref[0]];
    const l1 = Math.hypot(...n1);
    const v1 = n1.map((v) => v / l1);
    const v2 = [u[1] * v1[2] - u[2] * v1[1], u[2] * v1[0] - u[0] * v1[2], u[0] * v1[1] - u[1] * v1[0]];
    for (const f of [0.1, 0.5, 0.9]) {
      const c = [A[0] + d[0] * f, A[1] + d[1] * f, A[2] + d[2] * f];
      for (const dir of [v1, v2, v1.map((v) => -v), v2.map((v) => -v)]) {
        list.push({ p: add(c, dir.map((v) => v * RADIUS)), dir, link, place: f < 0.3 ? 'proximal' : f < 0.7 ? 'middle' : 'distal' });
      }
    }
  }
  const tip = points[6];
  const ax = apply(R, [1, 0, 0]);
  for (const off of [[0, 0], [0.03, 0], [-0.03, 0]]) {
    list.push({ p: add(tip, [0, off[0], off[1]]), dir: ax, link: 'tool_link', place: 'distal' });
  }
  return list;
}

const HUMAN_PLACE = { upper_arm_link: 'right upper arm', forearm_link: 'right forearm', wrist_link: 'right hand', tool_link: 'right fingertips' };

/** Reading of each sensor against the walls (planes): distance along its ray, or null. */
function readings(q, walls, range) {
  return sensorsOf(q).map((s) => {
    let best = null;
    for (const w of walls) {
      const n = w.normal;
      const dn = s.dir[0] * n[0] + s.dir[1] * n[1] + s.dir[2] * n[2];
      if (dn >= -1e-6) continue; // pointing away from the wall
      const h = (s.p[0] - w.point[0]) * n[0] + (s.p[1] - w.point[1]) * n[1] + (s.p[2] - w.point[2]) * n[2];
      const dist = h / -dn;
      if (dist >= 0 && dist <= range && (best === null || dist < best)) best = dist;
    }
    return best;
  });
}

function clearance(q, walls) {
  // Smallest distance of the arm's surface to any wall (for joint selection, Eq. 2 stand-in).
  const { points } = slaveFk(q);
  let m = Infinity;
  for (const w of walls) for (const p of points.slice(2)) {
    const h = (p[0] - w.point[0]) * w.normal[0] + (p[1] - w.point[1]) * w.normal[1] + (p[2] - w.point[2]) * w.normal[2];
    m = Math.min(m, h - RADIUS);
  }
  return m;
}

function simulate({ name, description, mapping, motion, duration, rate, walls = [], boxes = [] }) {
  const n = Math.round(duration * rate) + 1;
  const zones = { caution: 0.25, stop: 0.06 };
  const kappa = 4;
  const range = 0.4;
  const state = { above: true };
  const res = {
    name, description, mapping, rate, time: [],
    human: { points: ['shoulder', 'elbow', 'wrist', 'palm'], frames: [] },
    slave: { points: SLAVE_LINKS, radius: RADIUS, frames: [] },
    hand_path: [], ee_path: [],
    joints: { human_names: ['q1', 'q2', 'q3', 'q4', 'q5', 'q6', 'q7'], human: [], slave_names: ['base_yaw', 'shoulder_pitch', 'elbow_pitch', 'wrist_pitch', 'wrist_roll'], slave_target: [], slave_command: [] },
  };
  const scene = [...walls.map((w) => ({ type: 'plane', point: w.point, normal: w.normal, size: w.size || 2.5 })), ...boxes];
  const safety = walls.length ? { min_distance: [], scale: [], status: [], sensors: [], fired: [], fired_positions: [], zones: { ...zones, kappa } } : null;
  const alarms = [];
  let level = 'free';
  let cmd = null;
  let peak = 0;
  for (let k = 0; k < n; k++) {
    const t = k / rate;
    const qh = motion(t / duration);
    let target = table1(qh, state);
    if (mapping === 'baseline') target = target.map((v, i) => v + 0.03 * Math.sin(7 * t + i)); // stand-in for IK's different solution
    const prev = cmd ? cmd.slice() : null;
    if (!cmd) cmd = target.slice();
    const scale = [1, 1, 1, 1, 1];
    if (safety) {
      const read = readings(cmd, walls, range);
      const valid = read.filter((v) => v !== null);
      const dmin = valid.length ? Math.min(...valid) : null;
      const c0 = clearance(cmd, walls);
      for (let j = 0; j < 5; j++) {
        const dq = target[j] - cmd[j];
        const trial = cmd.slice();
        trial[j] += dq;
        const towards = clearance(trial, walls) < c0 - 1e-9;
        if (towards && dmin !== null) scale[j] = dmin <= zones.stop ? 0 : dmin <= zones.caution ? 1 / kappa : 1;
      }
      const maxStep = 1.5 / rate;
      for (let j = 0; j < 5; j++) {
        const dq = Math.max(-maxStep, Math.min(maxStep, target[j] - cmd[j]));
        cmd[j] += dq * scale[j];
      }
      const newLevel = dmin === null ? 'free' : dmin <= zones.stop ? 'stop' : dmin <= zones.caution ? 'caution' : level === 'caution' && dmin <= zones.caution + 0.03 ? 'caution' : 'free';
      const firedIdx = [];
      read.forEach((v, i) => { if (v !== null) firedIdx.push(i); });
      const sens = sensorsOf(cmd);
      if (newLevel !== level) {
        const iMin = read.indexOf(dmin);
        const s = sens[Math.max(0, iMin)];
        if (newLevel === 'free') alarms.push({ t: r6(t), level, event: 'clear', sensor: Math.max(0, iMin), link: s.link, distance: dmin, human_place: `${HUMAN_PLACE[s.link]}, ${s.place}` });
        else alarms.push({ t: r6(t), level: newLevel, event: 'raise', sensor: iMin, link: s.link, distance: r6(dmin), human_place: `${HUMAN_PLACE[s.link]}, ${s.place}` });
        level = newLevel;
      }
      if (k === 0) safety.sensors = sens.map((s) => s.p);
      safety.min_distance.push(dmin);
      safety.scale.push(scale);
      safety.status.push(level);
      safety.fired.push(firedIdx);
      safety.fired_positions.push(firedIdx.map((i) => sens[i].p));
    } else {
      cmd = target.slice();
    }
    if (prev) for (let j = 0; j < 5; j++) peak = Math.max(peak, Math.abs(cmd[j] - prev[j]) * rate);
    const hp = humanFk(qh);
    const sp = slaveFk(cmd).points;
    res.time.push(t);
    res.human.frames.push(hp);
    res.slave.frames.push(sp);
    res.hand_path.push(hp[3]);
    res.ee_path.push(sp[6]);
    res.joints.human.push(qh);
    res.joints.slave_target.push(target);
    res.joints.slave_command.push(cmd.slice());
  }
  const minD = safety ? Math.min(...safety.min_distance.filter((v) => v !== null)) : null;
  res.metrics = { direction_cosine: 0.8 + 0.15 * rand(), reversed_share: 0, intuitive_distance: 0.08 + 0.2 * rand(), direction_cosine_command: null, shape_distance: 0.02 + 0.1 * rand(), peak_joint_speed: peak, ik_failures: mapping === 'baseline' ? 3 : 0, time_per_frame_us: mapping === 'baseline' ? 24.5 : 0.31 };
  if (safety) { res.safety = safety; res.alarms = alarms; }
  if (scene.length) res.scene = scene;
  return { scenario: round(res), minDistance: minD === Infinity ? null : minD, alarms: alarms.length };
}

// ---- the paper's motions, as functions of the normalised time s in [0, 1]
const ease = (s) => 0.5 - 0.5 * Math.cos(Math.PI * Math.max(0, Math.min(1, s)));
const wristWrestling = (s) => [0, 0, (Math.PI / 2) * ease((s - 0.1) / 0.8), Math.PI / 2, 0, 0, 0];
const luckyCat = (s) => [0, 1.45 * ease(s / 0.35), (Math.PI / 2) * ease((s - 0.4) / 0.55), Math.PI / 2 * ease(s / 0.3), 0, 0, 0];
const KITE = [[0, 0.6], [0.4, 0.3], [0, 0.02], [-0.4, 0.3]]; // (yaw, pitch) corners [rad], elbow above the shoulder
function kite(s) {
  const u = (s * 4) % 4;
  const i = Math.floor(u);
  const f = u - i;
  const a = KITE[i % 4];
  const b = KITE[(i + 1) % 4];
  const yaw = a[0] + (b[0] - a[0]) * f;
  const pitch = a[1] + (b[1] - a[1]) * f;
  return [pitch, yaw, 0, 0.4, 0, 0.1, 0];
}
const wave = (s) => [0.2 + 0.15 * Math.sin(2 * Math.PI * s), 0.2, 0.6 + 0.5 * Math.sin(6 * Math.PI * s), 1.2, 0.3 * Math.sin(4 * Math.PI * s), 0.2, 0];

const runs = [];
const RATE = 50;
const wall = { point: [0, -0.42, 0.5], normal: [0, 1, 0], size: 2.6 };
for (const mapping of ['table', 'baseline']) {
  runs.push(simulate({ name: `wrist_wrestling_${mapping}`, description: 'Fig. 6: upper arm forward, elbow at 90°, the upper-arm roll turns the forearm from up to horizontal-left. (fixture data)', mapping, motion: wristWrestling, duration: 4, rate: RATE }));
  if (minimal) break;
  runs.push(simulate({ name: `lucky_cat_${mapping}`, description: 'Fig. 7: upper arm forward, swung out to the right, elbow bent, the upper-arm roll turns the forearm from up to horizontal-forward. (fixture data)', mapping, motion: luckyCat, duration: 4, rate: RATE }));
  runs.push(simulate({ name: `kite_free_${mapping}`, description: 'Fig. 8a: the hand draws a kite in a vertical plane in front of the body. (fixture data)', mapping, motion: kite, duration: 6, rate: RATE }));
  runs.push(simulate({ name: `kite_wall_${mapping}`, description: 'Fig. 8b: the same kite with a wall to the right of the slave at y = -0.42 m that the unconstrained end-effector path would cross. (fixture data)', mapping, motion: kite, duration: 6, rate: RATE, walls: [wall], boxes: [{ type: 'box', center: [0.9, 0.7, 0.1], half_extents: [0.2, 0.15, 0.1], rpy: [0, 0, 0.4] }, { type: 'sphere', center: [0.5, 0.6, 0.9], radius: 0.12 }, { type: 'capsule', a: [1.5, 0.5, 0], b: [1.5, 0.5, 0.8], radius: 0.05 }] }));
}
if (!minimal) runs.push(simulate({ name: 'cmu_wave_table', description: 'A waving motion like the CMU clip, no scene. (fixture data)', mapping: 'table', motion: wave, duration: 5, rate: RATE }));

const scenarios = runs.map((r) => r.scenario);
if (!minimal) {
  // An old-format scenario with the optional parts missing: no metrics, no alarms, no scene, no safety.
  const bare = JSON.parse(JSON.stringify(scenarios[0]));
  bare.name = 'bare_minimum';
  bare.description = 'Only the required parts (time, arms, paths, joints). (fixture data)';
  delete bare.metrics; delete bare.rate; delete bare.joints.slave_target;
  scenarios.push(bare);
  // What a writer that fills only part of the safety block produces: an empty "scale", no fired
  // sensors, no zones, an empty scene. The page must show the rest and say what it left out.
  const sparse = JSON.parse(JSON.stringify(scenarios.find((x) => x.name === 'kite_wall_table')));
  sparse.name = 'kite_wall_sparse';
  sparse.description = 'The wall scenario with a partial safety block (scale empty, no fired sensors, no zones, empty scene). (fixture data)';
  sparse.safety = { min_distance: sparse.safety.min_distance, status: sparse.safety.status, scale: [] };
  sparse.scene = [];
  scenarios.push(sparse);
  // A rig that goes partly blind, then blind (the sensors' readings stop): levels of their own
  // in the status plot, never a gap.
  const blind = JSON.parse(JSON.stringify(scenarios.find((x) => x.name === 'kite_wall_table')));
  blind.name = 'kite_wall_blind';
  blind.description = 'The wall scenario with the rig partly blind, then blind, for a while. (fixture data)';
  const n = blind.safety.status.length;
  for (let k = Math.floor(0.3 * n); k < Math.floor(0.45 * n); k++) blind.safety.status[k] = 'partly_blind';
  for (let k = Math.floor(0.45 * n); k < Math.floor(0.6 * n); k++) blind.safety.status[k] = 'blind';
  blind.alarms = [...(blind.alarms || []), { t: blind.time[Math.floor(0.45 * n)], level: 'blind', event: 'raise', sensor: 0, link: 'forearm_link', distance: null, human_place: 'forearm' }];
  scenarios.push(blind);
}
const data = {
  title: incomplete ? 'teleomap demo (fixture, interrupted run)' : 'teleomap demo (fixture)',
  generated: '2026-12-14T05:00:00Z',
  complete: !incomplete,
  summary: {
    columns: ['scenario', 'mapping', 'direction cosine', 'intuitive distance', 'shape distance', 'min obstacle distance [m]', 'alarms', 'time per frame [us]'],
    rows: runs.map((r) => {
      const s = r.scenario;
      const base = s.name.replace(/_(table|baseline)$/, '');
      return [base, s.mapping, s.metrics.direction_cosine, s.metrics.intuitive_distance, s.metrics.shape_distance, r.minDistance === null ? null : r6(r.minDistance), r.alarms, s.metrics.time_per_frame_us];
    }),
  },
  scenarios: incomplete ? scenarios.slice(0, 2) : scenarios,
};
if (incomplete) data.summary.rows = data.summary.rows.slice(0, 2);
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, `window.TELEOMAP_REPORT = ${JSON.stringify(data)};\n`);
console.log(`fixture with ${data.scenarios.length} scenarios written to ${out}`);
