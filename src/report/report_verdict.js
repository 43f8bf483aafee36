// The duty verdict's drawing in report.html (docs/motors.md, "The duty verdict"): adds to the
// operating-point heat map of report.js the motor's peak curves (motoring above, generating
// below), its S1 and short-time curves and, from summary.json verdict.efficiency_map, the
// efficiency contours (marching squares over the speed × torque grid). Only runs whose summary
// has a verdict embed this file.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('iwdsim-data').textContent);
  const V = (data.summary || {}).verdict;
  const el = document.getElementById('chart-heatmap');
  const chart = el && echarts.getInstanceByDom(el);
  const state = window.__iwdsimReport;
  if (!V || !chart) return;
  try {
    const R = V.ratings;
    const pts = (c, sign) => c.speed_rpm.map((w, i) => [w, sign * c.torque_nm[i]]);
    const series = [];
    const line = (name, d, style) => series.push({ type: 'line', name, showSymbol: false, data: d, z: 5,
      lineStyle: Object.assign({ width: 2 }, style), color: style.color });
    line('peak (datasheet)', pts(R.peak_motoring, 1), { color: '#000' });
    line('peak (datasheet) ', pts(R.peak_generating, -1), { color: '#000' });
    if (R.continuous.speed_rpm.length) {
      line('S1 continuous', pts(R.continuous, 1), { color: '#2ca02c', type: 'dashed' });
      line('S1 continuous ', pts(R.continuous, -1), { color: '#2ca02c', type: 'dashed' });
    }
    const stColors = ['#9467bd', '#8c564b', '#e377c2', '#17becf'];
    R.short_time.forEach((c, k) => {
      const name = (c.kind === 's2' ? 'S2 ' : 'peak ') + c.duration_s + ' s';
      const style = { color: stColors[k % stColors.length], type: 'dotted' };
      line(name, pts(c, 1), style);
      line(name + ' ', pts(c, -1), style);
    });
    const legend = series.map((s) => s.name).filter((n) => !n.endsWith(' '));
    // Efficiency contours: segments [x1, y1, x2, y2, level] by marching squares.
    const M = V.efficiency_map;
    const segs = [];
    const levels = [0.7, 0.8, 0.85, 0.9, 0.92, 0.94, 0.96];
    if (M) {
      const X = M.speed_rpm, Y = M.torque_nm, E = M.efficiency;
      const cut = (a, b, va, vb, l) => a + (b - a) * (l - va) / (vb - va);
      for (const l of levels) {
        for (let i = 0; i + 1 < X.length; ++i) for (let j = 0; j + 1 < Y.length; ++j) {
          const v = [E[i][j], E[i + 1][j], E[i + 1][j + 1], E[i][j + 1]];
          if (v.some((x) => x === null)) continue;
          const c = [[X[i], Y[j]], [X[i + 1], Y[j]], [X[i + 1], Y[j + 1]], [X[i], Y[j + 1]]];
          const cross = [];
          for (let e = 0; e < 4; ++e) {
            const a = e, b = (e + 1) % 4;
            if ((v[a] < l) !== (v[b] < l))
              cross.push([cut(c[a][0], c[b][0], v[a], v[b], l), cut(c[a][1], c[b][1], v[a], v[b], l)]);
          }
          for (let k = 0; k + 1 < cross.length; k += 2)
            segs.push([cross[k][0], cross[k][1], cross[k + 1][0], cross[k + 1][1], l]);
        }
      }
      const labelled = new Set();
      const labelAt = new Set();
      segs.forEach((s, n) => { if (!labelled.has(s[4]) && s[1] > 0) { labelled.add(s[4]); labelAt.add(n); } });
      series.push({
        type: 'custom', name: 'efficiency contours', z: 3, data: segs, encode: { x: [0, 2], y: [1, 3] },
        tooltip: { show: false }, color: '#999',
        renderItem: (params, api) => {
          const a = api.coord([api.value(0), api.value(1)]), b = api.coord([api.value(2), api.value(3)]);
          const children = [{ type: 'line', shape: { x1: a[0], y1: a[1], x2: b[0], y2: b[1] },
            style: { stroke: '#888', lineWidth: 1 } }];
          if (labelAt.has(params.dataIndex))
            children.push({ type: 'text', x: a[0] + 2, y: a[1] - 10,
              style: { text: 'η ' + api.value(4), fill: '#555', fontSize: 10 } });
          return { type: 'group', children };
        },
      });
      legend.push('efficiency contours');
    }
    const opt = chart.getOption();
    chart.setOption({
      legend: { data: opt.legend[0].data.concat(legend) },
      series: opt.series.map(() => ({})).concat(series),
    });
    const info = state && state.charts.find((c) => c.id === 'heatmap');
    if (info) { info.verdict_series = series.length; info.contour_segments = segs.length; }
  } catch (e) {
    if (state) state.errors.push(String(e && e.stack || e));
  }
})();
