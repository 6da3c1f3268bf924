(function () {
'use strict';
const data = JSON.parse(document.getElementById('collmap-data').textContent);
const NS = 'http://www.w3.org/2000/svg';
const COLOURS = { high: '#0072B2', low: '#D55E00', other: '#7F7F7F', region: '#A6A6A6',
  cases: ['#E69F00', '#56B4E9', '#009E73', '#CC79A7'], optimal: '#000000', delay: '#CC79A7',
  speed: '#009E73', ink: '#222222', grid: '#E4E4E4' };
const CASE_NAMES = ['+u_H', '\u2212u_H', '+u_L', '\u2212u_L'];
const dt = data.servo_period;
const robots = data.robots;
const $ = (id) => document.getElementById(id);

// --- numbers ----------------------------------------------------------------------------------
function fix(v, d) { const s = v.toFixed(d); return (/^-0(\.0*)?$/.test(s) ? s.slice(1) : s).replace('-', '\u2212'); }
function lastAtOrBefore(rows, t) {
  let lo = 0, hi = rows.length - 1;
  if (t <= rows[0][0]) return 0;
  if (t >= rows[hi][0]) return hi;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (rows[mid][0] <= t) lo = mid; else hi = mid; }
  return lo;
}
// Column col of rows [[t, ...], ...] at time t: linear between rows, held outside them.
function valueAt(rows, t, col) {
  const n = rows.length;
  if (t <= rows[0][0]) return rows[0][col];
  if (t >= rows[n - 1][0]) return rows[n - 1][col];
  const i = lastAtOrBefore(rows, t), a = rows[i], b = rows[i + 1];
  return a[col] + (t - a[0]) / (b[0] - a[0]) * (b[col] - a[col]);
}
// [x, y, yaw] of a trajectory [[t, x, y, yaw], ...] at time t; yaw the short way round.
function poseAt(traj, t) {
  const n = traj.length;
  if (t <= traj[0][0]) return [traj[0][1], traj[0][2], traj[0][3]];
  if (t >= traj[n - 1][0]) return [traj[n - 1][1], traj[n - 1][2], traj[n - 1][3]];
  const i = lastAtOrBefore(traj, t), a = traj[i], b = traj[i + 1], w = (t - a[0]) / (b[0] - a[0]);
  let dyaw = b[3] - a[3];
  dyaw -= 2 * Math.PI * Math.round(dyaw / (2 * Math.PI));
  return [a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2]), a[3] + w * dyaw];
}
function cumulative(path) {
  const out = [0];
  for (let i = 1; i < path.length; ++i) {
    out.push(out[i - 1] + Math.hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]));
  }
  return out;
}
// The point at arc length d along a polyline (cum: its cumulative lengths), clamped to its ends.
function pointAtLength(path, cum, d) {
  const n = path.length;
  if (n === 1 || d <= 0) return path[0].slice();
  if (d >= cum[n - 1]) return path[n - 1].slice();
  let i = 1;
  while (cum[i] < d) ++i;
  const w = (d - cum[i - 1]) / (cum[i] - cum[i - 1]);
  return [path[i - 1][0] + w * (path[i][0] - path[i - 1][0]), path[i - 1][1] + w * (path[i][1] - path[i - 1][1])];
}
// The first time at which the curve [[t, s], ...] (s not decreasing) reaches s.
function timeAtLength(curve, s) {
  if (s <= curve[0][1]) return curve[0][0];
  for (let i = 1; i < curve.length; ++i) {
    if (curve[i][1] >= s) {
      const a = curve[i - 1], b = curve[i];
      return b[1] > a[1] ? a[0] + (s - a[1]) / (b[1] - a[1]) * (b[0] - a[0]) : b[0];
    }
  }
  return curve[curve.length - 1][0];
}
function niceTicks(lo, hi, target) {
  const raw = (hi - lo) / Math.max(1, target), mag = Math.pow(10, Math.floor(Math.log10(raw)));
  let step = mag;
  for (const m of [1, 2, 2.5, 5, 10]) { step = m * mag; if (step >= raw) break; }
  const ticks = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  const decimals = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9) + (step / mag === 2.5 ? 1 : 0)));
  return { ticks: ticks, step: step, decimals: decimals };
}
function niceRange(lo, hi, target) {
  if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
  const step = niceTicks(lo, hi, target).step;
  return [Math.floor(lo / step + 1e-9) * step, Math.ceil(hi / step - 1e-9) * step];
}
function isStraight(path) {
  const a = path[0], b = path[path.length - 1], L = Math.hypot(b[0] - a[0], b[1] - a[1]);
  if (!(L > 0)) return false;
  for (const p of path) {
    if (Math.abs((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])) / L > 1e-6) return false;
  }
  return true;
}

// --- SVG --------------------------------------------------------------------------------------
function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}
function pts(list) { return list.map((p) => p[0].toFixed(2) + ',' + p[1].toFixed(2)).join(' '); }
// A convex counter-clockwise outline [[x, y], ...] (m) grown by a padding p (m): its edges moved
// out by p, joined by arcs about the corners in steps of at most 15 degrees.
function paddedOutline(outline, p) {
  const n = outline.length, out = [];
  const normal = (i) => {
    const a = outline[i], b = outline[(i + 1) % n], len = Math.hypot(b[0] - a[0], b[1] - a[1]);
    return len > 0 ? [(b[1] - a[1]) / len, -(b[0] - a[0]) / len] : [0, 0];
  };
  for (let i = 0; i < n; i++) {
    const u = normal((i + n - 1) % n), v = normal(i);
    const a0 = Math.atan2(u[1], u[0]);
    let a1 = Math.atan2(v[1], v[0]);
    while (a1 < a0) a1 += 2 * Math.PI;
    const steps = Math.max(1, Math.ceil((a1 - a0) / (Math.PI / 12)));
    for (let k = 0; k <= steps; k++) {
      const a = a0 + (a1 - a0) * k / steps;
      out.push([outline[i][0] + p * Math.cos(a), outline[i][1] + p * Math.sin(a)]);
    }
  }
  return out;
}
function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); }
// A frame maps data (x, y) to pixels in a plot area.
function makeFrame(left, top, width, height, xr, yr) {
  return { left: left, top: top, width: width, height: height, xr: xr, yr: yr,
    px(x, y) { return [left + (x - xr[0]) / (xr[1] - xr[0]) * width, top + (yr[1] - y) / (yr[1] - yr[0]) * height]; },
    inv(px, py) { return [xr[0] + (px - left) / width * (xr[1] - xr[0]), yr[1] - (py - top) / height * (yr[1] - yr[0])]; } };
}
function drawAxes(svg, f, xlabel, ylabel, xt, yt) {
  const g = el('g', { class: 'axes' }, svg);
  const xs = niceTicks(f.xr[0], f.xr[1], xt), ys = niceTicks(f.yr[0], f.yr[1], yt);
  for (const v of xs.ticks) { const x = f.px(v, 0)[0]; el('line', { x1: x, y1: f.top, x2: x, y2: f.top + f.height, stroke: COLOURS.grid }, g); }
  for (const v of ys.ticks) { const y = f.px(0, v)[1]; el('line', { x1: f.left, y1: y, x2: f.left + f.width, y2: y, stroke: COLOURS.grid }, g); }
  el('rect', { x: f.left, y: f.top, width: f.width, height: f.height, fill: 'none', stroke: COLOURS.ink }, g);
  for (const v of xs.ticks) {
    const x = f.px(v, 0)[0];
    el('line', { x1: x, y1: f.top + f.height, x2: x, y2: f.top + f.height + 5, stroke: COLOURS.ink }, g);
    el('text', { x: x, y: f.top + f.height + 19, 'font-size': 13, 'text-anchor': 'middle', fill: COLOURS.ink }, g).textContent = fix(v, xs.decimals);
  }
  let widest = 0;
  for (const v of ys.ticks) {
    const y = f.px(0, v)[1], label = fix(v, ys.decimals);
    widest = Math.max(widest, label.length * 7.8);
    el('line', { x1: f.left - 5, y1: y, x2: f.left, y2: y, stroke: COLOURS.ink }, g);
    el('text', { x: f.left - 8, y: y + 4.5, 'font-size': 13, 'text-anchor': 'end', fill: COLOURS.ink }, g).textContent = label;
  }
  el('text', { x: f.left + f.width / 2, y: f.top + f.height + 40, 'font-size': 14, 'text-anchor': 'middle', fill: COLOURS.ink, class: 'axis-label' }, g).textContent = xlabel;
  const yx = f.left - 8 - widest - 12, yy = f.top + f.height / 2;
  el('text', { x: yx, y: yy, 'font-size': 14, 'text-anchor': 'middle', fill: COLOURS.ink, class: 'axis-label', transform: 'rotate(-90 ' + yx + ' ' + yy + ')' }, g).textContent = ylabel;
}
function legend(node, items) {
  clear(node);
  for (const it of items) {
    const span = document.createElement('span');
    span.className = 'item';
    const key = el('svg', { viewBox: '0 0 30 14', width: 30, height: 14 }, null);
    if (it.patch) el('rect', { x: 3, y: 1, width: 24, height: 12, fill: it.fill || it.colour, 'fill-opacity': it.opacity || 1, stroke: it.stroke || 'none', 'stroke-dasharray': it.dash || 'none' }, key);
    else el('line', { x1: 1, y1: 7, x2: 29, y2: 7, stroke: it.colour, 'stroke-width': it.width || 3, 'stroke-dasharray': it.dash || 'none' }, key);
    span.appendChild(key);
    span.appendChild(document.createTextNode(it.label));
    node.appendChild(span);
  }
}

// --- the avoidance results of a pair ------------------------------------------------------------
function resultsOf(pair) {
  const out = [{ id: 'original', label: pair && !pair.collides ? 'original (no collision to avoid)' : 'original', kind: 'original' }];
  if (!pair) return out;
  const L = robots[pair.low];
  out[0].startDelay = L.arrival_time - L.duration;
  out[0].arrival = L.arrival_time;
  out[0].travel = L.duration;
  if (!pair.collides) return out;
  if (pair.delay.minimal !== null) {
    out.push({ id: 'delay', label: 'time delay ' + fix(pair.delay.minimal, 2) + ' s', kind: 'delay', delay: pair.delay.minimal });
  }
  if (pair.speed.profile.length > 0) {
    out.push({ id: 'speed', label: 'speed reduction', kind: 'speed', profile: pair.speed.profile });
  }
  for (const tr of pair.translations) {
    if (tr.exact === null) continue;
    out.push({ id: 'case' + tr.case, label: 'case ' + tr.case + ' (' + CASE_NAMES[tr.case - 1] + '), ' + fix(tr.exact, 3) + ' m',
      kind: 'translation', colour: COLOURS.cases[tr.case - 1],
      offset: [tr.direction[0] * tr.exact, tr.direction[1] * tr.exact] });
  }
  if (pair.optimal !== null) {
    out.push({ id: 'optimal', label: 'optimal (' + fix(pair.optimal[0], 3) + ', ' + fix(pair.optimal[1], 3) + ') m, ' + fix(Math.hypot(pair.optimal[0], pair.optimal[1]), 3) + ' m',
      kind: 'translation', colour: COLOURS.optimal, offset: pair.optimal });
  }
  for (const r of out) {
    r.startDelay = L.arrival_time - L.duration;
    r.arrival = r.kind === 'delay' ? (pair.delay.arrival !== null ? pair.delay.arrival : L.arrival_time + r.delay)
      : r.kind === 'speed' ? (pair.speed.arrival !== null ? pair.speed.arrival : r.profile[r.profile.length - 1][0])
      : L.arrival_time;
    r.travel = r.kind === 'speed' ? r.arrival - r.startDelay : L.duration;
  }
  return out;
}

const state = { pair: Math.min(data.pair, Math.max(0, data.pairs.length - 1)), result: 'original', t: 0, playing: false, speed: 1, last: null };
let results = [], current = null, tMax = 0, ws = null, map = null;
const cums = robots.map((r) => cumulative(r.path));
function currentPair() { return data.pairs.length ? data.pairs[state.pair] : null; }
function roleOf(i) {
  const p = currentPair();
  if (!p) return 'other';
  return i === p.high ? 'high' : i === p.low ? 'low' : 'other';
}

// [x, y, yaw] of robot i at time t under the selected result.
function robotPose(i, t) {
  const r = robots[i], p = currentPair();
  if (!p || i !== p.low || current.kind === 'original') return poseAt(r.trajectory, t);
  if (current.kind === 'delay') return poseAt(r.trajectory, t - current.delay);
  if (current.kind === 'speed') {
    const s = valueAt(current.profile, t, 1);
    const total = cums[i][cums[i].length - 1];
    const xy = pointAtLength(r.path, cums[i], r.length > 0 ? s * total / r.length : 0);
    const yaw = poseAt(r.trajectory, timeAtLength(p.tlvstc, s))[2];
    return [xy[0], xy[1], yaw];
  }
  const q = poseAt(r.trajectory, t);
  return [q[0] + current.offset[0], q[1] + current.offset[1], q[2]];
}
// The low robot's traveled length at t under the selected result.
function lowLength(t) {
  const p = currentPair();
  if (current.kind === 'delay') return valueAt(p.tlvstc, t - current.delay, 1);
  if (current.kind === 'speed') return valueAt(current.profile, t, 1);
  return valueAt(p.tlvstc, t, 1);
}
function curveOf(result) {
  const p = currentPair();
  if (result.kind === 'delay') return [[0, p.tlvstc[0][1]]].concat(p.tlvstc.map((q) => [q[0] + result.delay, q[1]]));
  if (result.kind === 'speed') return result.profile;
  return p.tlvstc;
}

// The collision region of the low robot's path translated by offset, derived from the original
// region: exact when both paths are straight (L at s on the translated path meets H at its
// position sigma as L at s + b on the original path meets H at sigma - a, with offset =
// a u_H + b u_L); null otherwise.
function translatedRegion(p, offset) {
  const H = robots[p.high], L = robots[p.low];
  if (!isStraight(H.path) || !isStraight(L.path)) return null;
  const h0 = H.path[0], h1 = H.path[H.path.length - 1], l0 = L.path[0], l1 = L.path[L.path.length - 1];
  const LH = Math.hypot(h1[0] - h0[0], h1[1] - h0[1]), LL = Math.hypot(l1[0] - l0[0], l1[1] - l0[1]);
  const uH = [(h1[0] - h0[0]) / LH, (h1[1] - h0[1]) / LH], uL = [(l1[0] - l0[0]) / LL, (l1[1] - l0[1]) / LL];
  const det = uH[0] * uL[1] - uH[1] * uL[0];
  if (Math.abs(det) < 1e-6) return null;
  const a = (offset[0] * uL[1] - offset[1] * uL[0]) / det, b = (uH[0] * offset[1] - uH[1] * offset[0]) / det;
  const sH = H.trajectory.map((q) => [q[0], (q[1] - h0[0]) * uH[0] + (q[2] - h0[1]) * uH[1]]);
  const byK = new Map();
  for (const s of p.region) byK.set(Math.round(s[0] / dt), s[1]);
  const out = [];
  const kMax = Math.ceil(tMax / dt + 1e-9);
  for (let k = 0; k <= kMax; ++k) {
    const t = k * dt, sigma = valueAt(sH, t, 1) - a;
    if (sigma < -1e-9 || sigma > LH + 1e-9) continue;  // H would be off its path: not known
    const tau = timeAtLength(sH, sigma);
    const iv = byK.get(Math.round(tau / dt));
    if (!iv) continue;
    const moved = [];
    for (const x of iv) {
      const lo = Math.max(0, x[0] - b), hi = Math.min(L.length, x[1] - b);
      if (hi >= lo) moved.push([lo, hi]);
    }
    if (moved.length) out.push([t, moved]);
  }
  return out;
}

// --- workspace panel --------------------------------------------------------------------------
function buildWorkspace() {
  const svg = $('workspace');
  clear(svg);
  const p = currentPair();
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity, reach = 0;
  const grow = (q) => { x0 = Math.min(x0, q[0]); x1 = Math.max(x1, q[0]); y0 = Math.min(y0, q[1]); y1 = Math.max(y1, q[1]); };
  robots.forEach((r) => { r.path.forEach(grow); r.footprint.forEach((f) => { reach = Math.max(reach, Math.hypot(f[0], f[1])); }); });
  data.obstacles.forEach((o) => o.footprint.forEach(grow));
  if (p) for (const res of results) if (res.offset) robots[p.low].path.forEach((q) => grow([q[0] + res.offset[0], q[1] + res.offset[1]]));
  const pad = Math.max(reach, 0.04 * Math.max(x1 - x0, y1 - y0)) + 0.05;
  x0 -= pad; x1 += pad; y0 -= pad; y1 += pad;
  const side = 520, minSide = 280, scale = side / Math.max(x1 - x0, y1 - y0);
  let w = (x1 - x0) * scale, h = (y1 - y0) * scale;
  if (w < minSide) { const c = (x0 + x1) / 2, half = minSide / scale / 2; x0 = c - half; x1 = c + half; w = minSide; }
  if (h < minSide) { const c = (y0 + y1) / 2, half = minSide / scale / 2; y0 = c - half; y1 = c + half; h = minSide; }
  const f = makeFrame(70, 12, w, h, [x0, x1], [y0, y1]);
  svg.setAttribute('viewBox', '0 0 ' + (w + 90) + ' ' + (h + 70));
  const ticks = Math.max(3, Math.round(Math.max(w, h) / 75));
  drawAxes(svg, f, 'x (m)', 'y (m)', Math.max(3, Math.round(ticks * w / Math.max(w, h))), Math.max(3, Math.round(ticks * h / Math.max(w, h))));
  const toPx = (list) => list.map((q) => f.px(q[0], q[1]));
  const g = el('g', { class: 'workspace' }, svg);
  data.obstacles.forEach((o) => {
    el('polygon', { class: 'obstacle', points: pts(toPx(o.footprint)), fill: '#BBBBBB', stroke: '#555555' }, g);
    if (o.padding > 0) el('polygon', { class: 'padding', points: pts(toPx(paddedOutline(o.footprint, o.padding))), fill: 'none', stroke: '#555555', 'stroke-dasharray': '3 3' }, g);
  });
  const paths = {}, markers = {};
  robots.forEach((r, i) => {
    const colour = COLOURS[roleOf(i)];
    paths[i] = el('polyline', { id: 'path-' + r.name, class: 'path', points: pts(toPx(r.path)), fill: 'none', stroke: colour, 'stroke-width': roleOf(i) === 'other' ? 2 : 3 }, g);
    const s = f.px(r.path[0][0], r.path[0][1]), e = f.px(r.path[r.path.length - 1][0], r.path[r.path.length - 1][1]);
    el('circle', { class: 'start', cx: s[0], cy: s[1], r: 5, fill: '#fff', stroke: colour, 'stroke-width': 2 }, g);
    el('rect', { class: 'goal', x: e[0] - 5, y: e[1] - 5, width: 10, height: 10, fill: colour }, g);
  });
  // The low robot's translated path (shown for translations).
  const moved = el('polyline', { id: 'path-translated', points: '', fill: 'none', 'stroke-width': 3, 'stroke-dasharray': '9 5', visibility: 'hidden' }, g);
  const movedStart = el('circle', { r: 5, fill: '#fff', 'stroke-width': 2, visibility: 'hidden' }, g);
  const movedGoal = el('rect', { width: 10, height: 10, visibility: 'hidden' }, g);
  const bodies = el('g', { class: 'robots' }, svg);
  const groups = robots.map((r, i) => {
    const colour = COLOURS[roleOf(i)];
    const grp = el('g', { id: 'robot-' + r.name, class: 'robot' }, bodies);
    const local = r.footprint.map((q) => [q[0] * scale, -q[1] * scale]);
    if (local.length >= 3) el('polygon', { points: pts(local), fill: colour, 'fill-opacity': 0.35, stroke: colour, 'stroke-width': 2 }, grp);
    else el('circle', { r: 6, fill: colour }, grp);
    // The padded outline the answers keep clear, dashed.
    if (r.padding > 0 && r.footprint.length >= 3) {
      const grown = paddedOutline(r.footprint, r.padding).map((q) => [q[0] * scale, -q[1] * scale]);
      el('polygon', { class: 'padding', points: pts(grown), fill: 'none', stroke: colour, 'stroke-width': 1, 'stroke-dasharray': '3 3' }, grp);
    }
    const front = Math.max(6, reach * scale * 0.9);
    el('line', { x1: 0, y1: 0, x2: front, y2: 0, stroke: colour, 'stroke-width': 2 }, grp);
    el('circle', { r: 2.5, fill: colour }, grp);
    return grp;
  });
  const labels = robots.map((r, i) => {
    const t = el('text', { id: 'label-' + r.name, 'font-size': 13, 'font-weight': 'bold', fill: COLOURS[roleOf(i)], stroke: '#fff', 'stroke-width': 3.5, 'paint-order': 'stroke', 'text-anchor': 'middle' }, bodies);
    t.textContent = r.name;
    return t;
  });
  ws = { f: f, scale: scale, reach: reach, groups: groups, labels: labels, paths: paths, moved: moved, movedStart: movedStart, movedGoal: movedGoal };
  const items = [];
  if (p) {
    items.push({ colour: COLOURS.high, label: robots[p.high].name + ' (high priority)' });
    items.push({ colour: COLOURS.low, label: robots[p.low].name + ' (low priority)' });
  }
  if (robots.length > (p ? 2 : 0)) items.push({ colour: COLOURS.other, label: p ? 'other robots' : 'robots' });
  items.push({ colour: '#555', dash: '6 4', width: 2.5, label: 'translated path (when selected)' });
  if (data.obstacles.length) items.push({ patch: true, colour: '#BBBBBB', stroke: '#555', label: 'obstacle' });
  legend($('workspace-legend'), items);
}

// --- collision map panel ----------------------------------------------------------------------
function buildMap() {
  const svg = $('map');
  clear(svg);
  const p = currentPair();
  if (!p) {
    svg.setAttribute('viewBox', '0 0 600 80');
    el('text', { x: 10, y: 40, 'font-size': 14, fill: COLOURS.ink }, svg).textContent = 'The report holds no pair of robots.';
    map = null;
    $('map-legend').textContent = '';
    return;
  }
  const L = robots[p.low];
  let sMax = L.length;
  for (const s of p.region) for (const iv of s[1]) sMax = Math.max(sMax, iv[1]);
  const xr = niceRange(0, Math.max(tMax, dt), 8), yr = niceRange(0, Math.max(sMax, 1e-3), 6);
  const f = makeFrame(70, 12, 520, 330, xr, yr);
  svg.setAttribute('viewBox', '0 0 610 400');
  drawAxes(svg, f, 'servo time t (s)', 'traveled length s of ' + L.name + ' (m)', 8, 6);
  const g = el('g', { class: 'map' }, svg);
  const region = el('path', { id: 'region', class: 'region', d: '', fill: COLOURS.region, stroke: 'none' }, g);
  let box = null;
  if (p.box) {
    const a = f.px(p.box.t_start, p.box.s_max), b = f.px(p.box.t_end, p.box.s_min);
    box = el('rect', { id: 'box', class: 'box', x: a[0], y: a[1], width: Math.max(1, b[0] - a[0]), height: Math.max(1, b[1] - a[1]), fill: 'none', stroke: COLOURS.ink, 'stroke-width': 1.5, 'stroke-dasharray': '6 4' }, g);
  }
  const original = el('polyline', { id: 'tlvstc-original', class: 'tlvstc', points: curvePoints(f, p.tlvstc), fill: 'none', stroke: COLOURS.low, 'stroke-width': 2.5 }, g);
  const selected = el('polyline', { id: 'tlvstc-selected', points: '', fill: 'none', 'stroke-width': 3 }, g);
  const cursor = el('line', { id: 'cursor', x1: f.left, x2: f.left, y1: f.top, y2: f.top + f.height, stroke: COLOURS.ink, 'stroke-width': 1.5 }, g);
  const dot = el('circle', { id: 'map-dot', r: 5, fill: '#fff', stroke: COLOURS.ink, 'stroke-width': 2 }, g);
  map = { f: f, region: region, box: box, original: original, selected: selected, cursor: cursor, dot: dot };
}
function curvePoints(f, curve) {
  const out = [];
  let last = null;
  for (const q of curve) {
    const p = f.px(q[0], q[1]);
    if (last && Math.abs(p[0] - last[0]) < 0.35 && Math.abs(p[1] - last[1]) < 0.35) continue;
    out.push(p);
    last = p;
  }
  if (curve.length) out.push(f.px(curve[curve.length - 1][0], curve[curve.length - 1][1]));
  return pts(out);
}
// One path of bars, one servo period wide, for region samples [[t, [[lo, hi], ...]], ...].
function regionPath(f, samples) {
  const minH = (f.yr[1] - f.yr[0]) / f.height;
  let d = '';
  for (const s of samples) {
    const x0 = f.px(s[0] - dt / 2, 0)[0].toFixed(2), x1 = f.px(s[0] + dt / 2, 0)[0].toFixed(2);
    for (const iv of s[1]) {
      let lo = iv[0], hi = iv[1];
      if (hi - lo < minH) { const c = (lo + hi) / 2; lo = c - minH / 2; hi = c + minH / 2; }
      const y0 = f.px(0, lo)[1].toFixed(2), y1 = f.px(0, hi)[1].toFixed(2);
      d += 'M' + x0 + ',' + y0 + 'H' + x1 + 'V' + y1 + 'H' + x0 + 'Z';
    }
  }
  return d;
}
function styleResult() {
  const p = currentPair();
  // Workspace: the low robot's path, original or translated.
  if (p) {
    const L = robots[p.low];
    const translated = current.kind === 'translation';
    ws.paths[p.low].setAttribute('stroke-opacity', translated ? 0.3 : 1);
    for (const node of [ws.moved, ws.movedStart, ws.movedGoal]) node.setAttribute('visibility', translated ? 'visible' : 'hidden');
    if (translated) {
      const moved = L.path.map((q) => ws.f.px(q[0] + current.offset[0], q[1] + current.offset[1]));
      ws.moved.setAttribute('points', pts(moved));
      ws.moved.setAttribute('stroke', current.colour);
      ws.movedStart.setAttribute('cx', moved[0][0]);
      ws.movedStart.setAttribute('cy', moved[0][1]);
      ws.movedStart.setAttribute('stroke', current.colour);
      const e = moved[moved.length - 1];
      ws.movedGoal.setAttribute('x', e[0] - 5);
      ws.movedGoal.setAttribute('y', e[1] - 5);
      ws.movedGoal.setAttribute('fill', current.colour);
    }
  }
  if (!map) return;
  // Map: the region (translated for translations) and the TLVSTC of the result.
  let samples = p.region, note = '';
  if (current.kind === 'translation') {
    const moved = translatedRegion(p, current.offset);
    if (moved) {
      samples = moved;
      note = 'Region of the translated path, derived from the original region (exact for straight paths; ' +
        'parts that need the high robot beyond its path are not shown).';
    } else {
      note = 'The region of the translated path is not in the report (it is derived here only for straight paths): the original region is shown faded.';
    }
  }
  map.region.setAttribute('d', regionPath(map.f, samples));
  // The status line says "in the region" only where the region shown is the robot's own.
  map.byK = new Map();
  const known = current.kind !== 'translation' || samples !== p.region;
  if (known) for (const x of samples) map.byK.set(Math.round(x[0] / dt), x[1]);
  map.region.setAttribute('fill-opacity', current.kind === 'translation' && samples === p.region ? 0.35 : 1);
  if (map.box) map.box.setAttribute('visibility', current.kind === 'translation' ? 'hidden' : 'visible');
  const own = current.kind === 'delay' || current.kind === 'speed';
  const colour = current.kind === 'delay' ? COLOURS.delay : current.kind === 'speed' ? COLOURS.speed : COLOURS.low;
  map.selected.setAttribute('points', own ? curvePoints(map.f, curveOf(current)) : '');
  map.selected.setAttribute('stroke', colour);
  map.selected.setAttribute('stroke-dasharray', current.kind === 'delay' ? '8 4' : 'none');
  map.original.setAttribute('stroke-opacity', own ? 0.35 : 1);
  map.dot.setAttribute('stroke', colour);
  $('map-note').textContent = note;
  const L = robots[p.low];
  const items = [{ patch: true, colour: COLOURS.region, label: 'collision region' }];
  if (p.box && current.kind !== 'translation') items.push({ patch: true, fill: 'none', stroke: COLOURS.ink, dash: '4 3', label: 'collision box' });
  items.push({ colour: COLOURS.low, label: 'TLVSTC of ' + L.name + (own ? ' (original)' : '') });
  if (current.kind === 'delay') items.push({ colour: COLOURS.delay, dash: '8 4', label: 'delayed by ' + fix(current.delay, 2) + ' s' });
  if (current.kind === 'speed') items.push({ colour: COLOURS.speed, label: 'speed reduction, arrival ' + fix(current.arrival, 2) + ' s' });
  items.push({ colour: COLOURS.ink, width: 1.5, label: 'current time' });
  legend($('map-legend'), items);
}

// --- table ------------------------------------------------------------------------------------
function buildTable() {
  const table = $('robot-table');
  clear(table);
  const head = table.createTHead().insertRow();
  for (const h of ['robot', 'trajectory', 'start (x, y) m', 'goal (x, y) m', 'travel time (s)', 'arrival (s)', 'travel distance (m)']) {
    const th = document.createElement('th');
    th.textContent = h;
    head.appendChild(th);
  }
  const body = table.createTBody();
  const p = currentPair();
  const xy = (q) => '(' + fix(q[0], 3) + ', ' + fix(q[1], 3) + ')';
  const add = (name, what, start, goal, travel, arrival, dist, id) => {
    const row = body.insertRow();
    for (const v of [name, what, xy(start), xy(goal), fix(travel, 2), fix(arrival, 2), fix(dist, 3)]) row.insertCell().textContent = v;
    if (id) {
      row.className = 'result';
      row.dataset.result = id;
      row.addEventListener('click', () => selectResult(id));
    }
    return row;
  };
  robots.forEach((r, i) => {
    const start = r.path[0], goal = r.path[r.path.length - 1];
    if (!p || i !== p.low) {
      add(r.name + (p && i === p.high ? ' (high)' : ''), 'original', start, goal, r.duration, r.arrival_time, r.length, null);
      return;
    }
    for (const res of results) {
      const off = res.offset || [0, 0];
      add(r.name + ' (low)', res.label, [start[0] + off[0], start[1] + off[1]], [goal[0] + off[0], goal[1] + off[1]],
        res.travel, res.arrival, r.length, res.id);
    }
  });
}

// --- state ------------------------------------------------------------------------------------
function positions() {
  const out = {};
  robots.forEach((r, i) => {
    const m = /translate\(([-0-9.e]+)[ ,]+([-0-9.e]+)\)/.exec(ws.groups[i].getAttribute('transform') || '');
    out[r.name] = m ? ws.f.inv(parseFloat(m[1]), parseFloat(m[2])) : null;
  });
  return out;
}
function render() {
  const t = state.t;
  robots.forEach((r, i) => {
    const q = robotPose(i, t), c = ws.f.px(q[0], q[1]);
    ws.groups[i].setAttribute('transform', 'translate(' + c[0].toFixed(4) + ' ' + c[1].toFixed(4) + ') rotate(' + (-q[2] * 180 / Math.PI).toFixed(3) + ')');
    // The low robot's name below its body, the others' above: they stay apart when bodies meet.
    const below = roleOf(i) === 'low';
    ws.labels[i].setAttribute('x', c[0].toFixed(1));
    ws.labels[i].setAttribute('y', (below ? c[1] + ws.reach * ws.scale + 17 : c[1] - ws.reach * ws.scale - 7).toFixed(1));
  });
  if (map) {
    const s = lowLength(t), c = map.f.px(t, s);
    map.cursor.setAttribute('x1', c[0].toFixed(2));
    map.cursor.setAttribute('x2', c[0].toFixed(2));
    map.dot.setAttribute('cx', c[0].toFixed(2));
    map.dot.setAttribute('cy', c[1].toFixed(2));
    // At the nearest servo sample: is the low robot's traveled length inside the region?
    const iv = map.byK.get(Math.round(t / dt)) || [];
    const inside = iv.some((x) => s >= x[0] && s <= x[1]);
    $('status').textContent = inside ? robots[currentPair().low].name + ' is in the collision region' : '';
  }
  $('time').textContent = 't = ' + fix(t, 2) + ' s';
  if (String($('slider').value) !== String(t)) $('slider').value = t;
  $('state').textContent = JSON.stringify({ t: t, pair: state.pair, result: state.result, positions: positions() });
}
function setTime(t) {
  state.t = Math.min(Math.max(0, Number(t) || 0), tMax);
  render();
}
function selectResult(id) {
  current = results.find((r) => r.id === id) || results[0];
  state.result = current.id;
  $('result').value = current.id;
  for (const row of $('robot-table').querySelectorAll('tr.result')) row.classList.toggle('selected', row.dataset.result === current.id);
  styleResult();
  render();
}
function selectPair(i) {
  state.pair = Math.min(Math.max(0, i | 0), Math.max(0, data.pairs.length - 1));
  const p = currentPair();
  results = resultsOf(p);
  tMax = 0;
  for (const r of robots) tMax = Math.max(tMax, r.trajectory[r.trajectory.length - 1][0]);
  if (p) for (const res of results) if (res.kind !== 'original' && res.kind !== 'translation') tMax = Math.max(tMax, res.arrival);
  $('slider').max = tMax;
  const sel = $('result');
  clear(sel);
  for (const r of results) { const o = document.createElement('option'); o.value = r.id; o.textContent = r.label; sel.appendChild(o); }
  $('pair').value = String(state.pair);
  buildWorkspace();
  buildMap();
  buildTable();
  const keep = results.find((r) => r.id === state.result) ? state.result : 'original';
  state.t = Math.min(state.t, tMax);
  selectResult(keep);
}
function play(on) {
  state.playing = on;
  $('play').textContent = on ? '\u275A\u275A Pause' : '\u25B6 Play';
  if (on) {
    if (state.t >= tMax) state.t = 0;
    state.last = null;
    requestAnimationFrame(tick);
  }
}
function tick(now) {
  if (!state.playing) return;
  if (state.last !== null) {
    const t = state.t + (now - state.last) / 1000 * state.speed;
    setTime(t);
    if (t >= tMax) { play(false); return; }
  }
  state.last = now;
  requestAnimationFrame(tick);
}
// "#t=3.5&result=delay&pair=0"; "probe=3.5@original;3.505@delay" records positions at those
// states into #probe-results (for tests), then restores t and result.
function applyHash() {
  const params = new URLSearchParams(location.hash.replace(/^#/, ''));
  if (params.has('pair')) selectPair(parseInt(params.get('pair'), 10));
  if (params.has('probe')) {
    const before = { t: state.t, result: state.result };
    const records = [];
    for (const item of params.get('probe').split(';')) {
      if (!item) continue;
      const [t, id] = item.split('@');
      const sel = $('result');
      sel.value = id || 'original';
      sel.dispatchEvent(new Event('change'));
      const slider = $('slider');
      slider.value = t;
      slider.dispatchEvent(new Event('input'));
      records.push({ t: state.t, result: state.result, positions: positions() });
    }
    $('probe-results').textContent = JSON.stringify(records);
    selectResult(before.result);
    setTime(before.t);
  }
  if (params.has('result')) selectResult(params.get('result'));
  if (params.has('t')) setTime(parseFloat(params.get('t')));
}

// --- wiring -----------------------------------------------------------------------------------
const pairSel = $('pair');
data.pairs.forEach((p, i) => {
  const o = document.createElement('option');
  o.value = String(i);
  o.textContent = robots[p.high].name + ' (high) / ' + robots[p.low].name + ' (low)' + (p.collides ? ': collides' : '');
  pairSel.appendChild(o);
});
pairSel.disabled = data.pairs.length < 2;
pairSel.addEventListener('change', () => selectPair(parseInt(pairSel.value, 10)));
$('result').addEventListener('change', () => selectResult($('result').value));
$('slider').addEventListener('input', () => { play(false); setTime(parseFloat($('slider').value)); });
$('speed').addEventListener('change', () => { state.speed = parseFloat($('speed').value); });
$('play').addEventListener('click', () => play(!state.playing));
window.addEventListener('hashchange', applyHash);
const collide = data.pairs.filter((p) => p.collides).length;
$('summary').textContent = robots.length + ' robots, ' + data.pairs.length + ' pair' + (data.pairs.length === 1 ? '' : 's') +
  (data.pairs.length ? ' (' + collide + ' colliding)' : '') + ', servo period ' + dt + ' s. Report: ' + data.file;
selectPair(state.pair);
applyHash();
window.collmapView = { positions: positions, setTime: setTime, selectResult: selectResult, selectPair: selectPair,
  state: () => ({ t: state.t, pair: state.pair, result: state.result }) };
document.body.setAttribute('data-ready', 'true');
})();
