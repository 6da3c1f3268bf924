(function () {
'use strict';
// The fleet viewer: every robot of a plan on one canvas, and the collision map of a picked one.
const data = JSON.parse(document.getElementById('collmap-data').textContent);
const $ = (id) => document.getElementById(id);
const KINDS = [
  ['none', '#9A9A9A', 'unchanged'], ['delayed', '#0072B2', 'delayed'],
  ['slowed', '#E69F00', 'slowed down'], ['translated', '#009E73', 'translated'],
  ['planned', '#CC79A7', 'new path (planned)'], ['unresolved', '#D00000', 'unresolved']];
const COLOUR = {};
for (const k of KINDS) COLOUR[k[0]] = k[1];
const n = data.names.length;
const step = data.frame_step;
const frames = data.frames;
const tEnd = data.t_end;

// --- poses: float32 [frame][robot][x, y, yaw] ---------------------------------------------------
const poses = (function () {
  const bin = atob(data.poses);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer);
})();
if (poses.length !== n * frames * 3) throw new Error('pose data: ' + poses.length + ' values, expected ' + n * frames * 3);
const index = new Map();
data.names.forEach((name, i) => index.set(name, i));

// [x, y, yaw] of robot i at time t: linear between frames, held outside them.
function pose(i, t) {
  const u = Math.min(Math.max(t / step, 0), frames - 1);
  const f = Math.floor(u), w = u - f, g = Math.min(f + 1, frames - 1);
  const a = (f * n + i) * 3, b = (g * n + i) * 3;
  if (w === 0) return [poses[a], poses[a + 1], poses[a + 2]];
  let dyaw = poses[b + 2] - poses[a + 2];
  dyaw -= 2 * Math.PI * Math.round(dyaw / (2 * Math.PI));
  return [poses[a] + w * (poses[b] - poses[a]), poses[a + 1] + w * (poses[b + 1] - poses[a + 1]), poses[a + 2] + w * dyaw];
}

const state = { t: 0, playing: false, speed: 4, picked: -1 };

// --- the floor ------------------------------------------------------------------------------------
const floor = $('floor');
const fctx = floor.getContext('2d');
const [bx0, by0, bx1, by1] = data.bounds;
const margin = 12;
const scale = Math.min((floor.width - 2 * margin) / Math.max(bx1 - bx0, 1e-9),
                       (floor.height - 2 * margin) / Math.max(by1 - by0, 1e-9));
const toX = (x) => margin + (x - bx0) * scale;
const toY = (y) => floor.height - margin - (y - by0) * scale;
const fromXY = (px, py) => [bx0 + (px - margin) / scale, by0 + (floor.height - margin - py) / scale];

// Paths and obstacles drawn once.
const background = document.createElement('canvas');
background.width = floor.width;
background.height = floor.height;
(function drawBackground() {
  const c = background.getContext('2d');
  c.fillStyle = '#ffffff';
  c.fillRect(0, 0, background.width, background.height);
  c.strokeStyle = 'rgba(0, 0, 0, 0.10)';
  c.lineWidth = 1;
  c.beginPath();
  for (const p of data.paths) {
    c.moveTo(toX(p[0]), toY(p[1]));
    for (let k = 2; k < p.length; k += 2) c.lineTo(toX(p[k]), toY(p[k + 1]));
  }
  c.stroke();
  c.fillStyle = '#555555';
  for (const o of data.obstacles) {
    if (!o.length) continue;
    c.beginPath();
    c.moveTo(toX(o[0][0]), toY(o[0][1]));
    for (const v of o) c.lineTo(toX(v[0]), toY(v[1]));
    c.closePath();
    c.fill();
  }
})();

function robotShape(c, i, p, colour, ring) {
  const shape = data.shapes[i];
  c.fillStyle = colour;
  c.beginPath();
  if (shape.length) {
    const cs = Math.cos(p[2]), sn = Math.sin(p[2]);
    shape.forEach((v, k) => {
      const x = p[0] + cs * v[0] - sn * v[1], y = p[1] + sn * v[0] + cs * v[1];
      if (k === 0) c.moveTo(toX(x), toY(y)); else c.lineTo(toX(x), toY(y));
    });
    c.closePath();
  } else {
    c.arc(toX(p[0]), toY(p[1]), Math.max(1.5, data.radii[i] * scale), 0, 2 * Math.PI);
  }
  c.fill();
  if (ring) {
    c.lineWidth = 2;
    c.strokeStyle = ring;
    c.beginPath();
    c.arc(toX(p[0]), toY(p[1]), Math.max(5, data.radii[i] * scale + 4), 0, 2 * Math.PI);
    c.stroke();
  }
}

const drawn = new Float64Array(2 * n);  // positions as last drawn, m
function drawFloor() {
  fctx.drawImage(background, 0, 0);
  const avoided = state.picked >= 0 ? new Set(data.avoided[state.picked]) : new Set();
  for (let i = 0; i < n; ++i) {
    const p = pose(i, state.t);
    drawn[2 * i] = p[0];
    drawn[2 * i + 1] = p[1];
    robotShape(fctx, i, p, COLOUR[data.kinds[i]], avoided.has(i) ? '#000000' : null);
  }
  if (state.picked >= 0) {
    const p = pose(state.picked, state.t);
    robotShape(fctx, state.picked, p, COLOUR[data.kinds[state.picked]], '#D00000');
  }
}

// --- the collision map of the picked robot --------------------------------------------------------
const mapCanvas = $('map');
const mctx = mapCanvas.getContext('2d');
const ML = 52, MR = 12, MT = 10, MB = 36;
function drawMap() {
  const c = mctx, W = mapCanvas.width, H = mapCanvas.height;
  c.fillStyle = '#ffffff';
  c.fillRect(0, 0, W, H);
  const i = state.picked;
  const map = i >= 0 ? data.maps[String(i)] : null;
  if (!map) {
    c.fillStyle = '#5a5a5a';
    c.font = '13px sans-serif';
    c.fillText(i < 0 ? 'Pick a robot: type its name or click it on the floor.'
                     : data.names[i] + ' avoided no robot: it has no collision map.', ML, H / 2);
    return;
  }
  const len = Math.max(map.length, 1e-9);
  const tx = (t) => ML + t / Math.max(tEnd, 1e-9) * (W - ML - MR);
  const sy = (s) => H - MB - s / len * (H - MT - MB);
  c.strokeStyle = '#222222';
  c.lineWidth = 1;
  c.strokeRect(ML, MT, W - ML - MR, H - MT - MB);
  c.fillStyle = '#222222';
  c.font = '12px sans-serif';
  c.fillText('t (s)', W - MR - 30, H - 6);
  c.fillText('0', ML - 4, H - MB + 14);
  c.fillText(tEnd.toFixed(1), W - MR - 28, H - MB + 14);
  c.save();
  c.translate(14, MT + (H - MT - MB) / 2 + 30);
  c.rotate(-Math.PI / 2);
  c.fillText('s (m) of ' + len.toFixed(2), 0, 0);
  c.restore();
  // The region: grey cells of one frame each.
  c.fillStyle = '#A6A6A6';
  const cells = map.cells, w = Math.max(1, tx(step) - tx(0));
  for (let k = 0; k < cells.length; k += 3) {
    const t = cells[k] * step;
    c.fillRect(tx(t) - w / 2, sy(cells[k + 2]), w, Math.max(1, sy(cells[k + 1]) - sy(cells[k + 2])));
  }
  const curve = (shift, colour, dash) => {
    c.strokeStyle = colour;
    c.setLineDash(dash);
    c.lineWidth = 2;
    c.beginPath();
    for (let f = 0; f < frames; ++f) {
      const t = f * step;
      const g = Math.min(frames - 1, Math.max(0, Math.round((t + shift) / step)));
      const x = tx(t), y = sy(map.s[g]);
      if (f === 0) c.moveTo(x, y); else c.lineTo(x, y);
    }
    c.stroke();
    c.setLineDash([]);
  };
  if (data.kinds[i] === 'delayed' && data.delays[i] > 0) curve(data.delays[i], '#5a5a5a', [5, 4]);
  curve(0, COLOUR[data.kinds[i]], []);
  // The cursor.
  c.strokeStyle = '#D00000';
  c.lineWidth = 1;
  c.beginPath();
  c.moveTo(tx(state.t), MT);
  c.lineTo(tx(state.t), H - MB);
  c.stroke();
}

function describePicked() {
  const i = state.picked;
  if (i < 0) { $('picked').textContent = ''; $('map-note').textContent = ''; return; }
  $('picked').textContent = data.names[i];
  const av = data.avoided[i].map((j) => data.names[j]);
  const shown = av.slice(0, 20).join(', ') + (av.length > 20 ? ', \u2026 (' + av.length + ')' : '');
  $('map-note').textContent = data.names[i] + ': ' + data.methods[i] + ' (' + data.reasons[i] + '); avoided ' +
    (av.length ? shown : 'no robot') + '. Grey: its collision region on its final path against them (and the obstacles); ' +
    'solid: its final s(t)' + (data.kinds[i] === 'delayed' ? '; dashed: its original s(t), before the delay.' : '.');
}

// --- state ----------------------------------------------------------------------------------------
function render() {
  drawFloor();
  drawMap();
  $('time').textContent = 't = ' + state.t.toFixed(2) + ' s';
  $('slider').value = String(state.t);
  $('state').textContent = JSON.stringify({ t: state.t, robot: state.picked >= 0 ? data.names[state.picked] : null });
}
function setTime(t) { state.t = Math.min(Math.max(t, 0), tEnd); render(); }
function pick(name) {
  const i = index.has(name) ? index.get(name) : -1;
  state.picked = i;
  describePicked();
  render();
  return i >= 0;
}
function positions(t) {
  if (t !== undefined) setTime(t);
  const out = {};
  for (let i = 0; i < n; ++i) out[data.names[i]] = [drawn[2 * i], drawn[2 * i + 1]];
  return out;
}

// --- controls -------------------------------------------------------------------------------------
$('slider').max = String(tEnd);
$('slider').step = String(step);
$('slider').addEventListener('input', (e) => setTime(Number(e.target.value)));
$('speed').addEventListener('change', (e) => { state.speed = Number(e.target.value); });
let last = null;
function tick(now) {
  if (!state.playing) return;
  if (last !== null) {
    const t = state.t + (now - last) / 1000 * state.speed;
    if (t >= tEnd) { setTime(tEnd); play(false); return; }
    setTime(t);
  }
  last = now;
  requestAnimationFrame(tick);
}
function play(on) {
  state.playing = on;
  $('play').innerHTML = on ? '&#10074;&#10074; Pause' : '&#9654; Play';
  last = null;
  if (on) { if (state.t >= tEnd) state.t = 0; requestAnimationFrame(tick); }
}
$('play').addEventListener('click', () => play(!state.playing));
$('robot').addEventListener('change', (e) => pick(e.target.value.trim()));
floor.addEventListener('click', (e) => {
  const r = floor.getBoundingClientRect();
  const [x, y] = fromXY((e.clientX - r.left) * floor.width / r.width, (e.clientY - r.top) * floor.height / r.height);
  let best = -1, bestD = Infinity;
  for (let i = 0; i < n; ++i) {
    const d = Math.hypot(drawn[2 * i] - x, drawn[2 * i + 1] - y);
    if (d < bestD) { bestD = d; best = i; }
  }
  if (best >= 0) { $('robot').value = data.names[best]; pick(data.names[best]); }
});
(function fillNames() {
  const list = $('robot-names');
  const parts = [];
  for (const name of data.names) parts.push('<option value="' + name.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;') + '">');
  list.innerHTML = parts.join('');
})();
(function legendAndSummary() {
  const count = {};
  for (const k of data.kinds) count[k] = (count[k] || 0) + 1;
  const legend = $('floor-legend');
  for (const [kind, colour, label] of KINDS) {
    const item = document.createElement('span');
    item.className = 'item';
    item.innerHTML = '<span class="swatch" style="background:' + colour + '"></span>';
    item.appendChild(document.createTextNode(label + ' (' + (count[kind] || 0) + ')'));
    legend.appendChild(item);
  }
  $('summary').textContent = n + ' robots over ' + tEnd.toFixed(1) + ' s (frames every ' + step.toFixed(2) +
    ' s); certificate: ' + data.pairs_certified + ' of ' + data.pairs_checked + ' pairs that can meet certified' +
    (data.all_certified ? '' : ' \u2014 NOT all certified');
})();

// --- URL fragment: #t=..&robot=..&probe=T1,T2 -----------------------------------------------------
function applyHash() {
  const params = new URLSearchParams(location.hash.replace(/^#/, ''));
  if (params.has('probe')) {
    const records = [];
    for (const item of params.get('probe').split(',')) {
      if (item === '') continue;
      const t = Number(item);
      records.push({ t: t, positions: positions(t) });
    }
    $('probe-results').textContent = JSON.stringify(records);
  }
  if (params.has('robot')) { $('robot').value = params.get('robot'); pick(params.get('robot')); }
  if (params.has('t')) setTime(Number(params.get('t')));
}
window.addEventListener('hashchange', applyHash);

const started = performance.now();
render();
applyHash();
window.collmapFleet = { positions: positions, pick: pick, setTime: setTime, frameStep: () => step };
document.body.setAttribute('data-draw-ms', String(Math.round(performance.now() - started)));
document.body.setAttribute('data-ready', 'true');
})();
