// Loads rocking's HTML reports in headless Chromium and drives the animation.
//
//   node report.test.mjs REPORT.html [REPORT.html ...]
//
// For each report: no console error and no uncaught exception; no request other than the
// file itself; after pressing #anim-play the text of #anim-time increases; setting
// #anim-scrub changes the drawn canvas and sets #anim-time to the scrubber's time; a
// screenshot has non-trivial content. Chromium is /usr/bin/chromium (or $CHROMIUM).
// When Chromium or playwright-core is missing the test says so and is skipped, except
// with CI=true, where that is a failure.

import { existsSync, mkdtempSync, rmSync, statSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";

const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";
const inCI = process.env.CI === "true";

function cannotRun(why) {
  if (inCI) {
    console.error(`browser test FAILED: cannot run: ${why}`);
    process.exit(1);
  }
  console.log(`browser test skipped: ${why} (set CI=true to make this a failure)`);
  process.exit(0);
}

const reports = process.argv.slice(2);
if (reports.length === 0) {
  console.error("usage: node report.test.mjs REPORT.html [REPORT.html ...]");
  process.exit(2);
}
if (!existsSync(CHROMIUM)) cannotRun(`no Chromium at ${CHROMIUM}`);
let chromium;
try {
  ({ chromium } = await import("playwright-core"));
} catch (e) {
  cannotRun(`playwright-core is not installed here (npm ci): ${e.message}`);
}

const failures = [];
function check(report, ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${report}: ${what}`);
  if (!ok) failures.push(`${report}: ${what}`);
}

async function testReport(context, report) {
  const url = pathToFileURL(resolve(report)).href;
  const page = await context.newPage();
  const errors = [];
  const foreign = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("request", (r) => { if (r.url() !== url) foreign.push(r.url()); });
  await page.goto(url, { waitUntil: "load" });

  const time = async () => parseFloat(await page.textContent("#anim-time"));
  const t0 = await time();
  await page.click("#anim-play");
  await page.waitForTimeout(800);
  const t1 = await time();
  check(report, t1 > t0, `after play #anim-time went from ${t0} to ${t1} s`);
  await page.click("#anim-play"); // pause

  const canvas = () => page.evaluate(() => document.getElementById("anim-canvas").toDataURL());
  const before = await canvas();
  const target = await page.evaluate(() => {
    const s = document.getElementById("anim-scrub");
    // A time well inside the run, away from the current frame.
    s.value = String(0.37 * parseFloat(s.max));
    s.dispatchEvent(new Event("input", { bubbles: true }));
    return parseFloat(s.value);
  });
  const after = await canvas();
  check(report, after !== before, "setting the scrubber changes the drawn frame");
  const shown = await page.textContent("#anim-time");
  check(report, shown === `${target.toFixed(3)} s`, `#anim-time shows "${shown}" for the scrubber at ${target} s`);

  // A blank 900x900 page compresses to a few kB; the report's figures and canvas to far more.
  const png = await page.screenshot({ fullPage: false });
  check(report, png.length > 30000, `screenshot of ${png.length} bytes has content`);
  check(report, errors.length === 0, `no console errors${errors.length ? ": " + errors.join(" | ") : ""}`);
  check(report, foreign.length === 0, `no request but the file${foreign.length ? ": " + foreign.join(", ") : ""}`);
  check(report, statSync(report).size < 5e6, `size ${(statSync(report).size / 1e6).toFixed(2)} MB < 5 MB`);
  await page.close();
}

const profile = mkdtempSync(join(tmpdir(), "rocking-browser-"));
let context;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 900, height: 900 },
    args: [
      "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
    ],
  });
} catch (e) {
  rmSync(profile, { recursive: true, force: true });
  cannotRun(`Chromium did not start: ${e.message}`);
}
try {
  for (const r of reports) {
    if (!existsSync(r)) { check(r, false, "the report exists"); continue; }
    await testReport(context, r);
  }
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
if (failures.length) {
  console.error(`browser test FAILED: ${failures.length} check(s)`);
  process.exit(1);
}
console.log(`browser test passed: ${reports.length} report(s)`);
