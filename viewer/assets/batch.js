// The batch page of `hunt view` (viewer/assets/batch.js, embedded into view.html at build time):
// sorts the aggregate table by a clicked column, numbers as numbers, empty cells last.
(function () {
  'use strict';
  const table = document.getElementById('agg');
  if (!table) { window.huntReady = true; window.huntReadyAt = performance.now(); return; }
  const body = table.tBodies[0];
  let sortedBy = -1, dir = 1;
  function value(tr, col) {
    const td = tr.querySelector(`td[data-col="${col}"]`);
    return td ? td.getAttribute('data-v') : '';
  }
  function sortBy(col) {
    dir = sortedBy === col ? -dir : 1;
    sortedBy = col;
    const rows = Array.from(body.rows);
    const numeric = rows.every((tr) => { const v = value(tr, col); return v === '' || isFinite(+v); });
    rows.sort((a, b) => {
      const x = value(a, col), y = value(b, col);
      if (x === '' || y === '') return (x === '') - (y === '');
      const c = numeric ? (+x) - (+y) : x.localeCompare(y, undefined, {numeric: true});
      return c * dir || (+a.getAttribute('data-point') - +b.getAttribute('data-point'));
    });
    for (const tr of rows) body.appendChild(tr);
    for (const th of table.tHead.rows[0].cells) th.classList.remove('asc', 'desc');
    table.tHead.querySelector(`th[data-col="${col}"]`).classList.add(dir > 0 ? 'asc' : 'desc');
  }
  for (const th of table.tHead.rows[0].cells) {
    if (th.classList.contains('nosort')) continue;
    th.addEventListener('click', () => sortBy(+th.getAttribute('data-col')));
  }
  window.huntSortBy = sortBy;
  window.huntReady = true;
  window.huntReadyAt = performance.now();
})();
