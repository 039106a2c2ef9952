// The monitor's page in headless Chromium against the simulated mission
// (mission_page_test.cc runs config/missions/tunnel.yaml on
// straight_one_person, with its monitor/web, and a second monitor/web in a
// process of its own, as a ground station):
//   node check_mission_page.mjs MISSION_URL GCS_URL NODE_DIR MISSION_PID GCS_PID SCREENSHOT
//  1. the mission's page draws the UGV and UAV paths, both vehicles and the
//     planner's detection of the person (screenshot pixels where the page drew them);
//  2. commands need the login; "pause mission" stops the UGV (its pose in
//     /api/state still over 2 s of simulated time), "resume mission" moves it on;
//  3. three pages on the ground station at once each get >= 10 updates in 3 s;
//  4. a fault: the mission's process frozen (SIGSTOP) raises the
//     component_silent alarm on the ground station's page; thawed, it goes;
//  5. the ground station's monitor killed (SIGKILL): the UGV planner keeps its
//     cycle rate (its health's status rate, before and after).
// Prints one JSON line per check; exits 1 with the reason at the first failure.
import { alongPolyline, check, clickCommand, colourNear, commandStatus, launch, logIn, openPages, packages, report,
         sleep, topDownShot, updatesDuring } from "./page_helpers.mjs";

const [missionUrl, gcsUrl, nodeDir, missionPidText, gcsPidText, screenshotPath] = process.argv.slice(2);
const missionPid = Number(missionPidText), gcsPid = Number(gcsPidText);
const { chromium, PNG } = packages(nodeDir);

const stateOf = async (url) => (await fetch(new URL("/api/state", url))).json();

// Polls the state until `done(state)`; fails after `timeoutMs` of wall time.
async function waitForState(url, what, timeoutMs, done) {
  const start = Date.now();
  for (;;) {
    const state = await stateOf(url);
    if (done(state)) return state;
    check(Date.now() - start < timeoutMs, `${what}: not within ${timeoutMs / 1000} s (time ${state.time})`);
    await sleep(250);
  }
}

// The UGV planner's cycle rate from its health (its status output) [Hz].
async function plannerRate(url) {
  const state = await stateOf(url);
  const planner = state.components.find((c) => c.type === "ugv/flisp_planner");
  check(planner, "no health of the UGV planner");
  return planner.rates["out:ugv/status"] || 0;
}
async function meanPlannerRate(url) {
  let sum = 0;
  for (let i = 0; i < 4; ++i) { sum += await plannerRate(url); await sleep(1000); }
  return sum / 4;
}

const browser = await launch(chromium);
let frozen = false;
try {
  // 1. The mission drawn: paths, vehicles and the person ahead as the UGV planner sees it.
  const [page] = await openPages(browser, missionUrl, 1);
  await page.waitForFunction(() => {
    const d = window.flispDrawn;
    return d && d.ugv && d.uav && d.ugvPath.length > 1 && d.uavPath.length > 1 && d.detections.length > 0;
  }, null, { timeout: 240000, polling: 500 });
  // The planner does not pass the person in every cycle: a drawing that has all of it.
  let shot = null;
  for (let attempt = 0; attempt < 20; ++attempt) {
    shot = await topDownShot(page, PNG, screenshotPath);
    const d = shot.drawn;
    if (d.ugv && d.uav && d.ugvPath.length > 1 && d.uavPath.length > 1 && d.detections.length > 0) break;
    await sleep(300);
  }
  const { png, drawn } = shot;
  check(drawn.detections.length > 0, "no drawing with the detection in 20 attempts");
  const detection = drawn.detections[0];
  const checks = {
    ugv: colourNear(png, drawn.ugv[0], drawn.ugv[1], "#ffdc00", 3),
    // The UAV's marker is drawn under the UGV's and larger: over the UGV, its edge shows.
    uav: colourNear(png, drawn.uav[0], drawn.uav[1], "#ff3c3c", 12),
    ugv_path: alongPolyline(png, drawn.ugvPath, [0.5, 0.7, 0.9], "#00c8ff"),
    uav_path: alongPolyline(png, drawn.uavPath, [0.5, 0.9], "#ff00c8", 4),
    detection: detection.kind === "obstacle" && colourNear(png, detection.centre[0], detection.centre[1], "#ff8c00", 6),
    background: !colourNear(png, 8, 8, "#ffdc00", 6) && !colourNear(png, 8, 8, "#ff8c00", 6),
  };
  const seen = await stateOf(missionUrl);
  report({ screenshot: screenshotPath, time_s: seen.time, ugv: seen.ugv.pose, detections: seen.detections, checks });
  for (const [name, ok] of Object.entries(checks)) check(ok, `screenshot: ${name} not drawn where expected`);

  // 2. Commands need the login; the pause stops the UGV, the resume moves it on.
  const refused = await commandStatus(page, "pause");
  report({ command_without_login: refused });
  check(refused === 401, "a command without login got " + refused);
  await logIn(page, "alice", process.env.MONITOR_PASSWORD);
  const atPause = await stateOf(missionUrl);
  await clickCommand(page, "pause");
  // Stopped: the pose still over 2 s of simulated time.
  let still = null;
  const stopped = await waitForState(missionUrl, "the UGV stops after the pause", 120000, (s) => {
    if (!still || Math.hypot(s.ugv.pose.x - still.ugv.pose.x, s.ugv.pose.y - still.ugv.pose.y) > 0.02) still = s;
    return s.time - still.time >= 2.0;
  });
  report({ paused_at: { time_s: atPause.time, x: atPause.ugv.pose.x }, stopped_at: { time_s: still.time, x: still.ugv.pose.x },
           braking_m: Math.hypot(still.ugv.pose.x - atPause.ugv.pose.x, still.ugv.pose.y - atPause.ugv.pose.y),
           still_until_s: stopped.time });
  await clickCommand(page, "resume_mission");
  const moved = await waitForState(missionUrl, "the UGV moves on after the resume", 120000,
    (s) => Math.hypot(s.ugv.pose.x - still.ugv.pose.x, s.ugv.pose.y - still.ugv.pose.y) > 0.5);
  report({ resumed: { time_s: moved.time, x: moved.ugv.pose.x } });

  // 3. Three browsers on the ground station's monitor at once.
  const gcsPages = await openPages(browser, gcsUrl, 3);
  for (const p of gcsPages) {
    await p.waitForFunction(() => window.flispStateCount > 0 && window.flispDrawn && window.flispDrawn.ugv, null,
                            { timeout: 30000 });
  }
  const updates = await updatesDuring(gcsPages, 3000);
  report({ gcs_updates_in_3s: updates });
  check(updates.every((n) => n >= 10), "a ground-station page got fewer than 10 state updates in 3 s: " + updates);

  // 4. The fault: the vehicle side's process hangs; the ground station says so, and stops once it runs again.
  process.kill(missionPid, "SIGSTOP");
  frozen = true;
  await gcsPages[0].waitForSelector(".alarm-component_silent", { state: "visible", timeout: 20000 });
  const alarm = await gcsPages[0].textContent(".alarm-component_silent");
  report({ alarm });
  process.kill(missionPid, "SIGCONT");
  frozen = false;
  await gcsPages[0].waitForSelector(".alarm-component_silent", { state: "detached", timeout: 30000 });
  report({ alarm_cleared: true });

  // 5. The ground station's monitor dies; the vehicle side keeps its pace.
  await sleep(3000);  // the rates settle after the freeze
  const before = await meanPlannerRate(missionUrl);
  process.kill(gcsPid, "SIGKILL");
  await sleep(2000);
  const after = await meanPlannerRate(missionUrl);
  report({ planner_rate_hz: { before_gcs_kill: before, after_gcs_kill: after } });
  check(before > 0, "the planner reported no cycles");
  check(after >= 0.6 * before, `the planner slowed from ${before} Hz to ${after} Hz once the ground station died`);
  report({ ok: true });
} catch (e) {
  report({ failed: String(e && e.message ? e.message : e) });
  process.exitCode = 1;
} finally {
  if (frozen) process.kill(missionPid, "SIGCONT");
  await browser.close();
}
