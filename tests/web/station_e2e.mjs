// End-to-end: `aisketch serve --terminal emulator` in a phone-sized headless Chromium. Upload the
// project's face photo, pick a candidate, press Draw, and watch progress reach 100%. Screenshots go
// to $AISKETCH_ARTIFACTS (default build/test-artifacts). The page runs under its Content-Security-
// Policy with no violation, and states the photo retention. Exits 77 (skipped) without Chromium or
// playwright-core, naming what is missing.
import { spawn } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import path from "node:path";
import { createInterface } from "node:readline";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../..");
const chromiumPath = process.env.CHROMIUM || "/usr/bin/chromium";
const binary = process.env.AISKETCH_BIN || path.join(root, "build/apps/aisketch");
const photo = path.join(root, "data/fixtures/demo_face.jpg");
const artifacts = process.env.AISKETCH_ARTIFACTS || path.join(root, "build/test-artifacts");

function skip(why) {
  console.log(`SKIPPED: ${why}`);
  process.exit(77);
}
if (!existsSync(chromiumPath)) skip(`no Chromium at ${chromiumPath} (apt-get install chromium)`);
if (!existsSync(binary)) skip(`no aisketch binary at ${binary} (build first)`);
let chromium;
try {
  ({ chromium } = await import("playwright-core"));
} catch {
  skip("playwright-core is not installed (cd tests/web && npm ci)");
}

const work = mkdtempSync(path.join(tmpdir(), "aisketch-e2e-"));
const server = spawn(binary, ["serve", "--port", "0", "--json", "-q", "--terminal", "emulator", "--emulator-speed", "40",
  "--candidates", "2", "--db", path.join(work, "jobs.db")], { stdio: ["ignore", "pipe", "inherit"] });
const url = await new Promise((resolve, reject) => {
  const timer = setTimeout(() => reject(new Error("the server did not start in 60 s")), 60000);
  createInterface({ input: server.stdout }).once("line", (line) => { clearTimeout(timer); resolve(JSON.parse(line).url); });
  server.once("exit", (code) => reject(new Error(`the server exited with ${code}`)));
});

let browser;
let failed = false;
try {
  browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync"],
  });
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const page = await context.newPage();
  const consoleErrors = [];
  page.on("pageerror", (e) => consoleErrors.push(e.message));
  // The page must work under its own Content-Security-Policy: a violation is reported on the console.
  page.on("console", (m) => { if (m.type() === "error" && /Content Security Policy|Refused to/.test(m.text())) consoleErrors.push(m.text()); });
  const landing = await page.goto(url);
  const headers = landing.headers();
  if (!/script-src 'self'/.test(headers["content-security-policy"] || "")) throw new Error(`no Content-Security-Policy on the page: ${JSON.stringify(headers)}`);
  if (headers["x-content-type-options"] !== "nosniff") throw new Error("no X-Content-Type-Options: nosniff on the page");
  await page.locator("#retention-hours").filter({ hasText: "after 24 hours" }).waitFor({ timeout: 10000 });
  // The drawing-time choice: full detail (the station's default here) and the offered budgets.
  await page.locator("#time-budget option[value='45']").waitFor({ state: "attached", timeout: 10000 });
  const offered = await page.locator("#time-budget option").allTextContents();
  if (offered.join("|") !== "Full detail|90 seconds|60 seconds|45 seconds") throw new Error(`drawing times offered: ${offered.join(", ")}`);
  if (await page.locator("#time-budget").inputValue() !== "full") throw new Error("full detail is not the default choice");
  await page.selectOption("#time-budget", "45");
  mkdirSync(artifacts, { recursive: true });
  await page.screenshot({ path: path.join(artifacts, "station-upload.png"), fullPage: true });
  await page.setInputFiles("#photo", photo);
  await page.click("#upload-button");
  await page.locator("[data-testid=candidate-1]").waitFor({ state: "visible", timeout: 120000 });
  await page.locator("[data-testid=candidate-2]").waitFor({ state: "visible" });
  const cardImage = await page.locator("[data-testid=candidate-1] img").getAttribute("src");
  if (!/\/preview\.png$/.test(cardImage)) throw new Error(`under a 45 s budget a card shows ${cardImage}, not the planned preview`);
  mkdirSync(artifacts, { recursive: true });
  await page.screenshot({ path: path.join(artifacts, "station-candidates.png"), fullPage: true });
  await page.click("[data-testid=candidate-1]");
  await page.locator("#draw-button").waitFor({ state: "visible" });
  const planned = await page.locator("#planned-time").textContent();
  if (!/Planned drawing time: \d.*within the 45 s asked for/.test(planned)) throw new Error(`no planned time within the chosen 45 s shown: ${planned}`);
  await page.click("#draw-button");
  await page.locator("#drawing").waitFor({ state: "visible", timeout: 30000 });
  let lastPercent = 0;
  await page.waitForFunction(() => !document.getElementById("finished").hidden, null, {
    timeout: 180000,
    polling: 100,
  }).finally(async () => { lastPercent = await page.locator("#progress").getAttribute("value"); });
  const title = await page.locator("#finished-title").textContent();
  const percent = await page.locator("#progress-text").textContent();
  await page.screenshot({ path: path.join(artifacts, "station-done.png"), fullPage: true });
  if (title !== "Done") throw new Error(`the page ended with "${title}": ${await page.locator("#finished-text").textContent()}`);
  if (percent !== "100%" || Number(lastPercent) !== 100) throw new Error(`progress ended at ${percent} (${lastPercent})`);
  const id = /job=([0-9a-f]{32})/.exec(page.url())?.[1];
  const job = await (await fetch(`${url}/api/jobs/${id}`)).json();
  if (job.state !== "done" || job.choice !== 1) throw new Error(`the API says ${JSON.stringify(job).slice(0, 300)}`);
  if (job.time_budget_s !== 45 || !job.candidates.every((c) => c.seconds <= 45)) throw new Error(`the 45 s choice was not kept: ${JSON.stringify(job).slice(0, 400)}`);
  if (consoleErrors.length) throw new Error(`page errors: ${consoleErrors.join("; ")}`);
  console.log(`PASSED: uploaded, picked candidate 1 (${planned.trim()}), drew to 100%; screenshots in ${artifacts}`);
} catch (e) {
  failed = true;
  console.error(`FAILED: ${e.message}`);
} finally {
  if (browser) await browser.close();
  server.kill("SIGTERM");
  await new Promise((resolve) => server.once("exit", resolve));
  rmSync(work, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
