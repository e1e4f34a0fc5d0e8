// naogait 3D replay: draws the walks of the JSON payload with three.js (vendored, MIT).
// World frame as MuJoCo's: x forward, y left, z up; lengths in m, times in s.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const walks = JSON.parse(document.getElementById("naogait-replay-data").textContent);
const root = document.getElementById("naogait-replay");
const canvas = root.querySelector("canvas");
const ui = {
  play: root.querySelector("[data-role=play]"),
  speed: root.querySelector("[data-role=speed]"),
  scrub: root.querySelector("[data-role=scrub]"),
  time: root.querySelector("[data-role=time]"),
  ghost: root.querySelector("[data-role=ghost]"),
  gait: root.querySelector("[data-role=gait]"),
  fall: root.querySelector("[data-role=fall]"),
};

// A packed frame array (naogait/report/packing.py): deflated int32 differences between
// frames of n channels, in steps of q; decoded once per walk, before anything is drawn.
async function unpackFloats(p) {
  const bytes = Uint8Array.from(atob(p.z), (ch) => ch.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
  const d = new Int32Array(await new Response(stream).arrayBuffer());
  const out = new Float32Array(d.length);
  const acc = new Float64Array(p.n);
  const q = Array.isArray(p.q) ? p.q : new Array(p.n).fill(p.q);
  for (let i = 0; i < d.length; i++) {
    const c = i % p.n;
    acc[c] += d[i];
    out[i] = acc[c] * q[c];
  }
  return out;
}

const PACKED = ["sim", "ghost", "zmp", "support", "fsr_pos", "fsr"];
await Promise.all(walks.flatMap((w) => PACKED.filter((k) => w[k]).map(async (k) => { w[k] = await unpackFloats(w[k]); })));
const floats = (a) => a.slice(); // a copy per build (the trail is lifted in place)

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f6f8);
const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
camera.position.set(-0.9, -1.1, 0.7);
const controls = new OrbitControls(camera, canvas);
controls.target.set(0, 0, 0.25);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(-1, -2, 3);
scene.add(sun);

const ROBOT = new THREE.MeshStandardMaterial({ color: 0xe0762f, roughness: 0.55 });
const GHOST = new THREE.MeshBasicMaterial({ color: 0x3b82f6, transparent: true, opacity: 0.22, depthWrite: false });
const SIDE = { left: 0x2563eb, right: 0xdc2626 };

function geometry(g) {
  const s = g.size;
  let geo;
  if (g.type === "box") geo = new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
  else if (g.type === "sphere") geo = new THREE.SphereGeometry(s[0], 24, 16);
  else if (g.type === "ellipsoid") {
    geo = new THREE.SphereGeometry(1, 24, 16);
    geo.scale(s[0], s[1], s[2]);
  } else if (g.type === "capsule") geo = new THREE.CapsuleGeometry(s[0], 2 * s[1], 8, 16).rotateX(Math.PI / 2);
  else geo = new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 20).rotateX(Math.PI / 2);
  return geo;
}

function robot(walk, material) {
  const bodies = [];
  for (let b = 0; b < walk.bodies; b++) {
    const group = new THREE.Group();
    bodies.push(group);
  }
  for (const g of walk.geoms) {
    const mesh = new THREE.Mesh(geometry(g), material);
    mesh.position.set(g.pos[0], g.pos[1], g.pos[2]);
    mesh.quaternion.set(g.quat[1], g.quat[2], g.quat[3], g.quat[0]);
    bodies[g.b].add(mesh);
  }
  const group = new THREE.Group();
  bodies.forEach((b) => group.add(b));
  return { group, bodies };
}

// Bodies posed between frames k and k + 1 (a in [0, 1]): positions interpolated linearly,
// quaternions normalised-linearly on the shorter arc.
function pose(rb, poses, nb, k, a) {
  const k1 = Math.min(k + 1, poses.length / (7 * nb) - 1);
  for (let b = 0; b < nb; b++) {
    const o = (k * nb + b) * 7;
    const o1 = (k1 * nb + b) * 7;
    const at = (i) => poses[o + i] + a * (poses[o1 + i] - poses[o + i]);
    rb.bodies[b].position.set(at(0), at(1), at(2));
    const s = poses[o + 3] * poses[o1 + 3] + poses[o + 4] * poses[o1 + 4] + poses[o + 5] * poses[o1 + 5] + poses[o + 6] * poses[o1 + 6] < 0 ? -1 : 1;
    const qt = (i) => (1 - a) * poses[o + i] + a * s * poses[o1 + i];
    rb.bodies[b].quaternion.set(qt(4), qt(5), qt(6), qt(3)).normalize();
  }
}

function line(points, color, loop) {
  const geo = new THREE.BufferGeometry().setAttribute("position", new THREE.BufferAttribute(points, 3));
  const mat = new THREE.LineBasicMaterial({ color, transparent: true });
  return loop ? new THREE.LineLoop(geo, mat) : new THREE.Line(geo, mat);
}

let view = null;

function build(walk) {
  if (view) scene.remove(view.group);
  const group = new THREE.Group();
  const fq = walk.floor_quat;
  const floor = new THREE.Group();
  floor.quaternion.set(fq[1], fq[2], fq[3], fq[0]);
  const grid = new THREE.GridHelper(6, 60, 0xb0b8c0, 0xd5dbe0);
  grid.rotateX(Math.PI / 2);
  floor.add(grid);
  group.add(floor);
  const sole = (p, color, z) => {
    const outline = walk.sole_outline[p.side];
    const pts = new Float32Array((outline.length / 2) * 3);
    for (let i = 0; i < outline.length / 2; i++) {
      pts[3 * i] = outline[2 * i];
      pts[3 * i + 1] = outline[2 * i + 1];
      pts[3 * i + 2] = z;
    }
    const l = line(pts, color, true);
    l.position.set(p.pos[0], p.pos[1], p.pos[2]);
    l.quaternion.copy(floor.quaternion).multiply(new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), p.yaw));
    group.add(l);
    return l;
  };
  const prints = walk.footprints.map((p) => ({ line: sole(p, SIDE[p.side], 0.001), t: p.t }));
  // an engine walk: the footprints its commands first asked for, in grey
  for (const p of walk.planned_footprints || []) sole(p, 0x9ca3af, 0.0005);
  const sim = robot(walk, ROBOT);
  group.add(sim.group);
  const ghostPoses = walk.ghost ? floats(walk.ghost) : null;
  const ghost = ghostPoses ? robot(walk, GHOST) : null;
  if (ghost) group.add(ghost.group);
  const zmp = floats(walk.zmp);
  for (let i = 2; i < zmp.length; i += 3) zmp[i] += 0.002;
  const trail = line(zmp, 0x16a34a, false);
  group.add(trail);
  const dot = new THREE.Mesh(new THREE.SphereGeometry(0.006, 12, 8), new THREE.MeshBasicMaterial({ color: 0x15803d }));
  group.add(dot);
  const poly = line(new Float32Array(walk.support_max * 3), 0x7c3aed, true);
  group.add(poly);
  const fsrPos = floats(walk.fsr_pos);
  const fsr = floats(walk.fsr);
  const bars = [];
  const barGeo = new THREE.CylinderGeometry(0.004, 0.004, 1, 10).rotateX(Math.PI / 2).translate(0, 0, 0.5);
  const barMat = new THREE.MeshBasicMaterial({ color: 0xfacc15 });
  for (let i = 0; i < 8; i++) {
    const m = new THREE.Mesh(barGeo, barMat);
    bars.push(m);
    group.add(m);
  }
  const marker = new THREE.Mesh(new THREE.TorusGeometry(0.08, 0.006, 8, 32), new THREE.MeshBasicMaterial({ color: 0xdc2626 }));
  marker.visible = false;
  group.add(marker);
  scene.add(group);
  view = {
    walk, group, prints, sim, simPoses: floats(walk.sim), ghost, ghostPoses, zmp, trail, dot,
    poly, support: floats(walk.support), fsrPos, fsr, bars, marker, last: 0,
  };
  ui.scrub.max = String(walk.duration);
  ui.fall.textContent = "";
  const p = view.simPoses;
  controls.target.set(p[0], p[1], 0.25);
  camera.position.set(p[0] - 0.9, p[1] - 1.1, 0.7);
}

const state = { t: 0, playing: true, speed: 1, wall: performance.now(), frame: 0 };

function show(t) {
  const w = view.walk;
  const k = Math.max(0, Math.min(w.frames - 1, Math.round(t * w.fps)));
  state.frame = k;
  const k0 = Math.max(0, Math.min(w.frames - 1, Math.floor(t * w.fps)));
  const a = Math.max(0, Math.min(1, t * w.fps - k0));
  pose(view.sim, view.simPoses, w.bodies, k0, a);
  if (view.ghost) {
    view.ghost.group.visible = ui.ghost.checked;
    pose(view.ghost, view.ghostPoses, w.bodies, k0, a);
  }
  for (const p of view.prints) p.line.material.opacity = p.t <= t + 1e-9 ? 1.0 : 0.25;
  view.trail.geometry.setDrawRange(0, k + 1);
  view.dot.position.set(view.zmp[3 * k], view.zmp[3 * k + 1], view.zmp[3 * k + 2]);
  const n = w.support_count[k];
  const m = w.support_max;
  const pos = view.poly.geometry.attributes.position;
  for (let i = 0; i < m; i++) {
    const j = (k * m + Math.min(i, Math.max(n - 1, 0))) * 2;
    pos.setXYZ(i, view.support[j], view.support[j + 1], 0.003);
  }
  pos.needsUpdate = true;
  view.poly.geometry.setDrawRange(0, n);
  for (let i = 0; i < 8; i++) {
    const o = (k * 8 + i) * 3;
    view.bars[i].position.set(view.fsrPos[o], view.fsrPos[o + 1], view.fsrPos[o + 2]);
    view.bars[i].scale.set(1, 1, Math.max(1e-4, (0.08 * view.fsr[k * 8 + i]) / w.fsr_max));
  }
  const fallen = w.fell && t >= w.t_fall;
  view.marker.visible = fallen;
  if (fallen) {
    const kf = Math.min(w.frames - 1, Math.round(w.t_fall * w.fps));
    const o = kf * w.bodies * 7;
    view.marker.position.set(view.simPoses[o], view.simPoses[o + 1], 0.004);
  }
  ui.fall.textContent = fallen ? w.fell_text : "";
  const o = k * w.bodies * 7;
  const dx = view.simPoses[o] - controls.target.x;
  const dy = view.simPoses[o + 1] - controls.target.y;
  controls.target.x += dx;
  controls.target.y += dy;
  camera.position.x += dx;
  camera.position.y += dy;
  ui.time.textContent = `${t.toFixed(2)} / ${w.duration.toFixed(2)} s`;
  if (document.activeElement !== ui.scrub) ui.scrub.value = String(t);
}

function resize() {
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  if (canvas.width !== Math.floor(width * renderer.getPixelRatio()) || canvas.height !== Math.floor(height * renderer.getPixelRatio())) {
    renderer.setSize(width, height, false);
    camera.aspect = width / Math.max(height, 1);
    camera.updateProjectionMatrix();
  }
}

function tick(now) {
  const dt = (now - state.wall) / 1000;
  state.wall = now;
  if (state.playing) {
    state.t += dt * state.speed;
    if (state.t > view.walk.duration) state.t = 0; // loop
  }
  resize();
  show(state.t);
  controls.update();
  renderer.render(scene, camera);
  requestAnimationFrame(tick);
}

function setPlaying(p) {
  state.playing = p;
  ui.play.textContent = p ? "Pause" : "Play";
}

ui.play.addEventListener("click", () => setPlaying(!state.playing));
ui.speed.addEventListener("change", () => { state.speed = Number(ui.speed.value); });
ui.scrub.addEventListener("input", () => { state.t = Number(ui.scrub.value); });
ui.gait.addEventListener("change", () => { build(walks[Number(ui.gait.value)]); state.t = 0; });
walks.forEach((w, i) => {
  const o = document.createElement("option");
  o.value = String(i);
  o.textContent = w.name + (w.fell ? " (falls)" : "");
  ui.gait.appendChild(o);
});
ui.gait.hidden = walks.length < 2;

build(walks[0]);
setPlaying(true);
requestAnimationFrame(tick);

// For scripts and tests: the replay's state and commands.
window.naogaitReplay = {
  ready: true,
  walks: walks.map((w) => w.name),
  time: () => state.t,
  frame: () => state.frame,
  playing: () => state.playing,
  play: () => setPlaying(true),
  pause: () => setPlaying(false),
  seek: (t) => { state.t = Math.max(0, Math.min(view.walk.duration, t)); show(state.t); renderer.render(scene, camera); },
  select: (i) => { ui.gait.value = String(i); build(walks[i]); state.t = 0; },
};
