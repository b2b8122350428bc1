// predgait's gait viewer: animates the scene data that src/view/view_page.cpp
// embeds in the page (#predgait-data; units and layout in docs/viewer.md).
// Bundled with three.js by esbuild at build time into one inline script.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const errors = [];
function recordError(message) {
  errors.push(String(message));
  document.body.dataset.errors = errors.join(' | ');
}
window.addEventListener('error', (e) => recordError(e.message));
const consoleError = console.error.bind(console);
console.error = (...parts) => { recordError(parts.join(' ')); consoleError(...parts); };
window.addEventListener('unhandledrejection', (e) => recordError(e.reason));

const D = JSON.parse(document.getElementById('predgait-data').textContent);
const L = D.length_unit, U = D.unit_scale, FU = D.force_unit;
const F = D.frames;

// ---------------------------------------------------------------- data access
function vec(a, i) { return new THREE.Vector3(a[3 * i] * L, a[3 * i + 1] * L, a[3 * i + 2] * L); }
function lerpVec(a, k, w) { return vec(a, k).lerp(vec(a, k + 1), w); }
function posePosition(p, k) { return new THREE.Vector3(p[7 * k] * L, p[7 * k + 1] * L, p[7 * k + 2] * L); }
function poseQuaternion(p, k) {
  return new THREE.Quaternion(p[7 * k + 3] * U, p[7 * k + 4] * U, p[7 * k + 5] * U, p[7 * k + 6] * U).normalize();
}

// Forward progress per cycle: the stride, from the first link (the floating
// base) or else the centre of mass, so the looped motion keeps walking on.
let stride = 0;
if (D.links.length > 0) stride = (D.links[0].pose[7 * (F - 1)] - D.links[0].pose[0]) * L;
else if (D.com) stride = (D.com[3 * (F - 1)] - D.com[0]) * L;

// Size of the animal at the first frame (link origins and bone ends), for
// the cameras, the arrows and the grid.
let extent = 0.3, middle = 0.15;
{
  const pts = [];
  for (const link of D.links) {
    const p = posePosition(link.pose, 0), q = poseQuaternion(link.pose, 0);
    pts.push(p);
    for (let i = 0; i < link.segments.length; ++i) pts.push(vec(link.segments[i], 0).applyQuaternion(q).add(p));
  }
  if (D.com) pts.push(vec(D.com, 0));
  const box = new THREE.Box3().setFromPoints(pts);
  box.expandByPoint(new THREE.Vector3(box.min.x, D.ground_height, box.min.z));
  const size = box.getSize(new THREE.Vector3());
  extent = Math.max(0.05, size.x, size.y, size.z);
  middle = 0.5 * (box.min.y + box.max.y);
}
let weight = D.body_weight;
if (!weight) {  // no model: scale arrows by the largest force
  weight = 1;
  for (const g of D.ground_reactions)
    for (let k = 0; k < F; ++k) weight = Math.max(weight, vec(g.force, k).length() * FU / L);
}

// ---------------------------------------------------------------- scene
const container = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f0);
scene.add(new THREE.HemisphereLight(0xffffff, 0x888877, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(1, 2, 1.5);
scene.add(sun);

const gridSpacing = Math.pow(10, Math.floor(Math.log10(extent / 2)));
const grid = new THREE.GridHelper(gridSpacing * 40, 40, 0x999990, 0xccccc4);
grid.position.y = D.ground_height;
scene.add(grid);

// Bones of the right side warm, of the left side cool, so the legs are told apart from any side.
const boneMaterials = {
  r: new THREE.MeshStandardMaterial({ color: 0xe8b48a, roughness: 0.7 }),
  l: new THREE.MeshStandardMaterial({ color: 0x9fb8d8, roughness: 0.7 }),
  '': new THREE.MeshStandardMaterial({ color: 0xe8dcc4, roughness: 0.7 }),
};
function sideOf(name) { const m = /_([rl])$/.exec(name); return m ? m[1] : ''; }
const jointMaterial = new THREE.MeshStandardMaterial({ color: 0x8a7a60, roughness: 0.6 });
const pointMaterial = new THREE.MeshStandardMaterial({ color: 0xcc3366 });
const contactMaterial = new THREE.MeshStandardMaterial({ color: 0x3377aa, transparent: true, opacity: 0.55 });
const up = new THREE.Vector3(0, 1, 0);

const links = D.links.map((link) => {
  const group = new THREE.Group();
  const r = link.radius * L;
  if (link.segments.length === 0) {
    group.add(new THREE.Mesh(new THREE.SphereGeometry(Math.max(r, 0.003), 12, 8), pointMaterial));
  } else {
    group.add(new THREE.Mesh(new THREE.SphereGeometry(1.15 * r, 16, 12), jointMaterial));
  }
  for (const s of link.segments) {
    const end = vec(s, 0);
    const bone = new THREE.Mesh(new THREE.CapsuleGeometry(r, Math.max(end.length() - 2 * r, 1e-4), 6, 12),
      boneMaterials[sideOf(link.name)]);
    bone.position.copy(end).multiplyScalar(0.5);
    bone.quaternion.setFromUnitVectors(up, end.clone().normalize());
    group.add(bone);
  }
  scene.add(group);
  return { data: link, group };
});
for (const c of D.contacts) {
  const ball = new THREE.Mesh(new THREE.SphereGeometry(c.radius * L, 16, 12), contactMaterial);
  ball.position.copy(vec(c.center, 0));
  if (c.link >= 0 && c.link < links.length) links[c.link].group.add(ball);
}

const muscles = D.muscles.map((m) => {
  let most = 2;
  for (const p of m.points) most = Math.max(most, p.length / 3);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * most), 3));
  const material = new THREE.LineBasicMaterial({ color: 0x888888 });
  const line = new THREE.Line(geometry, material);
  line.frustumCulled = false;
  scene.add(line);
  return { data: m, line, material };
});
const relaxed = new THREE.Color(0x6f7f99), active = new THREE.Color(0xe01010);

const arrows = D.ground_reactions.map((g) => {
  const arrow = new THREE.ArrowHelper(up, new THREE.Vector3(), 0.1, g.side === 'r' ? 0x1f9e3a : 0x8a2be2);
  scene.add(arrow);
  return { data: g, arrow };
});

let comBall = null, comPath = null;
if (D.com) {
  comBall = new THREE.Mesh(new THREE.SphereGeometry(0.02 * extent, 16, 12),
    new THREE.MeshStandardMaterial({ color: 0x111111 }));
  scene.add(comBall);
  const pts = [];
  for (let k = 0; k < F; ++k) pts.push(vec(D.com, k));
  comPath = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x111111 }));
  scene.add(comPath);
}

// ---------------------------------------------------------------- state
const state = { time: 0, playing: true, speed: 1, view: 'lateral' };
function applyFragment() {
  const p = new URLSearchParams(location.hash.replace(/^#/, ''));
  if (p.has('t')) state.time = Math.min(Math.max(parseFloat(p.get('t')) || 0, 0), 1) * D.duration;
  if (p.has('paused')) state.playing = false;
  if (p.has('play')) state.playing = true;
  if (p.has('speed')) state.speed = parseFloat(p.get('speed')) || 1;
  if (p.has('view')) setView(p.get('view'));
}

const camera = new THREE.PerspectiveCamera(35, 1, extent / 100, extent * 100);
// Far enough for the whole animal and a stride around it.
const distance = 0.8 * extent / Math.tan(THREE.MathUtils.degToRad(35 / 2));
const controls = new OrbitControls(camera, renderer.domElement);
controls.enabled = false;
let target = new THREE.Vector3();
const views = {
  lateral: { offset: [0, 0, 1], up: [0, 1, 0] },
  dorsal: { offset: [0, 1, 0], up: [0, 0, -1] },
  frontal: { offset: [1, 0, 0], up: [0, 1, 0] },
};
function setView(name) {
  if (!(name in views) && name !== 'free') return;
  if (name === 'free' && state.view !== 'free') {
    controls.target.copy(target);
    if (state.view === 'lateral') camera.position.copy(target).add(new THREE.Vector3(0.8, 0.5, 1.4).normalize().multiplyScalar(distance));
  }
  state.view = name;
  controls.enabled = name === 'free';
  for (const b of document.querySelectorAll('[data-view]')) b.classList.toggle('active', b.dataset.view === name);
}

// ---------------------------------------------------------------- frame update
function frameAt(time) {
  const cycles = Math.floor(time / D.duration);
  const phase = time / D.duration - cycles;
  const f = phase * (F - 1);
  const k = Math.min(Math.floor(f), F - 2);
  return { cycles, phase, k, w: f - k, offset: new THREE.Vector3(cycles * stride, 0, 0) };
}

function update() {
  const fr = frameAt(state.time);
  const { k, w, offset } = fr;
  for (const { data, group } of links) {
    group.position.copy(posePosition(data.pose, k).lerp(posePosition(data.pose, k + 1), w)).add(offset);
    group.quaternion.copy(poseQuaternion(data.pose, k).slerp(poseQuaternion(data.pose, k + 1), w));
  }
  for (const { data, line, material } of muscles) {
    const a = data.points[k], b = data.points[k + 1];
    const use = b.length === a.length ? null : (w < 0.5 ? a : b);
    const n = (use || a).length / 3;
    const pos = line.geometry.attributes.position;
    for (let i = 0; i < n; ++i) {
      const p = use ? vec(use, i) : vec(a, i).lerp(vec(b, i), w);
      pos.setXYZ(i, p.x + offset.x, p.y, p.z);
    }
    pos.needsUpdate = true;
    line.geometry.setDrawRange(0, n);
    if (data.activation) {
      const act = (data.activation[k] * (1 - w) + data.activation[k + 1] * w) * U;
      material.color.copy(relaxed).lerp(active, Math.min(Math.max(act, 0), 1));
    }
  }
  for (const { data, arrow } of arrows) {
    const force = lerpVec(data.force, k, w).multiplyScalar(FU / L);
    const size = force.length();
    // The centre of pressure of an unloaded foot is undefined (null): no arrow.
    const defined = data.point[3 * k] !== null && data.point[3 * (k + 1)] !== null;
    arrow.visible = defined && size > 0.01 * weight;
    if (arrow.visible) {
      arrow.position.copy(lerpVec(data.point, k, w)).add(offset);
      arrow.setDirection(force.clone().normalize());
      const length = 0.5 * extent * size / weight;
      arrow.setLength(length, Math.min(0.2 * length, 0.05 * extent), Math.min(0.1 * length, 0.025 * extent));
    }
  }
  if (comBall) {
    comBall.position.copy(lerpVec(D.com, k, w)).add(offset);
    comPath.position.copy(offset);
  }
  // The cameras follow the body forward.
  const next = links.length ? links[0].group.position.clone() : (comBall ? comBall.position.clone() : new THREE.Vector3());
  next.y = middle;
  if (state.view === 'free') {
    const delta = next.clone().sub(target);
    camera.position.add(delta);
    controls.target.add(delta);
    controls.update();
  } else {
    const v = views[state.view];
    camera.up.set(...v.up);
    camera.position.copy(next).add(new THREE.Vector3(...v.offset).multiplyScalar(distance));
    camera.lookAt(next);
  }
  target = next;
  grid.position.x = Math.round(next.x / gridSpacing) * gridSpacing;
  grid.position.z = Math.round(next.z / gridSpacing) * gridSpacing;
  return fr;
}

// ---------------------------------------------------------------- GRF plot
const plot = document.getElementById('grf');
const ctx = plot.getContext('2d');
function drawPlot(phase) {
  const W = plot.width, H = plot.height, m = 22;
  ctx.clearRect(0, 0, W, H);
  ctx.fillStyle = '#222';
  ctx.font = '11px sans-serif';
  ctx.fillText(D.body_weight ? 'vertical GRF (body weights)' : 'vertical GRF (N)', m, 12);
  let top = 0.5;
  const series = D.ground_reactions.map((g) => {
    const ys = [];
    for (let k = 0; k < F; ++k) ys.push(g.force[3 * k + 1] * FU / (D.body_weight || 1));
    top = Math.max(top, ...ys);
    return { side: g.side, ys };
  });
  ctx.strokeStyle = '#bbb';
  ctx.strokeRect(m, 18, W - m - 6, H - 18 - 14);
  const x = (f) => m + f * (W - m - 6), y = (v) => H - 14 - (v / top) * (H - 18 - 14);
  ctx.fillText(top.toFixed(1), 2, 24);
  ctx.fillText('0', 8, H - 14);
  for (const s of series) {
    ctx.strokeStyle = s.side === 'r' ? '#1f9e3a' : '#8a2be2';
    ctx.beginPath();
    s.ys.forEach((v, k) => (k ? ctx.lineTo : ctx.moveTo).call(ctx, x(k / (F - 1)), y(v)));
    ctx.stroke();
  }
  ctx.strokeStyle = '#d00';
  ctx.beginPath();
  ctx.moveTo(x(phase), 18);
  ctx.lineTo(x(phase), H - 14);
  ctx.stroke();
  ctx.fillStyle = '#222';
  ctx.fillText('right', W - 70, H - 2);
  ctx.fillStyle = '#8a2be2';
  ctx.fillText('left', W - 32, H - 2);
}

// The legs' box on screen (links named *_r / *_l), for the browser test.
function legBox() {
  const box = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
  const rect = renderer.domElement.getBoundingClientRect();
  for (const { data, group } of links) {
    if (!sideOf(data.name)) continue;
    const pts = [new THREE.Vector3()].concat(data.segments.map((s) => vec(s, 0)));
    for (const p of pts) {
      const s = group.localToWorld(p.clone()).project(camera);
      const px = rect.left + (s.x + 1) / 2 * rect.width, py = rect.top + (1 - s.y) / 2 * rect.height;
      box.x0 = Math.min(box.x0, px); box.y0 = Math.min(box.y0, py);
      box.x1 = Math.max(box.x1, px); box.y1 = Math.max(box.y1, py);
    }
  }
  return Number.isFinite(box.x0) ? [box.x0, box.y0, box.x1, box.y1].map(Math.round).join(',') : '';
}

// ---------------------------------------------------------------- UI
document.getElementById('title').textContent =
  `${D.model || 'no model'}: cycle ${D.duration.toFixed(3)} s, ${F - 1} frames`;
const warningBox = document.getElementById('warnings');
for (const w of D.warnings) {
  const line = document.createElement('div');
  line.textContent = 'warning: ' + w;
  warningBox.appendChild(line);
  console.warn('predgait view: ' + w);
}
const playButton = document.getElementById('play');
const slider = document.getElementById('time');
const speedSelect = document.getElementById('speed');
const clock = document.getElementById('clock');
playButton.addEventListener('click', () => { state.playing = !state.playing; });
speedSelect.addEventListener('change', () => { state.speed = parseFloat(speedSelect.value); });
slider.addEventListener('input', () => {
  const cycles = Math.floor(state.time / D.duration);
  state.time = (cycles + slider.value / 1000) * D.duration;
  state.playing = false;
});
for (const b of document.querySelectorAll('[data-view]')) b.addEventListener('click', () => setView(b.dataset.view));
window.addEventListener('hashchange', applyFragment);

function resize() {
  const w = container.clientWidth, h = container.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);

setView('lateral');
applyFragment();
resize();
// Every animation frame is drawn, paused or not: a headless browser's
// screenshot under virtual time waits for frames, and was seen to hang when
// a paused page drew none.
let last = null, frames = 0;
function tick(now) {
  if (last !== null && state.playing) state.time += (now - last) / 1000 * state.speed;
  last = now;
  const fr = update();
  renderer.render(scene, camera);
  drawPlot(fr.phase);
  playButton.textContent = state.playing ? 'pause' : 'play';
  slider.value = Math.round(fr.phase * 1000);
  clock.textContent = `${(fr.phase * D.duration).toFixed(3)} s, ${(100 * fr.phase).toFixed(1)} %`;
  if (++frames === 2) {
    document.body.dataset.legs = legBox();
    document.body.dataset.status = errors.length ? 'error' : 'ready';
  }
  requestAnimationFrame(tick);
}
requestAnimationFrame(tick);
