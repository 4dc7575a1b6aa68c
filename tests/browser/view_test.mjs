// `hunt view` in a real browser: headless Chromium (Debian's) driven by puppeteer-core.
//
//   node tests/browser/view_test.mjs --hunt build/release/hunt [--source .] [--keep DIR]
//
// Makes runs and a small batch with the hunt binary, writes their pages with `hunt view`, and
// checks in the browser: no console error and no request leaving file://; #step=400 opens at
// step 400 with the agents where trace.csv has them (read back from the SVG); the slider and
// the keys move the scene; a click on a robot shows its trace row and sector readings (and a
// run without --trace-sensors says it has none); overlays toggle; the DDR time plots are
// there; the batch page lists every grid point, sorts, and links episode pages that load.
// Exit status 0 when every check passes, 1 when one fails or when Chromium or puppeteer-core
// is not installed (scripts/setup.sh installs both).
import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';
import {launch, openPage} from './page.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name, def) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : def;
};
const hunt = path.resolve(opt('--hunt', path.join(here, '../../build/release/hunt')));
const source = path.resolve(opt('--source', path.join(here, '../..')));
const keep = opt('--keep', '');

if (!fs.existsSync(hunt)) {
  console.error(`no hunt binary at ${hunt}`);
  process.exit(1);
}

const tmp = keep ? path.resolve(keep) : fs.mkdtempSync(path.join(os.tmpdir(), 'hunt-view-'));
if (keep) fs.rmSync(tmp, {recursive: true, force: true});  // --keep DIR: made afresh, left for a look
fs.mkdirSync(tmp, {recursive: true});
const runHunt = (...a) => execFileSync(hunt, a, {cwd: source, stdio: ['ignore', 'pipe', 'pipe']}).toString();

let passed = 0, failed = 0;
function check(cond, what, detail = '') {
  if (cond) {
    passed++;
    console.log(`ok - ${what}`);
  } else {
    failed++;
    console.log(`not ok - ${what}${detail ? ': ' + detail : ''}`);
  }
}

// trace.csv as {columns, rows: Map(step -> [row per agent])}.
function readTrace(file) {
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

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const label = (page) => page.$eval('#step-label', (e) => e.textContent);
const waitLabel = (page, text) =>
  page.waitForFunction((t) => document.getElementById('step-label').textContent === t, {timeout: 10000}, text)
    .then(() => true, () => false);

// The agents' world positions as the SVG draws them: the circle of each agent's group, mapped
// back with the scene's current world-to-pixel mapping.
async function agentsInSvg(page) {
  return page.evaluate(() => {
    const scene = document.getElementById('scene');
    const [s, ox, oy] = scene.getAttribute('data-view').split(' ').map(Number);
    const out = [];
    for (const g of document.querySelectorAll('#L-dyn g.ag')) {
      const c = g.querySelector('circle');
      out.push({a: +g.getAttribute('data-a'), x: (+c.getAttribute('cx') - ox) / s, y: (oy - +c.getAttribute('cy')) / s, s});
    }
    return out;
  });
}

// How far each drawn trail ends from its agent's centre, px: the trail is the last step's
// polyline drawn up to a dash length, moved by the group's translation.
async function trailEnds(page) {
  return page.evaluate(() => {
    const g = document.getElementById('L-trails');
    const m = /translate\(([-\d.e]+) ([-\d.e]+)\)/.exec(g.getAttribute('transform') || '');
    const dx = m ? +m[1] : 0, dy = m ? +m[2] : 0;
    const out = [];
    for (const pl of g.querySelectorAll('polyline')) {
      if (pl.style.display === 'none') continue;
      const L = +pl.getAttribute('stroke-dasharray').split(' ')[0];
      const pts = pl.getAttribute('points').split(' ').map((p) => p.split(',').map(Number));
      let acc = 0, end = pts[pts.length - 1];
      for (let i = 1; i < pts.length; i++) {
        const d = Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
        if (acc + d >= L) {
          const t = d > 0 ? (L - acc) / d : 0;
          end = [pts[i - 1][0] + t * (pts[i][0] - pts[i - 1][0]), pts[i - 1][1] + t * (pts[i][1] - pts[i - 1][1])];
          break;
        }
        acc += d;
      }
      const c = document.querySelector(`#L-dyn g.ag[data-a="${pl.getAttribute('data-a')}"] circle`);
      out.push(Math.hypot(end[0] + dx - +c.getAttribute('cx'), end[1] + dy - +c.getAttribute('cy')));
    }
    return out;
  });
}

function comparePositions(svg, traceRows, what) {
  let worst = 0;
  const tol = 0.006 / svg[0].s + 1e-9;  // the SVG has two decimals of a pixel
  for (const p of svg) {
    const r = traceRows[p.a];
    worst = Math.max(worst, Math.abs(p.x - +r[4]), Math.abs(p.y - +r[5]));
  }
  check(svg.length === traceRows.length && worst <= tol, what,
    `${svg.length} agents drawn, ${traceRows.length} in the trace, worst error ${worst} (tolerance ${tol})`);
}

const browser = await launch();
try {
  // ---- a BCSLA run with sector readings ----
  const run = path.join(tmp, 'run');
  runHunt('run', 'worlds/bcsla_sim1.yaml', '--out', run, '--quiet', '--trace-sensors');
  runHunt('view', run, '--quiet');
  const trace = readTrace(path.join(run, 'trace.csv'));
  const lastStep = Math.max(...trace.rows.keys());
  {
    const {page, problems} = await openPage(browser, path.join(run, 'view.html'), '#step=400');
    check((await label(page)) === 'step 400', '#step=400 opens the page at step 400', await label(page));
    const header = await page.$eval('#L-header', (e) => e.textContent);
    check(/step 400\b/.test(header), "the scene's own header reads step 400", header);
    comparePositions(await agentsInSvg(page), trace.rows.get(400), 'at step 400 the agents are where trace.csv has them');
    const ends = await trailEnds(page);
    // 0.4 px: the trails' simplification tolerance (render/scene.cpp), plus the SVG's rounding.
    check(ends.length === trace.rows.get(400).length && ends.every((d) => d < 0.5), 'the trails end at the agents',
      ends.map((d) => d.toFixed(3)).join(','));

    // The slider: a click three quarters along its track.
    const box = await (await page.$('#slider')).boundingBox();
    await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2);
    await sleep(300);
    const afterSlider = +(await label(page)).replace('step ', '');
    check(Math.abs(afterSlider - 0.75 * lastStep) < lastStep * 0.05, 'the slider moves the scene', `step ${afterSlider}`);
    comparePositions(await agentsInSvg(page), trace.rows.get(afterSlider), 'after the slider the agents follow the trace');

    // The keys.
    await page.focus('body');
    await page.keyboard.press('ArrowRight');
    check(await waitLabel(page, `step ${afterSlider + 1}`), '→ steps forward', await label(page));
    await page.keyboard.down('Shift');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.up('Shift');
    check(await waitLabel(page, `step ${afterSlider - 9}`), 'Shift+← steps back ten', await label(page));
    await page.keyboard.press('Home');
    check(await waitLabel(page, 'step 0'), 'Home goes to step 0', await label(page));
    comparePositions(await agentsInSvg(page), trace.rows.get(0), 'at step 0 the agents are at their start');
    await page.keyboard.press('End');
    check(await waitLabel(page, `step ${lastStep}`), 'End goes to the last step', await label(page));
    await page.keyboard.press('Home');
    await waitLabel(page, 'step 0');
    await page.keyboard.press('Space');
    await sleep(800);
    await page.keyboard.press('Space');
    const played = +(await label(page)).replace('step ', '');
    await sleep(300);
    check(played > 0 && +(await label(page)).replace('step ', '') === played, 'space plays and pauses', `stopped at ${played}`);
    const hashNow = await page.evaluate(() => location.hash);
    check(hashNow === `#step=${played}`, 'the address follows the step', hashNow);

    // A new fragment jumps there.
    await page.evaluate(() => { location.hash = '#step=1000'; });
    check(await waitLabel(page, 'step 1000'), 'changing #step= jumps there', await label(page));

    // A click on robot 2 shows its row and its nine readings.
    const circle = await page.$('#L-dyn g.ag[data-a="1"] circle');
    const cb = await circle.boundingBox();
    await page.mouse.click(cb.x + cb.width / 2, cb.y + cb.height / 2);
    await page.waitForSelector('#agent-row', {timeout: 5000}).catch(() => {});
    const shown = await page.evaluate(() => {
      const o = {};
      for (const tr of document.querySelectorAll('#agent-row tr')) o[tr.getAttribute('data-col')] = tr.querySelector('td').textContent.trim();
      o.sectors = Array.from(document.querySelectorAll('#agent-sectors li')).map((li) => li.textContent);
      return o;
    });
    const row2 = trace.rows.get(1000)[1];
    const allMatch = trace.columns.every((c, i) => shown[c] === row2[i]);
    check(allMatch, "a click on robot 2 shows its trace row, every column",
      JSON.stringify(trace.columns.filter((c, i) => shown[c] !== row2[i])));
    const si = trace.columns.indexOf('s0');
    check(shown.sectors.length === 9 && shown.sectors.every((t, k) => t === `s${k} = ${+row2[si + k]}`),
      'and its nine sector readings', JSON.stringify(shown.sectors));
    await page.keyboard.press('ArrowRight');
    await waitLabel(page, 'step 1001');
    const follows = await page.$eval('#agent-row tr[data-col="step"] td', (e) => e.textContent.trim());
    check(follows === '1001', 'the selected agent follows the step', follows);

    // Overlays toggle.
    const hidden = () => page.evaluate(() => {
      const g = document.querySelector('#L-dyn .ov-sensors');
      return g ? getComputedStyle(g).display === 'none' : null;
    });
    const before = await hidden();
    await page.click('#ov-sensors');
    const after = await hidden();
    check(before === true && after === false, 'the sensors overlay toggles', `${before} -> ${after}`);

    // Zoom keeps the picture vector: the view box shrinks.
    const vb0 = await page.$eval('#scene', (e) => e.getAttribute('viewBox'));
    const sb = await (await page.$('#scene')).boundingBox();
    await page.mouse.move(sb.x + sb.width / 2, sb.y + sb.height / 2);
    await page.mouse.wheel({deltaY: -400});
    await sleep(100);
    const vb1 = await page.$eval('#scene', (e) => e.getAttribute('viewBox'));
    check(+vb1.split(' ')[2] < +vb0.split(' ')[2], 'the wheel zooms in', `${vb0} -> ${vb1}`);

    // The timeline: bands per agent, markers, and a click jumps.
    const bands = await page.$$eval('#timeline .tl-row', (rows) => rows.length);
    check(bands === trace.rows.get(0).length, 'a timeline row per agent', `${bands}`);
    const kinds = await page.$$eval('#timeline .marker', (ms) => [...new Set(ms.map((m) => m.getAttribute('data-kind')))]);
    check(['fail', 'team_seen', 'capture'].every((k) => kinds.includes(k)), 'timeline markers: failure, first sighting, capture', kinds.join(','));
    const failStep = await page.$eval('#timeline .marker[data-kind="fail"]', (m) => m.getAttribute('data-step'));
    const mb = await (await page.$('#timeline .marker[data-kind="fail"]')).boundingBox();
    await page.mouse.click(mb.x + mb.width / 2, mb.y + mb.height / 2);
    check(await waitLabel(page, `step ${failStep}`), 'a click on a timeline marker jumps to it', await label(page));

    check(problems.length === 0, 'the run page: no console error, nothing fetched', problems.join('; '));
    await page.close();
  }

  // ---- a run without sector readings, and --every ----
  {
    const run2 = path.join(tmp, 'plain');
    runHunt('run', 'worlds/greedy_arena.yaml', '--set', 'max_steps=120', '--out', run2, '--quiet');
    runHunt('view', run2, '--quiet', '--every', '5');
    const {page, problems} = await openPage(browser, path.join(run2, 'view.html'), '#step=62');
    check((await label(page)) === 'step 60', 'with --every 5, #step=62 shows the kept step before it', await label(page));
    const c = await (await page.$('#L-dyn g.ag[data-a="0"] circle')).boundingBox();
    await page.mouse.click(c.x + c.width / 2, c.y + c.height / 2);
    await page.waitForSelector('#agent-row', {timeout: 5000}).catch(() => {});
    check(await page.$('#no-sensors') !== null, 'without --trace-sensors the panel says there are no readings');
    check(problems.length === 0, 'the plain run page: no console error', problems.join('; '));
    await page.close();
  }

  // ---- an unbounded cluttered world: the view follows the agents, the obstacles are stored
  // once and shifted to each step's view ----
  {
    const run4 = path.join(tmp, 'clutter');
    runHunt('run', 'worlds/bcsla_sim2_env1.yaml', '--set', 'max_steps=300', '--out', run4, '--quiet');
    runHunt('view', run4, '--quiet');
    const world = fs.readFileSync(path.join(run4, 'world.yaml'), 'utf8');
    const centres = [...world.matchAll(/circle: \{center: \[([-\d.e]+), ([-\d.e]+)\]/g)].map((m) => [+m[1], +m[2]]);
    const {page, problems} = await openPage(browser, path.join(run4, 'view.html'), '#step=250');
    // Each obstacle circle, mapped back with this step's mapping, is at a circle of the world.
    const drawn = await page.evaluate(() => {
      const [s, ox, oy] = document.getElementById('scene').getAttribute('data-view').split(' ').map(Number);
      const g = document.getElementById('L-obst');
      const m = /translate\(([-\d.e]+) ([-\d.e]+)\)/.exec(g.getAttribute('transform') || '');
      const dx = m ? +m[1] : 0, dy = m ? +m[2] : 0;
      return [...g.querySelectorAll('circle')].map((c) => [(+c.getAttribute('cx') + dx - ox) / s, (oy - (+c.getAttribute('cy') + dy)) / s]);
    });
    let worst = 0;
    for (const [x, y] of drawn) worst = Math.max(worst, Math.min(...centres.map(([a, b]) => Math.hypot(x - a, y - b))));
    check(drawn.length === centres.length && centres.length > 0 && worst < 0.01,
      'the obstacles stored once sit at their world positions in a moved view',
      `${drawn.length} drawn, ${centres.length} in the world, worst ${worst}`);
    const moved = await page.$eval('#L-obst', (g) => g.getAttribute('transform') || '');
    check(/translate/.test(moved), 'at step 250 the obstacles are shifted from the first view', moved);
    check(problems.length === 0, 'the cluttered run page: no console error', problems.join('; '));
    await page.close();
  }

  // ---- a DDR run: the time plots ----
  {
    const run3 = path.join(tmp, 'ddr');
    runHunt('run', 'worlds/ddr_decrease.yaml', '--set', 'max_steps=3000', '--out', run3, '--quiet');
    runHunt('view', run3, '--quiet');
    const {page, problems} = await openPage(browser, path.join(run3, 'view.html'), '#step=1500');
    const plots = await page.$$eval('#plots .plot', (ps) => ps.map((p) => p.getAttribute('data-column')));
    check(['L', 'delta', 'u1', 'u2', 'u3', 'u4'].every((c) => plots.includes(c)), 'a DDR run has L, δ, u1..u4 plots', plots.join(','));
    const cx = await page.$eval('#plots .plot .plot-cursor', (l) => +l.getAttribute('x1'));
    await page.keyboard.press('End');
    await waitLabel(page, 'step 3000');
    const cx2 = await page.$eval('#plots .plot .plot-cursor', (l) => +l.getAttribute('x1'));
    check(cx2 > cx, 'the plots mark the current time', `${cx} -> ${cx2}`);
    const rod = await page.$$eval('#L-dyn .ov-rod', (g) => g.length);
    check(rod > 0, 'a DDR run draws the rod overlay');
    check(problems.length === 0, 'the DDR page: no console error', problems.join('; '));
    await page.close();
  }

  // ---- a batch ----
  {
    const sweep = path.join(tmp, 'sweep.yaml');
    fs.writeFileSync(sweep, [
      'name: view-test',
      `world: ${path.join(source, 'worlds/greedy_arena.yaml')}`,
      'set: [max_steps=150]',
      'grid:',
      '  team.params.tau_deg: [5, 10, 20]',
      '  evader.pose: [[4, 4, 180], [0, 5, 90]]',
      'seeds: {from: 1, count: 2}',
      ''].join('\n'));
    const batch = path.join(tmp, 'batch');
    runHunt('batch', sweep, '--traces', '--out', batch, '--quiet', '--jobs', '2');
    runHunt('view', batch, '--quiet');
    const agg = fs.readFileSync(path.join(batch, 'aggregate.csv'), 'utf8').trim().split('\n').slice(1);
    const {page, problems} = await openPage(browser, path.join(batch, 'view.html'));
    const pts = await page.$$eval('#agg tbody tr', (rows) => rows.map((r) => +r.getAttribute('data-point')));
    const want = agg.map((l) => +l.split(',')[0]);
    check(pts.length === want.length && want.every((p) => pts.includes(p)), 'the batch page lists every grid point',
      `${pts.join(',')} vs ${want.join(',')}`);
    const plotCount = await page.$$eval('figure.plot svg', (s) => s.length);
    check(plotCount >= 2, 'capture rate and median steps are plotted against the grid keys', `${plotCount} plots`);
    await page.click('#agg th[data-col="0"]');
    await page.click('#agg th[data-col="0"]');
    const desc = await page.$$eval('#agg tbody tr', (rows) => rows.map((r) => +r.getAttribute('data-point')));
    check(desc.join(',') === [...want].sort((a, b) => b - a).join(','), 'a column heading sorts the table', desc.join(','));
    const links = await page.$$eval('#agg a.ep', (as) => as.map((a) => a.getAttribute('href')));
    check(links.length === want.length * 2 && links.every((h) => fs.existsSync(path.join(batch, h))),
      "every episode's page is linked and written", `${links.length} links`);
    check(problems.length === 0, 'the batch page: no console error', problems.join('; '));
    await page.close();
    const ep = await openPage(browser, path.join(batch, links[0]), '#step=50');
    check((await label(ep.page)) === 'step 50', 'an episode page opens', await label(ep.page));
    check(ep.problems.length === 0, 'the episode page: no console error', ep.problems.join('; '));
    await ep.page.close();
  }

  // ---- hostile summaries: markup in a field the page shows runs nothing ----
  // The summary's fields are checked against their types (an ill-typed one is left out), the
  // script writes file content as text, and the Content-Security-Policy lets only the page's
  // own script run: markup planted in the page itself (the last line of defence) runs nothing.
  {
    const payload = '<img src=x onerror="document.title=\'PWNED\';window.pwned=1">';
    const plant = (file) => {
      const html = fs.readFileSync(file, 'utf8');
      fs.writeFileSync(file, html.replace('</body>', `${payload}</body>`));
    };
    const taint = (dir) => {
      const f = path.join(dir, 'summary.json');
      const j = JSON.parse(fs.readFileSync(f, 'utf8'));
      j.capture_step = payload;
      j.outcome = payload;
      fs.writeFileSync(f, JSON.stringify(j, null, 2));
    };
    const pwned = (page) => page.evaluate(() => window.pwned === 1 || document.title === 'PWNED');
    const run = path.join(tmp, 'hostile-run');
    runHunt('run', 'worlds/greedy_arena.yaml', '--set', 'max_steps=40', '--out', run, '--quiet');
    taint(run);
    runHunt('view', run, '--quiet');
    let {page} = await openPage(browser, path.join(run, 'view.html'));
    await sleep(300);
    check(!(await pwned(page)), 'a capture_step holding markup runs no script on the run page');
    check((await page.$$eval('#facts img', (i) => i.length)) === 0, 'and makes no element there');
    await page.close();
    plant(path.join(run, 'view.html'));
    ({page} = await openPage(browser, path.join(run, 'view.html')));
    await sleep(300);
    check(!(await pwned(page)), 'markup planted in the run page runs nothing (Content-Security-Policy)');
    await page.close();

    const sweep = path.join(tmp, 'hostile-sweep.yaml');
    fs.writeFileSync(sweep, ['name: hostile-view', `world: ${path.join(source, 'worlds/greedy_arena.yaml')}`,
      'set: [max_steps=40]', 'grid: {team.params.tau_deg: [5, 10]}', 'seeds: [1]', ''].join('\n'));
    const batch = path.join(tmp, 'hostile-batch');
    runHunt('batch', sweep, '--traces', '--out', batch, '--quiet', '--jobs', '1');
    taint(path.join(batch, 'traces', 'p0_s1'));
    runHunt('view', batch, '--quiet');
    ({page} = await openPage(browser, path.join(batch, 'traces', 'p0_s1', 'view.html')));
    await sleep(300);
    check(!(await pwned(page)), 'a capture_step holding markup runs no script on a batch episode page');
    await page.close();
    plant(path.join(batch, 'view.html'));
    ({page} = await openPage(browser, path.join(batch, 'view.html')));
    await sleep(300);
    check(!(await pwned(page)), 'markup planted in the batch page runs nothing (Content-Security-Policy)');
    await page.close();

    const figs = path.join(tmp, 'figures');
    runHunt('figures', '--only', 'bcsla-fig3', '--out', figs, '--quiet');
    plant(path.join(figs, 'index.html'));
    const fp = await browser.newPage();
    await fp.goto(pathToFileURL(path.join(figs, 'index.html')).href, {waitUntil: 'load'});
    await sleep(300);
    check(!(await pwned(fp)), 'markup planted in the figures index runs nothing (Content-Security-Policy)');
    await fp.close();
  }
} catch (e) {
  failed++;
  console.log(`not ok - the test stopped: ${e.stack || e}`);
} finally {
  await browser.close();
  if (!keep) fs.rmSync(tmp, {recursive: true, force: true});
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
