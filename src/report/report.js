// Draws the charts of report.html with echarts from the JSON block #iwdsim-data
// (docs/report.md §3).
// Sets window.__iwdsimReport = {ready, charts: [{id, points}], errors} when every chart has drawn.
(function () {
  'use strict';
  const tStart = performance.now();
  const data = JSON.parse(document.getElementById('iwdsim-data').textContent);
  const S = data.summary || {};
  const TS = data.timeseries || {};
  const R = data.route || {};
  // Column and key names of the output contract (sim/schema.hpp), as the report embeds them.
  const SC = data.schema;
  const wheelCol = (kind, w) => SC.wheel[kind][0] + w + SC.wheel[kind][1];
  const SK = SC.summary;
  const state = { ready: false, charts: [], errors: [], timing_ms: { parse: performance.now() - tStart } };
  window.__iwdsimReport = state;
  const charts = [];
  const base = {
    animation: false,
    grid: { left: 70, right: 70, top: 40, bottom: 70 },
    tooltip: { trigger: 'axis', axisPointer: { type: 'cross' } },
  };
  const zoom = [{ type: 'inside', xAxisIndex: 0 }, { type: 'slider', xAxisIndex: 0, height: 20, bottom: 10, showDataShadow: false }];
  const pairs = (ser) => ser.t.map((t, i) => [t, ser.v[i]]);
  const noData = (id, why) => {
    const el = document.getElementById('chart-' + id);
    el.classList.add('empty');
    el.textContent = why;
    state.charts.push({ id, points: 0, empty: why });
  };

  function make(id, option, points) {
    const el = document.getElementById('chart-' + id);
    const chart = echarts.init(el, null, { renderer: 'canvas' });
    chart.setOption(Object.assign({}, base, option));
    charts.push(chart);
    state.charts.push({ id, points });
    return chart;
  }

  // Plan view coloured by a road property: the points are split into colour classes, one fast
  // ("large") scatter series each, so 1500 points draw in a few ms; the legend names the classes.
  function routeMap(id, key, label, colors) {
    if (!R.present || !R.has_xy) return noData(id, 'route.csv has no plan-view geometry');
    const xs = R.x, ys = R.y, vals = R[key];
    const cx = (Math.min(...xs) + Math.max(...xs)) / 2, cy = (Math.min(...ys) + Math.max(...ys)) / 2;
    const half = 0.55 * Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 1);
    const lo = Math.min(...vals), hi = Math.max(...vals);
    const nc = colors.length, w = (hi - lo) / nc || 1;
    const classes = colors.map((c, i) => ({
      name: hi > lo ? `${label} ${(lo + i * w).toFixed(3)}–${(lo + (i + 1) * w).toFixed(3)}` : `${label} ${lo.toFixed(3)}`,
      type: 'scatter', symbolSize: 4, large: true, largeThreshold: 0, itemStyle: { color: c }, data: [] }));
    vals.forEach((v, i) => classes[Math.min(nc - 1, Math.floor((v - lo) / w))].data.push([xs[i], ys[i], v, R.s[i]]));
    // Only the classes with points: echarts' large scatter fails on an empty one (a constant
    // road has a single class).
    const used = classes.filter((c) => c.data.length > 0);
    make(id, {
      grid: { left: 70, right: 190, top: 30, bottom: 50 },
      tooltip: { trigger: 'axis', axisPointer: { type: 'cross' } },
      legend: { orient: 'vertical', right: 5, top: 'middle' },
      xAxis: { type: 'value', name: 'x [m]', min: Math.floor(cx - half), max: Math.ceil(cx + half) },
      yAxis: { type: 'value', name: 'y [m]', min: Math.floor(cy - half), max: Math.ceil(cy + half) },
      dataZoom: [{ type: 'inside', xAxisIndex: 0 }, { type: 'inside', yAxisIndex: 0 }],
      series: used,
    }, xs.length);
  }

  function curvature() {
    if (!R.present) return noData('curvature', 'no route.csv in the run directory');
    const k = pairs(R.curvature);
    make('curvature', {
      legend: { top: 5 },
      xAxis: { type: 'value', name: 's [m]' },
      yAxis: [{ type: 'value', name: 'k [1/m]' }, { type: 'value', name: 'μ, f [-]', min: 0, max: 1 }],
      dataZoom: zoom,
      series: [
        { name: 'curvature k', type: 'line', showSymbol: false, data: k },
        { name: 'μ_max', type: 'line', yAxisIndex: 1, showSymbol: false, data: R.s.map((s, i) => [s, R.mu[i]]) },
        { name: 'f', type: 'line', yAxisIndex: 1, showSymbol: false, data: R.s.map((s, i) => [s, R.f[i]]) },
      ],
    }, k.length + 2 * R.s.length);
  }

  // The road's profile: elevation (from route.csv's z_m), grade and, on a banked road, the
  // bank angle, both on the right axis.
  function profile() {
    if (!R.present || !R.z) return noData('profile', 'route.csv has no elevation');
    const series = [
      { name: 'elevation z', type: 'line', showSymbol: false, data: R.s.map((s, i) => [s, R.z[i]]) },
      { name: 'grade', type: 'line', yAxisIndex: 1, showSymbol: false, data: pairs(R.grade) },
    ];
    if (R.bank) series.push({ name: 'bank φ [rad]', type: 'line', yAxisIndex: 1, showSymbol: false, data: pairs(R.bank) });
    make('profile', {
      legend: { top: 5 },
      xAxis: { type: 'value', name: 's [m]' },
      yAxis: [{ type: 'value', name: 'z [m]', scale: true }, { type: 'value', name: 'grade, φ [-, rad]', scale: true }],
      dataZoom: zoom,
      series,
    }, series.reduce((n, x) => n + x.data.length, 0));
  }

  function timeChart(id, yName, series, extra) {
    let n = 0;
    const ser = series.map((s) => { n += s.data.length; return Object.assign({ type: 'line', showSymbol: false }, s); });
    make(id, Object.assign({
      legend: { top: 5, type: 'scroll', selector: [{ type: 'all', title: 'all' }, { type: 'inverse', title: 'invert' }] },
      xAxis: { type: 'value', name: 't [s]' },
      yAxis: { type: 'value', name: yName, scale: true },
      dataZoom: zoom,
      series: ser,
    }, extra || {}), n);
  }

  function speed() {
    const ra = S[SK.running_average];
    const series = [];
    const v = TS.present && TS.series[SC.columns.speed];
    if (v) series.push({ name: 'speed', data: pairs(v) });
    // The run's own running average (summary.json), not one recomputed from the record.
    if (ra && ra.t_s) {
      series.push({ name: 'running average s/t', data: ra.t_s.map((t, i) => [t, ra.avg_kmh[i]]) });
    }
    if (!series.length) return noData('speed', 'no time series and no running average recorded');
    if (ra && ra.final_kmh) {
      series[series.length - 1].markLine = { symbol: 'none', data: [{ yAxis: ra.final_kmh, name: 'final' }],
        label: { position: 'insideEndTop', formatter: `final ${ra.final_kmh.toFixed(1)} km/h` } };
    }
    timeChart('speed', 'v [km/h]', series);
  }

  // A trace run (its figure only exists then): the trace, the EPA band (±2 mph, ±1 s) and the
  // speed as driven.
  function trace() {
    if (!document.getElementById('chart-trace')) return;
    if (!TS.present) return noData('trace', 'no timeseries.csv (output.rate_hz = 0): see the table');
    const C = SC.columns;
    const band = { type: 'dashed', color: '#888', width: 1 };
    const series = [
      [C.band_low, 'band low', { lineStyle: band, color: '#888' }, (v) => Math.max(v, 0)],
      [C.band_high, 'band high', { lineStyle: band, color: '#888' }, (v) => v],
      [C.trace_speed, 'trace', { lineStyle: { color: '#2171b5', width: 2 }, color: '#2171b5' }, (v) => v],
      [C.speed, 'driven', { lineStyle: { color: '#e6550d', width: 1 }, color: '#e6550d' }, (v) => v],
    ].filter(([k]) => TS.series[k]).map(([k, name, style, f]) =>
      Object.assign({ name, data: TS.series[k].t.map((t, i) => [t, f(TS.series[k].v[i])]) }, style));
    timeChart('trace', 'v [km/h]', series);
  }

  // A vehicle with a battery (its figure only exists then): state of charge and terminal power.
  function battery() {
    if (!document.getElementById('chart-battery')) return;
    if (!TS.present) return noData('battery', 'no timeseries.csv (output.rate_hz = 0): see the table');
    const C = SC.columns;
    const p = TS.series[C.battery_power], soc = TS.series[C.battery_soc];
    if (!p || !soc) return noData('battery', 'no battery columns in timeseries.csv');
    let n = 0;
    const series = [
      { name: 'terminal power [kW]', data: pairs(p) },
      { name: 'state of charge', yAxisIndex: 1, data: pairs(soc) },
    ].map((s) => { n += s.data.length; return Object.assign({ type: 'line', showSymbol: false }, s); });
    make('battery', {
      legend: { top: 5 },
      xAxis: { type: 'value', name: 't [s]' },
      yAxis: [{ type: 'value', name: 'P [kW] (> 0 discharging)', scale: true },
        { type: 'value', name: 'SOC [-]', scale: true }],
      dataZoom: zoom,
      series,
    }, n);
  }

  function perWheel(id, kind, yName) {
    if (!TS.present) return noData(id, 'no timeseries.csv (output.rate_hz = 0): see the tables');
    const series = TS.wheels.filter((w) => TS.series[wheelCol(kind, w)])
      .map((w) => ({ name: w, data: pairs(TS.series[wheelCol(kind, w)]) }));
    timeChart(id, yName, series);
  }

  function coolant() {
    if (!TS.present) return noData('coolant', 'no timeseries.csv (output.rate_hz = 0): see the tables');
    const C = SC.columns;
    const nodes = [[C.t1, 'T1 radiator → motors']]
      .concat(TS.wheels.map((w) => [wheelCol('coolant_outlet', w), 'T2 ' + w]),
        [[C.t3, 'T3 motors → radiator'], [C.t4, 'T4 radiator']]);
    const series = nodes.filter(([k]) => TS.series[k]).map(([k, name]) => ({ name, data: pairs(TS.series[k]) }));
    if (!series.length) return noData('coolant', 'no cooling loop in this vehicle (cooling.enabled: false)');
    const c = S[SK.coolant] || {};
    if (series.length && c.target_outlet_c !== undefined) {
      series[0].markLine = { symbol: 'none', lineStyle: { type: 'dashed' },
        data: [{ yAxis: c.target_outlet_c, name: 'target' }, { yAxis: c.ambient_c, name: 'ambient' }],
        label: { formatter: (p) => `${p.name} ${p.value} °C` } };
    }
    timeChart('coolant', 'T [°C]', series);
  }

  function heatmap() {
    const H = S[SK.analysis] && S[SK.analysis].histogram;
    const V = S[SK.vehicle];
    if (!H || !V) return noData('heatmap', 'summary.json has no analysis.histogram / vehicle');
    const sel = document.getElementById('heatmap-unit');
    const units = ['all'].concat(Object.keys(H.per_motor));
    for (const u of units) {
      const o = document.createElement('option');
      o.value = u; o.textContent = u === 'all' ? 'mean of all motors' : u;
      sel.appendChild(o);
    }
    const ds = H.speed_max_rpm / H.speed_bins, dt = 2 * H.torque_max_nm / H.torque_bins;
    const cells = (u) => {
      const src = u === 'all' ? H.all : H.per_motor[u];
      const out = [];
      for (let i = 0; i < H.speed_bins; ++i) for (let j = 0; j < H.torque_bins; ++j) {
        const s = src[i * H.torque_bins + j];
        if (s > 0) out.push([(i + 0.5) * ds, -H.torque_max_nm + (j + 0.5) * dt, s]);
      }
      return out;
    };
    const env = V.envelope;
    const up = env.speed_rpm.map((w, i) => [w, env.torque_nm[i]]);
    const down = env.speed_rpm.map((w, i) => [w, -env.torque_nm[i]]);
    const maxOf = (c) => c.reduce((m, x) => Math.max(m, x[2]), 0);
    const render = (params, api) => {
      const a = api.coord([api.value(0) - ds / 2, api.value(1) + dt / 2]);
      const b = api.coord([api.value(0) + ds / 2, api.value(1) - dt / 2]);
      return { type: 'rect', shape: { x: a[0], y: a[1], width: b[0] - a[0], height: b[1] - a[1] },
        style: { fill: api.visual('color') } };
    };
    let c0 = cells('all');
    const chart = make('heatmap', {
      grid: { left: 70, right: 120, top: 40, bottom: 70 },
      tooltip: { trigger: 'item', formatter: (p) => p.seriesType === 'custom'
        ? `${p.value[0].toFixed(0)} rpm, ${p.value[1].toFixed(0)} N·m: ${p.value[2].toFixed(2)} s` : `${p.seriesName}` },
      legend: { top: 5, data: ['envelope'] },
      xAxis: { type: 'value', name: 'rotor speed [rpm]', min: 0, max: H.speed_max_rpm },
      yAxis: { type: 'value', name: 'torque · sign ω [N·m]', min: -H.torque_max_nm, max: H.torque_max_nm },
      visualMap: { type: 'continuous', dimension: 2, min: 0, max: maxOf(c0) || 1, right: 10, top: 'middle',
        text: ['s', ''], calculable: true, seriesIndex: 0,
        inRange: { color: ['#f7fbff', '#6baed6', '#2171b5', '#08306b', '#e6550d'] } },
      dataZoom: [{ type: 'inside', xAxisIndex: 0 }, { type: 'inside', yAxisIndex: 0 }],
      series: [
        { type: 'custom', name: 'time', renderItem: render, encode: { x: 0, y: 1 }, data: c0 },
        { type: 'line', name: 'envelope', showSymbol: false, data: up, lineStyle: { color: '#c00', width: 2 }, color: '#c00' },
        { type: 'line', name: 'envelope ', showSymbol: false, data: down, lineStyle: { color: '#c00', width: 2 }, color: '#c00',
          markLine: { symbol: 'none', lineStyle: { type: 'dashed', color: '#888' },
            data: [{ xAxis: V.motor.corner_speed_rpm, name: 'corner' }],
            label: { formatter: `corner ${V.motor.corner_speed_rpm.toFixed(0)} rpm` } } },
      ],
    }, c0.length + up.length);
    sel.addEventListener('change', () => {
      c0 = cells(sel.value);
      chart.setOption({ visualMap: { max: maxOf(c0) || 1 }, series: [{ data: c0 }] });
    });
  }

  const steps = [
    () => routeMap('route-mu', 'mu', 'μ', ['#a50026', '#f46d43', '#fdae61', '#fee08b', '#a6d96a', '#1a9850']),
    () => routeMap('route-f', 'f', 'f', ['#1a9850', '#a6d96a', '#fee08b', '#fdae61', '#f46d43', '#a50026']),
    curvature, profile, speed, trace, battery,
    () => perWheel('torque', 'motor_torque', 'T [N·m]'),
    () => perWheel('rotor', 'motor_speed', 'n [rpm]'),
    coolant, heatmap,
  ];
  for (const step of steps) {
    const t = performance.now();
    try { step(); } catch (e) { state.errors.push(String(e && e.stack || e)); console.error(e); }
    const last = state.charts[state.charts.length - 1];
    if (last) state.timing_ms[last.id] = Math.round(performance.now() - t);
  }
  state.timing_ms.script_start = Math.round(tStart);
  window.addEventListener('resize', () => charts.forEach((c) => c.resize()));
  // Charts render synchronously with animation off; mark ready on the next frame.
  requestAnimationFrame(() => requestAnimationFrame(() => { state.ready = true; document.body.dataset.ready = '1'; }));
})();
