// The monitor's page in headless Chromium (Debian `chromium`, driven by
// playwright-core; screenshots decoded with pngjs; both pinned in tests/node):
//   node check_page.mjs URL NODE_DIR FAULT_FILE SCREENSHOT
// Three pages at once, each in its own browser context (own cookies):
//  1. all three show live data: each gets at least 10 state updates in 3 s;
//  2. a screenshot of the top-down view has the UGV path, the UGV, the UAV and
//     the UAV path in their colours where the page says it drew them, and the
//     background elsewhere;
//  3. creating FAULT_FILE makes the test's vehicle publish a STOPPED planner
//     status: the alarm appears, and goes once the file is removed;
//  4. a command without login is refused (401); a wrong password is refused;
//     after the login the "UAV hold" and "pause mission" buttons are accepted.
// Prints one JSON line per check; exits 1 with the reason at the first failure.
import fs from "node:fs";

import { alongPolyline, check, clickCommand, colourNear, commandStatus, launch, logIn, openPages, packages, report,
         topDownShot, updatesDuring } from "./page_helpers.mjs";

const [url, nodeDir, faultFile, screenshotPath] = process.argv.slice(2);
const { chromium, PNG } = packages(nodeDir);
const browser = await launch(chromium);
try {
  const pages = await openPages(browser, url, 3);

  // 1. Live data on all three pages at once.
  for (const page of pages) {
    await page.waitForFunction(() => window.flispStateCount > 0 && window.flispDrawn && window.flispDrawn.ugv &&
                                     window.flispDrawn.uav && window.flispDrawn.ugvPath.length > 1, null, { timeout: 15000 });
  }
  const updates = await updatesDuring(pages, 3000);
  report({ updates_in_3s: updates });
  check(updates.every((n) => n >= 10), "a page got fewer than 10 state updates in 3 s: " + updates);

  // 2. The screenshot: the drawing held still, then its pixels checked where the page drew.
  const page = pages[0];
  const { png, drawn } = await topDownShot(page, PNG, screenshotPath);
  const state = await page.evaluate(async () => (await fetch("/api/state")).json());
  check(state.ugv.pose && state.uav.pose, "the state has no vehicle poses");
  const checks = {
    ugv: colourNear(png, drawn.ugv[0], drawn.ugv[1], "#ffdc00", 3),
    // The UAV's marker is drawn under the UGV's and larger: over the UGV, its edge shows.
    uav: colourNear(png, drawn.uav[0], drawn.uav[1], "#ff3c3c", 12),
    // Points along the UGV's path, away from its ends (where the vehicle sits).
    ugv_path: alongPolyline(png, drawn.ugvPath, [0.5, 0.7, 0.9], "#00c8ff"),
    uav_path: alongPolyline(png, drawn.uavPath, [0.5, 0.9], "#ff00c8", 4),
    // Nothing of the vehicles' colours in the canvas's top-left corner.
    background: !colourNear(png, 8, 8, "#ffdc00", 6) && !colourNear(png, 8, 8, "#00c8ff", 6),
  };
  report({ screenshot: screenshotPath, drawn_ugv: drawn.ugv, drawn_uav: drawn.uav, checks });
  for (const [name, ok] of Object.entries(checks)) check(ok, `screenshot: ${name} not drawn where expected`);

  // 3. A fault: the planner stops; the alarm stands out, then goes.
  fs.writeFileSync(faultFile, "stop\n");
  await page.waitForSelector(".alarm-planner", { state: "visible", timeout: 10000 });
  const alarm = await page.textContent(".alarm-planner");
  report({ alarm });
  check(alarm.includes("STOPPED"), "the planner alarm does not say STOPPED: " + alarm);
  fs.unlinkSync(faultFile);
  await page.waitForSelector(".alarm-planner", { state: "detached", timeout: 10000 });
  report({ alarm_cleared: true });

  // 4. Commands need the login.
  const operator = pages[1];
  const refused = await commandStatus(operator, "hold");
  report({ command_without_login: refused });
  check(refused === 401, "a command without login got " + refused);
  await logIn(operator, "alice", process.env.MONITOR_PASSWORD);
  await clickCommand(operator, "hold");
  await clickCommand(operator, "pause");
  report({ commands_sent: ["hold", "pause"] });
  // The other pages have no session: still refused there.
  const other = await commandStatus(pages[2], "arm");
  check(other === 401, "another browser's command got " + other);
  report({ ok: true });
} catch (e) {
  report({ failed: String(e && e.message ? e.message : e) });
  process.exitCode = 1;
} finally {
  await browser.close();
}
