// A run's page of `hunt view` shows the states its strategies named, whoever wrote them (a
// plugin's, a Python module's): headless Chromium opens the page, which must load with no
// problem, and every state given must be in the timeline's legend and band of some agent.
//
//   node tests/browser/states_test.mjs --page RUN/view.html --states chase,wait
//
// Exit status 0 when every check passes, 1 otherwise (also without Chromium or puppeteer-core).
import fs from 'node:fs';
import {launch, openPage} from './helpers.mjs';

const args = process.argv.slice(2);
const opt = (name) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : '';
};
const file = opt('--page');
const states = opt('--states').split(',').filter((s) => s.length);
if (!file || !fs.existsSync(file) || states.length === 0) {
  console.error('usage: states_test.mjs --page VIEW.html --states STATE[,STATE...]');
  process.exit(1);
}

let failed = 0;
const check = (cond, what, detail = '') => {
  console.log(`${cond ? 'ok' : 'not ok'} - ${what}${!cond && detail ? ': ' + detail : ''}`);
  if (!cond) failed++;
};

const browser = await launch();
try {
  const {page, problems} = await openPage(browser, file);
  const legend = await page.$$eval('#timeline-legend .lg', (ls) => ls.map((l) => l.textContent.trim()));
  const bands = await page.$$eval('#timeline [data-state]', (rs) => [...new Set(rs.map((r) => r.getAttribute('data-state')))]);
  for (const s of states) {
    check(legend.includes(s), `the legend names the state '${s}'`, legend.join(','));
    check(bands.includes(s), `an agent's timeline shows '${s}'`, bands.join(','));
  }
  check(problems.length === 0, 'the page: no console error, nothing fetched', problems.join('; '));
} catch (e) {
  failed++;
  console.log(`not ok - the test stopped: ${e.stack || e}`);
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
