// Browser test of the live monitor (issue 14): headless Debian chromium driven by
// playwright-core against a running `turf run --monitor`. Checks: the page loads, the camera
// image updates, pause stops the simulated clock (only steps move it, exactly), resume starts
// it, a training click changes the label image in the next frame; a bounded loop of bad requests
// gets 4xx JSON answers while the simulation keeps running. Prints measured figures; saves a
// screenshot. Usage: node monitor_test.mjs TURF_BINARY SCREENSHOT.png
import { spawn } from "node:child_process";
import { connect } from "node:net";
import { chromium } from "playwright-core";

const [turf, shot] = process.argv.slice(2);
const fail = (m) => { console.error("monitor_test: FAIL: " + m); process.exitCode = 1; throw new Error(m); };
const check = (c, m) => { if (!c) fail(m); };

const proc = spawn(turf, ["run", "--start", "center", "--seed", "1", "--planner", "potential_field_navfn",
  "--monitor", "127.0.0.1:0", "--monitor-paused", "--monitor-exit", "--monitor-speed", "1"], { stdio: ["ignore", "pipe", "pipe"] });
let stderr = "";
const url = await new Promise((resolve, reject) => {
  proc.stderr.on("data", (d) => { stderr += d; const m = /monitor at (http:\/\/127\.0\.0\.1:\d+\/)/.exec(stderr); if (m) resolve(m[1]); });
  proc.on("exit", (c) => reject(new Error("turf exited early " + c + ": " + stderr)));
  setTimeout(() => reject(new Error("no monitor URL in 20 s: " + stderr)), 20000);
});
// an oversized upload announced by its Content-Length: the server answers 413 before the body
// (a fetch() would fail writing the body into the closed connection, so use a socket)
const oversized = () => new Promise((resolve, reject) => {
  const u = new URL(url), sock = connect(+u.port, u.hostname);
  let data = "";
  sock.on("connect", () => sock.write(`POST /api/table?robot=0 HTTP/1.1\r\nHost: x\r\nContent-Length: ${600 * 1024}\r\n\r\n`));
  sock.on("data", (d) => {
    data += d;
    const head = data.indexOf("\r\n\r\n"), len = /Content-Length: (\d+)/i.exec(data);
    if (head < 0 || !len || data.length < head + 4 + +len[1]) return;
    sock.destroy();
    const status = +/^HTTP\/1\.1 (\d+)/.exec(data)[1], body = data.slice(head + 4, head + 4 + +len[1]);
    resolve({ status, json: async () => JSON.parse(body) });
  });
  sock.on("error", reject);
});
const state = async () => (await fetch(url + "api/state")).json();
const control = (body) => fetch(url + "api/control", { method: "POST", body: JSON.stringify(body) }).then((r) => r.json());

const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", headless: true, args: ["--no-sandbox"] });
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 820 } });
  const errors = []; page.on("pageerror", (e) => errors.push(e.message));
  const resp = await page.goto(url, { waitUntil: "load" });
  check(resp.status() === 200, "page status " + resp.status());
  await page.waitForFunction(() => window.monitorState && window.monitorState().updates >= 1, null, { timeout: 10000 });

  // paused from the start: the clock stands; resume starts it and frames arrive
  let s0 = await state();
  check(s0.playback.paused && s0.playback.ticks === 0, "not paused at start: " + JSON.stringify(s0.playback));
  await page.click("#resume");
  const w0 = Date.now(), f0 = await page.evaluate(() => window.monitorState().frames);
  await page.waitForFunction((f) => window.monitorState().frames >= f + 10, f0, { timeout: 10000 });
  const dt = (Date.now() - w0) / 1000, f1 = await page.evaluate(() => window.monitorState().frames);
  const s1 = await state();
  check(s1.playback.sim_time_s > 0, "resume did not start the clock");
  console.log(`monitor_test: camera updates in the page: ${f1 - f0} in ${dt.toFixed(2)} s wall = ` +
              `${((f1 - f0) / dt).toFixed(1)} per s at speed 1x (t=${s1.playback.sim_time_s.toFixed(2)} s)`);
  const px = await page.evaluate(() => Array.from(document.getElementById("camera").getContext("2d").getImageData(160, 200, 1, 1).data));
  check(px[3] === 255 && px[0] + px[1] + px[2] > 0, "camera image not drawn: " + px);

  // pause: the clock stops; a step of 10 ticks moves it by exactly 0.1 s and no further
  await page.click("#pause");
  await page.waitForFunction(() => window.monitorState().paused, null, { timeout: 5000 });
  const p1 = await state(), p2 = await state();
  check(p1.playback.ticks === p2.playback.ticks && p1.playback.sim_time_s === p2.playback.sim_time_s, "clock moved while paused");
  await control({ action: "step", ticks: 10 });
  let p3; for (let k = 0; k < 200; k++) { p3 = await state(); if (p3.playback.ticks === p1.playback.ticks + 10) break; await new Promise((r) => setImmediate(r)); }
  check(p3.playback.ticks === p1.playback.ticks + 10, `step: ticks ${p1.playback.ticks} -> ${p3.playback.ticks}`);
  check(Math.abs(p3.playback.sim_time_s - p1.playback.sim_time_s - 0.1) < 1e-6, "step moved the clock by " + (p3.playback.sim_time_s - p1.playback.sim_time_s));
  console.log(`monitor_test: paused at t=${p1.playback.sim_time_s.toFixed(2)} s; step 10 ticks -> t=${p3.playback.sim_time_s.toFixed(2)} s`);

  // training: obstacle-positive click on the field in front of the robot; next frame's labels
  const labelAt = () => page.evaluate(() => Array.from(document.getElementById("labels").getContext("2d").getImageData(160, 225, 1, 1).data));
  await page.waitForFunction((s) => window.monitorState().sample >= s, 0);
  const before = await labelAt(), sample0 = await page.evaluate(() => window.monitorState().sample);
  await page.selectOption("#cls", "obstacle");
  const box = await page.locator("#camera").boundingBox();
  await page.mouse.click(box.x + 160 * box.width / 320, box.y + 225 * box.height / 240);
  await page.waitForFunction(() => /px/.test(document.getElementById("trainmsg").textContent), null, { timeout: 5000 });
  await control({ action: "step", ticks: 4 });  // one camera frame comes every 3-4 ticks
  await page.waitForFunction((s) => window.monitorState().sample > s, sample0, { timeout: 5000 });
  // the label canvas is drawn when its PNG has decoded: wait for the obstacle colour (5 s at most)
  await page.waitForFunction(() => { const d = document.getElementById("labels").getContext("2d").getImageData(160, 225, 1, 1).data;
    return d[0] < 80 && d[1] < 80 && d[2] < 80; }, null, { timeout: 5000 }).catch(() => {});
  const after = await labelAt();
  console.log(`monitor_test: label pixel before ${before.slice(0, 3)} after training ${after.slice(0, 3)} (${await page.textContent("#trainmsg")})`);
  check(!(before[0] < 80 && before[1] < 80 && before[2] < 80) && after[0] < 80 && after[1] < 80 && after[2] < 80, "training click did not turn the clicked colour into obstacle labels");
  await page.screenshot({ path: shot });

  // bounded loop of bad requests: clear 4xx JSON errors, and the run keeps going
  await page.click("#undo");  // the table as it was: the robot walks on normally
  await page.waitForFunction(() => /undone/.test(document.getElementById("trainmsg").textContent), null, { timeout: 5000 });
  await control({ action: "speed", speed: 0.25 });  // slow, so the run outlasts the loop
  await control({ action: "resume" });
  const t0 = (await state()).playback.sim_time_s;
  const bad = [
    () => fetch(url + "api/stream?robot=9"),
    () => fetch(url + "api/control", { method: "POST", body: "{not json" }),
    () => fetch(url + "api/train", { method: "POST", body: JSON.stringify({ robot: 3, col: 1, row: 1, class: "green" }) }),
    () => fetch(url + "api/train", { method: "POST", body: JSON.stringify({ robot: 0, col: 9999, row: 1, class: "green" }) }),
    () => fetch(url + "api/train", { method: "POST", body: JSON.stringify({ robot: 0, col: 1, row: 1, class: "purple" }) }),
    () => fetch(url + "api/table?robot=0", { method: "POST", body: new Uint8Array(1000) }),
    () => oversized(),
    () => fetch(url + "api/table/save", { method: "POST", body: JSON.stringify({ robot: 0, name: "../x" }) }),
    () => fetch(url + "api/state", { method: "DELETE" }),
    () => fetch(url + "nothing-here"),
  ];
  const counts = {};
  for (let k = 0; k < 200; k++) {
    const r = await bad[k % bad.length]();
    const j = await r.json();
    check(r.status >= 400 && r.status < 500 && typeof j.error === "string", `request ${k % bad.length}: ${r.status} ${JSON.stringify(j)}`);
    counts[r.status] = (counts[r.status] || 0) + 1;
  }
  // a good table goes in whatever Content-Type the client sends (curl's default is a form type)
  const table = new Uint8Array(await (await fetch(url + "api/table?robot=0")).arrayBuffer());
  check(table.length === 262144, `table download has ${table.length} bytes`);
  for (const type of ["application/octet-stream", "application/x-www-form-urlencoded"]) {
    const r = await fetch(url + "api/table?robot=0", { method: "POST", headers: { "Content-Type": type }, body: table });
    check(r.status === 200, `a 262144-byte table sent as ${type} was refused: ${r.status} ${await r.text()}`);
  }
  const t1 = (await state()).playback.sim_time_s;
  console.log(`monitor_test: 200 bad requests answered ${JSON.stringify(counts)}; simulation ran on ${t0.toFixed(2)} -> ${t1.toFixed(2)} s`);
  check(t1 > t0, "the simulation stopped during the request loop");
  check(errors.length === 0, "page errors: " + errors.join("; "));

  // as fast as it goes with the page open: the run's own figures when it ends
  const g0 = await page.evaluate(() => window.monitorState().frames), w1 = Date.now(), st0 = (await state()).playback.sim_time_s;
  await control({ action: "speed", speed: 0 });
  await new Promise((r) => proc.exitCode !== null ? r() : proc.on("exit", r));
  const g1 = await page.evaluate(() => window.monitorState().frames), dw = (Date.now() - w1) / 1000;
  const rtf = /real-time factor ([0-9.]+)/.exec(stderr), sent = /monitor sent .*/.exec(stderr);
  console.log(`monitor_test: at full speed the page drew ${g1 - g0} camera updates in ${dw.toFixed(2)} s wall ` +
              `(${((g1 - g0) / dw).toFixed(1)} per s) while the run went on from t=${st0.toFixed(2)} s; run: ` +
              `${rtf ? "real-time factor " + rtf[1] + " over the whole run incl. pauses" : "?"}; ${sent ? sent[0] : ""}`);
  check(proc.exitCode === 0, "turf exit code " + proc.exitCode + ": " + stderr);
  console.log("monitor_test: OK");
} finally {
  await browser.close();
  proc.kill("SIGINT");
  await new Promise((r) => proc.exitCode !== null ? r() : proc.on("exit", r));
}
