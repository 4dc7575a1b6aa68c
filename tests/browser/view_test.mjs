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
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';
import {checker, clickAgent, label, launch, openPage, opt, readTrace, scratch, shownRow, sleep, waitLabel} from './helpers.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const hunt = path.resolve(opt('--hunt', path.join(here, '../../build/release/hunt')));
const source = path.resolve(opt('--source', path.join(here, '../..')));

if (!fs.existsSync(hunt)) {
  console.error(`no hunt binary at ${hunt}`);
  process.exit(1);
}

const {dir: tmp, done} = scratch(opt('--keep'), 'hunt-view-');
const runHunt = (...a) => execFileSync(hunt, a, {cwd: source, stdio: ['ignore', 'pipe', 'pipe']}).toString();

const {check, stopped, finish} = checker();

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
    await clickAgent(page, 1);
    const shown = await shownRow(page);
    shown.sectors = await page.$$eval('#agent-sectors li', (lis) => lis.map((li) => li.textContent));
    const row2 = trace.rows.get(1000)[1];
    const allMatch = trace.columns.every((c, i) => shown[c] === row2[i]);
    check(allMatch, "a click on robot 2 shows its trace row, every column",
      JSON.stringify(trace.columns.filter((c, i) => shown[c] !== row2[i])));
    const si = trace.columns.indexOf('s0');
    check(shown.sectors.length === 9 && shown.sectors.every((t, k) => t.startsWith(`s${k} = ${+row2[si + k]} `)),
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

    // What each sector hit, beside its distance: a reading short of the range names a wall,
    // an obstacle, a robot or the evader, and a full-range one nothing.
    await page.evaluate(() => { location.hash = '#step=1000'; });
    await waitLabel(page, 'step 1000');
    await clickAgent(page, 1);
    const hitsShown = await page.$$eval('#agent-sectors li', (lis) => lis.map((li) => li.getAttribute('data-hit')));
    const range = +(await page.evaluate(() => window.hunt.data.agents[1].range));
    check(hitsShown.length === 9 && hitsShown.every((h, k) => (+row2[si + k] < range - 1e-9
      ? ['wall', 'obstacle', 'robot', 'evader'].includes(h) : h === 'nothing')) && hitsShown.some((h) => h !== 'nothing'),
    'each sector names what it hit beside its distance', JSON.stringify(hitsShown));

    // Per-robot colours: each robot's trail and timeline label in its own colour, the one the
    // page's data holds (render/robot_colors.h's robot_hex, checked by tests/viewer), no two alike.
    const colours = await page.evaluate(() => {
      const D = window.hunt.data;
      return D.agents.map((ag, a) => ({
        evader: ag.evader, want: ag.color,
        trail: (document.querySelector(`#L-trails polyline[data-a="${a}"]`) || {getAttribute: () => null}).getAttribute('stroke'),
        label: (document.querySelectorAll('#timeline .tl-label')[a + 1] || {getAttribute: () => null}).getAttribute('fill'),
      }));
    });
    const robots = colours.filter((c) => !c.evader);
    check(robots.length === 4 && robots.every((c) => /^#[0-9a-f]{6}$/.test(c.want) && c.trail === c.want && c.label === c.want) &&
      new Set(robots.map((c) => c.want)).size === robots.length,
    'every robot has its own colour, on its trail and its timeline label', JSON.stringify(colours));

    // The events: every state entry of a robot after its first decision (a sighting, a
    // re-sighting, catch, predict, ...), as the trace has them, each in the list at its step.
    const stateCol = trace.columns.indexOf('state'), failedCol = trace.columns.indexOf('failed');
    const want = new Set();
    const steps = [...trace.rows.keys()].sort((a, b) => a - b);
    for (let i = 1; i < steps.length; i++) {
      const prev = trace.rows.get(steps[i - 1]), now = trace.rows.get(steps[i]);
      now.forEach((r, a) => {
        if (r[3] === 'robot' && r[failedCol] === '0' && prev[a][stateCol] !== r[stateCol] && prev[a][stateCol] !== 'start') {
          want.add(`${steps[i]}:${a}:${r[stateCol]}`);
        }
      });
    }
    const listed = await page.$$eval('#events li', (lis) => lis.map((li) => ({
      kind: li.getAttribute('data-kind'), step: li.getAttribute('data-step'), agent: li.getAttribute('data-agent'),
      state: li.getAttribute('data-state'), text: li.textContent})));
    const entries = listed.filter((e) => ['state', 'seen', 'resight'].includes(e.kind));
    const got = new Set(entries.map((e) => `${e.step}:${e.agent}:${e.state}`));
    check(want.size > 0 && want.size === got.size && [...want].every((w) => got.has(w)),
      'the events list every state entry of every robot', `${[...want].filter((w) => !got.has(w)).slice(0, 5).join(' ')} missing; ${got.size} listed, ${want.size} in the trace`);
    const entered = (st) => entries.some((e) => e.kind === 'state' && e.text.endsWith(`→ ${st}`));
    check(entered('catch'), 'the events list the entry into catch', entries.map((e) => e.text).slice(0, 12).join('; '));
    const predicts = [...want].some((w) => w.endsWith(':predict'));
    check(!predicts || entered('predict'), 'and every entry into predict the trace has', `${predicts}`);
    check(await page.$eval('#t-note', (e) => /target/.test(e.textContent) && /evader/.test(e.textContent)),
      'the page says that T is the evader');

    check(problems.length === 0, 'the run page: no console error, nothing fetched', problems.join('; '));
    await page.close();
  }

  // ---- what the strategy thought: the besieging and catch circles at a surround step, and
  // the evader's fan, drawn from the run directory (shapes.csv, fan.csv) ----
  {
    const shapes = fs.readFileSync(path.join(run, 'shapes.csv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split(','));
    const stateCol = trace.columns.indexOf('state'), failedCol = trace.columns.indexOf('failed');
    const surround = [...trace.rows.keys()].sort((a, b) => a - b).find((st) => {
      const robots = trace.rows.get(st).filter((r) => r[3] === 'robot' && r[failedCol] === '0');
      return robots.length > 0 && robots.every((r) => r[stateCol] === 'surround') && shapes.some((c) => +c[0] === st && c[7] === 'r_s');
    });
    check(surround !== undefined, 'the run has a step where the team surrounds T', `${surround}`);
    const {page, problems} = await openPage(browser, path.join(run, 'view.html'), `#step=${surround}`);
    await page.click('#ov-circles');
    const drawn = await page.evaluate(() => {
      const [s, ox, oy] = document.getElementById('scene').getAttribute('data-view').split(' ').map(Number);
      const g = document.querySelector('#L-dyn .ov-circles');
      if (!g || getComputedStyle(g).display === 'none') return null;
      // Each dashed circle is a <use> of one drawn about the origin in the scene's <defs>.
      const rings = [...g.querySelectorAll('use')].map((u) => {
        const pl = document.getElementById(u.getAttribute('href').slice(1));
        const dx = +u.getAttribute('x'), dy = +u.getAttribute('y');
        return pl.getAttribute('points').split(' ').map((p) => p.split(',').map(Number)).map(([x, y]) => [x + dx, y + dy]);
      });
      return {s, ox, oy, rings,
              labels: [...g.querySelectorAll('text')].map((t) => t.textContent)};
    });
    const ringAt = (name) => {
      const c = shapes.find((r) => +r[0] === surround && r[7] === name);
      if (!drawn || !c) return false;
      const cx = drawn.ox + drawn.s * +c[2], cy = drawn.oy - drawn.s * +c[3], R = drawn.s * +c[4];
      return drawn.rings.some((pts) => pts.length > 8 && pts.every(([x, y]) => Math.abs(Math.hypot(x - cx, y - cy) - R) < 0.05));
    };
    check(ringAt('r_s') && drawn.labels.includes('rs'), `at step ${surround} (surround) the besieging circle r_s is drawn where shapes.csv has it`,
      JSON.stringify(drawn && drawn.labels));
    check(ringAt('r_c') && drawn.labels.includes('rc'), 'and the catch circle r_c', JSON.stringify(drawn && drawn.labels));
    check(await page.$$eval('#L-dyn .ov-ideal', (g) => g.length) === 3, 'and the three working robots\' ideal points');
    // The fan: one line per direction fan.csv holds at this step.
    const fanRow = fs.readFileSync(path.join(run, 'fan.csv'), 'utf8').split('\n').find((l) => l.startsWith(`${surround},`));
    const count = fanRow ? fanRow.split(',')[1].split(' ').reduce((n, t) => n + (t.includes(':') ? +t.split(':')[2] : 1), 0) : 0;
    await page.click('#ov-fan');
    const fanLines = await page.evaluate(() => {
      const g = document.querySelector('#L-dyn .ov-fan');
      return g && getComputedStyle(g).display !== 'none' ? g.querySelectorAll('polyline, line').length : -1;
    });
    check(count > 0 && fanLines === count, "and the evader's fan, a line per direction of fan.csv", `${fanLines} drawn, ${count} in fan.csv`);
    await page.screenshot({path: path.join(tmp, 'surround.png')});
    check(problems.length === 0, 'the surround page: no console error', problems.join('; '));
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
      'set: [max_steps=1000]',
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
    // The title is the sweep's name (not the folder's), and each median plot's y range holds
    // every 95% interval aggregate.csv gives.
    check((await page.$eval('#title', (e) => e.textContent)) === 'view-test', "the title is the sweep's name");
    // aggregate.csv's fields (a grid value such as [4, 4, 180] is quoted, commas inside).
    const fields = (line) => {
      const out = [];
      let cell = '', q = false;
      for (const ch of line) {
        if (ch === '"') q = !q;
        else if (ch === ',' && !q) { out.push(cell); cell = ''; } else cell += ch;
      }
      out.push(cell);
      return out;
    };
    const head = fields(fs.readFileSync(path.join(batch, 'aggregate.csv'), 'utf8').split('\n')[0]);
    const [med, lo, hi] = ['km_median_steps', 'km_median_ci95_low', 'km_median_ci95_high'].map((c) => head.indexOf(c));
    // The intervals drawn: those of the points whose median is reached.
    const cells = agg.map(fields).filter((f) => f[med] !== '');
    const bounds = cells.flatMap((f) => [f[lo], f[hi]]).filter((v) => v !== '').map(Number);
    const ylims = await page.$$eval('figure.plot[data-column="km_median_steps"]', (fs) => fs.map((f) => f.getAttribute('data-ylim')));
    check(bounds.length > 0 && ylims.length === 2 && ylims.every((y) => {
      const [a, b] = (y || '').split(' ').map(Number);
      return bounds.every((v) => v >= a && v <= b);
    }), "the median plots' y ranges hold every interval", `${ylims.join(' | ')} vs ${Math.min(...bounds)}..${Math.max(...bounds)}`);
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
  stopped(e);
} finally {
  await browser.close();
  done();
}
finish();
