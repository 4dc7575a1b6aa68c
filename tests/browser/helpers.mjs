// What the browser tests share: Chromium through puppeteer-core (both from scripts/setup.sh), a
// page of `hunt view` opened from file:// with every problem it has collected (console errors,
// page errors, failed requests, any request leaving file://), the command line's options, the
// tally of checks, a scratch directory, trace.csv read back, and the page's step label.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

// The value after `name` on the command line, else `def`.
export function opt(name, def = '') {
  const args = process.argv.slice(2);
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : def;
}

// A directory for the test's files: `--keep DIR` (made afresh, left for a look), else a fresh
// temporary one. done() removes a temporary one.
export function scratch(keep, prefix) {
  const dir = keep ? path.resolve(keep) : fs.mkdtempSync(path.join(os.tmpdir(), prefix));
  if (keep) fs.rmSync(dir, {recursive: true, force: true});
  fs.mkdirSync(dir, {recursive: true});
  return {dir, done: () => { if (!keep) fs.rmSync(dir, {recursive: true, force: true}); }};
}

// ok / not ok lines, counted; finish() prints the tally and exits 0 only when all passed.
export function checker() {
  let passed = 0, failed = 0;
  return {
    check(cond, what, detail = '') {
      if (cond) {
        passed++;
        console.log(`ok - ${what}`);
      } else {
        failed++;
        console.log(`not ok - ${what}${detail ? ': ' + detail : ''}`);
      }
    },
    stopped(e) {
      failed++;
      console.log(`not ok - the test stopped: ${e.stack || e}`);
    },
    finish() {
      console.log(`${passed} passed, ${failed} failed`);
      process.exit(failed ? 1 : 0);
    },
  };
}

// trace.csv as {columns, rows: Map(step -> [row per agent])}.
export function readTrace(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.length);
  const columns = lines[0].split(',');
  const rows = new Map();
  for (const l of lines.slice(1)) {
    const f = l.split(',');
    const s = +f[0];
    if (!rows.has(s)) rows.set(s, []);
    rows.get(s).push(f);
  }
  return {columns, rows};
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// The run page's step label, and waiting for it to read `text`.
export const label = (page) => page.$eval('#step-label', (e) => e.textContent);
export const waitLabel = (page, text) =>
  page.waitForFunction((t) => document.getElementById('step-label').textContent === t, {timeout: 10000}, text)
    .then(() => true, () => false);

// The selected agent's trace row as the panel shows it, column -> text.
export const shownRow = (page) => page.evaluate(() => {
  const o = {};
  for (const tr of document.querySelectorAll('#agent-row tr')) o[tr.getAttribute('data-col')] = tr.querySelector('td').textContent.trim();
  return o;
});

// A click on agent `a`'s disc in the scene, then the panel's row.
export async function clickAgent(page, a) {
  const circle = await page.$(`#L-dyn g.ag[data-a="${a}"] circle`);
  const cb = await circle.boundingBox();
  await page.mouse.click(cb.x + cb.width / 2, cb.y + cb.height / 2);
  await page.waitForSelector('#agent-row', {timeout: 5000}).catch(() => {});
}

// The browser, or exit 1 saying what is missing.
export async function launch() {
  const chromium = process.env.HUNT_CHROMIUM || '/usr/bin/chromium';
  let puppeteer;
  try {
    puppeteer = (await import('puppeteer-core')).default;
  } catch (e) {
    console.log(`FAIL: puppeteer-core is not installed in ${here}/node_modules (run scripts/setup.sh): ${e.message}`);
    process.exit(1);
  }
  if (!fs.existsSync(chromium)) {
    console.log(`FAIL: no Chromium at ${chromium} (apt-get install chromium, or scripts/setup.sh)`);
    process.exit(1);
  }
  return puppeteer.launch({
    executablePath: chromium,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run'],
  });
}

export async function openPage(browser, file, hash = '') {
  const page = await browser.newPage();
  await page.setViewport({width: 1400, height: 1000});
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith('file:')) problems.push(`request off the page: ${u}`);
  });
  await page.goto(pathToFileURL(file).href + hash, {waitUntil: 'load'});
  await page.waitForFunction('window.huntReady === true', {timeout: 30000});
  return {page, problems};
}
