// The run page of `hunt view` (viewer/assets/run.js, embedded into view.html at build time).
//
// The page's data (the <script id="hunt-data"> JSON, written by viewer/view_run.cpp; kept,
// views, view_of and trails inside `bulk`, a zlib stream in base64 of them):
//   kept            the step numbers the page holds, ascending
//   chunks          per chunk_steps kept steps, a zlib stream in base64 of
//                   {first, s: [[agents+overlays, header, legend|null, trail lengths]],
//                    rows: the trace.csv rows of those steps, hits: for a trace with readings,
//                    nine letters per agent and step, what each sector hit (w wall, o obstacle,
//                    r robot, e evader, . nothing)}; a null legend is the previous one
//   views, view_of  the scene's world-to-pixel mappings [scale, x0, y0] (pixel of the world
//                   origin) and from which kept index each one holds
//   statics         per view, its static part (frame | grid, walls, obstacles), stored once;
//                   null when the view follows the agents step by step: then each chunk entry
//                   has it as a fifth item (null: the entry before's)
//   obstacles       null, or (a view that follows the agents) {svg, origin}: the obstacles
//                   drawn once in the view whose world origin is at pixel `origin`, shifted
//                   to each step's view; the static parts then hold no obstacles
//   circle_defs     the dashed circles (the circles overlay's r_s, r_c, ...) about the origin,
//                   ids hc0, hc1, ...: a step places one with <use href="#hcN" x= y=>
//   trails          the last step's trail polylines; each step draws the first `length` px
//   fan             null, or {line: a fan line's SVG element with its points "@", radii:
//                   [[view scale, from, to]]}: a chunk entry's sixth item is then the step's
//                   fan.csv text (hundredths of a degree, runs A:D:N), and the page draws a
//                   line per direction from the evader's centre, `from` to `to` px out, into
//                   the step's empty fan group
//   spans, events   the state timeline: per agent [state, from, to], and the markers
//   agents          per agent its id, label, radius, range and identity colour (`color`, from
//                   render/robot_colors.h: the palette is the binary's, never written here)
// The SVG of the scene comes from the same draw list as the PNG frames (render::draw_scene);
// this script only places it, shows one step at a time, and adds the controls.
(async function () {
  'use strict';
  const marks = window.huntMarks = {start: performance.now()};
  const D = JSON.parse(document.getElementById('hunt-data').textContent);
  // kept, views, view_of and trails come compressed, as a chunk does (`bulk`).
  Object.assign(D, JSON.parse(await inflate(bytesOf(D.bulk))));
  delete D.bulk;
  marks.parsed = performance.now();
  const $ = (id) => document.getElementById(id);
  const SVGNS = 'http://www.w3.org/2000/svg';
  const kept = D.kept;
  const nK = kept.length;
  const nA = D.agents.length;
  const W = D.width, H = D.height;
  const colIndex = {};
  D.columns.forEach((c, i) => { colIndex[c] = i; });

  // ---- the chunks ----
  const decoded = new Array(D.chunks.length).fill(null);
  const pending = new Array(D.chunks.length).fill(null);
  function bytesOf(b64) {
    const bin = atob(b64);
    const u = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
    return u;
  }
  async function inflate(bytes) {
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Response(stream).text();
  }
  function loadChunk(i) {
    if (decoded[i]) return Promise.resolve(decoded[i]);
    if (!pending[i]) {
      pending[i] = inflate(bytesOf(D.chunks[i])).then((text) => {
        const c = JSON.parse(text);
        c.lines = null;
        decoded[i] = c;
        D.chunks[i] = null;  // the decoded chunk replaces its text
        return c;
      });
    }
    return pending[i];
  }
  const chunkOf = (k) => Math.floor(k / D.chunk_steps);

  // ---- lookups ----
  function keptIndexOf(step) {  // the last kept step at or before `step` (the first if none)
    let lo = 0, hi = nK - 1;
    if (step <= kept[0]) return 0;
    if (step >= kept[hi]) return hi;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (kept[mid] <= step) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  function viewIndexAt(k) {
    const vo = D.view_of;
    let lo = 0, hi = vo.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (vo[mid][0] <= k) lo = mid; else hi = mid - 1;
    }
    return vo.length ? vo[lo][1] : 0;
  }
  const viewAt = (k) => D.views[viewIndexAt(k)];
  // What each of agent a's nine sectors hit at kept index k (letters, see above), or null.
  const hitName = {w: 'wall', o: 'obstacle', r: 'robot', e: 'evader', '.': 'nothing'};
  function hitsOf(c, k, a) {
    if (typeof c.hits !== 'string') return null;
    const at = ((k - c.first) * nA + a) * 9;
    return at + 9 <= c.hits.length ? c.hits.slice(at, at + 9) : null;
  }
  function rowOf(c, k, a) {
    if (!c.lines) c.lines = c.rows.split('\n');
    const line = c.lines[(k - c.first) * nA + a];
    return line === undefined ? null : line.split(',');
  }
  const fmtTime = (t) => (Math.abs(t) >= 1e5 || (t !== 0 && Math.abs(t) < 1e-3)) ? t.toExponential(4) : String(+t.toPrecision(6));

  // ---- the scene ----
  const scene = $('scene');
  const L = {pre: $('L-pre'), stat: $('L-static'), obst: $('L-obst'), trails: $('L-trails'), dyn: $('L-dyn'), sel: $('L-sel'),
             header: $('L-header'), legend: $('L-legend')};
  scene.setAttribute('viewBox', `0 0 ${W} ${H}`);
  scene.style.aspectRatio = `${W} / ${H}`;
  // The clip, and the dashed circles each step places with a <use> (circle_defs).
  $('scene-defs').innerHTML = (D.clip || '') + (D.circle_defs || []).join('');
  if (!D.clip) $('L-world').removeAttribute('clip-path');
  if (D.obstacles) L.obst.innerHTML = D.obstacles.svg;
  const trailEls = [];
  L.trails.innerHTML = D.trails.map((t) => t.svg).join('');
  D.trails.forEach((t, i) => { trailEls.push({el: L.trails.children[i], total: t.len}); });

  let cur = -1;          // the kept index shown
  let want = 0;          // the kept index asked for last
  let shownStatic = null, shownLegend = null;
  let selected = -1;
  let currentChunk = null;

  function render(k, c) {
    const i = k - c.first;
    const e = c.s[i];
    const vi = viewIndexAt(k);
    let st = D.statics ? D.statics[vi] : null;
    for (let j = i; st === null && j >= 0; j--) st = c.s[j][4];
    let lg = null;
    for (let j = i; j >= 0 && lg === null; j--) lg = c.s[j][2];
    if (st !== shownStatic) {
      const cut = st.indexOf('\f');
      L.pre.innerHTML = st.slice(0, cut);
      L.stat.innerHTML = st.slice(cut + 1);
      shownStatic = st;
    }
    if (lg !== shownLegend) { L.legend.innerHTML = lg; shownLegend = lg; }
    L.dyn.innerHTML = e[0];
    if (D.fan && typeof e[5] === 'string') drawFan(e[5], vi);
    L.header.innerHTML = e[1];
    const lens = e[3];
    for (const t of trailEls) {
      const a = +t.el.getAttribute('data-a');
      const len = lens[a] || 0;
      if (len <= 0.05) { t.el.style.display = 'none'; continue; }
      t.el.style.display = '';
      t.el.setAttribute('stroke-dasharray', `${len} ${Math.ceil(t.total + 1000)}`);
    }
    const v = D.views[vi];
    const dx = v[1] - D.trail_origin[0], dy = v[2] - D.trail_origin[1];
    if (Math.abs(dx) > 1e-9 || Math.abs(dy) > 1e-9) L.trails.setAttribute('transform', `translate(${dx} ${dy})`);
    else L.trails.removeAttribute('transform');
    if (D.obstacles) {
      const ox = v[1] - D.obstacles.origin[0], oy = v[2] - D.obstacles.origin[1];
      if (Math.abs(ox) > 1e-9 || Math.abs(oy) > 1e-9) L.obst.setAttribute('transform', `translate(${ox} ${oy})`);
      else L.obst.removeAttribute('transform');
    }
    scene.setAttribute('data-view', v.join(' '));
    scene.setAttribute('data-step', kept[k]);
    cur = k;
    currentChunk = c;
    const step = kept[k];
    $('step-label').textContent = `step ${step}`;
    $('step-label').title = `t = ${fmtTime(step * D.dt)} s; ${k + 1} of ${nK} kept steps`;
    const slider = $('slider');
    if (+slider.value !== k) slider.value = k;
    setHash(step);
    drawSelection();
    showAgent();
    moveCursors(step);
    const fl = $('frame-link');
    if (frameSteps && frameSteps.has(step)) {
      const name = `frame_${String(step).padStart(D.frames.digits, '0')}.png`;
      const a = document.createElement('a');
      a.href = `${D.frames.dir}/${name}`;
      a.textContent = `${D.frames.dir}/${name}`;
      fl.textContent = 'PNG frame of this step: ';
      fl.append(a);
    } else if (frameSteps) {
      fl.textContent = 'No PNG frame of this step in frames/.';
    }
  }

  // The address follows the step, at most a few times a second (browsers throttle history
  // updates that come faster, as during playback).
  let hashTimer = 0, hashAt = 0, hashStep = null;
  function setHash(step) {
    hashStep = step;
    const now = performance.now();
    if (hashTimer) return;
    const write = () => {
      hashTimer = 0;
      hashAt = performance.now();
      if (location.hash !== `#step=${hashStep}`) history.replaceState(null, '', `#step=${hashStep}`);
    };
    if (now - hashAt > 250) write();
    else hashTimer = setTimeout(write, 250 - (now - hashAt));
  }

  async function goIndex(k) {
    k = Math.max(0, Math.min(nK - 1, k | 0));
    want = k;
    const ci = chunkOf(k);
    if (!decoded[ci]) $('loading').style.display = 'block';
    const c = await loadChunk(ci);
    $('loading').style.display = 'none';
    if (want !== k) return false;  // a later request won
    render(k, c);
    return true;
  }
  const goStep = (step) => goIndex(keptIndexOf(step));

  // ---- the fan ----
  // render::svg_num: two decimals, halves away from zero, no trailing zeros.
  function svgNum(v) {
    if (!isFinite(v)) return '0';
    let k = Math.sign(v) * Math.round(Math.abs(v) * 100);
    if (k === 0) return '0';
    const neg = k < 0;
    k = Math.abs(k);
    let s = String(Math.floor(k / 100));
    const f = k % 100;
    if (f) {
      let t = String(f).padStart(2, '0');
      if (t.endsWith('0')) t = t.slice(0, -1);
      s += '.' + t;
    }
    return neg ? '-' + s : s;
  }
  // fan.csv's directions field: hundredths of a degree, A:D:N a run of N.
  function fanAngles(text) {
    const out = [];
    for (const t of text.split(' ')) {
      const p = t.split(':').map(Number);
      if (p.length === 3) for (let i = 0; i < p[2] && i < 100000; i++) out.push(p[0] + p[1] * i);
      else out.push(p[0]);
    }
    return out;
  }
  function drawFan(text, vi) {
    const g = L.dyn.querySelector('g.ov-fan');
    const c = agentCircle(nA - 1);
    if (!g || !c || !D.fan.radii.length) return;
    const scale = D.views[vi][0];
    const r = D.fan.radii.find((x) => Math.abs(x[0] - scale) <= 1e-9 * scale) || D.fan.radii[0];
    const cx = +c.getAttribute('cx'), cy = +c.getAttribute('cy');
    const out = [];
    for (const cd of fanAngles(text)) {
      const a = (cd / 100) * (Math.PI / 180), ux = Math.cos(a), uy = -Math.sin(a);
      out.push(D.fan.line.replace('@', `${svgNum(cx + ux * r[1])},${svgNum(cy + uy * r[1])} ` +
        `${svgNum(cx + ux * r[2])},${svgNum(cy + uy * r[2])}`));
    }
    g.innerHTML = out.join('');
  }

  // ---- selection ----
  function agentCircle(a) {
    return L.dyn.querySelector(`g.ag[data-a="${a}"] circle`);
  }
  function drawSelection() {
    L.sel.innerHTML = '';
    if (selected < 0) return;
    const c = agentCircle(selected);
    if (!c) return;
    const ring = document.createElementNS(SVGNS, 'circle');
    ring.setAttribute('cx', c.getAttribute('cx'));
    ring.setAttribute('cy', c.getAttribute('cy'));
    ring.setAttribute('r', +c.getAttribute('r') + 7);
    ring.setAttribute('class', 'sel-ring');
    L.sel.appendChild(ring);
  }
  function select(a) {
    selected = a;
    drawSelection();
    showAgent();
  }
  // A small square of an agent's identity colour (a colour of the page's data, set as a style
  // property, never as markup).
  function colorChip(color) {
    const c = document.createElement('span');
    c.className = 'chip id-chip';
    c.style.background = color;
    return c;
  }
  function esc(s) {
    return String(s).replace(/[&<>"]/g, (ch) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[ch]));
  }
  const hitFill = {w: '#ff9f1c', o: '#ff9f1c', r: '#1f77b4', e: '#e41a1c'};
  function sectorGlyph(vals, range, headingDeg, hits) {
    const R = 70, cx = 85, cy = 85;
    const parts = [`<svg class="sectors" viewBox="0 0 170 170" width="170" height="170" xmlns="${SVGNS}">`,
      `<circle cx="${cx}" cy="${cy}" r="${R}" fill="none" stroke="#ccc" stroke-dasharray="3 3"/>`];
    for (let t = 0; t < 9; t++) {
      const v = vals[t];
      const hit = v < range - 1e-9;
      const r = Math.max(1, Math.min(1, v / range) * R);
      const a0 = (headingDeg + 180 + 40 * t) * Math.PI / 180, a1 = a0 + 40 * Math.PI / 180;
      const p = (a, rr) => `${(cx + rr * Math.cos(a)).toFixed(2)} ${(cy - rr * Math.sin(a)).toFixed(2)}`;
      parts.push(`<path d="M${cx} ${cy}L${p(a0, r)}A${r.toFixed(2)} ${r.toFixed(2)} 0 0 0 ${p(a1, r)}Z" ` +
        `fill="${hit ? (hits && hitFill[hits[t]]) || '#ff9f1c' : '#e8e8e8'}" fill-opacity="${hit ? 0.45 : 0.6}" stroke="#888" stroke-width="0.7"/>`);
      const m = (a0 + a1) / 2, lr = Math.min(R + 6, Math.max(r, 22) + 4);
      parts.push(`<text x="${(cx + lr * Math.cos(m)).toFixed(1)}" y="${(cy - lr * Math.sin(m) + 3).toFixed(1)}" ` +
        `font-size="8.5" text-anchor="middle" fill="#333">s${t}</text>`);
    }
    const h = headingDeg * Math.PI / 180;
    parts.push(`<line x1="${cx}" y1="${cy}" x2="${(cx + 20 * Math.cos(h)).toFixed(2)}" y2="${(cy - 20 * Math.sin(h)).toFixed(2)}" stroke="#222" stroke-width="2"/>`);
    parts.push('</svg>');
    return parts.join('');
  }
  function showAgent() {
    const body = $('agent-body');
    if (selected < 0 || !currentChunk) {
      $('agent-title').textContent = 'Agent';
      $('agent-hint').style.display = '';
      body.innerHTML = '';
      return;
    }
    const ag = D.agents[selected];
    const row = rowOf(currentChunk, cur, selected);
    $('agent-hint').style.display = 'none';
    $('agent-title').textContent = `${ag.label} at step ${kept[cur]}`;
    $('agent-title').prepend(colorChip(ag.color));
    if (!row) { body.textContent = 'no trace row'; return; }
    const html = ['<table id="agent-row" class="kv"><tbody>'];
    D.columns.forEach((c, i) => {
      let v = row[i] === undefined ? '' : row[i];
      let extra = '';
      if (c === 'state') extra = ` <span class="chip" style="background:${stateColor[v] || '#999'}"></span>`;
      html.push(`<tr data-col="${esc(c)}"><th>${esc(c)}</th><td>${esc(v)}${extra}</td></tr>`);
    });
    html.push('</tbody></table>');
    if (D.sensors) {
      const vals = [];
      let ok = true;
      for (let t = 0; t < 9; t++) {
        const v = row[colIndex['s' + t]];
        if (v === undefined || v === '') ok = false;
        vals.push(+v);
      }
      html.push('<h3>Sector readings</h3>');
      if (ok) {
        const hits = hitsOf(currentChunk, cur, selected);
        const what = (t) => {
          if (!(vals[t] < ag.range - 1e-9)) return 'nothing';
          return hits ? (hitName[hits[t]] || 'something') : '';
        };
        html.push(`<div id="agent-sectors">${sectorGlyph(vals, ag.range, +row[colIndex.heading], hits)}` +
          `<ol class="sector-list" start="0">${vals.map((v, t) => `<li data-sector="${t}" data-hit="${what(t)}">s${t} = ${v}${what(t) ? ` <span class="hit hit-${what(t)}">${what(t)}</span>` : ''}</li>`).join('')}</ol></div>` +
          `<p class="note">Distance from the centre to the nearest surface per 40° sector (s4 centred on the heading); ${ag.range} = nothing within range. What each sector hit is measured at the drawn pose, as the sensor wedges are.</p>`);
      } else {
        html.push('<p class="note">This row has no readings.</p>');
      }
    } else {
      html.push('<p class="note" id="no-sensors">No sector readings: this run was made without <code>--trace-sensors</code>.</p>');
    }
    body.innerHTML = html.join('');
  }

  // ---- pan and zoom ----
  const vb = {x: 0, y: 0, w: W, h: H};
  function applyViewBox() { scene.setAttribute('viewBox', `${vb.x} ${vb.y} ${vb.w} ${vb.h}`); }
  function svgPoint(clientX, clientY) {
    const r = scene.getBoundingClientRect();
    return {x: vb.x + (clientX - r.left) / r.width * vb.w, y: vb.y + (clientY - r.top) / r.height * vb.h};
  }
  function zoom(f, cx, cy) {
    const nw = Math.max(W / 200, Math.min(W * 4, vb.w / f));
    const g = nw / vb.w;
    vb.x = cx - (cx - vb.x) * g;
    vb.y = cy - (cy - vb.y) * g;
    vb.w = nw;
    vb.h = vb.h * g;
    applyViewBox();
  }
  function resetZoom() { vb.x = 0; vb.y = 0; vb.w = W; vb.h = H; applyViewBox(); }
  scene.addEventListener('wheel', (ev) => {
    ev.preventDefault();
    const p = svgPoint(ev.clientX, ev.clientY);
    zoom(Math.exp(-ev.deltaY * 0.0015), p.x, p.y);
  }, {passive: false});
  $('zoom-in').onclick = () => zoom(1.5, vb.x + vb.w / 2, vb.y + vb.h / 2);
  $('zoom-out').onclick = () => zoom(1 / 1.5, vb.x + vb.w / 2, vb.y + vb.h / 2);
  $('zoom-reset').onclick = resetZoom;
  scene.addEventListener('dblclick', resetZoom);
  let drag = null;
  scene.addEventListener('pointerdown', (ev) => {
    if (ev.button !== 0) return;
    drag = {x: ev.clientX, y: ev.clientY, vx: vb.x, vy: vb.y, moved: false, target: ev.target};
    scene.setPointerCapture(ev.pointerId);
  });
  scene.addEventListener('pointermove', (ev) => {
    if (!drag) return;
    const dxp = ev.clientX - drag.x, dyp = ev.clientY - drag.y;
    if (!drag.moved && Math.hypot(dxp, dyp) < 4) return;
    drag.moved = true;
    scene.classList.add('panning');
    const r = scene.getBoundingClientRect();
    vb.x = drag.vx - dxp / r.width * vb.w;
    vb.y = drag.vy - dyp / r.height * vb.h;
    applyViewBox();
  });
  scene.addEventListener('pointerup', (ev) => {
    if (!drag) return;
    const d = drag;
    drag = null;
    scene.classList.remove('panning');
    if (d.moved) return;
    pick(ev.clientX, ev.clientY, d.target);
  });
  function pick(clientX, clientY, target) {
    const g = target && target.closest ? target.closest('#L-dyn g[data-a]') : null;
    if (g) { select(+g.getAttribute('data-a')); return; }
    // Else the nearest agent within a few pixels of its disc.
    const p = svgPoint(clientX, clientY);
    const r = scene.getBoundingClientRect();
    const pxPerUnit = r.width / vb.w;
    let best = -1, bestD = Infinity;
    for (let a = 0; a < nA; a++) {
      const c = agentCircle(a);
      if (!c) continue;
      const d = Math.hypot(+c.getAttribute('cx') - p.x, +c.getAttribute('cy') - p.y) - +c.getAttribute('r');
      if (d < bestD) { bestD = d; best = a; }
    }
    if (best >= 0 && bestD * pxPerUnit < 12) select(best);
  }

  // ---- overlays ----
  const ovBox = $('overlays');
  if (!D.overlays.length) ovBox.innerHTML = '<p class="note">none (<code>hunt view --overlay</code> picks them)</p>';
  for (const o of D.overlays) {
    const id = `ov-${o.name}`;
    const lab = document.createElement('label');
    lab.className = 'toggle';
    lab.innerHTML = `<input type="checkbox" id="${id}" data-overlay="${o.name}"${o.on ? ' checked' : ''}> ${o.name}`;
    ovBox.appendChild(lab);
    const box = lab.querySelector('input');
    const apply = () => scene.classList.toggle(`hide-${o.name}`, !box.checked);
    box.addEventListener('change', apply);
    apply();
  }
  if (D.note) $('note').textContent = D.note;

  // ---- the state timeline ----
  const stateNames = D.states.map((s) => s[0]);
  const stateColor = {};
  D.states.forEach((s) => { stateColor[s[0]] = s[1]; });
  const tl = $('timeline');
  const TL = {left: 92, right: 12, rowH: 15, gap: 3, top: 4, teamH: 16};
  const lastStep = Math.max(1, D.last_step);
  const firstStep = kept[0];
  let tlW = 600;
  const xOf = (s) => TL.left + (s - firstStep) / Math.max(1, lastStep - firstStep) * (tlW - TL.left - TL.right);
  const stepOfX = (x) => Math.round(firstStep + (x - TL.left) / (tlW - TL.left - TL.right) * (lastStep - firstStep));
  const rowY = (a) => TL.top + TL.teamH + TL.gap + a * (TL.rowH + TL.gap);
  const markerShape = {
    fail: (x, y) => `<path d="M${x - 4} ${y - 4}L${x + 4} ${y + 4}M${x - 4} ${y + 4}L${x + 4} ${y - 4}" stroke="#000" stroke-width="2.2"/>`,
    seen: (x, y) => `<path d="M${x} ${y - 5}L${x + 4.5} ${y + 4}L${x - 4.5} ${y + 4}Z" fill="#ffd400" stroke="#6b5800"/>`,
    resight: (x, y) => `<path d="M${x} ${y - 5}L${x + 4.5} ${y + 4}L${x - 4.5} ${y + 4}Z" fill="#fff" stroke="#6b5800" stroke-width="1.4"/>`,
    team_seen: (x, y) => `<path d="M${x} ${y - 6}L${x + 5} ${y}L${x} ${y + 6}L${x - 5} ${y}Z" fill="#ffd400" stroke="#6b5800"/>`,
    teleport: (x, y) => `<path d="M${x - 5} ${y}L${x + 5} ${y}M${x + 1} ${y - 4}L${x + 5} ${y}L${x + 1} ${y + 4}" stroke="#c0008a" stroke-width="2" fill="none"/>`,
    leader: (x, y) => `<circle cx="${x}" cy="${y}" r="3.6" fill="none" stroke="#e6a800" stroke-width="2"/>`,
    capture: (x, y) => `<path d="M${x} ${y - 6}L${x + 1.8} ${y - 1.8}L${x + 6} ${y - 1.5}L${x + 2.7} ${y + 1.5}L${x + 3.7} ${y + 6}L${x} ${y + 3.4}L${x - 3.7} ${y + 6}L${x - 2.7} ${y + 1.5}L${x - 6} ${y - 1.5}L${x - 1.8} ${y - 1.8}Z" fill="#e41a1c" stroke="#600"/>`,
    end: (x, y) => `<rect x="${x - 4}" y="${y - 4}" width="8" height="8" fill="#444"/>`,
  };
  function drawTimeline() {
    tlW = Math.max(320, $('timeline-box').clientWidth || 600);
    const h = rowY(nA) + 22;
    tl.setAttribute('width', tlW);
    tl.setAttribute('height', h);
    tl.setAttribute('viewBox', `0 0 ${tlW} ${h}`);
    const out = [];
    out.push(`<text x="4" y="${TL.top + TL.teamH - 4}" class="tl-label">team</text>`);
    out.push(`<rect x="${TL.left}" y="${TL.top}" width="${tlW - TL.left - TL.right}" height="${TL.teamH}" fill="#f4f4f4"/>`);
    D.spans.forEach((sp, a) => {
      const y = rowY(a);
      out.push(`<rect x="4" y="${y + 3}" width="9" height="9" fill="${esc(D.agents[a].color)}" class="tl-id" data-agent="${a}"/>` +
        `<text x="17" y="${y + TL.rowH - 3}" class="tl-label" fill="${esc(D.agents[a].color)}">${esc(D.agents[a].label)}</text>`);
      out.push(`<g class="tl-row" data-agent="${a}">`);
      for (const [si, from, to] of sp) {
        const x0 = xOf(from), x1 = Math.max(x0 + 0.6, xOf(Math.min(to + 1, lastStep)));
        const name = stateNames[si];
        out.push(`<rect class="band" x="${x0.toFixed(2)}" y="${y}" width="${(x1 - x0).toFixed(2)}" height="${TL.rowH}" ` +
          `fill="${stateColor[name]}" data-state="${esc(name)}"><title>${esc(D.agents[a].label)}: ${esc(name)}, steps ${from}–${to}</title></rect>`);
      }
      out.push('</g>');
    });
    for (const e of D.events) {
      if (e.kind === 'state') continue;  // the bands show them; the events list names them
      const x = xOf(e.step);
      const y = e.agent >= 0 ? rowY(e.agent) + TL.rowH / 2 : TL.top + TL.teamH / 2;
      const shape = markerShape[e.kind] || markerShape.end;
      out.push(`<g class="marker" data-step="${e.step}" data-kind="${e.kind}">${shape(x, y)}` +
        `<rect x="${x - 6}" y="${y - 7}" width="12" height="14" fill="transparent"/><title>step ${e.step}: ${esc(e.text)}</title></g>`);
    }
    // The step axis.
    const ay = rowY(nA) + 2;
    out.push(`<line x1="${TL.left}" y1="${ay}" x2="${tlW - TL.right}" y2="${ay}" stroke="#999"/>`);
    const span = lastStep - firstStep;
    const raw = span / 8, mag = Math.pow(10, Math.floor(Math.log10(Math.max(1, raw))));
    const stepT = [1, 2, 5, 10].map((m) => m * mag).find((v) => v >= raw) || mag * 10;
    for (let s = Math.ceil(firstStep / stepT) * stepT; s <= lastStep; s += stepT) {
      const x = xOf(s);
      out.push(`<line x1="${x}" y1="${ay}" x2="${x}" y2="${ay + 4}" stroke="#999"/><text x="${x}" y="${ay + 15}" class="tl-tick">${s}</text>`);
    }
    out.push(`<line id="tl-cursor" x1="0" y1="${TL.top - 2}" x2="0" y2="${ay}" stroke="#000" stroke-width="1.5"/>`);
    tl.innerHTML = out.join('');
    if (cur >= 0) moveCursors(kept[cur]);
  }
  function moveCursors(step) {
    const c = document.getElementById('tl-cursor');
    if (c) { const x = xOf(step); c.setAttribute('x1', x); c.setAttribute('x2', x); }
    for (const p of plotEls) {
      const t = step * D.dt;
      const x = p.d.x0 + (t - p.d.t0) / Math.max(1e-300, p.d.t1 - p.d.t0) * (p.d.x1 - p.d.x0);
      p.cursor.setAttribute('x1', x);
      p.cursor.setAttribute('x2', x);
    }
  }
  let tlDrag = false;
  function tlJump(ev) {
    const m = ev.target.closest && ev.target.closest('.marker');
    if (m && !tlDrag) { goStep(+m.getAttribute('data-step')); return; }
    const r = tl.getBoundingClientRect();
    const x = (ev.clientX - r.left) / r.width * tlW;
    if (x < TL.left - 4) return;
    goStep(stepOfX(x));
  }
  tl.addEventListener('pointerdown', (ev) => { tlJump(ev); tlDrag = true; tl.setPointerCapture(ev.pointerId); });
  tl.addEventListener('pointermove', (ev) => { if (tlDrag && ev.buttons) tlJump(ev); });
  tl.addEventListener('pointerup', () => { tlDrag = false; });
  window.addEventListener('resize', drawTimeline);
  const lg = [];
  for (const s of D.states) lg.push(`<span class="lg"><span class="chip" style="background:${s[1]}"></span>${esc(s[0])}</span>`);
  const mk = {team_seen: 'T first seen', seen: 'robot has T', resight: 'has T again', fail: 'failure', teleport: 'moved by hand', leader: 'leader change', capture: 'capture', end: 'end'};
  const kinds = new Set(D.events.map((e) => e.kind));
  for (const k of Object.keys(mk)) {
    if (kinds.has(k)) lg.push(`<span class="lg"><svg width="14" height="14" viewBox="-7 -7 14 14">${markerShape[k](0, 0)}</svg>${mk[k]}</span>`);
  }
  $('timeline-legend').innerHTML = lg.join('');

  // ---- events ----
  const evList = $('events');
  for (const e of D.events) {
    const li = document.createElement('li');
    li.setAttribute('data-kind', e.kind);
    li.setAttribute('data-step', e.step);
    li.setAttribute('data-agent', e.agent);
    if (e.state) li.setAttribute('data-state', e.state);
    li.innerHTML = `<a href="#step=${e.step}" data-step="${e.step}">step ${e.step}</a> `;
    if (e.agent >= 0 && D.agents[e.agent]) li.append(colorChip(D.agents[e.agent].color), ' ');
    li.append(e.text);
    evList.appendChild(li);
  }
  if (!D.events.length) evList.innerHTML = '<li class="note">none</li>';
  evList.addEventListener('click', (ev) => {
    const a = ev.target.closest('a[data-step]');
    if (!a) return;
    ev.preventDefault();
    goStep(+a.getAttribute('data-step'));
  });

  // ---- time plots (DDR runs) ----
  const plotEls = [];
  for (const p of D.plots) {
    const div = document.createElement('div');
    div.className = 'plot';
    div.setAttribute('data-column', p.column);
    div.innerHTML = p.svg;
    const svg = div.querySelector('svg');
    svg.removeAttribute('width');
    svg.removeAttribute('height');
    const cursor = document.createElementNS(SVGNS, 'line');
    cursor.setAttribute('y1', p.y0);
    cursor.setAttribute('y2', p.y1);
    cursor.setAttribute('class', 'plot-cursor');
    svg.appendChild(cursor);
    svg.addEventListener('click', (ev) => {
      const r = svg.getBoundingClientRect();
      const vbw = svg.viewBox.baseVal.width || r.width;
      const x = (ev.clientX - r.left) / r.width * vbw;
      const t = p.t0 + (x - p.x0) / (p.x1 - p.x0) * (p.t1 - p.t0);
      goStep(Math.round(t / D.dt));
    });
    $('plots').appendChild(div);
    plotEls.push({d: p, cursor});
  }

  // ---- controls ----
  const slider = $('slider');
  slider.max = nK - 1;
  slider.addEventListener('input', () => { stop(); goIndex(+slider.value); });
  const step = (d) => { stop(); goIndex((cur < 0 ? 0 : cur) + d); };
  $('first').onclick = () => { stop(); goIndex(0); };
  $('last').onclick = () => { stop(); goIndex(nK - 1); };
  $('prev').onclick = () => step(-1);
  $('next').onclick = () => step(1);
  let playing = false, lastT = 0, acc = 0, busy = false;
  function stop() { playing = false; $('play').classList.remove('on'); }
  function play() {
    if (cur >= nK - 1) goIndex(0);
    playing = true;
    $('play').classList.add('on');
    lastT = performance.now();
    acc = 0;
    requestAnimationFrame(tick);
  }
  async function tick(now) {
    if (!playing) return;
    acc += (now - lastT) / 1000 * +$('speed').value;
    lastT = now;
    if (!busy && acc >= 1) {
      const n = Math.floor(acc);
      acc -= n;
      const k = Math.min(nK - 1, cur + n);
      busy = true;
      await goIndex(k);
      busy = false;
      if (k >= nK - 1) { stop(); return; }
    }
    requestAnimationFrame(tick);
  }
  $('play').onclick = () => (playing ? stop() : play());
  document.addEventListener('keydown', (ev) => {
    const t = ev.target;
    if (t && (t.tagName === 'SELECT' || (t.tagName === 'INPUT' && t.type !== 'range' && t.type !== 'checkbox'))) return;
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    const big = ev.shiftKey ? 10 : 1;
    switch (ev.key) {
      case 'ArrowRight': step(big); break;
      case 'ArrowLeft': step(-big); break;
      case ' ': case 'Spacebar': playing ? stop() : play(); break;
      case 'Home': stop(); goIndex(0); break;
      case 'End': stop(); goIndex(nK - 1); break;
      case 'Escape': select(-1); return;
      default: return;
    }
    ev.preventDefault();
  });
  function fromHash() {
    const m = /(?:^#|&)step=(-?\d+)/.exec(location.hash);
    return m ? +m[1] : null;
  }
  window.addEventListener('hashchange', () => {
    const s = fromHash();
    if (s !== null && (cur < 0 || s !== kept[cur])) { stop(); goStep(s); }
  });

  // ---- facts ----
  const frameSteps = D.frames ? new Set(D.frames.steps) : null;
  // File content as data only: text nodes and <b> elements, never markup.
  const facts = [['world ', [D.world]], ['team ', [D.strategy], ' vs evader ', [D.evader_strategy]],
    [`seed ${D.seed}`], [`${D.steps_total} steps (last ${D.last_step}, dt ${D.dt} s)`]];
  if (D.outcome) facts.push(['outcome ', [D.outcome], Number.isInteger(D.capture_step) ? ` at step ${D.capture_step}` : '']);
  if (D.every > 1) facts.push([`every ${D.every}th step kept (${nK} steps)`]);
  const factsBox = $('facts');
  factsBox.textContent = '';
  facts.forEach((parts, i) => {
    if (i) factsBox.append(' · ');
    for (const part of parts) {
      if (Array.isArray(part)) {
        const b = document.createElement('b');
        b.textContent = String(part[0]);
        factsBox.append(b);
      } else {
        factsBox.append(part);
      }
    }
  });

  // ---- start ----
  window.hunt = {
    data: D,
    keptSteps: kept,
    goto: goStep,
    gotoIndex: goIndex,
    step: () => (cur < 0 ? null : kept[cur]),
    viewAt: (s) => viewAt(keptIndexOf(s)),
    select,
    selected: () => selected,
    play, stop,
  };
  marks.setup = performance.now();
  drawTimeline();
  marks.timeline = performance.now();
  const h = fromHash();
  goIndex(h === null ? 0 : keptIndexOf(h)).then(() => {
    window.huntReady = true;
    window.huntReadyAt = performance.now();
    document.body.classList.add('ready');
    // The other chunks, in the background, nearest first.
    const order = [];
    const c0 = chunkOf(cur);
    for (let d = 1; d < D.chunks.length; d++) {
      if (c0 + d < D.chunks.length) order.push(c0 + d);
      if (c0 - d >= 0) order.push(c0 - d);
    }
    let i = 0;
    const next = () => {
      if (i >= order.length) return;
      loadChunk(order[i++]).then(() => setTimeout(next, 0));
    };
    setTimeout(next, 50);
  });
})();
