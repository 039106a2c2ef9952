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
import { createRequire } from "node:module";
import fs from "node:fs";
import path from "node:path";

const [url, nodeDir, faultFile, screenshotPath] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(nodeDir), "package.json"));
const { chromium } = require("playwright-core");
const { PNG } = require("pngjs");

const report = (line) => console.log(JSON.stringify(line));
function check(condition, message) {
  if (!condition) throw new Error(message);
}
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

function hex(colour) {
  return [1, 3, 5].map((i) => parseInt(colour.slice(i, i + 2), 16));
}

// Whether a pixel within `radius` of (u, v) has the colour (each channel within 40).
function colourNear(png, u, v, colour, radius) {
  const [r, g, b] = hex(colour);
  for (let y = Math.round(v) - radius; y <= Math.round(v) + radius; ++y) {
    for (let x = Math.round(u) - radius; x <= Math.round(u) + radius; ++x) {
      if (x < 0 || y < 0 || x >= png.width || y >= png.height) continue;
      const i = (y * png.width + x) * 4;
      if (Math.abs(png.data[i] - r) < 40 && Math.abs(png.data[i + 1] - g) < 40 && Math.abs(png.data[i + 2] - b) < 40) {
        return true;
      }
    }
  }
  return false;
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu"],
});
try {
  const pages = [];
  for (let i = 0; i < 3; ++i) {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    page.on("pageerror", (e) => report({ page: i, pageerror: String(e) }));
    await page.goto(url, { waitUntil: "load" });
    pages.push(page);
  }

  // 1. Live data on all three pages at once.
  for (const page of pages) {
    await page.waitForFunction(() => window.flispStateCount > 0 && window.flispDrawn && window.flispDrawn.ugv &&
                                     window.flispDrawn.uav && window.flispDrawn.ugvPath.length > 1, null, { timeout: 15000 });
  }
  const before = await Promise.all(pages.map((p) => p.evaluate(() => window.flispStateCount)));
  await sleep(3000);
  const after = await Promise.all(pages.map((p) => p.evaluate(() => window.flispStateCount)));
  const updates = after.map((n, i) => n - before[i]);
  report({ updates_in_3s: updates });
  check(updates.every((n) => n >= 10), "a page got fewer than 10 state updates in 3 s: " + updates);

  // 2. The screenshot: the drawing held still, then its pixels checked where the page drew.
  const page = pages[0];
  await page.evaluate(() => { window.flispPaused = true; });
  await sleep(400);  // an update in flight lands
  const drawn = await page.evaluate(() => window.flispDrawn);
  const state = await page.evaluate(async () => (await fetch("/api/state")).json());
  check(state.ugv.pose && state.uav.pose, "the state has no vehicle poses");
  const canvas = await page.$("#topdown");
  const shot = await canvas.screenshot();
  await page.screenshot({ path: screenshotPath, fullPage: true });
  const png = PNG.sync.read(shot);
  const box = await canvas.boundingBox();
  check(Math.abs(png.width - box.width) <= 1, `screenshot width ${png.width}, canvas ${box.width}`);
  const checks = {
    ugv: colourNear(png, drawn.ugv[0], drawn.ugv[1], "#ffdc00", 3),
    uav: colourNear(png, drawn.uav[0], drawn.uav[1], "#ff3c3c", 3),
    // Points along the UGV's path, away from its ends (where the vehicle sits).
    ugv_path: [0.5, 0.7, 0.9].every((f) => {
      const p = drawn.ugvPath[Math.floor(f * (drawn.ugvPath.length - 1))];
      return colourNear(png, p[0], p[1], "#00c8ff", 2);
    }),
    uav_path: [0.5, 0.9].every((f) => {
      const p = drawn.uavPath[Math.floor(f * (drawn.uavPath.length - 1))];
      return colourNear(png, p[0], p[1], "#ff00c8", 2);
    }),
    // Nothing of the vehicles' colours in the canvas's top-left corner.
    background: !colourNear(png, 8, 8, "#ffdc00", 6) && !colourNear(png, 8, 8, "#00c8ff", 6),
  };
  report({ screenshot: screenshotPath, drawn_ugv: drawn.ugv, drawn_uav: drawn.uav, checks });
  for (const [name, ok] of Object.entries(checks)) check(ok, `screenshot: ${name} not drawn where expected`);
  await page.evaluate(() => { window.flispPaused = false; });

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
  const refused = await operator.evaluate(async () => (await fetch("/api/command", {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ action: "hold" }) })).status);
  report({ command_without_login: refused });
  check(refused === 401, "a command without login got " + refused);
  check(await operator.isHidden("#commands"), "the command buttons show before the login");
  await operator.fill("#login-user", "alice");
  await operator.fill("#login-password", "not the password");
  await operator.click("#login-button");
  await operator.waitForFunction(() => document.getElementById("command-result").textContent.startsWith("login refused"));
  check(await operator.isHidden("#commands"), "the command buttons show after a wrong password");
  await operator.fill("#login-password", process.env.MONITOR_PASSWORD);
  await operator.click("#login-button");
  await operator.waitForSelector("#commands", { state: "visible", timeout: 5000 });
  await operator.click("button[data-action=hold]");
  await operator.waitForFunction(() => document.getElementById("command-result").textContent === "sent: hold");
  await operator.click("button[data-action=pause]");
  await operator.waitForFunction(() => document.getElementById("command-result").textContent === "sent: pause");
  report({ commands_sent: ["hold", "pause"] });
  // The other pages have no session: still refused there.
  const other = await pages[2].evaluate(async () => (await fetch("/api/command", {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ action: "arm" }) })).status);
  check(other === 401, "another browser's command got " + other);
  report({ ok: true });
} catch (e) {
  report({ failed: String(e && e.message ? e.message : e) });
  process.exitCode = 1;
} finally {
  await browser.close();
}
