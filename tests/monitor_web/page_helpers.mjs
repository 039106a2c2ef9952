// What the browser tests of the monitor's page share (check_page.mjs against
// a small publisher, check_mission_page.mjs against the simulated mission):
// headless Debian chromium through playwright-core, screenshots decoded with
// pngjs (both pinned in tests/node), pixel checks, the login, live updates.
import { createRequire } from "node:module";
import path from "node:path";

export function packages(nodeDir) {
  const require = createRequire(path.join(path.resolve(nodeDir), "package.json"));
  return { chromium: require("playwright-core").chromium, PNG: require("pngjs").PNG };
}

export const report = (line) => console.log(JSON.stringify(line));
export function check(condition, message) {
  if (!condition) throw new Error(message);
}
export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

function hex(colour) {
  return [1, 3, 5].map((i) => parseInt(colour.slice(i, i + 2), 16));
}

// Whether a pixel within `radius` of (u, v) has the colour (each channel within 40).
export function colourNear(png, u, v, colour, radius) {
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

export async function launch(chromium) {
  return chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
                           args: ["--no-sandbox", "--disable-gpu"] });
}

// `count` pages, each in its own browser context (own cookies), on `url`.
export async function openPages(browser, url, count) {
  const pages = [];
  for (let i = 0; i < count; ++i) {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    page.on("pageerror", (e) => report({ page: i, pageerror: String(e) }));
    await page.goto(url, { waitUntil: "load" });
    pages.push(page);
  }
  return pages;
}

// Each page's state updates over `ms` while all poll at once.
export async function updatesDuring(pages, ms) {
  const before = await Promise.all(pages.map((p) => p.evaluate(() => window.flispStateCount || 0)));
  await sleep(ms);
  const after = await Promise.all(pages.map((p) => p.evaluate(() => window.flispStateCount || 0)));
  return after.map((n, i) => n - before[i]);
}

// The top-down view held still (window.flispPaused), its screenshot decoded,
// and where the page says it drew things; the drawing resumes after.
export async function topDownShot(page, PNG, fullPagePath) {
  await page.evaluate(() => { window.flispPaused = true; });
  await sleep(400);  // an update in flight lands
  const drawn = await page.evaluate(() => window.flispDrawn);
  const canvas = await page.$("#topdown");
  const shot = await canvas.screenshot();
  if (fullPagePath) await page.screenshot({ path: fullPagePath, fullPage: true });
  const png = PNG.sync.read(shot);
  const box = await canvas.boundingBox();
  check(Math.abs(png.width - box.width) <= 1, `screenshot width ${png.width}, canvas ${box.width}`);
  await page.evaluate(() => { window.flispPaused = false; });
  return { png, drawn };
}

// Whether the colour is on the drawn polyline at fractions of its length (away
// from its ends, where a vehicle sits).
export function alongPolyline(png, points, fractions, colour, radius = 2) {
  return points.length > 1 && fractions.every((f) => {
    const p = points[Math.floor(f * (points.length - 1))];
    return colourNear(png, p[0], p[1], colour, radius);
  });
}

export async function commandStatus(page, action) {
  return page.evaluate(async (a) => (await fetch("/api/command", {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ action: a }) })).status,
  action);
}

// The login through the page's form: a wrong password first (refused, no
// buttons), then the right one (the command buttons show).
export async function logIn(page, user, password) {
  check(await page.isHidden("#commands"), "the command buttons show before the login");
  await page.fill("#login-user", user);
  await page.fill("#login-password", "not the password");
  await page.click("#login-button");
  await page.waitForFunction(() => document.getElementById("command-result").textContent.startsWith("login refused"));
  check(await page.isHidden("#commands"), "the command buttons show after a wrong password");
  await page.fill("#login-password", password);
  await page.click("#login-button");
  await page.waitForSelector("#commands", { state: "visible", timeout: 5000 });
}

// Clicks a command button and waits for the page to say it was sent.
export async function clickCommand(page, action) {
  await page.click(`button[data-action=${action}]`);
  await page.waitForFunction((a) => document.getElementById("command-result").textContent === "sent: " + a, action);
}
