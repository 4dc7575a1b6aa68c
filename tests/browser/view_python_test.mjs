// `hunt view` of a strategy written in Python, in a real browser: headless Chromium (Debian's)
// driven by puppeteer-core, as view_test.mjs does for the built-in strategies.
//
//   node tests/browser/view_python_test.mjs --python /usr/bin/python3 --pythonpath BUILD/python [--source .] [--keep DIR]
//
// Runs examples/python_strategy/ring.py through `python3 -m hunt --import` (a run, and a small
// batch beside lilcs with --traces), writes their pages with `python3 -m hunt ... view`, and
// checks in the browser: no console error and no request leaving file://; the page names the
// strategy and its robots' states (search, then ring) in the timeline's legend; the circles
// overlay (the strategy's ring and slot lines, from shapes.csv) is drawn where the trace says
// the robots ring the evader and toggles; a click on a robot shows its trace row with the
// strategy's own column; the batch page lists both grid points and its episode pages load.
// Exit status 0 when every check passes, 1 otherwise (also without Chromium or puppeteer-core).
import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {checker, clickAgent, label, launch, openPage, opt, scratch, shownRow} from './helpers.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const python = opt('--python', '/usr/bin/python3');
const pythonpath = path.resolve(opt('--pythonpath', path.join(here, '../../build/release/python')));
const source = path.resolve(opt('--source', path.join(here, '../..')));
const ring = path.join(source, 'examples/python_strategy/ring.py');

const {dir: tmp, done} = scratch(opt('--keep'), 'hunt-view-py-');
// Under the sanitizers the module needs their runtimes preloaded into the interpreter
// (HUNT_PY_PRELOAD, set by ctest); Chromium must not get them.
const env = {...process.env, PYTHONPATH: pythonpath,
             ...(process.env.HUNT_PY_PRELOAD ? {LD_PRELOAD: process.env.HUNT_PY_PRELOAD} : {})};
const huntPy = (...a) => execFileSync(python, ['-m', 'hunt', '--import', ring, ...a],
  {cwd: source, env, stdio: ['ignore', 'pipe', 'pipe']}).toString();

const {check, stopped, finish} = checker();

const browser = await launch();
try {
  // ---- one run: the evader starts out of every robot's sight, so the robots search first ----
  const run = path.join(tmp, 'ring');
  huntPy('run', 'worlds/lilcs_sim1.yaml', '--strategy', 'ring', '--set', 'evader.pose=[-6,-6,0]',
    '--out', run, '--quiet');
  huntPy('view', run, '--quiet');
  const lines = fs.readFileSync(path.join(run, 'trace.csv'), 'utf8').trim().split('\n');
  const columns = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(','));
  const stateAt = columns.indexOf('state');
  const ringStep = +rows.find((r) => r[stateAt] === 'ring')[0];
  check(rows.some((r) => r[stateAt] === 'search') && ringStep > 0, 'the run searches, then rings', `ring from step ${ringStep}`);
  const at = ringStep + 5;
  {
    const {page, problems} = await openPage(browser, path.join(run, 'view.html'), `#step=${at}`);
    check((await label(page)) === `step ${at}`, `#step=${at} opens the page there`, await label(page));
    const facts = await page.$eval('#facts', (e) => e.textContent);
    check(/team ring\b/.test(facts), 'the page names the strategy', facts);
    const legend = await page.$eval('#timeline-legend', (e) => e.textContent);
    check(legend.includes('search') && legend.includes('ring'), "the timeline's legend has its states", legend);

    // The circles overlay: the ring (a dashed circle, drawn as a polyline) and a line per robot.
    const circlesShown = () => page.evaluate(() => {
      const g = document.querySelector('#L-dyn .ov-circles');
      return g ? {shown: getComputedStyle(g).display !== 'none', items: g.querySelectorAll('polyline, line, path, circle, use').length}
               : null;
    });
    const box = await page.$('#ov-circles');
    check(box !== null, 'the circles overlay is offered (the run has shapes.csv)');
    const before = await circlesShown();
    await page.click('#ov-circles');
    const after = await circlesShown();
    check(before && after && !before.shown && after.shown && after.items >= 5,
      'it toggles on, drawing the ring and the slot lines', JSON.stringify({before, after}));

    // The evader's fan (lilcs's safety motion) is drawn from fan.csv beside the ring's geometry.
    const fanRow = fs.readFileSync(path.join(run, 'fan.csv'), 'utf8').split('\n').find((l) => l.startsWith(`${at},`));
    const want = fanRow ? fanRow.split(',')[1].split(' ').reduce((n, t) => n + (t.includes(':') ? +t.split(':')[2] : 1), 0) : 0;
    const fanLines = await page.$$eval('#L-dyn .ov-fan polyline', (l) => l.length);
    check(want > 0 && fanLines === want, "the evader's fan is drawn, a line per direction of fan.csv", `${fanLines} vs ${want}`);

    // A click on robot 1 shows its row, the strategy's slot_distance among the columns.
    await clickAgent(page, 0);
    const shown = await shownRow(page);
    const row = rows.find((r) => +r[0] === at && r[2] === '1');
    check(columns.every((c, i) => shown[c] === row[i]) && shown.slot_distance !== '',
      "a click on robot 1 shows its trace row, slot_distance too", JSON.stringify(shown));
    check(problems.length === 0, 'the run page: no console error, nothing fetched', problems.join('; '));
    await page.close();
  }

  // ---- a batch beside lilcs, its traces kept ----
  {
    const sweep = path.join(tmp, 'sweep.yaml');
    fs.writeFileSync(sweep, [
      'name: ring-vs-lilcs',
      `world: ${path.join(source, 'worlds/lilcs_sim1.yaml')}`,
      'grid:',
      '  team.strategy: [ring, lilcs]',
      'seeds: {from: 1, count: 2}',
      'record: ["ring.first_seen_at?"]',
      ''].join('\n'));
    const batch = path.join(tmp, 'batch');
    huntPy('batch', sweep, '--traces', '--out', batch, '--quiet', '--jobs', '2');
    huntPy('view', batch, '--quiet');
    const {page, problems} = await openPage(browser, path.join(batch, 'view.html'));
    const cells = await page.$$eval('#agg tbody tr', (trs) => trs.map((r) => r.textContent));
    check(cells.length === 2 && cells.some((t) => t.includes('ring')) && cells.some((t) => t.includes('lilcs')),
      'the batch page lists both grid points', cells.join(' | '));
    const links = await page.$$eval('#agg a.ep', (as) => as.map((a) => a.getAttribute('href')));
    check(links.length === 4 && links.every((h) => fs.existsSync(path.join(batch, h))),
      "every episode's page is linked and written", `${links.length} links`);
    // team.strategy is categorical: its values drawn as points, no line between them.
    const joined = await page.$$eval('figure.plot[data-key="team.strategy"] svg polyline', (pls) =>
      pls.filter((p) => p.getAttribute('stroke') === '#1f77b4' && !p.hasAttribute('stroke-opacity')).length);
    const marks = await page.$$eval('figure.plot[data-key="team.strategy"] svg circle', (cs) => cs.length);
    check(joined === 0 && marks >= 2, 'a categorical key is drawn as points, not a line', `${joined} lines, ${marks} points`);
    check(problems.length === 0, 'the batch page: no console error', problems.join('; '));
    await page.close();
    const ep = await openPage(browser, path.join(batch, 'traces/p0_s1/view.html'));
    const legend = await ep.page.$eval('#timeline-legend', (e) => e.textContent);
    check(legend.includes('ring'), "the ring episode's page has its states", legend);
    check(ep.problems.length === 0, 'the episode page: no console error', ep.problems.join('; '));
    await ep.page.close();
  }
} catch (e) {
  stopped(e);
} finally {
  await browser.close();
  done();
}
finish();
