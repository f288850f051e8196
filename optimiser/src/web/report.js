// The optimise report's interactive parts, driven by the REPORT data the page embeds: the
// Pareto plot (or scatter matrix), parallel coordinates with brushing, a sortable and
// filterable design table, and the panel of the selected design. Charts are plotly.js.
(function () {
  'use strict';
  const R = REPORT;
  const nObj = R.objectives.length;
  const designs = R.designs;

  function sig4(v) {
    if (v === null || v === undefined) return '';
    if (!Number.isFinite(v)) return String(v);
    if (v === 0) return '0';
    const m = Math.floor(Math.log10(Math.abs(v)));
    if (m >= 4) return String(Number(v.toPrecision(4)));
    return v.toFixed(Math.max(0, 3 - m));
  }
  // A design variable's value: a discrete one (clicks) as the multiple of its step it is.
  function varText(k, v) {
    const h = R.variables[k].step;
    if (h && Number.isFinite(v) && Math.abs(Math.round(v / h) * h - v) <= 1e-9 * h) return String(Number(v.toPrecision(12)));
    return sig4(v);
  }
  // A variable's name with what it means, where the FMU says.
  const varLabel = k => R.variables[k].name + (R.variables[k].description ? ' (' + R.variables[k].description + ')' : '');
  function esc(s) {
    return String(s).replace(/[&<>"]/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c]));
  }
  const shownRaw = (k, v) => v * R.raw[k].factor + R.raw[k].offset;
  const rawLabel = k => R.raw[k].name + (R.raw[k].unit && R.raw[k].unit !== '1' ? ' [' + R.raw[k].unit + ']' : '');
  const setupsOf = i => R.setups.filter(s => s.index === i).map(s => s.name);
  const setupByName = n => R.setups.find(s => s.name === n);
  // On a bound: within R.bound_tolerance of the variable's range (as the setup pages say).
  function boundOf(k, v) {
    const b = R.variables[k], tol = R.bound_tolerance * (b.upper - b.lower);
    return Math.abs(v - b.lower) <= tol ? 'lower bound' : Math.abs(v - b.upper) <= tol ? 'upper bound' : '';
  }

  function hoverText(d) {
    const lines = [];
    R.objectives.forEach((o, k) => lines.push('<b>' + esc(o.name) + ' = ' + sig4(d.f[k]) + '</b>'));
    R.raw.forEach((r, k) => lines.push(esc(rawLabel(k)) + ' = ' + sig4(shownRaw(k, d.raw[k]))));
    R.variables.forEach((v, k) => lines.push(esc(v.name) + ' = ' + varText(k, d.x[k])));
    return lines.join('<br>');
  }

  // ---------------------------------------------------------------- Pareto plot
  const paretoDiv = document.getElementById('pareto');
  const frontText = designs.map(hoverText);
  function paretoTraces() {
    const traces = [];
    if (nObj === 2) {
      traces.push({
        type: 'scatter', mode: 'markers', name: 'Pareto front', x: designs.map(d => d.f[0]),
        y: designs.map(d => d.f[1]), text: frontText, customdata: designs.map((_, i) => i),
        hovertemplate: '%{text}<extra>Pareto front</extra>', marker: {color: R.front_colour, size: 7},
      });
      R.setups.forEach(s => traces.push({
        type: 'scatter', mode: 'markers', name: s.name, x: [s.f[0]], y: [s.f[1]],
        text: [hoverText(s)], customdata: [s.index], hovertemplate: '%{text}<extra>' + s.name + '</extra>',
        marker: {color: s.colour, size: 15, symbol: 'diamond', line: {color: '#fff', width: 1}},
      }));
    } else {
      const dims = pts => R.objectives.map((o, k) => ({label: o.name, values: pts.map(p => p.f[k])}));
      traces.push({
        type: 'splom', name: 'Pareto front', dimensions: dims(designs), text: frontText,
        customdata: designs.map((_, i) => i), hovertemplate: '%{text}<extra>Pareto front</extra>',
        marker: {color: R.front_colour, size: 5}, showupperhalf: false, diagonal: {visible: false},
      });
      R.setups.forEach(s => traces.push({
        type: 'splom', name: s.name, dimensions: dims([s]), text: [hoverText(s)], customdata: [s.index],
        hovertemplate: '%{text}<extra>' + s.name + '</extra>', showupperhalf: false, diagonal: {visible: false},
        marker: {color: s.colour, size: 13, symbol: 'diamond'},
      }));
    }
    return traces;
  }
  const paretoLayout = nObj === 2
    ? {title: {text: 'Pareto front: click a point for its setup'}, hovermode: 'closest',
       xaxis: {title: {text: R.objectives[0].label}}, yaxis: {title: {text: R.objectives[1].label}},
       height: 520, margin: {t: 90}}
    : {title: {text: 'Scatter matrix of the objectives: click a point for its setup'}, hovermode: 'closest',
       height: Math.max(520, 200 * nObj), dragmode: 'select', margin: {t: 90}};
  // (The top margin keeps the title clear of plotly's toolbar, which sits at the top right.)
  if (paretoDiv) {
    Plotly.newPlot(paretoDiv, paretoTraces(), paretoLayout, {responsive: true, displaylogo: false});
    paretoDiv.on('plotly_click', ev => {
      const p = ev.points && ev.points[0];
      if (!p) return;
      const trace = p.data.name;
      const s = setupByName(trace);
      if (s) select(s.index, s.name); else select(p.customdata, null);
    });
  }

  // ---------------------------------------------------------------- parallel coordinates
  const parDiv = document.getElementById('parallel');
  const parDims = [];
  R.variables.forEach((v, k) => parDims.push({label: v.name.replace(/^damper\./, ''), range: [v.lower, v.upper],
    values: designs.map(d => d.x[k]), key: 'x' + k}));
  // An objective's axis spans its values, its ends rounded outwards to a step of the order of
  // the span (0.82156 .. 1.00412 becomes 0.8 .. 1.1), so the axis-end labels stay short.
  const niceRange = values => {
    const finite = values.filter(Number.isFinite);
    if (!finite.length) return undefined;
    const lo = Math.min(...finite), hi = Math.max(...finite);
    const span = hi - lo || Math.abs(hi) || 1;
    const step = Math.pow(10, Math.floor(Math.log10(span)));
    const round = v => Number(v.toPrecision(12));
    return [round(Math.floor(lo / step) * step), round(Math.ceil(hi / step) * step)];
  };
  R.objectives.forEach((o, k) => {
    const values = designs.map(d => d.f[k]);
    parDims.push({label: o.name, values, range: niceRange(values), key: 'f' + k});
  });
  let brushed = designs.map(() => true);
  if (parDiv) {
    Plotly.newPlot(parDiv, [{
      // The axes keep the left 88 % of the plot; the colour bar stands in the rest, clear of
      // the last axis and its labels.
      type: 'parcoords', domain: {x: [0, 0.88]},
      dimensions: parDims.map(d => ({label: d.label, values: d.values, range: d.range})),
      line: {color: designs.map(d => d.f[0]), colorscale: 'Viridis', showscale: true,
             colorbar: {title: {text: R.objectives[0].name, side: 'right'}, x: 0.95, xanchor: 'left'}},
    }], {title: {text: 'Design variables and objectives of the Pareto-optimal designs: drag along an axis to filter'},
         height: 460, margin: {l: 70, r: 70, t: 90}}, {responsive: true, displaylogo: false});
    parDiv.on('plotly_restyle', () => {
      const dims = parDiv.data[0].dimensions;
      brushed = designs.map((d, i) => dims.every((dim, k) => {
        const c = dim.constraintrange;
        if (!c || c.length === 0) return true;
        const ranges = Array.isArray(c[0]) ? c : [c];
        const v = parDims[k].values[i];
        return ranges.some(r => v >= r[0] && v <= r[1]);
      }));
      renderTable();
      if (paretoDiv) Plotly.restyle(paretoDiv, {'marker.opacity': [designs.map((_, i) => brushed[i] ? 1 : 0.12)]}, [0]);
    });
  }

  // ---------------------------------------------------------------- design table
  const table = document.getElementById('designs');
  const columns = [{title: 'row', value: (d, i) => i + 1, numeric: true},
                   {title: 'setup', value: (d, i) => setupsOf(i).join(' '), numeric: false}];
  R.objectives.forEach((o, k) => columns.push({title: o.name, value: d => d.f[k], numeric: true}));
  R.raw.forEach((r, k) => columns.push({title: rawLabel(k), value: d => shownRaw(k, d.raw[k]), numeric: true}));
  R.variables.forEach((v, k) => columns.push({title: v.name, value: d => d.x[k], numeric: true, variable: k}));
  let sortColumn = 2, sortAscending = true, selectedRow = -1;
  const filters = columns.map(() => '');

  function passes(text, v, numeric) {
    text = text.trim();
    if (!text) return true;
    if (!numeric) return String(v).toLowerCase().includes(text.toLowerCase());
    let m = text.match(/^(-?[\d.eE+-]+)\s*\.\.\s*(-?[\d.eE+-]+)$/);
    if (m) return v >= Number(m[1]) && v <= Number(m[2]);
    m = text.match(/^(<=|>=|<|>|=)?\s*(-?[\d.eE+-]+)$/);
    if (!m) return true;
    const x = Number(m[2]);
    switch (m[1]) {
      case '<': return v < x; case '<=': return v <= x; case '>': return v > x; case '>=': return v >= x;
      default: return Math.abs(v - x) <= 5e-4 * Math.max(1, Math.abs(x));
    }
  }
  function renderTable() {
    if (!table) return;
    let rows = designs.map((d, i) => i).filter(i => brushed[i] &&
      columns.every((c, k) => passes(filters[k], c.value(designs[i], i), c.numeric)));
    const col = columns[sortColumn];
    rows.sort((a, b) => {
      const va = col.value(designs[a], a), vb = col.value(designs[b], b);
      const c = col.numeric ? va - vb : String(va).localeCompare(String(vb));
      return sortAscending ? c : -c;
    });
    const body = rows.map(i => {
      const d = designs[i];
      const names = setupsOf(i);
      const cls = (names.length ? 'named' : '') + (i === selectedRow ? ' selected' : '');
      const cells = columns.map((c, k) => {
        if (k === 1) return '<td>' + names.map(n => '<span class="badge" style="background:' +
          setupByName(n).colour + '">' + esc(n) + '</span>').join('') + '</td>';
        const v = c.value(d, i);
        const onBound = c.variable !== undefined && boundOf(c.variable, v) !== '';
        const text = c.variable !== undefined ? varText(c.variable, v) : sig4(v);
        return '<td' + (onBound ? ' class="bound" title="on a bound"' : '') + '>' + (c.numeric && k > 0 ? text : esc(v)) + '</td>';
      });
      return '<tr data-i="' + i + '" class="' + cls + '">' + cells.join('') + '</tr>';
    }).join('');
    table.querySelector('tbody').innerHTML = body;
    const count = document.getElementById('count');
    if (count) count.textContent = rows.length + ' of ' + designs.length + ' designs shown';
  }
  if (table) {
    const head = '<tr>' + columns.map((c, k) => '<th class="sortable" data-k="' + k + '">' + esc(c.title) + '</th>').join('') + '</tr>' +
      '<tr>' + columns.map((c, k) => '<th><input class="filter" data-k="' + k + '" placeholder="' +
        (c.numeric ? '&lt;0.9, 1..2' : 'set1') + '"></th>').join('') + '</tr>';
    table.innerHTML = '<thead>' + head + '</thead><tbody></tbody>';
    table.querySelectorAll('th.sortable').forEach(th => th.addEventListener('click', () => {
      const k = Number(th.dataset.k);
      if (k === sortColumn) sortAscending = !sortAscending; else { sortColumn = k; sortAscending = true; }
      renderTable();
    }));
    table.querySelectorAll('input.filter').forEach(inp => inp.addEventListener('input', () => {
      filters[Number(inp.dataset.k)] = inp.value;
      renderTable();
    }));
    table.querySelector('tbody').addEventListener('click', ev => {
      const tr = ev.target.closest('tr');
      if (tr) select(Number(tr.dataset.i), null);
    });
    renderTable();
  }

  // ---------------------------------------------------------------- selected design
  function select(i, name) {
    const panel = document.getElementById('selected');
    if (!panel) return;
    const s = name ? setupByName(name) : null;
    const d = s || designs[i];
    if (!d) return;
    selectedRow = (i === undefined || i === null) ? -1 : i;
    const names = s ? [s.name] : setupsOf(i);
    let html = '<h3>' + (names.length ? names.map(esc).join(', ') : 'Pareto row ' + (i + 1)) + '</h3>';
    const links = names.map(setupByName).filter(x => x && x.page).map(x =>
      '<a href="' + esc(x.page) + '">setup page of ' + esc(x.name) + ': damper forces, curves and time responses</a>');
    if (links.length) html += '<p>' + links.join('<br>') + '</p>';
    if (selectedRow >= 0) html += '<p class="note">Simulate it: <code>orca-opt simulate --design ' + esc(R.folder) +
      '/pareto.csv:' + (selectedRow + 1) + '</code></p>';
    html += '<table><thead><tr><th>quantity</th><th>value</th><th></th></tr></thead><tbody>';
    R.objectives.forEach((o, k) => { html += '<tr><td>' + esc(o.label) + '</td><td>' + sig4(d.f[k]) + '</td><td></td></tr>'; });
    R.raw.forEach((r, k) => { html += '<tr><td>' + esc(rawLabel(k)) + '</td><td>' + sig4(shownRaw(k, d.raw[k])) + '</td><td></td></tr>'; });
    R.variables.forEach((v, k) => {
      const b = boundOf(k, d.x[k]);
      html += '<tr><td>' + esc(varLabel(k)) + '</td><td>' + varText(k, d.x[k]) + '</td><td class="bound">' + b + '</td></tr>';
    });
    panel.innerHTML = html + '</tbody></table>';
    renderTable();
  }
  const first = R.setups.find(s => s.index >= 0);
  if (first) select(first.index, first.name);
  window.orcaReport = {select: select, rendered: () => document.querySelectorAll('.js-plotly-plot').length};
})();
