// turf monitor page: plain JS, no packages. Reads /api/stream (server-sent events) for the
// chosen robot, draws camera, labels + contour + horizon, grid + points, the field, variables;
// sends pause/step/resume/speed and colour-table training to the JSON API.
"use strict";
const $ = (id) => document.getElementById(id);
const state = { robot: 0, updates: 0, frames: 0, sample: -1, simTime: 0, paused: false,
                labelVersion: 0, labelHash: 0, source: null, info: null };
window.monitorState = () => ({ ...state, source: undefined });

async function api(path, body) {
  const r = await fetch(path, body === undefined ? {} :
    { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  const j = await r.json().catch(() => ({}));
  if (!r.ok) throw new Error(j.error || r.status);
  return j;
}
function drawImage(canvas, b64, type, after) {
  const img = new Image();
  img.onload = () => { const c = canvas.getContext("2d"); c.drawImage(img, 0, 0, canvas.width, canvas.height); if (after) after(c); };
  img.src = "data:" + type + ";base64," + b64;
}
function hash(s) { let h = 0; for (let i = 0; i < s.length; i += 7) h = (h * 31 + s.charCodeAt(i)) | 0; return h; }

function drawLabels(im) {
  drawImage($("labels"), im.labels, "image/png", (c) => {
    const sx = $("labels").width / im.width, sy = $("labels").height / im.height;
    if (im.horizon && im.horizon[0] !== null) {
      c.strokeStyle = "#0ff"; c.beginPath();
      c.moveTo(0, im.horizon[0] * sy); c.lineTo($("labels").width, im.horizon[1] * sy); c.stroke();
    }
    if (im.contour) {
      const s = im.contour.scale; c.strokeStyle = "#f00"; c.lineWidth = 2; c.beginPath();
      im.contour.rows.forEach((r, i) => {
        const x = (i + 0.5) * s * sx, y = (r < 0 ? 0 : (r + 1) * s) * sy;
        i ? c.lineTo(x, y) : c.moveTo(x, y);
      });
      c.stroke();
    }
  });
}
function drawGrid(im) {
  const g = im.grid, cv = $("grid");
  if (!g) return;
  // raster cell (ix along x = forward, iy along y = left) drawn with x up and y to the left
  const raw = atob(g.data), k = Math.min(cv.width / g.rows, cv.height / g.columns);
  const img = new ImageData(g.rows, g.columns);
  for (let iy = 0; iy < g.rows; iy++) for (let ix = 0; ix < g.columns; ix++) {
    const v = 255 - raw.charCodeAt(iy * g.columns + ix), o = 4 * ((g.columns - 1 - ix) * g.rows + (g.rows - 1 - iy));
    img.data[o] = img.data[o + 1] = img.data[o + 2] = v; img.data[o + 3] = 255;
  }
  const tmp = document.createElement("canvas"); tmp.width = g.rows; tmp.height = g.columns;
  tmp.getContext("2d").putImageData(img, 0, 0);
  const c = cv.getContext("2d");
  c.fillStyle = "#000"; c.fillRect(0, 0, cv.width, cv.height);
  c.imageSmoothingEnabled = false; c.drawImage(tmp, 0, 0, g.rows * k, g.columns * k);
  const px = (x, y) => [(g.rows - (y - g.y0_m) / g.cell_m) * k, (g.columns - (x - g.x0_m) / g.cell_m) * k];
  c.fillStyle = "#f00";
  for (const [x, y] of im.points || []) { const [u, v] = px(x, y); c.fillRect(u - 1, v - 1, 3, 3); }
  const [u0, v0] = px(0, 0); c.fillStyle = "#0f0"; c.beginPath(); c.arc(u0, v0, 4, 0, 7); c.fill();
}
function drawField(f) {
  const cv = $("field"), c = cv.getContext("2d");
  const L = f.length_m || 9, W = f.width_m || 6, k = Math.min(cv.width / (L + 1), cv.height / (W + 1));
  const C = f.centre || [0, 0], P = (x, y) => [cv.width / 2 + (x - C[0]) * k, cv.height / 2 - (y - C[1]) * k];
  c.fillStyle = "#2a6"; c.fillRect(0, 0, cv.width, cv.height);
  c.strokeStyle = "#fff"; const [a, b] = P(C[0] - L / 2, C[1] + W / 2); c.strokeRect(a, b, L * k, W * k);
  for (const [x, y, r] of f.posts || []) { const [u, v] = P(x, y); c.fillStyle = "#222"; c.beginPath(); c.arc(u, v, Math.max(2, r * k), 0, 7); c.fill(); }
  if (f.ball) { const [u, v] = P(f.ball[0], f.ball[1]); c.fillStyle = "#f90"; c.beginPath(); c.arc(u, v, 4, 0, 7); c.fill(); }
  const line = (pts, colour, dash) => {
    if (!pts || pts.length < 2) return;
    c.strokeStyle = colour; c.setLineDash(dash || []); c.beginPath();
    pts.forEach(([x, y], i) => { const [u, v] = P(x, y); i ? c.lineTo(u, v) : c.moveTo(u, v); });
    c.stroke(); c.setLineDash([]);
  };
  f.robots.forEach((r, i) => {
    const mine = i === state.robot, col = r.agent ? (mine ? "#ff0" : "#0cf") : "#f0f";
    line(r.truth_trail, col); line(r.belief_trail, col, [3, 3]); if (mine) line(r.path, "#00f");
    const glyph = (p, fill) => {
      const [u, v] = P(p[0], p[1]); c.beginPath(); c.arc(u, v, 5, 0, 7);
      if (fill) { c.fillStyle = col; c.fill(); } else { c.strokeStyle = col; c.stroke(); }
      c.beginPath(); c.moveTo(u, v); c.lineTo(u + 9 * Math.cos(p[2]), v - 9 * Math.sin(p[2])); c.strokeStyle = col; c.stroke();
    };
    if (r.truth) glyph(r.truth, true);
    if (r.belief) glyph(r.belief, false);
  });
}
function drawVars(u) {
  const rows = [["sim time s", u.state.playback.sim_time_s.toFixed(2)],
                ["paused", u.state.playback.paused], ["speed", u.state.playback.speed || "max"],
                ["updates/s", u.state.monitor.updates_per_s.toFixed(1)]];
  const flat = (o, p) => { for (const [k, v] of Object.entries(o || {})) {
    if (["contour", "contour_state", "path", "obstacles", "timestamp"].includes(k)) continue;
    if (v && typeof v === "object") flat(v, p + k + "."); else rows.push([p + k, typeof v === "number" ? +v.toFixed(3) : v]); } };
  flat(u.vars, "");
  if (u.vars) rows.push(["path points", u.vars.path.length], ["obstacles", u.vars.obstacles.length]);
  if (u.train) rows.push(["table clicks", u.train.clicks], ["table version", u.train.version]);
  $("vars").innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td>${v}</td></tr>`).join("");
}
function onUpdate(u) {
  state.updates++;
  state.simTime = u.state.playback.sim_time_s;
  state.paused = u.state.playback.paused;
  if (u.images) {
    state.frames++; state.sample = u.sample; state.labelHash = hash(u.images.labels || "");
    drawImage($("camera"), u.images.camera, "image/jpeg");
    if (u.images.labels) drawLabels(u.images);
    drawGrid(u.images);
    state.width = u.images.width; state.height = u.images.height;
  }
  if (u.train) state.labelVersion = u.train.version;
  drawField(u.field);
  drawVars(u);
  $("status").textContent = `t=${state.simTime.toFixed(2)} s ${state.paused ? "paused" : "running"} frames=${state.frames}`;
}
function connect() {
  if (state.source) state.source.close();
  state.source = new EventSource("/api/stream?robot=" + state.robot);
  state.source.onmessage = (e) => onUpdate(JSON.parse(e.data));
  state.source.onerror = () => { $("status").textContent = "disconnected (retrying)"; };
  $("download").href = "/api/table?robot=" + state.robot;
  $("download").download = "robot" + state.robot + ".lut";
}
async function init() {
  const s = await api("/api/state");
  state.info = s;
  $("robot").innerHTML = s.robots.filter((r) => r.agent).map((r) => `<option value="${r.index}">${r.index}: ${r.name}</option>`).join("");
  $("robot").onchange = () => { state.robot = +$("robot").value; connect(); };
  const control = (body) => api("/api/control", body).catch((e) => ($("status").textContent = e.message));
  $("pause").onclick = () => control({ action: "pause" });
  $("resume").onclick = () => control({ action: "resume" });
  $("step").onclick = () => control({ action: "step", ticks: 10 });
  $("speed").onchange = () => control({ action: "speed", speed: +$("speed").value });
  $("threshold").oninput = () => ($("thv").textContent = $("threshold").value);
  $("camera").onclick = async (e) => {
    const r = $("camera").getBoundingClientRect();
    const col = Math.floor((e.clientX - r.left) / r.width * (state.width || 320));
    const row = Math.floor((e.clientY - r.top) / r.height * (state.height || 240));
    const positive = document.querySelector("input[name=sign]:checked").value === "+";
    try {
      const j = await api("/api/train", { robot: state.robot, col, row, threshold: +$("threshold").value,
                                          class: $("cls").value, positive });
      $("trainmsg").textContent = `${positive ? "+" : "-"}${$("cls").value} at (${col},${row}): ${j.region_pixels} px`;
    } catch (err) { $("trainmsg").textContent = "error: " + err.message; }
  };
  $("undo").onclick = async () => {
    try { const j = await api("/api/undo", { robot: state.robot }); $("trainmsg").textContent = j.undone ? "undone" : "nothing to undo"; }
    catch (err) { $("trainmsg").textContent = "error: " + err.message; }
  };
  $("upload").onchange = async () => {
    const f = $("upload").files[0]; if (!f) return;
    const r = await fetch("/api/table?robot=" + state.robot, { method: "POST", body: await f.arrayBuffer() });
    const j = await r.json(); $("trainmsg").textContent = r.ok ? "table loaded" : "error: " + j.error;
  };
  $("save").onclick = async () => {
    try { const j = await api("/api/table/save", { robot: state.robot, name: $("savename").value }); $("trainmsg").textContent = "saved " + j.saved; }
    catch (err) { $("trainmsg").textContent = "error: " + err.message; }
  };
  connect();
}
init();
