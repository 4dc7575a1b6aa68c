// What the browser tests share: Chromium through puppeteer-core (both from scripts/setup.sh), and
// a page of `hunt view` opened from file:// with every problem it has collected (console errors,
// page errors, failed requests, any request leaving file://).
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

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
