// The FLISP monitor page: polls GET /api/state (5 Hz) and /api/cloud (1 Hz)
// and draws them on canvases; the login and the operator commands are POSTs
// to /api/login and /api/command (docs/components/monitor_web.md).
'use strict';

// Drawing colours; the browser test looks for them in a screenshot.
const COLOURS = {
  ugv: '#ffdc00', ugvPath: '#00c8ff', ugvTrajectory: '#2f6fb0', uav: '#ff3c3c', uavPath: '#ff00c8',
  uavTrajectory: '#8a2f6a', cloud: '#7a8590', track: { TRACKING: '#3cff78', COASTING: '#ffb000', LOST: '#ff2020',
  SEARCHING: '#909090' }, gimbal: '#ffffff', grid: '#1f262d',
  detection: { obstacle: '#ff8c00', person: '#b4ff00', gate: '#9b5cff' },
};

let state = null;
let cloud = [];
let stateInFlight = false;
let cloudInFlight = false;
let orbit = { azimuth: -0.8, elevation: 0.6, distance: 30 };
const $ = (id) => document.getElementById(id);

// The top-down view's world-to-pixel mapping, fitted to what is drawn; kept
// on window for the browser test, which checks pixels where things must be.
window.flispTopDown = { scale: 10, cx: 0, cy: 0, toPixel(x, y) {
  const c = $('topdown');
  return [c.width / 2 + (x - this.cx) * this.scale, c.height / 2 - (y - this.cy) * this.scale];
} };

async function poll() {
  // window.flispPaused (set by the browser test) holds the drawing still for a screenshot.
  if (stateInFlight || window.flispPaused) return;  // a slow answer is never piled up behind
  stateInFlight = true;
  try {
    const r = await fetch('/api/state', { cache: 'no-store' });
    state = await r.json();
    $('status').textContent = 'live: state at ' + new Date().toLocaleTimeString();
    window.flispStateCount = (window.flispStateCount || 0) + 1;
    render();
  } catch (e) {
    $('status').textContent = 'monitor unreachable: ' + e;
  } finally {
    stateInFlight = false;
  }
}

async function pollCloud() {
  if (cloudInFlight) return;
  cloudInFlight = true;
  try {
    const r = await fetch('/api/cloud', { cache: 'no-store' });
    cloud = (await r.json()).points;
  } catch (e) { /* the state poll reports the monitor unreachable */ } finally { cloudInFlight = false; }
}

// A detection's box footprint (its four corners, world x-y) and its 3D corners.
function detectionCorners(d) {
  const c = Math.cos(d.yaw), s = Math.sin(d.yaw), hl = d.length / 2, hw = d.width / 2;
  return [[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]].map(([a, b]) => [d.x + c * a - s * b, d.y + s * a + c * b]);
}

function vehiclePoints(v) {
  const pts = v.path.map((p) => [p[0], p[1]]).concat(v.trajectory);
  if (v.pose) pts.push([v.pose.x, v.pose.y]);
  return pts;
}

function fitTopDown(c) {
  let pts = vehiclePoints(state.ugv).concat(vehiclePoints(state.uav));
  for (let i = 0; i < cloud.length; i += 30) pts.push([cloud[i], cloud[i + 1]]);
  for (const d of state.detections || []) pts.push([d.x, d.y]);
  if (pts.length === 0) pts = [[0, 0]];
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const minX = Math.min(...xs), maxX = Math.max(...xs), minY = Math.min(...ys), maxY = Math.max(...ys);
  const t = window.flispTopDown;
  t.cx = (minX + maxX) / 2;
  t.cy = (minY + maxY) / 2;
  t.scale = Math.min((c.width - 60) / Math.max(maxX - minX, 10), (c.height - 60) / Math.max(maxY - minY, 10));
}

function polyline(ctx, pts, toPixel, colour, width) {
  if (pts.length < 2) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.beginPath();
  pts.forEach((p, i) => { const [u, v] = toPixel(p); if (i) ctx.lineTo(u, v); else ctx.moveTo(u, v); });
  ctx.stroke();
}

// A vehicle: a filled triangle pointing along its heading (yaw in pixel space: y up).
function vehicleMarker(ctx, u, v, yaw, colour, size) {
  ctx.fillStyle = colour;
  ctx.beginPath();
  ctx.moveTo(u + Math.cos(yaw) * size, v - Math.sin(yaw) * size);
  ctx.lineTo(u + Math.cos(yaw + 2.5) * size, v - Math.sin(yaw + 2.5) * size);
  ctx.lineTo(u + Math.cos(yaw - 2.5) * size, v - Math.sin(yaw - 2.5) * size);
  ctx.closePath();
  ctx.fill();
}

function drawTopDown() {
  const c = $('topdown'), ctx = c.getContext('2d'), t = window.flispTopDown;
  fitTopDown(c);
  ctx.clearRect(0, 0, c.width, c.height);
  const px = (p) => t.toPixel(p[0], p[1]);
  ctx.fillStyle = COLOURS.cloud;
  for (let i = 0; i < cloud.length; i += 3) { const [u, v] = t.toPixel(cloud[i], cloud[i + 1]); ctx.fillRect(u, v, 1.5, 1.5); }
  const drawn = { ugvPath: state.ugv.path.map(px), uavPath: state.uav.path.map(px), detections: [] };
  for (const d of state.detections || []) {  // filled footprints under the paths, outlined so a thin one still shows
    const corners = detectionCorners(d).map(px), colour = COLOURS.detection[d.kind] || COLOURS.detection.obstacle;
    ctx.fillStyle = colour;
    ctx.strokeStyle = colour;
    ctx.lineWidth = 3;
    ctx.beginPath();
    corners.forEach(([u, v], i) => (i ? ctx.lineTo(u, v) : ctx.moveTo(u, v)));
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    const [u, v] = px([d.x, d.y]);
    ctx.fillText(d.kind, u + 8, v - 8);
    drawn.detections.push({ kind: d.kind, centre: [u, v] });
  }
  // The UAV flies over the UGV's path: its path and marker go under the UGV's,
  // wider, so that both show where they coincide.
  polyline(ctx, state.uav.trajectory, px, COLOURS.uavTrajectory, 2);
  polyline(ctx, state.ugv.trajectory, px, COLOURS.ugvTrajectory, 2);
  polyline(ctx, state.uav.path, px, COLOURS.uavPath, 8);
  polyline(ctx, state.ugv.path, px, COLOURS.ugvPath, 3);
  const ugv = state.ugv.pose;
  if (ugv && state.gimbal) {  // the gimbal's direction: pan is relative to the UGV's heading
    const [u, v] = t.toPixel(ugv.x, ugv.y), a = ugv.yaw + state.gimbal.pan;
    polyline(ctx, [[u, v], [u + Math.cos(a) * 60, v - Math.sin(a) * 60]], (p) => p, COLOURS.gimbal, 1.5);
  }
  if (ugv && state.track) {  // the tracked UAV, in the UGV's body frame
    const tr = state.track, c0 = Math.cos(ugv.yaw), s0 = Math.sin(ugv.yaw);
    const [u, v] = t.toPixel(ugv.x + c0 * tr.x - s0 * tr.y, ugv.y + s0 * tr.x + c0 * tr.y);
    ctx.strokeStyle = COLOURS.track[tr.state] || '#909090';
    ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(u, v, 12, 0, 2 * Math.PI); ctx.stroke();
  }
  for (const [name, v, colour, size] of [['uav', state.uav, COLOURS.uav, 18], ['ugv', state.ugv, COLOURS.ugv, 10]]) {
    if (!v.pose) continue;
    const [u, w] = t.toPixel(v.pose.x, v.pose.y);
    vehicleMarker(ctx, u, w, v.pose.yaw, colour, size);
    drawn[name] = [u, w];
  }
  window.flispDrawn = drawn;  // where things went, for the browser test's pixel checks
  ctx.fillStyle = '#9aa7b4';
  ctx.fillText('10 m', 12, c.height - 12);
  ctx.fillRect(12, c.height - 8, 10 * t.scale, 2);
}

// The 3D view: a perspective projection of the cloud, paths and vehicles,
// from a camera orbiting the UGV (drag to turn, wheel to zoom).
function drawView3d() {
  const c = $('view3d'), ctx = c.getContext('2d');
  ctx.clearRect(0, 0, c.width, c.height);
  const centre = state.ugv.pose || state.uav.pose || { x: 0, y: 0, z: 0 };
  const { azimuth, elevation, distance } = orbit;
  const eye = [centre.x + distance * Math.cos(elevation) * Math.cos(azimuth),
               centre.y + distance * Math.cos(elevation) * Math.sin(azimuth), centre.z + distance * Math.sin(elevation)];
  const f = [centre.x - eye[0], centre.y - eye[1], centre.z - eye[2]];
  const norm = (a) => { const n = Math.hypot(...a); return a.map((x) => x / n); };
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const fw = norm(f), right = norm(cross(fw, [0, 0, 1])), up = cross(right, fw);
  const focal = c.height;
  const project = (x, y, z) => {
    const d = [x - eye[0], y - eye[1], z - eye[2]];
    const depth = d[0] * fw[0] + d[1] * fw[1] + d[2] * fw[2];
    if (depth < 0.5) return null;
    return [c.width / 2 + focal * (d[0] * right[0] + d[1] * right[1] + d[2] * right[2]) / depth,
            c.height / 2 - focal * (d[0] * up[0] + d[1] * up[1] + d[2] * up[2]) / depth];
  };
  for (let i = 0; i < cloud.length; i += 3) {
    const p = project(cloud[i], cloud[i + 1], cloud[i + 2]);
    if (!p) continue;
    const h = Math.max(0, Math.min(1, (cloud[i + 2] - centre.z + 1) / 4));  // colour by height
    ctx.fillStyle = `hsl(${220 - 180 * h}, 70%, 55%)`;
    ctx.fillRect(p[0], p[1], 1.5, 1.5);
  }
  const line3 = (pts, colour, width) => {
    ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.beginPath();
    let open = false;
    for (const q of pts) {
      const p = project(q[0], q[1], q[2] === undefined ? centre.z : q[2]);
      if (!p) { open = false; continue; }
      if (open) ctx.lineTo(p[0], p[1]); else ctx.moveTo(p[0], p[1]);
      open = true;
    }
    ctx.stroke();
  };
  line3(state.ugv.path, COLOURS.ugvPath, 3);
  line3(state.uav.path, COLOURS.uavPath, 3);
  for (const d of state.detections || []) {  // wireframe boxes: bottom, top and the uprights
    const colour = COLOURS.detection[d.kind] || COLOURS.detection.obstacle, corners = detectionCorners(d);
    const z0 = d.z - d.height / 2, z1 = d.z + d.height / 2;
    const ring = (z) => corners.concat([corners[0]]).map(([x, y]) => [x, y, z]);
    line3(ring(z0), colour, 2);
    line3(ring(z1), colour, 2);
    for (const [x, y] of corners) line3([[x, y, z0], [x, y, z1]], colour, 2);
  }
  for (const [v, colour] of [[state.ugv, COLOURS.ugv], [state.uav, COLOURS.uav]]) {
    if (!v.pose) continue;
    const p = project(v.pose.x, v.pose.y, v.pose.z);
    if (p) { ctx.fillStyle = colour; ctx.fillRect(p[0] - 5, p[1] - 5, 10, 10); }
  }
}

// The cross-section at the UGV: cloud points within 0.5 m of the plane
// through the UGV across its heading, lateral offset (left positive) against
// height above the UGV.
function drawSection() {
  const c = $('section'), ctx = c.getContext('2d');
  ctx.clearRect(0, 0, c.width, c.height);
  const ugv = state.ugv.pose;
  if (!ugv) return;
  const h = [Math.cos(ugv.yaw), Math.sin(ugv.yaw)], scale = 20;
  const u0 = c.width / 2, v0 = c.height * 0.7;
  ctx.strokeStyle = COLOURS.grid;
  ctx.strokeRect(u0 - 5 * scale, v0 - 5 * scale, 10 * scale, 5 * scale + 40);
  ctx.fillStyle = COLOURS.cloud;
  for (let i = 0; i < cloud.length; i += 3) {
    const dx = cloud[i] - ugv.x, dy = cloud[i + 1] - ugv.y;
    if (Math.abs(dx * h[0] + dy * h[1]) > 0.5) continue;
    const lateral = -dx * h[1] + dy * h[0];
    ctx.fillRect(u0 - lateral * scale, v0 - (cloud[i + 2] - ugv.z) * scale, 2, 2);
  }
  vehicleMarker(ctx, u0, v0, Math.PI / 2, COLOURS.ugv, 8);
}

function drawLatency() {
  const c = $('latency'), ctx = c.getContext('2d');
  ctx.clearRect(0, 0, c.width, c.height);
  const p = state.planner;
  if (!p || p.history_ms.length < 2) return;
  const top = Math.max(...p.history_ms, 1);
  ctx.strokeStyle = '#3fa7ff'; ctx.lineWidth = 1.5; ctx.beginPath();
  p.history_ms.forEach((ms, i) => {
    const u = i * c.width / (p.history_ms.length - 1), v = c.height - 4 - ms / top * (c.height - 16);
    if (i) ctx.lineTo(u, v); else ctx.moveTo(u, v);
  });
  ctx.stroke();
  ctx.fillStyle = '#9aa7b4';
  ctx.fillText(top.toFixed(1) + ' ms', 4, 10);
}

function text(el, value) { if (el.textContent !== value) el.textContent = value; }

function renderPanels() {
  const p = state.planner;
  text($('planner'), p ? `${p.planner}: ${p.state}${p.reason ? ' (' + p.reason + ')' : ''} — latency median ` +
       `${p.latency_ms.median.toFixed(1)} ms, p99 ${p.latency_ms.p99.toFixed(1)} ms` : 'no planner status yet');
  const parts = [];
  if (state.track) parts.push(`track ${state.track.state} (${state.track.time_since_measurement_s.toFixed(1)} s since a fix)`);
  if (state.gimbal) parts.push(`gimbal pan ${(state.gimbal.pan * 180 / Math.PI).toFixed(0)}°, tilt ${(state.gimbal.tilt * 180 / Math.PI).toFixed(0)}°`);
  if (state.uav_hold) parts.push(state.uav_hold.hold ? 'UAV holding' : 'UAV flying');
  for (const d of state.detections || []) parts.push(`${d.source} ${d.kind}: ${d.label}`);
  text($('vehicle-state'), parts.join(' · '));
  const links = $('links');
  links.replaceChildren(...state.links.map((l) => {
    const s = document.createElement('span');
    s.className = l.up ? 'up' : 'down';
    s.textContent = `${l.host} ${l.up ? 'up' : 'lost'}`;
    return s;
  }));
  if (state.progress) {
    const pct = Math.max(0, Math.min(100, state.progress.fraction * 100));
    text($('progress-text'), `mission ${pct.toFixed(0)} % (${state.progress.station.toFixed(1)} of ${state.progress.length.toFixed(0)} m)`);
    $('progress-fill').style.width = pct + '%';
  }
  $('alarms').replaceChildren(...state.alarms.map((a) => {
    const d = document.createElement('div');
    d.className = 'alarm alarm-' + a.kind;
    d.textContent = a.text;
    return d;
  }));
  $('health').tBodies[0].replaceChildren(...state.components.map((comp) => {
    const tr = document.createElement('tr');
    const rates = Object.entries(comp.rates).map(([k, v]) => `${k} ${v.toFixed(1)}`).join(', ');
    for (const cell of [comp.name + ' (' + comp.type + ')', comp.state, comp.alive ? 'yes' : 'NO (' + comp.age_s.toFixed(0) + ' s)',
      (comp.cpu * 100).toFixed(0) + ' %', comp.handler_p99_ms.toFixed(2) + ' ms', rates]) {
      const td = document.createElement('td');
      td.textContent = cell;
      tr.appendChild(td);
    }
    return tr;
  }));
}

function render() {
  drawTopDown();
  drawView3d();
  drawSection();
  drawLatency();
  renderPanels();
}

async function post(path, body) {
  const r = await fetch(path, { method: 'POST', headers: { 'Content-Type': 'application/json' },
                                 body: JSON.stringify(body), credentials: 'same-origin' });
  let json = {};
  try { json = await r.json(); } catch (e) { /* an empty body */ }
  return { status: r.status, json };
}

function showSession(user) {
  $('login-form').hidden = !!user;
  $('commands').hidden = !user;
  text($('session-user'), user ? 'operator ' + user : '');
}

$('login-form').addEventListener('submit', async (event) => {
  event.preventDefault();
  const r = await post('/api/login', { user: $('login-user').value, password: $('login-password').value });
  $('login-password').value = '';
  text($('command-result'), r.status === 200 ? 'logged in' : 'login refused: ' + (r.json.error || r.status));
  if (r.status === 200) showSession(r.json.user);
});

$('logout-button').addEventListener('click', async () => {
  await post('/api/logout', {});
  showSession(null);
  text($('command-result'), 'logged out');
});

for (const button of document.querySelectorAll('#commands button[data-action]')) {
  button.addEventListener('click', async () => {
    const action = button.dataset.action;
    const r = await post('/api/command', { action, reason: 'operator ' + action + ' from the page' });
    if (r.status === 401) showSession(null);  // the session expired
    text($('command-result'), r.status === 200 ? 'sent: ' + action : `${action} refused: ${r.json.error || r.status}`);
  });
}

const view3d = $('view3d');
view3d.addEventListener('mousemove', (e) => {
  if (!(e.buttons & 1)) return;
  orbit.azimuth -= e.movementX * 0.01;
  orbit.elevation = Math.max(0.05, Math.min(1.5, orbit.elevation + e.movementY * 0.01));
});
view3d.addEventListener('wheel', (e) => {
  e.preventDefault();
  orbit.distance = Math.max(3, Math.min(300, orbit.distance * (e.deltaY > 0 ? 1.1 : 0.9)));
});

fetch('/api/session').then(async (r) => showSession(r.status === 200 ? (await r.json()).user : null));
setInterval(poll, 200);
setInterval(pollCloud, 1000);
poll();
pollCloud();
