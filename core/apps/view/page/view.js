/* view.js - the nutate viewer's drawing (docs/viewer.md).
 *
 * Frames.  The trajectory's quaternion q (q4 scalar) gives T, the
 * geocentric-inertial-to-body matrix (body = T frame), as nutate's
 * rotation.h.  The scene is drawn in the local east-north-up axes at the
 * body: their inertial directions come from the geodetic latitude and the
 * inertial longitude atan2(Py, Px).  The camera is orthographic, at
 * azimuth az (from north toward east) and elevation el, looking at the
 * body; screen right is up x c and screen up c x right, c the unit vector
 * toward the camera.
 *
 * Between two rows the attitude is the torque-free motion of the
 * axisymmetric body (Ixx and It = (Iyy + Izz) / 2 of summary.ini) from
 * each row, blended: C(tau) = R(h, |H| tau / It) C_k R(x, w1 (1 - Ixx/It)
 * tau), exact where the air is thin, so the spin shows even with rows far
 * apart. */
'use strict';

const RUNS = window.NUTATE_RUNS;
const COLORS = ['#1f5fbf', '#c0392b'];
const NOSE_COLORS = ['#ff00ff', '#00b8e6'];
const NOW_COLOR = '#ff8000';
const DEG = 180 / Math.PI;

/* ---- vectors and matrices (arrays of 3, rows of arrays) ---- */
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0]];
const norm = a => Math.sqrt(dot(a, a));
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const unit = a => scale(a, 1 / norm(a));
const transpose = m => [0, 1, 2].map(i => [m[0][i], m[1][i], m[2][i]]);
const matVec = (m, v) => [dot(m[0], v), dot(m[1], v), dot(m[2], v)];
const matMul = (a, b) => { const bt = transpose(b);
  return a.map(row => bt.map(col => dot(row, col))); };
/* The angle (rad) between unit vectors a and b. */
const angleBetween = (a, b) => Math.acos(Math.max(-1, Math.min(1, dot(a, b))));

/* T (frame to body) of quaternion q = (q1, q2, q3, q4), as rotation.h. */
function quatToMatrix(q) {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  const [a, b, c, d] = q.map(x => x / n);
  return [
    [a * a - b * b - c * c + d * d, 2 * (a * b + c * d), 2 * (a * c - b * d)],
    [2 * (a * b - c * d), -a * a + b * b - c * c + d * d, 2 * (b * c + a * d)],
    [2 * (a * c + b * d), 2 * (b * c - a * d), -a * a - b * b + c * c + d * d]];
}

/* The rotation by angle about unit axis u (Rodrigues), as a matrix that
 * turns vectors: v' = R v. */
function rotation(u, angle) {
  const c = Math.cos(angle), s = Math.sin(angle), k = 1 - c;
  const [x, y, z] = u;
  return [[c + x * x * k, x * y * k - z * s, x * z * k + y * s],
    [y * x * k + z * s, c + y * y * k, y * z * k - x * s],
    [z * x * k - y * s, z * y * k + x * s, c + z * z * k]];
}

/* The nearest rotation to m, column by column (Gram-Schmidt). */
function orthonormal(m) {
  const t = transpose(m);
  const x = unit(t[0]);
  const y = unit(add(t[1], scale(x, -dot(x, t[1]))));
  return transpose([x, y, cross(x, y)]);
}

/* ---- a run: its rows, and its state at any time ---- */
function prepareRun(data, index) {
  const c = data.columns;
  const n = c.time.length;
  const run = { data, index, n, t: c.time, color: COLORS[index],
    nose: NOSE_COLORS[index] };
  const [ixx, iyy, izz] = data.vehicle.inertia;
  run.ixx = ixx;
  run.it = (iyy + izz) / 2;
  run.C = [];  /* body-to-inertial matrix of each row */
  run.w = [];
  for (let i = 0; i < n; i++) {
    run.C.push(transpose(quatToMatrix([c.q1[i], c.q2[i], c.q3[i], c.q4[i]])));
    run.w.push([c.omega1[i], c.omega2[i], c.omega3[i]]);
  }
  return run;
}

/* The row k with t[k] <= t < t[k + 1] (clamped). */
function rowBefore(run, t) {
  let lo = 0, hi = run.n - 1;
  if (t <= run.t[0]) return 0;
  if (t >= run.t[hi]) return hi - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (run.t[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/* The attitude tau seconds from row k, as the torque-free axisymmetric
 * body moves: body-to-inertial matrix. */
function freeMotion(run, k, tau) {
  const C = run.C[k], w = run.w[k];
  const hb = [run.ixx * w[0], run.it * w[1], run.it * w[2]];
  const hi = matVec(C, hb);
  const h = norm(hi);
  if (!(h > 0)) return C;
  const about = rotation(scale(hi, 1 / h), h / run.it * tau);
  const roll = rotation([1, 0, 0], w[0] * (1 - run.ixx / run.it) * tau);
  return matMul(matMul(about, C), roll);
}

function attitudeAt(run, t) {
  const k = rowBefore(run, t);
  const t0 = run.t[k], t1 = run.t[k + 1];
  const s = Math.min(1, Math.max(0, (t - t0) / (t1 - t0)));
  if (s === 0) return run.C[k];
  if (s === 1) return run.C[k + 1];
  const a = freeMotion(run, k, t - t0), b = freeMotion(run, k + 1, t - t1);
  const m = a.map((row, i) => row.map((x, j) => (1 - s) * x + s * b[i][j]));
  return orthonormal(m);
}

function lerpColumn(run, name, t) {
  const k = rowBefore(run, t), col = run.data.columns[name];
  const s = Math.min(1, Math.max(0, (t - run.t[k]) / (run.t[k + 1] - run.t[k])));
  if (col[k] === null || col[k + 1] === null) return s < 0.5 ? col[k] : col[k + 1];
  return col[k] + s * (col[k + 1] - col[k]);
}

/* East, north, up in inertial axes at geodetic latitude lat and inertial
 * longitude lon (radians). */
function enuBasis(lat, lon) {
  const sl = Math.sin(lat), cl = Math.cos(lat), so = Math.sin(lon), co = Math.cos(lon);
  return [[-so, co, 0], [-sl * co, -sl * so, cl], [cl * co, cl * so, sl]];
}

/* Everything drawn of a run at time t, in the local east-north-up axes. */
function stateAt(run, t) {
  const v = name => lerpColumn(run, name, t);
  const lat = v('latitude') / DEG, lon = Math.atan2(v('Py'), v('Px'));
  const enu = enuBasis(lat, lon);
  const C = attitudeAt(run, t);
  const toEnu = a => matVec(enu, a);
  const Ct = transpose(C);  /* rows: the body axes in inertial axes */
  const axes = Ct.map(toEnu);
  const vel = [v('v_east'), v('v_north'), -v('v_down')];
  /* no direction at rest (a body dropped from standstill): null */
  return { t, axes, C, vel, velDir: norm(vel) > 0 ? unit(vel) : null,
    altitude: v('altitude'), downrange: v('downrange'), speed: v('speed'),
    latitude: v('latitude'), longitude: v('longitude'),
    alpha: v('angle_of_attack') };
}

/* ---- the page ---- */
const runs = RUNS.map(prepareRun);
const view = { t: runs[0].t[0], playing: false, speed: 0.1, az: 0, el: 20,
  tEnd: Math.max(...runs.map(r => r.t[r.n - 1])), tStart: runs[0].t[0] };
const stateEl = document.getElementById('view-state');
const canvases = {};

function defaultCamera() {
  const c = runs[0].data.columns;
  const heading = Math.atan2(c.v_east[0], c.v_north[0]) * DEG;
  view.az = heading + 90;  /* from the right of the flight */
  view.el = 20;
}

/* A canvas sized to its box (one canvas pixel per CSS pixel times the
 * device's ratio), and its 2-D context in CSS pixels. */
function context(id) {
  const cv = document.getElementById(id);
  const r = cv.getBoundingClientRect(), dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
  if (cv.width !== Math.round(w * dpr) || cv.height !== Math.round(h * dpr)) {
    cv.width = Math.round(w * dpr);
    cv.height = Math.round(h * dpr);
  }
  const ctx = cv.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  canvases[id] = { x: r.left + window.scrollX, y: r.top + window.scrollY, w, h };
  return { ctx, w, h };
}

/* ---- the 3-D body ---- */
function camera(w, h, radius) {
  const az = view.az / DEG, el = view.el / DEG;
  const c = [Math.cos(el) * Math.sin(az), Math.cos(el) * Math.cos(az), Math.sin(el)];
  const right = unit(cross([0, 0, 1], c));
  const up = cross(c, right);
  const s = 0.42 * Math.min(w, h) / radius;
  return { c, right, up, s, cx: w / 2, cy: h / 2,
    project: p => [w / 2 + s * dot(p, right), h / 2 - s * dot(p, up)] };
}

/* The cone about its centroid: the nose 3/4 of the length ahead, the
 * base 1/4 behind; a stripe on the +y side shows the roll. */
function drawBody(ctx, cam, st, run, faint) {
  const L = run.data.vehicle.length, R = run.data.vehicle.diameter / 2;
  const [x, y, z] = st.axes;
  const apex = scale(x, 0.75 * L), centre = scale(x, -0.25 * L);
  const N = 36, base = [];
  for (let j = 0; j < N; j++) {
    const a = 2 * Math.PI * (j + 0.5) / N;
    base.push(add(centre, add(scale(y, R * Math.cos(a)), scale(z, R * Math.sin(a)))));
  }
  const light = unit(add(add(cam.c, scale(cam.up, 0.8)), scale(cam.right, -0.5)));
  const face = (pts, normal, rgb) => {
    if (dot(normal, cam.c) <= 0) return;  /* convex: the far faces are hidden */
    const b = 0.35 + 0.65 * Math.max(0, dot(normal, light));
    ctx.fillStyle = `rgb(${rgb.map(v => Math.round(v * b)).join(',')})`;
    ctx.beginPath();
    pts.forEach((p, i) => { const q = cam.project(p); i ? ctx.lineTo(...q) : ctx.moveTo(...q); });
    ctx.closePath();
    ctx.fill();
    ctx.strokeStyle = ctx.fillStyle;
    ctx.lineWidth = 0.6;
    ctx.stroke();
  };
  ctx.globalAlpha = faint ? 0.45 : 1;
  const shell = run.index ? [150, 185, 235] : [215, 215, 205];
  const stripe = run.index ? [40, 90, 200] : [200, 30, 30];
  for (let j = 0; j < N; j++) {
    const a = 2 * Math.PI * (j + 1) / N;  /* between base[j] and base[j + 1] */
    const radial = add(scale(y, Math.cos(a)), scale(z, Math.sin(a)));
    const normal = unit(add(scale(radial, L), scale(x, R)));
    face([apex, base[j], base[(j + 1) % N]], normal, j < 3 || j >= N - 3 ? stripe : shell);
  }
  face(base, scale(x, -1), shell.map(v => v * 0.8));
  ctx.globalAlpha = 1;
  return apex;
}

function arrow(ctx, cam, from, to, color, label) {
  const a = cam.project(from), b = cam.project(to);
  const ang = Math.atan2(b[1] - a[1], b[0] - a[0]);
  ctx.strokeStyle = ctx.fillStyle = color;
  ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(...a); ctx.lineTo(...b); ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(...b);
  ctx.lineTo(b[0] - 10 * Math.cos(ang - 0.4), b[1] - 10 * Math.sin(ang - 0.4));
  ctx.lineTo(b[0] - 10 * Math.cos(ang + 0.4), b[1] - 10 * Math.sin(ang + 0.4));
  ctx.closePath(); ctx.fill();
  if (label) ctx.fillText(label, b[0] + 6, b[1] - 4);
}

/* The sphere around the body, the trace of the nose on it over the last
 * seconds, and where the velocity meets it. */
function drawSphere(ctx, cam, radius, t) {
  ctx.strokeStyle = '#bbb';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.arc(cam.cx, cam.cy, cam.s * radius, 0, 2 * Math.PI);
  ctx.stroke();
  const horizon = [];
  for (let j = 0; j <= 72; j++) {
    const a = 2 * Math.PI * j / 72;
    horizon.push([radius * Math.cos(a), radius * Math.sin(a), 0]);
  }
  ctx.setLineDash([3, 4]);
  ctx.beginPath();
  horizon.forEach((p, i) => { const q = cam.project(p); i ? ctx.lineTo(...q) : ctx.moveTo(...q); });
  ctx.stroke();
  ctx.setLineDash([]);
  for (const run of runs) {
    ctx.strokeStyle = run.color;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    traceTimes(run, t).forEach((s, i) => {
      const p = cam.project(scale(stateAt(run, s).axes[0], radius));
      i ? ctx.lineTo(...p) : ctx.moveTo(...p);
    });
    ctx.stroke();
  }
}

/* The times a trace of the nose is drawn at, from the start to t: 1500
 * at most, 0.01 s apart at least (a coning period is a second or more). */
function traceTimes(run, t) {
  const to = Math.min(t, run.t[run.n - 1]), from = run.t[0];
  const dt = Math.max(0.01, (to - from) / 1500), times = [];
  for (let s = from; s < to; s += dt) times.push(s);
  times.push(to);
  return times;
}

/* The angle of attack as an arc from the velocity to the body axis,
 * beyond the nose, labelled with the trajectory's value. */
function alphaArc(ctx, cam, st, radius) {
  const x = st.axes[0], v = st.velDir;
  if (!v) return;
  const angle = angleBetween(x, v);
  if (!(angle > 1e-4)) return;
  const n = unit(cross(v, x)), w = cross(n, v);  /* the plane of v and x */
  const r = radius, pts = [];  /* on the sphere: the trace meets it */
  for (let j = 0; j <= 24; j++) {
    const a = angle * j / 24;
    pts.push(cam.project(add(scale(v, r * Math.cos(a)), scale(w, r * Math.sin(a)))));
  }
  ctx.strokeStyle = ctx.fillStyle = '#b36b00';
  ctx.lineWidth = 2;
  ctx.beginPath();
  pts.forEach((p, i) => i ? ctx.lineTo(...p) : ctx.moveTo(...p));
  ctx.stroke();
  const a = st.alpha, end = pts[pts.length - 1];
  ctx.fillText(`α ${a === null ? '-' : a.toFixed(2) + '°'}`, end[0] - 60, end[1] + 4);
}

/* North, east and up, small, in a corner: which way the camera looks. */
function triad(ctx, cam, h) {
  const o = [34, h - 58];
  ctx.lineWidth = 1.5;
  ctx.font = '11px sans-serif';
  [['E', [1, 0, 0]], ['N', [0, 1, 0]], ['up', [0, 0, 1]]].forEach(([name, d]) => {
    const p = [o[0] + 22 * dot(d, cam.right), o[1] - 22 * dot(d, cam.up)];
    ctx.strokeStyle = ctx.fillStyle = '#666';
    ctx.beginPath(); ctx.moveTo(...o); ctx.lineTo(...p); ctx.stroke();
    ctx.fillText(name, p[0] + 2, p[1] - 2);
  });
}

function drawBodyPanel() {
  const { ctx, w, h } = context('body');
  const L = Math.max(...runs.map(r => r.data.vehicle.length));
  const radius = 0.8 * L;
  const cam = camera(w, h, radius);
  ctx.font = '12px sans-serif';
  drawSphere(ctx, cam, radius, view.t);
  const states = runs.map(r => stateAt(r, Math.min(view.t, r.t[r.n - 1])));
  const noses = states.map((st, i) => drawBody(ctx, cam, st, runs[i], i > 0));
  states.forEach((st, i) => st.velDir && arrow(ctx, cam, [0, 0, 0],
    scale(st.velDir, radius), i ? '#5cb85c' : '#1e8c1e', i ? '' : 'velocity'));
  alphaArc(ctx, cam, states[0], radius);
  const noseScreen = noses.map((p, i) => {
    const q = cam.project(p);
    ctx.fillStyle = runs[i].nose;
    ctx.beginPath(); ctx.arc(q[0], q[1], 5, 0, 2 * Math.PI); ctx.fill();
    return q;
  });
  triad(ctx, cam, h);
  ctx.fillStyle = '#222';
  ctx.fillText(`camera az ${view.az.toFixed(0)}°, el ${view.el.toFixed(0)}°`, w - 150, h - 10);
  return { cam, noseScreen, states, radius };
}

/* ---- 2-D plots ---- */
function niceStep(span, n) {
  const raw = span / n, p = Math.pow(10, Math.floor(Math.log10(raw)));
  return [1, 2, 5, 10].map(m => m * p).find(s => s >= raw);
}

function range(values, pad) {
  const known = values.filter(v => v !== null && isFinite(v));
  let lo = Math.min(...known), hi = Math.max(...known);
  if (!known.length) { lo = 0; hi = 1; }
  if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
  const d = (hi - lo) * pad;
  return [lo - d, hi + d];
}

/* Axes in box, with ticks; returns the mapping of data to pixels. */
function axes(ctx, w, h, xr, yr, xlabel, ylabel, equal) {
  const box = { x: 58, y: 8, w: w - 70, h: h - 42 };
  if (equal) {  /* one unit as long on both axes */
    const k = Math.min(box.w / (xr[1] - xr[0]), box.h / (yr[1] - yr[0]));
    const xm = (xr[0] + xr[1]) / 2, ym = (yr[0] + yr[1]) / 2;
    xr = [xm - box.w / k / 2, xm + box.w / k / 2];
    yr = [ym - box.h / k / 2, ym + box.h / k / 2];
  }
  const X = x => box.x + (x - xr[0]) / (xr[1] - xr[0]) * box.w;
  const Y = y => box.y + box.h - (y - yr[0]) / (yr[1] - yr[0]) * box.h;
  ctx.strokeStyle = '#999'; ctx.fillStyle = '#444'; ctx.lineWidth = 1;
  ctx.font = '11px sans-serif';
  ctx.strokeRect(box.x, box.y, box.w, box.h);
  const ticks = (r, n, f) => { const s = niceStep(r[1] - r[0], n);
    for (let v = Math.ceil(r[0] / s) * s; v <= r[1] + 1e-9 * s; v += s) f(v, s); };
  const fmt = (v, s) => (Math.abs(v) < s / 2 ? 0 : v).toFixed(Math.max(0, -Math.floor(Math.log10(s))));
  ctx.textAlign = 'center';
  ticks(xr, 6, (v, s) => { ctx.fillText(fmt(v, s), X(v), box.y + box.h + 13);
    ctx.beginPath(); ctx.moveTo(X(v), box.y + box.h); ctx.lineTo(X(v), box.y + box.h - 4); ctx.stroke(); });
  ctx.textAlign = 'right';
  ticks(yr, 5, (v, s) => { ctx.fillText(fmt(v, s), box.x - 4, Y(v) + 4);
    ctx.beginPath(); ctx.moveTo(box.x, Y(v)); ctx.lineTo(box.x + 4, Y(v)); ctx.stroke(); });
  ctx.textAlign = 'center';
  ctx.fillText(xlabel, box.x + box.w / 2, h - 6);
  ctx.save(); ctx.translate(12, box.y + box.h / 2); ctx.rotate(-Math.PI / 2);
  ctx.fillText(ylabel, 0, 0); ctx.restore();
  ctx.textAlign = 'left';
  return { X, Y, box, xr, yr, labels: [xlabel, ylabel] };
}

/* A polyline of the points (xs, ys), broken where a value is unknown. */
function curve(ctx, m, xs, ys, color) {
  ctx.strokeStyle = color; ctx.lineWidth = 1.5;
  ctx.beginPath();
  let pen = false;
  xs.forEach((x, i) => {
    const y = ys[i];
    if (!isFinite(x) || y === null || !isFinite(y)) { pen = false; return; }
    pen ? ctx.lineTo(m.X(x), m.Y(y)) : ctx.moveTo(m.X(x), m.Y(y));
    pen = true;
  });
  ctx.stroke();
}

function nowDot(ctx, x, y) {
  ctx.fillStyle = NOW_COLOR;
  ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI); ctx.fill();
}

function drawProfile(states) {
  const { ctx, w, h } = context('profile');
  const u = runs[0].data.length_unit;
  const all = k => runs.flatMap(r => r.data.columns[k]);
  const m = axes(ctx, w, h, range(all('downrange'), 0.02), range(all('altitude'), 0.04),
    `downrange (${u})`, `altitude (${u})`);
  runs.forEach(r => curve(ctx, m, r.data.columns.downrange, r.data.columns.altitude, r.color));
  ctx.fillStyle = '#444';
  const labels = [];  /* where a name is written: one over another is left out */
  for (const e of eventGroups()) {
    const x = m.X(e.downrange), y = m.Y(e.altitude);
    ctx.fillRect(x - 2, y - 2, 4, 4);
    if (labels.some(p => Math.abs(p[0] - x) < 60 && Math.abs(p[1] - y) < 12)) continue;
    labels.push([x, y]);
    const right = x + 6 + ctx.measureText(e.name).width > m.box.x + m.box.w;
    ctx.textAlign = right ? 'right' : 'left';
    ctx.fillText(e.name, right ? x - 6 : x + 6, y - 6);
    ctx.textAlign = 'left';
  }
  const st = states[0], p = [m.X(st.downrange), m.Y(st.altitude)];
  nowDot(ctx, ...p);
  return { box: m.box, xr: m.xr, yr: m.yr, now: p, labels: m.labels };
}

function drawTrack(states) {
  const { ctx, w, h } = context('track');
  const all = k => runs.flatMap(r => r.data.columns[k]);
  const lat = range(all('latitude'), 0.05), lon = range(all('longitude'), 0.05);
  const k = Math.cos((lat[0] + lat[1]) / 2 / DEG);  /* east-west deg shorten */
  const m = axes(ctx, w, h, [lon[0] * k, lon[1] * k], lat, 'longitude x cos(latitude) (deg)',
    'latitude (deg)', true);
  runs.forEach(r => curve(ctx, m, r.data.columns.longitude.map(x => x * k),
    r.data.columns.latitude, r.color));
  nowDot(ctx, m.X(states[0].longitude * k), m.Y(states[0].latitude));
  return { labels: m.labels };
}

/* The nose seen from behind the velocity: its offset from the velocity
 * in degrees, right and up as the body panel's camera has them. */
function noseOffset(st) {
  const v = st.velDir;
  if (!v) return [NaN, NaN];
  let up = add([0, 0, 1], scale(v, -v[2]));
  up = norm(up) > 1e-9 ? unit(up) : unit(cross(v, [1, 0, 0]));
  const right = cross(v, up);
  const x = st.axes[0], a = angleBetween(x, v);
  const d = [dot(x, right), dot(x, up)], n = Math.hypot(...d);
  return n > 0 ? [a * DEG * d[0] / n, a * DEG * d[1] / n] : [0, 0];
}

function drawNose() {
  const { ctx, w, h } = context('nose');
  if (!view.noseScale) {  /* fixed for the run, from its largest angle */
    const amax = Math.max(0.05, ...runs.flatMap(r => r.data.columns.angle_of_attack
      .filter(a => a !== null)));
    view.noseScale = amax * 1.15;
  }
  const lim = view.noseScale;
  const m = axes(ctx, w, h, [-lim, lim], [-lim, lim], 'right (deg)', 'up (deg)', true);
  ctx.textAlign = 'left';
  ctx.strokeStyle = '#ddd';
  const step = niceStep(lim, 3);
  for (let r = step; r <= lim * 1.5; r += step) {
    ctx.beginPath(); ctx.arc(m.X(0), m.Y(0), m.X(r) - m.X(0), 0, 2 * Math.PI); ctx.stroke();
  }
  ctx.fillStyle = '#1e8c1e';
  ctx.fillRect(m.X(0) - 3, m.Y(0) - 3, 6, 6);
  for (const run of runs) {
    const to = Math.min(view.t, run.t[run.n - 1]);
    ctx.strokeStyle = run.color; ctx.lineWidth = 1.2;
    ctx.beginPath();
    traceTimes(run, to).forEach((s, i) => {
      const o = noseOffset(stateAt(run, s));
      i ? ctx.lineTo(m.X(o[0]), m.Y(o[1])) : ctx.moveTo(m.X(o[0]), m.Y(o[1]));
    });
    ctx.stroke();
    const o = noseOffset(stateAt(run, to));
    ctx.fillStyle = run.nose;
    ctx.beginPath(); ctx.arc(m.X(o[0]), m.Y(o[1]), 4, 0, 2 * Math.PI); ctx.fill();
  }
  ctx.fillStyle = '#444';
  ctx.fillText('since the start; square: the velocity', m.box.x + 4, m.box.y + 12);
}

/* One run: its angle of attack against time.  Two: the angle between
 * their attitudes, where the formulations or steps part. */
function attitudeDifference(t) {
  const a = attitudeAt(runs[0], t), b = attitudeAt(runs[1], t);
  const tr = dot(a[0], b[0]) + dot(a[1], b[1]) + dot(a[2], b[2]);
  return Math.acos(Math.max(-1, Math.min(1, (tr - 1) / 2))) * DEG;
}

function drawDiff() {
  const { ctx, w, h } = context('diff');
  const r0 = runs[0];
  if (!view.diff) {  /* fixed for the page: on a grid finer than the rows */
    const tEnd = Math.min(...runs.map(r => r.t[r.n - 1]));
    const ts = traceTimes(r0, tEnd);
    view.diff = { ts, ys: runs.length === 1
      ? ts.map(t => { const st = stateAt(r0, t);
        return st.velDir ? angleBetween(st.axes[0], st.velDir) * DEG : NaN; })
      : ts.map(attitudeDifference) };
  }
  const { ts, ys } = view.diff;
  const alpha = r0.data.columns.angle_of_attack;
  const top = Math.max(1e-6, ...ys.filter(isFinite),
    ...(runs.length === 1 ? alpha.filter(a => a !== null) : []));
  view.diffTop = top;
  const m = axes(ctx, w, h, [r0.t[0], view.tEnd], [0, top * 1.05], 'time (s)',
    runs.length === 1 ? 'angle of attack (deg)' : 'attitude difference (deg)');
  curve(ctx, m, ts, ys, runs.length === 1 ? r0.color : '#555');
  if (runs.length === 1 && r0.n <= 300) {  /* the file's own, where rows are few */
    ctx.fillStyle = '#222';
    r0.t.forEach((t, i) => { if (alpha[i] !== null) ctx.fillRect(m.X(t) - 1.5, m.Y(alpha[i]) - 1.5, 3, 3); });
  }
  ctx.strokeStyle = NOW_COLOR;
  ctx.beginPath(); ctx.moveTo(m.X(view.t), m.box.y); ctx.lineTo(m.X(view.t), m.box.y + m.box.h);
  ctx.stroke();
}

/* The events, those at one time (a band edge on the turbulence
 * boundary) as one, their names joined. */
function eventGroups() {
  const groups = [];
  for (const e of runs[0].data.events) {
    const g = groups.find(x => Math.abs(x.time - e.time) < 1e-6);
    if (g) g.name += ', ' + e.name;
    else groups.push({ ...e });
  }
  return groups.sort((a, b) => a.time - b.time);
}

function drawMarks() {
  const { ctx, w, h } = context('marks');
  const slider = document.getElementById('slider');
  const pad = 8;  /* the thumb's half width: where the range starts */
  const X = t => pad + (t - view.tStart) / (view.tEnd - view.tStart) * (w - 2 * pad);
  ctx.font = '11px sans-serif';
  ctx.fillStyle = '#444'; ctx.strokeStyle = '#444';
  const ends = [-1e9, -1e9];  /* where each of the two label lines is taken */
  for (const e of eventGroups()) {
    const x = X(e.time), text = `${e.name} ${e.time.toFixed(2)} s`;
    const tw = ctx.measureText(text).width;
    const left = x + 3 + tw > w ? x - 3 - tw : x + 3;
    const line = left > ends[0] + 6 ? 0 : left > ends[1] + 6 ? 1 : -1;
    ctx.beginPath(); ctx.moveTo(x, 0); ctx.lineTo(x, line ? 20 : 8); ctx.stroke();
    if (line < 0) continue;  /* no room: the tick alone, the name in Now */
    ctx.fillText(text, left, 18 + 13 * line);
    ends[line] = left + tw;
  }
  ctx.textAlign = 'left';
  slider.min = view.tStart; slider.max = view.tEnd;
  slider.value = view.t;
}

function fmt(x, digits, u) { return x === null || x === undefined ? '-' :
  `${(Math.abs(x) < 0.5 * Math.pow(10, -digits) ? 0 : x).toFixed(digits)} ${u}`; }

function drawReadout(states) {
  const u = runs[0].data.length_unit, su = `${u}/s`;
  const rows = [['altitude', s => fmt(s.altitude, 1, u)], ['downrange', s => fmt(s.downrange, 1, u)],
    ['speed', s => fmt(s.speed, 1, su)], ['angle of attack', s => fmt(s.alpha, 3, 'deg')],
    ['latitude', s => fmt(s.latitude, 5, 'deg')], ['longitude', s => fmt(s.longitude, 5, 'deg')]];
  let html = '<table><tr><th></th>' + runs.map(r => `<th style="color:${r.color}">run ${r.index + 1}</th>`).join('') + '</tr>';
  for (const [name, f] of rows)
    html += `<tr><td>${name}</td>` + states.map(s => `<td>${f(s)}</td>`).join('') + '</tr>';
  html += '</table>';
  const next = eventGroups().find(e => e.time >= view.t - 1e-9);
  html += `<p>${next ? `next: ${escapeHtml(next.name)} at ${next.time.toFixed(3)} s` : ''}</p>`;
  html += '<p>Rows: ' + runs.map(r => `${r.n}`).join(', ') + '. Between rows the attitude is the torque-free motion from both neighbours.</p>';
  document.getElementById('readout').innerHTML = html;
}

function escapeHtml(s) { return s.replace(/[&<>"]/g, c => `&#${c.charCodeAt(0)};`); }

function draw() {
  const body = drawBodyPanel();
  drawNose();
  const profile = drawProfile(body.states);
  const track = drawTrack(body.states);
  drawDiff();
  drawMarks();
  drawReadout(body.states);
  document.getElementById('clock').textContent =
    `t = ${view.t.toFixed(3)} s of ${view.tEnd.toFixed(3)} s`;
  document.getElementById('play').textContent = view.playing ? 'pause' : 'play';
  stateEl.textContent = JSON.stringify({ t: view.t, camera: { az: view.az, el: view.el,
    scale: body.cam.s, cx: body.cam.cx, cy: body.cam.cy, radius: body.radius },
    panels: canvases, nose: body.noseScreen,
    attitude: body.states.map(s => s.C), profile, track, diff_top: view.diffTop,
    readout: document.getElementById('readout').textContent });
}

/* ---- time and input ---- */
let lastFrame = null;
function frame(now) {
  if (!view.playing) { lastFrame = null; return; }
  if (lastFrame !== null) view.t += (now - lastFrame) / 1000 * view.speed;
  lastFrame = now;
  if (view.t >= view.tEnd) { view.t = view.tEnd; view.playing = false; }
  draw();
  requestAnimationFrame(frame);
}

function setPlaying(on) {
  if (on && view.t >= view.tEnd) view.t = view.tStart;
  view.playing = on;
  draw();
  if (on) requestAnimationFrame(frame);
}

function fromHash() {
  for (const part of location.hash.replace(/^#/, '').split('&')) {
    const [k, v] = part.split('=');
    const x = parseFloat(v);
    if (k === 't' && isFinite(x)) view.t = Math.min(view.tEnd, Math.max(view.tStart, x));
    if (k === 'az' && isFinite(x)) view.az = x;
    if (k === 'el' && isFinite(x)) view.el = x;
    if (k === 'speed' && isFinite(x)) view.speed = x;
    if (k === 'play') view.playing = true;
  }
}

function legend() {
  document.getElementById('legend').innerHTML = runs.map(r =>
    `<span><span class="swatch" style="background:${r.color}"></span>run ${r.index + 1}: ` +
    `${escapeHtml(r.data.config || r.data.dir)}` +
    r.data.overrides.map(o => ` <code>-s ${escapeHtml(o)}</code>`).join('') +
    ` <small>(${escapeHtml(r.data.dir)}, ${escapeHtml(r.data.status)})</small></span>`).join('');
  if (runs.length > 1) document.getElementById('diff-caption').innerHTML =
    'Attitude difference of the runs <small>(deg, the angle of the rotation between them)</small>';
}

function start() {
  defaultCamera();
  fromHash();
  legend();
  document.getElementById('speed').value = String(view.speed);
  document.getElementById('play').onclick = () => setPlaying(!view.playing);
  document.getElementById('speed').onchange = e => { view.speed = parseFloat(e.target.value); };
  document.getElementById('slider').oninput = e => { view.t = parseFloat(e.target.value); draw(); };
  document.addEventListener('keydown', e => { if (e.key === ' ') { e.preventDefault(); setPlaying(!view.playing); } });
  const body = document.getElementById('body');
  let drag = null;
  body.onpointerdown = e => { drag = [e.clientX, e.clientY, view.az, view.el]; body.setPointerCapture(e.pointerId); };
  body.onpointermove = e => { if (!drag) return;
    view.az = drag[2] - (e.clientX - drag[0]) * 0.5;
    view.el = Math.max(-89, Math.min(89, drag[3] + (e.clientY - drag[1]) * 0.5));
    if (!view.playing) draw(); };
  body.onpointerup = () => { drag = null; };
  window.onresize = draw;
  setPlaying(view.playing);
}

start();
