// Draws the charts of a campaign's report.html with echarts from the JSON block #iwdsim-data
// (docs/report.md, "The campaign report"). src/report/campaign_report.cpp lays out one
// <div id="chart-ID"> per entry of data.charts and fills the entry with what its chart needs.
// Sets window.__iwdsimReport = {ready, charts: [{id, points}], errors} when every chart has drawn,
// as report.js does for the run report.
(function () {
  'use strict';
  const tStart = performance.now();
  const data = JSON.parse(document.getElementById('iwdsim-data').textContent);
  const P = data.points;
  const state = { ready: false, charts: [], errors: [], timing_ms: { parse: performance.now() - tStart } };
  window.__iwdsimReport = state;
  const charts = [];
  // Design points: the same colour in every chart.
  const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
    '#7f7f7f', '#bcbd22', '#17becf'];
  const colour = (p) => palette[p % palette.length];
  const finite = (x) => typeof x === 'number' && Number.isFinite(x);
  const fmt = (x) => (finite(x) ? Number(x.toPrecision(4)).toString() : '–');
  // Up to 8 design points are told on the category axis by their key values, more by name only
  // (the tables say which is which).
  const axisLabels = P.length <= 8 ? P.map((p) => p.axis) : P.map((p) => p.name);
  const axisLines = P.length <= 8 ? Math.max(...P.map((p) => p.axis.split('\n').length)) : 1;
  const pointName = (p) => P[p].name + ' ' + P[p].design;
  // A legend of every design point, wrapped onto as many rows as the chart's width needs (up to
  // 4; more scroll): its height moves the plot down, so that the two never overlap.
  function legend(id, top) {
    const width = Math.max(200, document.getElementById('chart-' + id).clientWidth - 20);
    let rows = 1, x = 0;
    for (let p = 0; p < P.length; ++p) {
      const w = 7 * pointName(p).length + 40;
      if (x > 0 && x + w > width) { ++rows; x = 0; }
      x += w;
    }
    const scroll = rows > 4;
    rows = Math.min(rows, scroll ? 1 : 4);
    return { option: { type: scroll ? 'scroll' : 'plain', top, left: 10, right: 10, itemGap: 12,
      textStyle: { fontSize: 11 } }, height: 22 * rows };
  }

  function make(id, option, points) {
    const el = document.getElementById('chart-' + id);
    const chart = echarts.init(el, null, { renderer: 'canvas' });
    chart.setOption(Object.assign({ animation: false }, option));
    charts.push(chart);
    state.charts.push({ id, points });
    return chart;
  }

  // Percentile q of sorted values, Hyndman–Fan type 7 (as campaign.json's, src/campaign/stats.hpp).
  function quantile(sorted, q) {
    const h = (sorted.length - 1) * q, lo = Math.floor(h);
    return lo + 1 < sorted.length ? sorted[lo] + (h - lo) * (sorted[lo + 1] - sorted[lo]) : sorted[lo];
  }
  // A route's sideways offset in its design point's column: spread evenly, the same every time.
  const jitter = (r) => (((r * 0.6180339887) % 1) - 0.5) * 0.36;

  const title = (text, subtext) => ({ text, subtext, left: 10, top: 4, textStyle: { fontSize: 13 },
    subtextStyle: { fontSize: 11 } });
  // An error bar from (x, lo) to (x, hi) with caps, for a custom series.
  const errorBar = (stroke, cap) => (params, api) => {
    const a = api.coord([api.value(0), api.value(1)]), b = api.coord([api.value(0), api.value(2)]);
    const style = { stroke, lineWidth: 1.6 };
    return { type: 'group', children: [
      { type: 'line', shape: { x1: a[0], y1: a[1], x2: b[0], y2: b[1] }, style },
      { type: 'line', shape: { x1: a[0] - cap, y1: a[1], x2: a[0] + cap, y2: a[1] }, style },
      { type: 'line', shape: { x1: b[0] - cap, y1: b[1], x2: b[0] + cap, y2: b[1] }, style },
    ] };
  };

  function distribution(c) {
    const boxes = [], strip = [], mean = [], ci = [];
    let n = 0;
    c.values.forEach((vals, p) => {
      const v = vals.filter(finite).sort((a, b) => a - b);
      boxes.push(v.length ? { value: [0.05, 0.25, 0.5, 0.75, 0.95].map((q) => quantile(v, q)),
        itemStyle: { color: colour(p) + '33', borderColor: colour(p) } } : '-');
      vals.forEach((x, r) => { if (finite(x)) strip.push({ value: [p + jitter(r), x, data.routes[p][r]], itemStyle: { color: colour(p) } }); });
      n += v.length;
      const [m, lo, hi] = c.mean_ci[p];
      if (finite(m)) {
        mean.push([p + 0.3, m]);
        if (finite(lo) && finite(hi)) ci.push([p + 0.3, lo, hi, m]);
      }
    });
    make(c.id, {
      title: title(c.title),
      grid: { left: 72, right: 20, top: 40, bottom: 16 + 14 * axisLines },
      tooltip: { trigger: 'item', confine: true, formatter: (q) => {
        if (q.seriesName === 'box') {
          const d = q.value.slice(-5);
          return `${pointName(q.dataIndex)}<br>p5 ${fmt(d[0])}, Q1 ${fmt(d[1])}, median ${fmt(d[2])}, Q3 ${fmt(d[3])}, p95 ${fmt(d[4])} ${c.unit}`;
        }
        if (q.seriesName === 'route') return `${pointName(Math.round(q.value[0]))}, ${q.value[2]}: ${fmt(q.value[1])} ${c.unit}`;
        if (q.seriesName === 'mean ± 95 % CI') {
          const p = Math.round(q.value[0] - 0.3);
          const e = c.mean_ci[p];
          return `${pointName(p)}<br>mean ${fmt(e[0])} ${c.unit}, 95 % CI ${fmt(e[1])} … ${fmt(e[2])}`;
        }
        return '';
      } },
      xAxis: [
        { type: 'category', data: axisLabels, axisLabel: { interval: 0, fontSize: 11, lineHeight: 14 } },
        { type: 'value', min: -0.5, max: P.length - 0.5, show: false },
      ],
      yAxis: { type: 'value', name: `[${c.unit}]`, nameLocation: 'middle', nameGap: 56, scale: true,
        axisLine: { show: true, onZero: false } },
      series: [
        { type: 'boxplot', name: 'box', data: boxes, boxWidth: ['20%', '45%'] },
        { type: 'scatter', name: 'route', xAxisIndex: 1, symbolSize: 6, data: strip, z: 3 },
        { type: 'custom', name: 'mean ± 95 % CI', xAxisIndex: 1, renderItem: errorBar('#c00', 4),
          encode: { x: 0, y: [1, 2] }, data: ci, z: 4 },
        { type: 'scatter', name: 'mean ± 95 % CI', xAxisIndex: 1, symbol: 'diamond', symbolSize: 9,
          itemStyle: { color: '#c00' }, data: mean, z: 5 },
      ],
    }, n);
  }

  function heatmap(c) {
    const ds = c.speed_max_rpm / c.speed_bins, dt = 2 * c.torque_max_nm / c.torque_bins;
    const cells = c.cells.map(([i, j, s]) => [(i + 0.5) * ds, -c.torque_max_nm + (j + 0.5) * dt, s]);
    const render = (params, api) => {
      const a = api.coord([api.value(0) - ds / 2, api.value(1) + dt / 2]);
      const b = api.coord([api.value(0) + ds / 2, api.value(1) - dt / 2]);
      return { type: 'rect', shape: { x: a[0], y: a[1], width: b[0] - a[0], height: b[1] - a[1] },
        style: { fill: api.visual('color') } };
    };
    const routes = data.routes[c.point].length;
    make(c.id, {
      title: title(c.title, `${fmt(c.total_s)} s over ${routes} route${routes === 1 ? '' : 's'}` +
        (finite(c.out_of_frame_s) && c.out_of_frame_s > 0 ? `, ${fmt(c.out_of_frame_s)} s outside the frame (in the edge cells)` : '')),
      grid: { left: 72, right: 96, top: 62, bottom: 50 },
      tooltip: { trigger: 'item', formatter: (p) => `${p.value[0].toFixed(0)} rpm, ${p.value[1].toFixed(0)} N·m: ${p.value[2].toFixed(2)} s` },
      xAxis: { type: 'value', name: 'rotor speed [rpm]', nameLocation: 'middle', nameGap: 28, min: 0, max: c.speed_max_rpm },
      yAxis: { type: 'value', name: 'torque · sign ω [N·m]', nameLocation: 'middle', nameGap: 52,
        min: -c.torque_max_nm, max: c.torque_max_nm },
      visualMap: { type: 'continuous', dimension: 2, min: 0, max: c.scale_max_s || 1, right: 8, top: 'middle',
        itemHeight: 180, text: ['s', ''], calculable: true, seriesIndex: 0,
        inRange: { color: ['#f7fbff', '#6baed6', '#2171b5', '#08306b', '#e6550d'] } },
      dataZoom: [{ type: 'inside', xAxisIndex: 0 }, { type: 'inside', yAxisIndex: 0 }],
      series: [{ type: 'custom', name: 'time', renderItem: render, encode: { x: 0, y: 1 }, data: cells }],
    }, cells.length);
  }

  // The window lengths as a category axis; each design point's bars a little beside the others'.
  function s2(c) {
    const W = c.windows_s;
    const wlabel = (w) => (w >= 60 ? `${w / 60} min` : `${w} s`);
    const shift = (p) => (P.length > 1 ? (p - (P.length - 1) / 2) * Math.min(0.12, 0.6 / P.length) : 0);
    const series = [];
    let n = 0;
    c.points.forEach((rows, p) => {
      const at = (w) => W.indexOf(w) + shift(p);
      const name = pointName(p);
      series.push({ type: 'line', name, xAxisIndex: 1, symbolSize: 7, color: colour(p),
        data: rows.filter((r) => finite(r[2])).map((r) => [at(r[0]), r[2], r[0], r[1], r[3], r[4]]) });
      series.push({ type: 'custom', name, xAxisIndex: 1, renderItem: errorBar(colour(p), 4), encode: { x: 0, y: [1, 2] },
        data: rows.filter((r) => finite(r[1]) && finite(r[3])).map((r) => [at(r[0]), r[1], r[3]]) });
      n += rows.length;
    });
    const lg = legend(c.id, 44);
    make(c.id, {
      title: title('S2 rating: largest moving-window RMS torque of any motor [N·m]', 'line: median over the routes (p50); bar: 5th to 95th percentile'),
      legend: lg.option,
      grid: { left: 72, right: 30, top: 56 + lg.height, bottom: 50 },
      tooltip: { trigger: 'item', formatter: (q) => q.seriesType === 'line'
        ? `${q.seriesName}<br>${wlabel(q.value[2])}: p5 ${fmt(q.value[3])}, p50 ${fmt(q.value[1])}, p95 ${fmt(q.value[4])} N·m (${q.value[5]} routes)`
        : q.seriesName },
      xAxis: [
        { type: 'category', data: W.map(wlabel), name: 'window length', nameLocation: 'middle', nameGap: 28 },
        { type: 'value', min: -0.5, max: W.length - 0.5, show: false },
      ],
      yAxis: { type: 'value', name: 'RMS torque [N·m]', nameLocation: 'middle', nameGap: 52, scale: true,
        axisLine: { show: true, onZero: false } },
      series,
    }, n);
  }

  function ci(c) {
    let n = 0;
    const series = c.points.map((rows, p) => {
      n += rows.length;
      return { type: 'line', name: pointName(p), color: colour(p), symbolSize: 6, data: rows };
    });
    const label = c.title.replace(/\s*\[[^\]]*\]\s*$/, '');
    const lg = legend(c.id, 44);
    make(c.id, {
      title: title(label, 'half width of its mean\'s 95 % confidence interval'),
      legend: lg.option,
      grid: { left: 72, right: 24, top: 56 + lg.height, bottom: 50 },
      tooltip: { trigger: 'axis', valueFormatter: (v) => `${fmt(v)} ${c.unit}` },
      xAxis: { type: 'value', name: 'routes n', nameLocation: 'middle', nameGap: 28, min: 2, minInterval: 1 },
      yAxis: { type: 'value', name: `half width [${c.unit}]`, nameLocation: 'middle', nameGap: 52, min: 0 },
      series,
    }, n);
  }

  const draw = { distribution, heatmap, s2, ci };
  for (const c of data.charts) {
    const t = performance.now();
    try { draw[c.kind](c); } catch (e) { state.errors.push(String(e && e.stack || e)); console.error(e); }
    state.timing_ms[c.id] = Math.round(performance.now() - t);
  }
  state.timing_ms.script_start = Math.round(tStart);
  window.addEventListener('resize', () => charts.forEach((ch) => ch.resize()));
  // Charts render synchronously with animation off; mark ready on the next frame.
  requestAnimationFrame(() => requestAnimationFrame(() => { state.ready = true; document.body.dataset.ready = '1'; }));
})();
