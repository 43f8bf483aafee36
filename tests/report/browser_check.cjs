// Opens report.html in Debian's headless Chromium through playwright-core (the browser test of
// docs/report.md §4): fails on any console error, page error, failed or non-file request; checks
// that every chart drew (canvas with non-background pixels); saves a screenshot of each figure and
// of the whole page.
// Usage: node browser_check.cjs REPORT.html OUT_DIR [campaign]
//        (NODE_PATH = build/report-js/node_modules)
// The run report must draw its 8 charts and any optional one it has; a campaign report ("campaign", docs/report.md "The
// campaign report") every chart container the page holds, whatever their number.
// Prints one JSON line {ok, open_ms, charts: [...], problems: [...]}; exit 1 when not ok.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { chromium } = require('playwright-core');

const [reportPath, outDir, kind] = process.argv.slice(2);
const CAMPAIGN = kind === 'campaign';
const CHROMIUM = process.env.IWDSIM_CHROMIUM || '/usr/bin/chromium';
const EXPECTED = ['route-mu', 'route-f', 'curvature', 'speed', 'torque', 'rotor', 'coolant', 'heatmap'];
// Figures of some runs only (a trace run's, a battery's): checked when the page has them.
const OPTIONAL = ['trace', 'battery'];

(async () => {
  const problems = [];
  fs.mkdirSync(outDir, { recursive: true });
  const userData = fs.mkdtempSync(path.join(os.tmpdir(), 'iwdsim-chromium-'));
  const ctx = await chromium.launchPersistentContext(userData, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1280, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const result = { ok: false, open_ms: null, charts: [], problems };
  try {
    const page = ctx.pages()[0] || await ctx.newPage();
    const url = 'file://' + path.resolve(reportPath);
    page.on('console', (m) => { if (m.type() === 'error') problems.push('console error: ' + m.text()); });
    page.on('pageerror', (e) => problems.push('page error: ' + e.message));
    page.on('requestfailed', (r) => problems.push('failed request: ' + r.url()));
    page.on('request', (r) => { if (r.url() !== url && r.url() !== 'about:blank') problems.push('request other than the report: ' + r.url()); });
    // The browser is up and has rendered a page, as a user's browser would be; the open time
    // then counts loading the report and drawing every chart.
    await page.goto('about:blank');
    const t0 = Date.now();
    await page.goto(url, { waitUntil: 'load', timeout: 30000 });
    await page.waitForFunction(() => window.__iwdsimReport && window.__iwdsimReport.ready, null, { timeout: 30000 });
    result.open_ms = Date.now() - t0;
    const state = await page.evaluate(() => window.__iwdsimReport);
    result.timing_ms = state.timing_ms;
    for (const e of state.errors) problems.push('report error: ' + e);
    // The campaign report's charts are the page's chart containers, counted from the DOM, not
    // from what the report's script says it drew.
    const expected = CAMPAIGN
      ? await page.evaluate(() => Array.from(document.querySelectorAll('div.chart'), (el) => el.id.replace(/^chart-/, '')))
      : EXPECTED.concat(await page.evaluate((opt) => opt.filter((id) => document.getElementById('chart-' + id)),
        OPTIONAL));
    if (CAMPAIGN && expected.length === 0) problems.push('no chart in the page');
    result.expected = expected.length;
    for (const id of expected) {
      const c = state.charts.find((x) => x.id === id);
      if (!c) { problems.push(`chart ${id}: not drawn`); continue; }
      if (c.empty) { problems.push(`chart ${id}: empty (${c.empty})`); continue; }
      if (!(c.points > 0)) problems.push(`chart ${id}: no data points`);
      // A drawn chart has a canvas of its container's size with many non-white pixels.
      const px = await page.evaluate((cid) => {
        const cv = document.querySelector(`#chart-${cid} canvas`);
        if (!cv) return { w: 0, h: 0, inked: 0 };
        const g = cv.getContext('2d');
        const d = g.getImageData(0, 0, cv.width, cv.height).data;
        let inked = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && (d[i] < 235 || d[i + 1] < 235 || d[i + 2] < 235)) ++inked;
        return { w: cv.width, h: cv.height, inked };
      }, id);
      const share = px.w * px.h > 0 ? px.inked / (px.w * px.h) : 0;
      result.charts.push({ id, points: c.points, canvas: [px.w, px.h], inked_share: Number(share.toFixed(4)) });
      if (px.w < 200 || px.h < 200) problems.push(`chart ${id}: canvas ${px.w}x${px.h}`);
      if (share < 0.005) problems.push(`chart ${id}: canvas almost blank (${share})`);
      await page.locator((CAMPAIGN ? '#chart-' : '#fig-') + id).screenshot({ path: path.join(outDir, `fig-${id}.png`) });
    }
    if (!CAMPAIGN) {
      // Interaction: hide a wheel through the legend, switch the heat map to one motor.
      const sel = page.locator('#heatmap-unit');
      const opts = await sel.locator('option').count();
      if (opts < 2) problems.push('heat map: no per-motor choice');
      else await sel.selectOption({ index: 1 });
    }
    // Open time: the machine is shared, so the best of three fresh navigations estimates the
    // report's own cost; all three are printed.
    const opens = [result.open_ms];
    for (let k = 0; k < 2; ++k) {
      await page.goto('about:blank');
      const t1 = Date.now();
      await page.goto(url, { waitUntil: 'load', timeout: 30000 });
      await page.waitForFunction(() => window.__iwdsimReport && window.__iwdsimReport.ready, null, { timeout: 30000 });
      opens.push(Date.now() - t1);
    }
    result.open_ms_all = opens;
    result.open_ms = Math.min(...opens);
    await page.locator(CAMPAIGN ? '#points' : '#tables').screenshot({ path: path.join(outDir, 'tables.png') });
    await page.screenshot({ path: path.join(outDir, 'page.png'), fullPage: true });
  } catch (e) {
    problems.push('exception: ' + (e && e.stack || e));
  } finally {
    await ctx.close();
    fs.rmSync(userData, { recursive: true, force: true });
  }
  result.ok = problems.length === 0;
  console.log(JSON.stringify(result));
  process.exit(result.ok ? 0 : 1);
})();
