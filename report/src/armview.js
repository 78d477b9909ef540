// The 3D view of both arms: the operator's arm (left half, shoulder frame) and the slave arm with
// its scene (right half, base frame), side by side in one WebGL canvas with two viewports that
// share the viewing direction, so that "left for the operator is left for the robot" is visible.
// Fed frame by frame (setFrame), so the same module serves the report's animation and a live
// viewer fed over HTTP (issue #7).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export const COLORS = {
  background: 0xf3f5f8,
  human: 0xd9822b,
  humanJoint: 0x8a4a12,
  slave: 0x3b6ea8,
  slaveJoint: 0x1d3b63,
  handPath: 0xe8a23a,
  eePath: 0x2a8fd6,
  scene: 0x8f9aa6,
  fired: 0xe0262b,
  blind: 0xb01ec8,
  blindSmall: 0xd7b0e0,
};

const Z_UP = new THREE.Vector3(0, 0, 1);
let sharedRenderer = null;
// Materials are shared by all views and never disposed: disposing them releases their shader
// programs, and recompiling those costs about a second per scenario switch in software WebGL.
const materials = new Map();
function material(key, make) {
  if (!materials.has(key)) materials.set(key, make());
  return materials.get(key);
}
const Y_AXIS = new THREE.Vector3(0, 1, 0);

function v3(p) { return new THREE.Vector3(p[0], p[1], p[2]); }
const isArrayOf = (p, n) => Array.isArray(p) && p.length >= n && p.slice(0, n).every(Number.isFinite);

/** A chain of capsules (links) and spheres (joints), updated in place from a list of points. */
class Chain {
  constructor(group, count, radius, color, jointColor) {
    this.radius = radius;
    this.links = [];
    this.joints = [];
    const linkGeo = new THREE.CylinderGeometry(1, 1, 1, 20, 1, false);
    const jointGeo = new THREE.SphereGeometry(1, 20, 14);
    const linkMat = material(`link${color}`, () => new THREE.MeshLambertMaterial({ color }));
    const jointMat = material(`joint${jointColor}`, () => new THREE.MeshLambertMaterial({ color: jointColor }));
    for (let i = 0; i < count; i++) {
      const j = new THREE.Mesh(jointGeo, jointMat);
      j.scale.setScalar(radius * 1.15);
      group.add(j);
      this.joints.push(j);
      if (i + 1 < count) {
        const l = new THREE.Mesh(linkGeo, linkMat);
        group.add(l);
        this.links.push(l);
      }
    }
  }

  set(points) {
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    const d = new THREE.Vector3();
    for (let i = 0; i < this.joints.length; i++) {
      const p = points[i];
      const ok = Array.isArray(p);
      this.joints[i].visible = ok;
      if (ok) this.joints[i].position.set(p[0], p[1], p[2]);
    }
    for (let i = 0; i < this.links.length; i++) {
      const l = this.links[i];
      if (!Array.isArray(points[i]) || !Array.isArray(points[i + 1])) { l.visible = false; continue; }
      a.fromArray(points[i]);
      b.fromArray(points[i + 1]);
      d.subVectors(b, a);
      const len = d.length();
      l.visible = len > 1e-6;
      if (!l.visible) continue;
      l.position.addVectors(a, b).multiplyScalar(0.5);
      l.quaternion.setFromUnitVectors(Y_AXIS, d.divideScalar(len));
      l.scale.set(this.radius, len, this.radius);
    }
  }
}

/** A path drawn faintly in full and strongly up to the current frame. Grows for live feeds. */
class Path {
  constructor(group, color, capacity) {
    this.capacity = Math.max(2, capacity);
    this.count = 0;
    this.positions = new Float32Array(this.capacity * 3);
    this.geo = new THREE.BufferGeometry();
    this.attr = new THREE.BufferAttribute(this.positions, 3);
    this.geo.setAttribute('position', this.attr);
    this.geo.setDrawRange(0, 0);
    this.full = new THREE.Line(this.geo, new THREE.LineBasicMaterial({ color, transparent: true, opacity: 0.35 }));
    this.doneGeo = new THREE.BufferGeometry();
    this.doneGeo.setAttribute('position', this.attr);
    this.doneGeo.setDrawRange(0, 0);
    this.done = new THREE.Line(this.doneGeo, new THREE.LineBasicMaterial({ color }));
    group.add(this.full);
    group.add(this.done);
    this.group = group;
  }

  setAll(points) {
    this.count = 0;
    for (const p of points) this.push(p);
    this.progress(0);
  }

  push(p) {
    if (!Array.isArray(p)) return;
    if (this.limit && this.count >= this.limit) {
      // Live feeds run for hours: keep the newest half of the limit.
      const keep = Math.floor(this.limit / 2);
      this.positions.copyWithin(0, (this.count - keep) * 3, this.count * 3);
      this.count = keep;
    }
    if (this.count >= this.capacity) this.grow();
    this.positions.set([p[0], p[1], p[2]], this.count * 3);
    this.count++;
    this.attr.needsUpdate = true;
    this.geo.setDrawRange(0, this.count);
    this.geo.computeBoundingSphere();
  }

  grow() {
    const bigger = new Float32Array(this.capacity * 2 * 3);
    bigger.set(this.positions);
    this.capacity *= 2;
    this.positions = bigger;
    this.attr = new THREE.BufferAttribute(this.positions, 3);
    this.geo.setAttribute('position', this.attr);
    this.doneGeo.setAttribute('position', this.attr);
  }

  progress(index) {
    this.doneGeo.setDrawRange(0, Math.min(this.count, index + 1));
    this.doneGeo.computeBoundingSphere();
  }
}

function sceneObject(obj, color) {
  const opacity = obj.type === 'plane' ? 0.22 : 0.55;
  const transparent = material(`obstacle${opacity}`, () => new THREE.MeshLambertMaterial({
    color, transparent: true, opacity, side: THREE.DoubleSide, depthWrite: false,
  }));
  const edgeMat = material('edges', () => new THREE.LineBasicMaterial({ color: 0x5d6670 }));
  let mesh;
  if (obj.type === 'plane') {
    const size = obj.size || 3;
    mesh = new THREE.Mesh(new THREE.PlaneGeometry(size, size), transparent);
    const n = v3(obj.normal || [0, 0, 1]).normalize();
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
    mesh.position.copy(v3(obj.point || [0, 0, 0]));
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry), edgeMat);
    mesh.add(edges);
  } else if (obj.type === 'box') {
    const h = obj.half_extents || [0.1, 0.1, 0.1];
    mesh = new THREE.Mesh(new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]), transparent);
    const r = obj.rpy || [0, 0, 0];
    mesh.rotation.set(r[0], r[1], r[2], 'ZYX');
    mesh.position.copy(v3(obj.center || [0, 0, 0]));
    mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry), edgeMat));
  } else if (obj.type === 'sphere') {
    mesh = new THREE.Mesh(new THREE.SphereGeometry(obj.radius || 0.1, 28, 18), transparent);
    mesh.position.copy(v3(obj.center || [0, 0, 0]));
  } else if (obj.type === 'capsule') {
    const a = v3(obj.a || [0, 0, 0]);
    const b = v3(obj.b || [0, 0, 1]);
    const d = new THREE.Vector3().subVectors(b, a);
    const len = d.length();
    mesh = new THREE.Mesh(new THREE.CapsuleGeometry(obj.radius || 0.05, len, 8, 20), transparent);
    mesh.position.addVectors(a, b).multiplyScalar(0.5);
    if (len > 1e-9) mesh.quaternion.setFromUnitVectors(Y_AXIS, d.divideScalar(len));
  } else {
    return null;
  }
  // Moving obstacles (constant velocity) are drawn where they are at t, see setTime.
  mesh.userData.start = mesh.position.clone();
  mesh.userData.velocity = Array.isArray(obj.velocity) ? v3(obj.velocity) : null;
  return mesh;
}

function axes(group, length) {
  const mk = (dir, color) => {
    const g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), dir.clone().multiplyScalar(length)]);
    group.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color })));
  };
  mk(new THREE.Vector3(1, 0, 0), 0xd62728);
  mk(new THREE.Vector3(0, 1, 0), 0x2ca02c);
  mk(new THREE.Vector3(0, 0, 1), 0x1f5fd6);
}

function floorGrid(group, size, z) {
  const grid = new THREE.GridHelper(size, Math.round(size / 0.1), 0xb9c0c8, 0xdde1e6);
  grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z; the floor here is x-y (z up).
  grid.position.z = z;
  group.add(grid);
}

function lights(scene) {
  scene.add(new THREE.HemisphereLight(0xffffff, 0x99a0a8, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, 1.5, 3);
  scene.add(sun);
}

function boundsOf(pointLists, fallbackRadius) {
  const box = new THREE.Box3();
  for (const list of pointLists) for (const p of list) if (Array.isArray(p)) box.expandByPoint(v3(p));
  if (box.isEmpty()) box.setFromCenterAndSize(new THREE.Vector3(), new THREE.Vector3(1, 1, 1).multiplyScalar(fallbackRadius));
  return box;
}

/**
 * Creates the view inside `container` (which should have a size; the canvas fills it).
 * options: {scene: [objects], slaveRadius [m], sensors: S x 3 [m] (optional),
 *           humanRadius [m], extent: {human: [[x,y,z]...], slave: [[x,y,z]...]} points to frame,
 *           reach: {human, slave} [m] chain lengths (the views frame at least that much),
 *           pathCapacity: expected number of frames, pathLimit: most path points kept (live; 0 = all),
 *           coverage: [{spots, large}] blind regions per link in its frame (setCoverage places them;
 *           large: blind to obstacles of the rig's declared size)}
 * Returns {canvas, setFrame(humanPoints, slavePoints, firedSensorIndices, firedPositions),
 *          setCoverage(poses), showCoverage(on),
 *          setPaths(handPath, eePath), appendPaths(hand, ee), setProgress(index), setTime(t),
 *          render(), resize(), dispose()}.
 */
export function createArmView(container, options = {}) {
  // One renderer per page, reused by every view: a WebGL context and its compiled shaders are
  // expensive (seconds with a software renderer), switching scenarios should not pay for them.
  if (!sharedRenderer) {
    // preserveDrawingBuffer: the canvas can be read back (screenshots, the browser test).
    sharedRenderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    sharedRenderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
  }
  const renderer = sharedRenderer;
  renderer.setClearColor(COLORS.background, 1);
  renderer.setScissorTest(true);
  const canvas = renderer.domElement;
  canvas.className = 'arm-canvas';
  container.appendChild(canvas);

  const labels = document.createElement('div');
  labels.className = 'arm-labels';
  labels.innerHTML = '<span>Operator\'s right arm (shoulder frame)</span><span>Slave arm and scene (base frame)</span>';
  container.appendChild(labels);

  const humanScene = new THREE.Scene();
  const slaveScene = new THREE.Scene();
  lights(humanScene);
  lights(slaveScene);

  const slaveRadius = options.slaveRadius || 0.05;
  const humanRadius = options.humanRadius || 0.035;
  const human = new Chain(humanScene, options.humanPointCount || 4, humanRadius, COLORS.human, COLORS.humanJoint);
  const slave = new Chain(slaveScene, options.slavePointCount || 7, slaveRadius, COLORS.slave, COLORS.slaveJoint);
  // The gripper's two fingers at the tool point (setGripper: 0 closed .. 1 open), drawn beside the
  // tool axis in its plane with the vertical (the wrist roll is not in the frames); hidden until set.
  const fingerMat = material(`joint${COLORS.slaveJoint}`, () => new THREE.MeshLambertMaterial({ color: COLORS.slaveJoint }));
  const fingerGeo = new THREE.BoxGeometry(1, 1, 1);
  const fingers = [-1, 1].map(() => { const m = new THREE.Mesh(fingerGeo, fingerMat); m.visible = false; slaveScene.add(m); return m; });
  let gripOpening = null;
  let lastSlave = null;
  function placeFingers() {
    const pts = (lastSlave || []).filter((p) => Array.isArray(p));
    let p0 = null;
    const p1 = pts[pts.length - 1];
    for (let i = pts.length - 2; i >= 0 && !p0; i--) {
      if (Math.hypot(p1[0] - pts[i][0], p1[1] - pts[i][1], p1[2] - pts[i][2]) > 1e-6) p0 = pts[i];
    }
    const ok = Number.isFinite(gripOpening) && p0 !== null;
    for (const f of fingers) f.visible = ok;
    if (!ok) return;
    const d = new THREE.Vector3(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]).normalize();
    const side = new THREE.Vector3().crossVectors(d, new THREE.Vector3(0, 0, 1));
    if (side.length() < 0.1) side.crossVectors(d, new THREE.Vector3(1, 0, 0));
    side.normalize();
    const third = new THREE.Vector3().crossVectors(side, d);
    const basis = new THREE.Matrix4().makeBasis(side, d, third);
    const r = slaveRadius;
    // Straddling the tool point (the centre between the fingers), longer than the joint ball there.
    const half = r * (0.6 + 1.4 * Math.max(0, Math.min(1, gripOpening)));
    fingers.forEach((f, k) => {
      const s = k === 0 ? -1 : 1;
      f.position.set(p1[0], p1[1], p1[2]).addScaledVector(side, s * half).addScaledVector(d, 0.4 * r);
      f.quaternion.setFromRotationMatrix(basis);
      f.scale.set(0.4 * r, 3.2 * r, 0.9 * r);
    });
  }
  const handPath = new Path(humanScene, COLORS.handPath, options.pathCapacity || 256);
  const eePath = new Path(slaveScene, COLORS.eePath, options.pathCapacity || 256);
  handPath.limit = options.pathLimit || 0;
  eePath.limit = options.pathLimit || 0;

  const movers = [];
  for (const obj of options.scene || []) {
    const m = sceneObject(obj, COLORS.scene);
    if (!m) continue;
    slaveScene.add(m);
    if (m.userData.velocity) movers.push(m);
  }
  const sensors = options.sensors || [];
  const firedGeo = new THREE.SphereGeometry(Math.max(0.03, slaveRadius * 0.7), 14, 10);
  // Drawn over the arm (no depth test): a firing sensor is a warning and must not hide behind a link.
  const firedMat = new THREE.MeshBasicMaterial({ color: COLORS.fired, depthTest: false, transparent: true, opacity: 0.9 });
  const firedPool = [];

  // Blind regions of the rig (options.coverage: [{spots: [[x, y, z, nx, ny, nz, kind], ...]}], link
  // frame): one group per link, placed by setCoverage with the link's pose, the spots a little
  // out along their normals. Drawn over the arm like the fired sensors: a gap in the sensing must
  // be visible from any side.
  // Strong where the rig misses obstacles of its declared size or larger, pale where only smaller ones.
  const blindMat = (large) => material(`blind${large}`, () => new THREE.PointsMaterial({
    color: large ? COLORS.blind : COLORS.blindSmall, size: large ? 6 : 3, sizeAttenuation: false, depthTest: false, transparent: true, opacity: large ? 0.95 : 0.6,
  }));
  const blindGroups = (options.coverage || []).map((link) => {
    const group = new THREE.Group();
    const spots = (link.spots || []).filter((p) => isArrayOf(p, 6));
    const pos = new Float32Array(spots.length * 3);
    spots.forEach((p, k) => { for (let a = 0; a < 3; a++) pos[3 * k + a] = p[a] + 0.01 * p[3 + a]; });
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    const pts = new THREE.Points(geo, blindMat(link.large !== false));
    pts.renderOrder = 11;
    group.add(pts);
    group.visible = false;
    slaveScene.add(group);
    return group;
  });
  let blindShown = true;

  // Frame both halves from the points they will show (all frames when known).
  const hb = boundsOf([options.extent?.human || [[0, 0, 0], [0.6, 0, 0]]], 0.8);
  const sb = boundsOf([options.extent?.slave || [[0, 0, 0], [1.2, 0, 0.2]]], 1.4);
  const hTarget = hb.getCenter(new THREE.Vector3());
  const sTarget = sb.getCenter(new THREE.Vector3());
  // An arm that stays folded must not fill its half: frame at least the arm's reach.
  const hSize = Math.max(0.5, 1.3 * (options.reach?.human || 0), hb.getSize(new THREE.Vector3()).length());
  const sSize = Math.max(0.8, 1.3 * (options.reach?.slave || 0), sb.getSize(new THREE.Vector3()).length());
  axes(humanScene, 0.15);
  axes(slaveScene, 0.25);
  floorGrid(humanScene, Math.ceil(hSize * 2 * 10) / 10 + 0.4, hb.min.z - 0.02);
  floorGrid(slaveScene, Math.ceil(sSize * 2 * 10) / 10 + 0.4, Math.min(0, sb.min.z) - 0.001);

  const hCam = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  const sCam = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  hCam.up.copy(Z_UP);
  sCam.up.copy(Z_UP);
  // Looking over the operator's right shoulder (from behind, right, above): nearly what the operator
  // sees, so that the operator's left (+y) is on the left of the screen in both halves.
  const viewDir = new THREE.Vector3(-1.4, -0.6, 1.0).normalize();
  const fit = (size) => (size * 0.7) / Math.tan(THREE.MathUtils.degToRad(20));
  sCam.position.copy(sTarget).addScaledVector(viewDir, fit(sSize));
  sCam.lookAt(sTarget);
  const controls = new OrbitControls(sCam, canvas);
  controls.target.copy(sTarget);
  controls.enableDamping = false;
  controls.update();

  let dirty = true;
  let raf = 0;
  controls.addEventListener('change', () => { dirty = true; schedule(); });

  function syncHumanCamera() {
    // Same direction as the slave camera, distance scaled by the size ratio.
    const dir = new THREE.Vector3().subVectors(sCam.position, controls.target);
    const scale = hSize / sSize;
    hCam.position.copy(hTarget).addScaledVector(dir, scale);
    hCam.up.copy(Z_UP);
    hCam.lookAt(hTarget);
  }

  function resize() {
    const w = Math.max(200, container.clientWidth);
    const h = Math.max(200, container.clientHeight);
    renderer.setSize(w, h, false);
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
    const half = w / 2;
    hCam.aspect = half / h;
    sCam.aspect = half / h;
    hCam.updateProjectionMatrix();
    sCam.updateProjectionMatrix();
    dirty = true;
    render();
  }

  function render() {
    dirty = false;
    const w = canvas.clientWidth || container.clientWidth;
    const h = canvas.clientHeight || container.clientHeight;
    const half = Math.floor(w / 2);
    syncHumanCamera();
    renderer.setViewport(0, 0, half, h);
    renderer.setScissor(0, 0, half, h);
    renderer.render(humanScene, hCam);
    renderer.setViewport(half, 0, w - half, h);
    renderer.setScissor(half, 0, w - half, h);
    renderer.render(slaveScene, sCam);
  }

  function schedule() {
    if (raf) return;
    raf = requestAnimationFrame(() => { raf = 0; if (dirty) render(); });
  }

  function setFrame(humanPoints, slavePoints, firedSensorIndices = [], firedPositions = null) {
    if (humanPoints) human.set(humanPoints);
    if (slavePoints) { slave.set(slavePoints); lastSlave = slavePoints; }
    placeFingers();
    const fired = firedSensorIndices || [];
    while (firedPool.length < fired.length) {
      const m = new THREE.Mesh(firedGeo, firedMat);
      m.renderOrder = 10;
      slaveScene.add(m);
      firedPool.push(m);
    }
    for (let k = 0; k < firedPool.length; k++) {
      const m = firedPool[k];
      const p = k < fired.length ? (firedPositions && firedPositions[k]) || sensors[fired[k]] : null;
      m.visible = Array.isArray(p);
      if (m.visible) m.position.set(p[0], p[1], p[2]);
    }
    dirty = true;
    schedule();
  }

  const ro = typeof ResizeObserver !== 'undefined' ? new ResizeObserver(() => resize()) : null;
  if (ro) ro.observe(container);
  resize();

  return {
    canvas,
    setFrame,
    /** poses[i] = [x, y, z, qw, qx, qy, qz] of coverage link i (null: hidden). */
    setCoverage(poses) {
      blindGroups.forEach((g, i) => {
        const p = poses?.[i];
        g.visible = blindShown && isArrayOf(p, 7);
        if (g.visible) { g.position.set(p[0], p[1], p[2]); g.quaternion.set(p[4], p[5], p[6], p[3]); }
      });
      dirty = true; schedule();
    },
    showCoverage(on) { blindShown = on; if (!on) for (const g of blindGroups) g.visible = false; dirty = true; schedule(); },
    setGripper(opening) { gripOpening = opening; placeFingers(); dirty = true; schedule(); },
    setPaths(hand, ee) { handPath.setAll(hand || []); eePath.setAll(ee || []); dirty = true; schedule(); },
    appendPaths(hand, ee) {
      handPath.push(hand); eePath.push(ee);
      handPath.progress(handPath.count - 1); eePath.progress(eePath.count - 1);
      dirty = true; schedule();
    },
    setProgress(index) { handPath.progress(index); eePath.progress(index); dirty = true; schedule(); },
    setTime(t) {
      for (const m of movers) m.position.copy(m.userData.start).addScaledVector(m.userData.velocity, t);
      if (movers.length) { dirty = true; schedule(); }
    },
    render,
    resize,
    dispose() {
      if (ro) ro.disconnect();
      controls.dispose();
      if (raf) cancelAnimationFrame(raf);
      for (const sc of [humanScene, slaveScene]) {
        // Geometries only: materials stay alive so their shader programs stay compiled (see above).
        sc.traverse((o) => { o.geometry?.dispose(); });
      }
      renderer.renderLists.dispose();
      canvas.remove();
      labels.remove();
    },
  };
}
