// End-to-end test of the built page, as a person would use it: serve dist/ on 127.0.0.1, open it
// in headless Chromium (Debian's, driven by playwright-core), wait for the app, check the console,
// the canvas and that moving the ζ slider changes the chart. Screenshots go to web/screenshots/.
// Widgets are found by the names the app publishes with their places (`data-widgets`,
// src/app/widgets/handles.rs), not by pixel positions, so that a layout change does not break the test.
// Prints "N passed, N failed" and exits non-zero on any failure.
// The page has two builds (web/build.sh) and loads the WebGPU one where the browser has a WebGPU
// adapter: SHIMMY_E2E_BUILD=webgpu (the default) runs Chromium with SwiftShader's WebGPU adapter
// (`--enable-unsafe-webgpu`), =webgl without one. SHIMMY_E2E_SMOKE=1 runs the first page's checks
// only (load, canvas, tyre view, slider, chart click, console); its screenshots go to
// web/screenshots/<build>/.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { BUILD_PROBE_WARNING, backendOf, launchChromium } from './chromium.mjs';
import { serveDist } from './static_server.mjs';
import { decodePng, regionStats, diffFraction } from './png.mjs';
import { randomLinks } from './links.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const build = process.env.SHIMMY_E2E_BUILD || 'webgpu';
if (!['webgpu', 'webgl'].includes(build)) throw new Error(`SHIMMY_E2E_BUILD=${build}: webgpu or webgl`);
const smoke = process.env.SHIMMY_E2E_SMOKE === '1';
const shots = smoke ? path.join(here, 'screenshots', build) : path.join(here, 'screenshots');
fs.mkdirSync(shots, { recursive: true });

const { server, base } = await serveDist();

const results = [];
// each line ends with the seconds since the start, so a CI log shows where the time goes
const started = Date.now();
const check = (name, ok, detail = '') => { results.push({ name, ok }); console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ' — ' + detail : ''} [${((Date.now() - started) / 1000).toFixed(0)} s]`); };

const browser = await launchChromium(build);
const W = 1280, H = 800;

// A widget by its name in `data-widgets` (waits until the app has drawn it): its rectangle in the
// page's CSS pixels, its centre, `at(fx, fy)` a point at fractions of its width and height, and
// `box` the integer [x0, y0, x1, y1] for the screenshot statistics.
async function widget(page, name, timeout = 15000) {
  const read = (n) => {
    const c = document.querySelector('canvas');
    const o = c ? c.getBoundingClientRect() : { left: 0, top: 0 };
    let all = {};
    try { all = JSON.parse(document.body.dataset.widgets || '{}'); } catch (e) { all = {}; }
    const r = all[n];
    return r ? { r, left: o.left, top: o.top } : { names: Object.keys(all) };
  };
  const drawn = (n) => { try { return Boolean(JSON.parse(document.body.dataset.widgets || '{}')[n]); } catch (e) { return false; } };
  await page.waitForFunction(drawn, name, { timeout }).catch(() => {});
  const got = await page.evaluate(read, name);
  if (!got.r) throw new Error(`no widget "${name}" on the page (published: ${got.names.join(', ')})`);
  const [x, y, w, h] = got.r;
  const r = { x: x + got.left, y: y + got.top, w, h };
  r.cx = r.x + w / 2;
  r.cy = r.y + h / 2;
  r.at = (fx, fy = 0.5) => ({ x: r.x + fx * w, y: r.y + fy * h });
  r.box = [Math.ceil(r.x), Math.ceil(r.y), Math.floor(r.x + w), Math.floor(r.y + h)];
  return r;
}
const clickWidget = async (page, name) => { const r = await widget(page, name); await page.mouse.click(r.cx, r.cy); return r; };
// Waits until the app has drawn `n` more frames (`data-frame`, egui's frame number), at most
// `timeout` ms: an idle egui draws no frames, so a time-out is not an error (the input that
// should have caused a frame is checked by what the caller reads next).
// The time lost so is summed (`idleWaits`) and reported at the end: a wait for frames that an idle
// page never draws costs its whole time-out.
const idleWaits = { ms: 0, count: 0, where: new Map() };
async function frames(page, n = 2, timeout = 5000) {
  // (the callers' lines in this file, taken before the first await: innermost first)
  const at = (new Error().stack || '').split('\n').slice(2).map((l) => (/e2e\.mjs:(\d+)/.exec(l) || [])[1]).filter(Boolean).slice(0, 2).join('<');
  const now = await page.evaluate(() => Number(document.body.dataset.frame || 0));
  const t0 = Date.now();
  await page.waitForFunction((f) => Number(document.body.dataset.frame || 0) >= f, now + n, { timeout }).catch(() => {
    const lost = Date.now() - t0;
    idleWaits.ms += lost;
    idleWaits.count += 1;
    idleWaits.where.set(at, (idleWaits.where.get(at) || 0) + lost);
  });
}
// Waits for the frame an input or a resize asked for, and for a second one if egui asks for it
// at once (a layout pass): an idle page draws no more, so waiting for a fixed number of frames on
// it only runs into the time-out.
async function settled(page) {
  await frames(page, 1, 8000);
  await frames(page, 1, 1500);
}
// Waits, after an input whose frames have begun (a resize, a layout change seen in the page's
// data), until the page has drawn `n` more frames (a page that animates: a playing simulation) or
// none for `ms` (a page that went idle: `frames` would run into its time-out), at most `timeout`.
// After a resize, whose own frame is not seen before the wait, `ms` is twice the slowest frame
// here (a 1920x1080 frame under SwiftShader takes up to ~1 s on a loaded machine).
async function quiet(page, n = 4, ms = 1200, timeout = 30000) {
  const frameNo = () => page.evaluate(() => Number(document.body.dataset.frame || 0));
  const t0 = Date.now();
  const first = await frameNo();
  let last = first, since = Date.now();
  while (Date.now() - t0 < timeout) {
    await new Promise((r) => setTimeout(r, 100));
    const f = await frameNo();
    if (f >= first + n) return;
    if (f !== last) { last = f; since = Date.now(); } else if (Date.now() - since >= ms) return;
  }
}
// The readability of plots (issue 23): each named plot shows at least two tick numbers on each
// axis (`<name>.ticks`, counted by the page with egui_plot's own label-spacing rule) and its key
// (`<name>.key`, a line above the plot) does not overlap its frame; the problems found.
async function plotsReadable(page, names, optional = false) {
  let all = {};
  try { all = JSON.parse((await data(page)).widgets || '{}'); } catch (e) { all = {}; }
  const bad = [];
  let drawn = 0;
  for (const n of names) {
    const f = all[n], t = all[`${n}.ticks`], k = all[`${n}.key`];
    if (!Array.isArray(f) || !Array.isArray(t)) { if (!optional) bad.push(`${n}: not drawn`); continue; }
    drawn += 1;
    if (t[0] < 2 || t[1] < 2) bad.push(`${n}: ${t[0]} x and ${t[1]} y tick numbers`);
    if (Array.isArray(k)) {
      const apart = k[1] + k[3] <= f[1] + 0.5 || k[1] >= f[1] + f[3] - 0.5 || k[0] >= f[0] + f[2] - 0.5 || k[0] + k[2] <= f[0] + 0.5;
      if (!apart) bad.push(`${n}: its key [${k.map(Math.round)}] overlaps the plot [${f.map(Math.round)}]`);
    }
  }
  if (drawn === 0) bad.push(`none of ${names.join(', ')} drawn`);
  return bad;
}
// The readability check at the page's size and at a projector's (1920x1080), then back.
// (`tabs`: where the panel is too low for the plots one above the other it shows one at a time,
// its tabs `<tabs>0`, `<tabs>1`, …: each is clicked and checked.)
async function checkReadable(page, names, what, file, tabs) {
  const size = page.viewportSize();
  for (const [w, h, label] of [[size.width, size.height, 'laptop'], [1920, 1080, 'projector']]) {
    if (w !== size.width || h !== size.height) { await page.setViewportSize({ width: w, height: h }); await quiet(page, 4, 2500); }
    let bad = [];
    const all = JSON.parse((await data(page)).widgets || '{}');
    if (tabs && Array.isArray(all[`${tabs}0`])) {
      for (let k = 0; Array.isArray(all[`${tabs}${k}`]); k++) {
        await clickWidget(page, `${tabs}${k}`);
        await frames(page, 3, 30000);
        bad = bad.concat(await plotsReadable(page, names, true));
      }
      await clickWidget(page, `${tabs}0`);
      await frames(page, 3, 30000);
    } else {
      bad = await plotsReadable(page, names);
    }
    check(`${what} carry tick numbers on both axes and keys off the data (${label}, ${w}x${h})`, bad.length === 0, bad.length ? bad.join('; ') : names.join(', '));
    if (file) await shot(page, `${file}-${label}.png`);
  }
  await page.setViewportSize(size);
  await quiet(page, 4, 2500);
}
// A plot's exports (issue 23), each downloaded once: its CSV (`<plot>.csv`, the button beside its
// key) checked by `expect(header, rows)` (problems found, against what the page publishes), and its
// PNG (`<plot>.png`: the plot cropped from a screenshot) at least the plot's frame in size.
async function checkExports(page, plot, header, expect, frameName = plot) {
  const bad = [];
  let detail = '';
  try {
    const [dl] = await Promise.all([page.waitForEvent('download', { predicate: (d) => d.suggestedFilename().endsWith('.csv'), timeout: 20000 }), clickWidget(page, `${plot}.csv`)]);
    const lines = fs.readFileSync(await dl.path(), 'utf8').trim().split('\n');
    const rows = lines.slice(1).map((l) => l.split(','));
    if (lines[0] !== header) bad.push(`header "${lines[0]}"`);
    bad.push(...(await expect(rows)));
    detail = `${dl.suggestedFilename()}: ${rows.length} rows`;
  } catch (e) { bad.push(String(e)); }
  try {
    const frame = await widget(page, frameName);
    const dpr = await page.evaluate(() => window.devicePixelRatio || 1);
    let dl = null;
    for (let tries = 0; !dl && tries < 2; tries++) {
      [dl] = await Promise.all([page.waitForEvent('download', { predicate: (d) => d.suggestedFilename().endsWith('.png'), timeout: 15000 }).catch(() => null), clickWidget(page, `${plot}.png`)]);
    }
    if (!dl) throw new Error('no PNG download after two clicks');
    const png = decodePng(fs.readFileSync(await dl.path()));
    if (png.width < 0.95 * frame.w * dpr || png.height < 0.95 * frame.h * dpr) bad.push(`PNG ${png.width}×${png.height} smaller than the plot's ${Math.round(frame.w)}×${Math.round(frame.h)}`);
    detail += `; ${dl.suggestedFilename()}: ${png.width}×${png.height}`;
  } catch (e) { bad.push(String(e)); }
  try {
    const [dl] = await Promise.all([page.waitForEvent('download', { predicate: (d) => d.suggestedFilename().endsWith('.svg'), timeout: 20000 }), clickWidget(page, `${plot}.svg`)]);
    const svg = fs.readFileSync(await dl.path(), 'utf8');
    const count = (re) => (svg.match(re) || []).length;
    const marks = count(/<(polyline|line|polygon|circle) /g), texts = count(/<text /g);
    if (!/^<svg [^>]*xmlns=/.test(svg) || !/<\/svg>\s*$/.test(svg) || marks < 10 || texts < 4) bad.push(`SVG with ${marks} marks and ${texts} texts`);
    detail += `; ${dl.suggestedFilename()}: ${marks} marks, ${texts} texts, ${svg.length} bytes`;
  } catch (e) { bad.push(String(e)); }
  check(`the ${plot} plot exports its data (CSV), its picture (PNG) and its drawing (SVG)`, bad.length === 0, bad.length ? `${bad.join('; ')} (${detail})` : detail);
}
// Rows of a CSV whose column `col` equals `value`, and the distinct values of a column.
const rowsWith = (rows, col, value) => rows.filter((r) => r[col] === value);
const distinct = (rows, col) => new Set(rows.map((r) => r[col])).size;
// Waits (at most `timeout` ms) until `data-<key>` differs from `old`.
async function changed(page, key, old, timeout = 10000) {
  await page.waitForFunction(([k, o]) => document.body.dataset[k] !== o, [key, old], { timeout }).catch(() => {});
}
// The page point of the plot coordinates (px, py) in the plot `name`: its frame is `name`, its data
// window `name.data` ([x_min, y_min, x_span, y_span] in plot coordinates, y upwards).
async function plotPoint(page, name, px, py) {
  const f = await widget(page, name);
  const d = await page.evaluate((n) => JSON.parse(document.body.dataset.widgets || '{}')[n] || null, `${name}.data`);
  if (!d) throw new Error(`no data window "${name}.data" on the page`);
  return { x: f.x + (px - d[0]) / d[2] * f.w, y: f.y + f.h - (py - d[1]) / d[3] * f.h };
}
const console_ = [];
async function openPage(hash = '') {
  const page = await browser.newPage({ viewport: { width: W, height: H } });
  page.on('console', (m) => console_.push({ type: m.type(), text: m.text() }));
  page.on('pageerror', (e) => console_.push({ type: 'pageerror', text: String(e) }));
  const t0 = Date.now();
  await page.goto(base + hash);
  await page.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
  const readyMs = Date.now() - t0;
  await page.waitForFunction(() => document.body.dataset.chartDone === 'true', null, { timeout: 120000 });
  return { page, readyMs, doneMs: Date.now() - t0 };
}
const shot = async (page, name) => {
  const buf = await page.screenshot({ path: path.join(shots, name) });
  return decodePng(buf);
};
const data = (page) => page.evaluate(() => ({ ...document.body.dataset }));

try {
  const { page, readyMs, doneMs } = await openPage();
  {
    // what "started" means: the canvas fills the window and the app published a parameter point
    const d0 = await data(page);
    const canvas = await page.evaluate(() => { const c = document.querySelector('canvas'); return c ? [c.clientWidth, c.clientHeight] : [0, 0]; });
    check('page loads and the app starts', canvas[0] === W && canvas[1] === H && /^string:V=/.test(d0.params || '') && d0.chartDone === 'true',
      `app ready ${readyMs} ms, chart refined ${doneMs} ms after navigation; canvas ${canvas.join('×')}, ${d0.params}`);
  }
  {
    const d = await data(page);
    const backend = backendOf(build);
    check(`the page loaded the ${build} build and runs on wgpu's ${backend} backend`, d.build === build && d.gpuBackend === backend, `build ${d.build}, backend ${d.gpuBackend}`);
  }
  const img1 = await shot(page, '01-loaded.png');
  const chartBox = (await widget(page, 'chart')).box;
  const stats = regionStats(img1, ...chartBox);
  check('the canvas is not blank (chart area has many colours)', stats.colors > 8, `${stats.colors} colours`);
  const tyre = regionStats(img1, ...(await widget(page, 'view.tyre')).box);
  check('the wgpu tyre view draws', tyre.colors > 3, `${tyre.colors} colours`);
  const d1 = await data(page);
  check('the app publishes its state', /^string:/.test(d1.params || '') && /sum=/.test(d1.chart || ''), `${d1.params} | ${d1.chart}`);
  {
    // the handles this test clicks by: present, inside the window, the chart's data window finite
    const all = JSON.parse(d1.widgets || '{}');
    const need = ['combo.model', 'slider.V', 'slider.L', 'slider.zeta', 'slider.Sigma', 'button.csv', 'button.png', 'chart', 'chart.data', 'view.tyre', 'button.play', 'panel.central'];
    const bad = need.filter((n) => {
      const r = all[n];
      if (!Array.isArray(r) || r.length !== 4 || !r.every(Number.isFinite) || !(r[2] > 0 && r[3] > 0)) return true;
      return !n.endsWith('.data') && (r[0] < 0 || r[1] < 0 || r[0] + r[2] > W + 0.5 || r[1] + r[3] > H + 0.5);
    });
    check('the app publishes the places of its widgets by name (data-widgets)', bad.length === 0,
      `${Object.keys(all).length} widgets${bad.length ? '; missing or outside: ' + bad.join(', ') : ''}`);
  }

  // the worker pool (issue 20): the chart's rows are counted by Web Workers (the page's own wasm
  // module in each); the same chart with none (?workers=0: on the UI thread in slices, as before)
  // and with two workers is the same chart, count for count
  {
    check('the chart rows run in the worker pool (data-workers)', /^[1-8] Web Workers?$/.test(d1.workers || ''), d1.workers);
    const runs = [];
    for (const w of [0, 2]) {
      const { page: pw, doneMs: ms } = await openPage(`?workers=${w}`);
      const dw = await data(pw);
      runs.push({ w, chart: dw.chart, workers: dw.workers, ms });
      await pw.close();
    }
    check('the chart is the same with no workers, with the default pool and with two workers', runs.every((r) => r.chart === d1.chart) && /^2 Web Workers$/.test(runs[1].workers || '') && /^no workers/.test(runs[0].workers || ''),
      `default pool (${d1.workers}): ${d1.chart}, chart refined ${doneMs} ms; ` + runs.map((r) => `${r.workers}: ${r.chart}, ${r.ms} ms`).join('; '));
  }

  // the chart's CSV export downloads one line per cell
  try {
    const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), clickWidget(page, 'button.csv')]);
    const text = fs.readFileSync(await dl.path(), 'utf8').trim().split('\n');
    const sumCsv = text.slice(1).reduce((s, line) => s + (Number(line.split(',')[2]) || 0), 0);
    const sumApp = Number((/sum=(\d+)/.exec(d1.chart) || [])[1]);
    check('the chart exports as CSV', text[0] === 'V,L,unstable' && text.length === 1 + 300 * 300 && sumCsv === sumApp, `${dl.suggestedFilename()}: ${text.length} lines, count sum ${sumCsv} (app ${sumApp})`);
  } catch (e) {
    check('the chart exports as CSV', false, String(e));
  }

  // the root locus exports its roots (one row per root kept at each speed) and its picture
  {
    await page.waitForFunction(() => /done=true/.test(document.body.dataset.locus || ''), null, { timeout: 120000 }).catch(() => {});
    const dl = await data(page);
    const points = Number((/points=(\d+)/.exec(dl.locus || '') || [])[1]);
    await checkExports(page, 'locus', 'x,rank,re_lambda,im_lambda,f_over_fn,unstable', (rows) =>
      (distinct(rows, 0) === points && rows.length >= points ? [] : [`${distinct(rows, 0)} speeds in ${rows.length} rows, the page has ${points} points`]), 'view.locus');
  }
  // the view exports as a PNG image (egui's screenshot, encoded in the page)
  try {
    // the file is written a few frames after the click; on SwiftShader (≈ 5 frames/s) Chromium has
    // now and then dropped it, so a second click is allowed (and reported)
    let dl = null;
    let tries = 0;
    while (!dl && tries < 2) {
      tries += 1;
      [dl] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }).catch(() => null), clickWidget(page, 'button.png')]);
    }
    if (!dl) throw new Error('no download after two clicks on Export PNG');
    const buf = fs.readFileSync(await dl.path());
    const png = decodePng(buf);
    check('the view exports as PNG', buf.slice(1, 4).toString() === 'PNG' && png.width >= 1000 && png.height >= 600, `${dl.suggestedFilename()}: ${png.width}×${png.height}, ${buf.length} bytes${tries > 1 ? ' (second click)' : ''}`);
  } catch (e) {
    check('the view exports as PNG', false, String(e));
  }

  // drag the ζ slider (its rail spans ζ = 0…0.3) from 12 % to 52 % of its width
  const zetaRail = await widget(page, 'slider.zeta');
  await page.mouse.move(zetaRail.at(0.12).x, zetaRail.cy);
  await page.mouse.down();
  await page.mouse.move(zetaRail.at(0.52).x, zetaRail.cy, { steps: 8 });
  await page.mouse.up();
  await page.waitForFunction((old) => document.body.dataset.params !== old, d1.params, { timeout: 10000 }).catch(() => {});
  await page.waitForFunction(() => document.body.dataset.chartDone === 'true', null, { timeout: 120000 });
  const d2 = await data(page);
  const zeta1 = Number((/zeta=([\d.]+)/.exec(d1.params) || [])[1]);
  const zeta2 = Number((/zeta=([\d.]+)/.exec(d2.params) || [])[1]);
  check('dragging the ζ slider raises ζ', zeta2 > zeta1, `ζ ${zeta1} → ${zeta2}`);
  check('the chart is recomputed for the new ζ', d2.chart !== d1.chart, `${d1.chart} → ${d2.chart}`);
  const img2 = await shot(page, '02-zeta-dragged.png');
  const frac = diffFraction(img1, img2, ...chartBox);
  check('the chart looks different after the drag', frac > 0.01, `${(100 * frac).toFixed(1)} % of chart pixels changed`);

  // click on the chart: the operating point moves there
  const onChart = (await widget(page, 'chart')).at(0.2, 0.55);
  await page.mouse.click(onChart.x, onChart.y);
  await changed(page, 'params', d2.params);
  const d3 = await data(page);
  check('clicking the chart moves the operating point', d3.params !== d2.params, `${d2.params} → ${d3.params}`);
  await shot(page, '03-point-moved.png');
  await page.close();
  // the boundary surfaces' 3-D view (issue 22), in both builds: the Fig 4.5 preset puts it in the
  // root locus's place and computes its 41 slices in the pool, drawn as they come; it renders
  // (non-blank) at laptop and projector sizes; a drag turns it; the ζ slider moves its slice plane
  {
    const { page: ps } = await openPage();
    const sfield = (d, k) => Number((new RegExp(`(?:^|:)${k}=([-\\d.]+)`).exec(d.surface || '') || [])[1]);
    const t0 = Date.now();
    await clickWidget(ps, 'preset.fig45');
    let done = true;
    await ps.waitForFunction(() => /slices=41\/41:pending=false/.test(document.body.dataset.surface || ''), null, { timeout: 180000 }).catch(() => { done = false; });
    await settled(ps);
    const d0 = await data(ps);
    check('the Fig 4.5 preset computes the brush tyre\'s boundary surfaces in (V, L, ζ) (41 slices)', done && /^brush:/.test(d0.params || '') && sfield(d0, 'triangles') > 500 && !/error=true/.test(d0.surface || ''),
      `${d0.surface}; ${((Date.now() - t0) / 1000).toFixed(1)} s after the click`);
    for (const [w, h, label] of [[W, H, 'laptop'], [1920, 1080, 'projector']]) {
      if (w !== W) { await ps.setViewportSize({ width: w, height: h }); await settled(ps); }
      const img = await shot(ps, `30-surfaces-${label}${smoke ? '-' + build : ''}.png`);
      const box = (await widget(ps, 'view.surface')).box;
      const st = regionStats(img, ...box);
      check(`the 3-D view of the surfaces renders (${label}, ${w}x${h})`, st.colors > 12, `${st.colors} colours in ${box.join(',')}`);
    }
    await ps.setViewportSize({ width: W, height: H });
    await settled(ps);
    const before = await data(ps);
    const imgA = await shot(ps, '31-surfaces-before-drag.png');
    const v = await widget(ps, 'view.surface');
    await ps.mouse.move(v.cx, v.cy + 40);
    await ps.mouse.down();
    for (let k = 1; k <= 6; k++) await ps.mouse.move(v.cx + 20 * k, v.cy + 40 + 4 * k);
    await ps.mouse.up();
    await ps.waitForFunction((y) => !(document.body.dataset.surface || '').includes(`yaw=${y}:`), sfield(before, 'yaw').toFixed(3), { timeout: 15000 }).catch(() => {});
    // (the frame that published the new yaw drew it)
    await frames(ps, 1, 1500);
    const after = await data(ps);
    const imgB = await shot(ps, '32-surfaces-dragged.png');
    const moved = diffFraction(imgA, imgB, ...v.box);
    check('a drag turns the 3-D view', sfield(after, 'yaw') !== sfield(before, 'yaw') && moved > 0.01,
      `yaw ${sfield(before, 'yaw')} → ${sfield(after, 'yaw')}, ${(100 * moved).toFixed(1)} % of its pixels changed; scene built in ${sfield(after, 'buildMs')} ms (${sfield(after, 'triangles')} triangles)`);
    const rail = (await widget(ps, 'slider.zeta')).at(0.08);
    await ps.mouse.click(rail.x, rail.y);
    await ps.waitForFunction((z) => !(document.body.dataset.surface || '').includes(`slice=${z}:`), sfield(after, 'slice').toFixed(5), { timeout: 15000 }).catch(() => {});
    const moved2 = await data(ps);
    check('the ζ slider moves the slice plane (the surfaces stay)', sfield(moved2, 'slice') !== sfield(after, 'slice') && /slices=41\/41/.test(moved2.surface || ''),
      `slice ζ ${sfield(after, 'slice')} → ${sfield(moved2, 'slice')}; ${moved2.params}`);
    await shot(ps, '33-surfaces-slice-moved.png');
    if (!smoke) {
      // Fig 5.8: the steer model with the rig's parameter surfaces and their intersection curves
      const t1 = Date.now();
      await clickWidget(ps, 'preset.fig58');
      let done58 = true;
      await ps.waitForFunction(() => /pending=false/.test(document.body.dataset.surface || '') && /intersections=[1-9]/.test(document.body.dataset.surface || ''), null, { timeout: 240000 }).catch(() => { done58 = false; });
      await settled(ps);
      const d58 = await data(ps);
      check('the Fig 5.8 preset computes the steer model\'s surfaces with the rig\'s parameter surfaces and their intersections', done58 && /^steer:/.test(d58.params || ''),
        `${d58.surface}; ${((Date.now() - t1) / 1000).toFixed(1)} s after the click`);
      await shot(ps, '34-fig-5-8.png');
      await ps.setViewportSize({ width: 1920, height: 1080 });
      await settled(ps);
      await shot(ps, '35-fig-5-8-projector.png');
    }
    await ps.close();
  }
  // everything else: the full run only
  if (!smoke) {

    // preset A, then play (space bar): the caster angle grows (A is linearly unstable, Fig 4.15)
    {
      const p4 = await browser.newPage({ viewport: { width: W, height: H } });
      p4.on('console', (m) => console_.push({ type: m.type(), text: m.text() }));
      p4.on('pageerror', (e) => console_.push({ type: 'pageerror', text: String(e) }));
      await p4.goto(base + '#model=string&zeta=0.012');
      await p4.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
      await clickWidget(p4, 'preset.A'); // Table 4.2 preset "A" in the left panel (ζ = 0.01: a new chart refines)
      await frames(p4, 2);
      // the empty panel area right of the "Presets" heading: nothing keeps the keyboard focus
      const heading = await widget(p4, 'heading.presets');
      await p4.mouse.click(heading.x + heading.w + 40, heading.cy);
      await p4.keyboard.press('Space');
      const sim = async () => {
        const d = await data(p4);
        const m = /t=([\d.]+):psimax=([\d.]+):psirecent=([\d.]+):playing=(\w+):status=(\w+)/.exec(d.sim || '') || [];
        return { raw: d.sim, params: d.params, done: d.chartDone, t: Number(m[1]), recent: Number(m[3]), playing: m[4], status: m[5] };
      };
      // frames per second while the simulation plays and the new chart refines
      const fps = await p4.evaluate(() => new Promise((resolve) => {
        let n = 0; const t0 = performance.now();
        const f = () => { n++; if (performance.now() - t0 < 3000) requestAnimationFrame(f); else resolve(n / ((performance.now() - t0) / 1000)); };
        requestAnimationFrame(f);
      }));
      const cpu = [];
      for (let i = 0; i < 10; i++) { cpu.push(Number((await data(p4)).frameMs)); await frames(p4, 1); }
      cpu.sort((x, y) => x - y);
      const s1 = await sim();
      console.log(`measure: ${fps.toFixed(1)} frames/s in headless Chromium (SwiftShader, software GL) while the simulation plays and the chart refines (chart done: ${s1.done}); app CPU per frame median ${cpu[5]} ms (min ${cpu[0]}, max ${cpu[9]})`);
      check('preset A sets the operating point and Space starts the simulation', /^string:V=0\.2999\d+:L=5\.0+:zeta=0\.010/.test(s1.params || '') && s1.playing === 'true', `${s1.params} | ${s1.raw}`);
      // the simulation's own clock, not the wall's: 2.5 s simulated (however slow the frames)
      await p4.waitForFunction((t0) => Number((/t=([\d.]+)/.exec(document.body.dataset.sim || '') || [])[1]) > t0 + 2.5, s1.t, { timeout: 120000 }).catch(() => {});
      const s2 = await sim();
      check('playing makes ψ(t) grow at point A', s2.t > s1.t + 2 && s2.recent > 1.15 * s1.recent && s2.status === 'running', `t ${s1.t} → ${s2.t} s, max|ψ| over the last second ${s1.recent} → ${s2.recent} rad`);
      await shot(p4, '06-simulation-A.png');
      await p4.keyboard.press('Space');
      await p4.waitForFunction(() => /playing=false/.test(document.body.dataset.sim || ''), null, { timeout: 10000 }).catch(() => {});
      const s3 = await sim();
      check('Space pauses the simulation', s3.playing === 'false', s3.raw);
      await p4.close();
    }

    // keyboard only: Tab reaches the V slider (after the model selector), the arrow keys move it
    {
      const { page: p5 } = await openPage();
      const before = (await data(p5)).params;
      // a frame between the keys, as a person types (egui moves the focus once per frame; at
      // SwiftShader's 4 frames/s four keys in one millisecond can land in one frame)
      for (const key of ['Tab', 'Tab', 'ArrowRight', 'ArrowRight']) {
        await p5.keyboard.press(key);
        await frames(p5, 2);
      }
      const after = (await data(p5)).params;
      const v = (t) => Number((/V=([\d.]+)/.exec(t || '') || [])[1]);
      check('the controls are keyboard-reachable (Tab, arrow keys)', v(after) > v(before), `${before} → ${after}`);
      await p5.close();
    }

    // a shared link restores its state
    {
      const { page: p2 } = await openPage('#model=rigid&V=4&L=3&zeta=0.1&kappa=0.203&chi=5.67');
      const d = await data(p2);
      check('a link with state restores it', /^rigid:V=4\.000000:L=3\.000000:zeta=0\.100000/.test(d.params || '') && !d.notice, `${d.params} | notice: ${d.notice}`);
      await shot(p2, '04-link-rigid.png');
      await p2.close();
    }
    // a link with garbage opens the page anyway and says what it ignored
    {
      const { page: p3 } = await openPage('#model=rigid&V=abc&zeta=NaN&foo=%3Cscript%3E&Vmin=9&Vmax=1');
      const d = await data(p3);
      check('a link with garbage shows a notice and keeps working', /^rigid:/.test(d.params || '') && /not a number/.test(d.notice || '') && /foo/.test(d.notice || ''), `${d.params} | notice: ${d.notice}`);
      await shot(p3, '05-link-garbage.png');
      await p3.close();
    }
    // ≥ 100 random and extreme links typed into the address bar of one running page: each is applied
    // (data-links counts them) within 5 s and shows a notice, and the page keeps drawing (a frame
    // within 1 s, timed on every 4th)
    {
      const { page: pl } = await openPage();
      const links = randomLinks(Number(process.env.SHIMMY_E2E_LINKS || 100));
      const failures = [];
      let worst = 0;
      for (const [k, h] of links.entries()) {
        const before = Number((await data(pl)).links || 0);
        await pl.evaluate((x) => { location.hash = x; }, h);
        try {
          await pl.waitForFunction((b) => Number(document.body.dataset.links || 0) > b, before, { timeout: 5000 });
        } catch (e) {
          failures.push(`${h}: not applied in 5 s`);
          continue;
        }
        // every link is applied within 5 s (above: a page that froze on one would not apply the
        // next); on every 4th the next frame is timed too (each timing waits a frame: ~0.3 s here)
        if (k % 4 === 0) {
          const frameMs = await pl.evaluate(() => new Promise((r) => {
            const t = performance.now();
            requestAnimationFrame(() => r(performance.now() - t));
            setTimeout(() => r(Infinity), 1000);
          }));
          worst = Math.max(worst, frameMs);
          if (!(frameMs <= 1000)) failures.push(`${h}: no frame within 1 s`);
        }
        const d = await data(pl);
        if (!d.notice) failures.push(`${h}: no notice (${d.params})`);
      }
      check(`${links.length} random and extreme links each show a notice and the page stays responsive`, failures.length === 0,
        `worst wait for a frame ${worst.toFixed(0)} ms${failures.length ? '; ' + failures.length + ' failed: ' + failures.slice(0, 3).join(' | ') : ''}`);
      await pl.close();
    }
    // the rig's (v, l) chart of Fig 5.10(b) from a link; a click on its upper island puts the point on
    // the rig there (L = l/a with a = 39.5 mm) without restarting the chart
    {
      const { page: p6 } = await openPage('#model=steer&V=0.2&L=3.54&zeta=0.1&Sigma=3.29&K=0&B=260&rig=3.17');
      const d = await data(p6);
      const crossings = Number((/crossings=(\d+)/.exec(d.chart || '') || [])[1]);
      check('a link opens the rig chart of Fig 5.10(b) with its boundary crossings', /:rig=3\.17:/.test(d.chart || '') && crossings > 100, d.chart);
      await shot(p6, '07-rig-chart.png');
      // its boundaries are the row crossings joined into lines (issue 23: they were dots, a thick
      // jagged band along the thin tongue at v ≈ 0.07–0.15 m/s), the tongue's tips capped
      const lines = Number((/lines=(\d+)/.exec(d.chart || '') || [])[1]);
      const caps = Number((/caps=(\d+)/.exec(d.chart || '') || [])[1]);
      check('the rig chart draws its boundaries as lines through the row crossings, the thin tongue closed at its tips', lines > 0 && lines < crossings / 5 && caps >= 2, `${crossings} crossings on ${lines} lines, ${caps} tip caps`);
      await p6.setViewportSize({ width: 1920, height: 1080 });
      await settled(p6);
      await shot(p6, '07-rig-chart-projector.png');
      await p6.setViewportSize({ width: W, height: H });
      await settled(p6);
      // v = 0.5 m/s, l = 0.27 m, placed by the chart's published frame and data window
      const at = await plotPoint(p6, 'chart', 0.5, 0.27);
      await p6.mouse.click(at.x, at.y);
      await changed(p6, 'params', d.params);
      const e = await data(p6);
      const L = Number((/L=([-\d.]+)/.exec(e.params || '') || [])[1]);
      check('clicking the rig chart puts the point on the rig', Math.abs(L - 0.27 / 0.0395) < 0.1 && e.chart === d.chart, `${d.params} → ${e.params} | ${e.chart}`);
      await shot(p6, '08-rig-point.png');
      await p6.close();
    }
    // a touch tablet (1024×768, touch events only): a tap on the chart moves the operating point
    {
      const ctx = await browser.newContext({ viewport: { width: 1024, height: 768 }, hasTouch: true });
      const p7 = await ctx.newPage();
      p7.on('console', (m) => console_.push({ type: m.type(), text: m.text() }));
      p7.on('pageerror', (e) => console_.push({ type: 'pageerror', text: String(e) }));
      await p7.goto(base);
      await p7.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
      await p7.waitForFunction(() => document.body.dataset.chartDone === 'true', null, { timeout: 120000 });
      const before = (await data(p7)).params;
      const tap = (await widget(p7, 'chart')).at(0.35, 0.45);
      await p7.touchscreen.tap(tap.x, tap.y);
      await changed(p7, 'params', before);
      const after = (await data(p7)).params;
      check('on a touch tablet a tap on the chart moves the operating point', after !== before, `${before} → ${after}`);
      await p7.screenshot({ path: path.join(shots, '09-tablet-tap.png') });
      await ctx.close();
    }
    // the rigid wheel's nonlinear mode from a link: the trolley's Fig 3.8 chart at b_l = 0.5 fills in
    // slices (Hopf boundary, folds, bistable region), then moving the b_l slider restarts it
    {
      const p8 = await browser.newPage({ viewport: { width: W, height: H } });
      p8.on('console', (m) => console_.push({ type: m.type(), text: m.text() }));
      p8.on('pageerror', (e) => console_.push({ type: 'pageerror', text: String(e) }));
      const t0 = Date.now();
      await p8.goto(base + '#model=rigid&mode=nonlinear&bl=0.5&nlv=3&nll=0.1&diagram=l&psi0=0.5');
      await p8.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
      const field = (d, k) => Number((new RegExp(`${k}=([-\\d.]+)`).exec(d.nonlinear || '') || [])[1]);
      let ok = true;
      await p8.waitForFunction(() => /foldDone=true/.test(document.body.dataset.nonlinear || ''), null, { timeout: 180000 }).catch(() => { ok = false; });
      const d = await data(p8);
      const foldMs = Date.now() - t0;
      check('the nonlinear mode computes the fold chart of Fig 3.8 in slices', ok && field(d, 'hopf') > 10 && field(d, 'folds') >= 1 && field(d, 'bistable') >= 1,
        `${d.nonlinear}; finished ${(foldMs / 1000).toFixed(1)} s after navigation (job ${field(d, 'foldS')} s), app CPU per frame ${d.frameMs} ms`);
      await p8.waitForFunction(() => /diagramDone=true/.test(document.body.dataset.nonlinear || ''), null, { timeout: 120000 }).catch(() => {});
      await frames(p8, 2);
      const dd = await data(p8);
      await checkReadable(p8, ['chart.fold', 'diagram'], 'the fold chart and the bifurcation diagram', '12-fold-chart-readable');
      check('the bifurcation diagram and the orbits at point B', field(dd, 'branches') >= 1 && field(dd, 'cycles') >= 1, dd.nonlinear);
      await checkExports(p8, 'chart.fold', 'series,part,v_m_per_s,l_m,frequency_hz,subcritical', (rows) => {
        const b = rowsWith(rows, 0, 'bistable'), h = rowsWith(rows, 0, 'hopf'), f = rowsWith(rows, 0, 'fold');
        const bad = [];
        if (h.length !== field(dd, 'hopf')) bad.push(`${h.length} Hopf rows, the page has ${field(dd, 'hopf')}`);
        if (distinct(f, 1) !== field(dd, 'folds')) bad.push(`${distinct(f, 1)} fold curves, the page has ${field(dd, 'folds')}`);
        if (distinct(b, 1) !== field(dd, 'bistable') || b.length < 3 * field(dd, 'bistable')) bad.push(`${b.length} bistable vertices in ${distinct(b, 1)} polygons, the page has ${field(dd, 'bistable')}`);
        return bad;
      });
      await checkExports(p8, 'diagram', 'branch,parameter,amplitude_psi_rad,frequency_hz,stable,fold', (rows) =>
        (distinct(rows, 0) === field(dd, 'branches') && rows.length > 10 ? [] : [`${distinct(rows, 0)} branches in ${rows.length} rows, the page has ${field(dd, 'branches')}`]));
      const img8 = await shot(p8, '10-nonlinear.png');
      check('the nonlinear view draws (chart, diagram, phase space)', regionStats(img8, ...(await widget(p8, 'panel.central')).box).colors > 8);
      // the b_l slider (0…2 N s/m): a click at 22 % of its rail sets b_l ≈ 0.44 N s/m
      const before = dd.nonlinear;
      const bl = (await widget(p8, 'slider.bl')).at(0.22);
      await p8.mouse.click(bl.x, bl.y);
      await p8.waitForFunction((r) => Number((/restarts=(\d+)/.exec(document.body.dataset.nonlinear || '') || [])[1]) > r, field(dd, 'restarts'), { timeout: 10000 }).catch(() => {});
      const d2 = await data(p8);
      check('moving the b_l slider restarts the fold chart', field(d2, 'restarts') > field(dd, 'restarts') && field(d2, 'bl') !== field(dd, 'bl'), `${before} → ${d2.nonlinear}`);
      await shot(p8, '11-nonlinear-bl-moved.png');
      await p8.close();
    }
    // the tyre's micro-shimmy set (Fig 5.23) from its preset button: the rig chart at J_A+ = 3.17 with
    // the point at l = 0.3 m, the speed sweep with sliding advancing in slices (progress, Cancel), the
    // senses of the rig chart's Hopf boundaries; a click on the diagram puts the point there and plays
    {
      const { page: pa } = await openPage();
      const tfield = (d, k) => Number((new RegExp(`(?:^|:)${k}=([-\\d.]+)`).exec(d.tyre || '') || [])[1]);
      const t0 = Date.now();
      await clickWidget(pa, 'preset.fig523');
      await pa.waitForFunction(() => /sweep=/.test(document.body.dataset.tyre || ''), null, { timeout: 10000 }).catch(() => {});
      const d0 = await data(pa);
      const hash = await pa.evaluate(() => location.hash);
      check('the Fig 5.23 preset opens the rig chart at J_A+ = 3.17, the sweep and the senses', /^steer:/.test(d0.params || '') && /rig=3\.17/.test(hash) && /sweep=1/.test(hash) && /senses=1/.test(hash) && /pending=true/.test(d0.tyre || ''),
        `${d0.params} | ${d0.tyre}`);
      // a worker killed while the branches run (the pool's restart), early: they take about 20 s
      // on the one worker beside the sweep and the senses; the lost task goes to the fresh
      // worker, the branches finish, and the pool says that a worker died and was restarted
      let killed = false;
      await pa.waitForFunction(() => /branchPoints=([2-9]\d|\d{3})/.test(document.body.dataset.tyre || '') && /branchesPending=true/.test(document.body.dataset.tyre || ''), null, { timeout: 240000 }).catch(() => {});
      const dw = await data(pa);
      if (/^1 Web Worker$/.test(dw.workers || '')) {
        killed = await pa.evaluate(() => { if (!/branchesPending=true/.test(document.body.dataset.tyre || '')) return false; document.body.dataset.killWorker = '0'; return true; });
      }
      let progressed = true;
      await pa.waitForFunction(() => /:points=([3-9]|\d\d)/.test(document.body.dataset.tyre || ''), null, { timeout: 240000 }).catch(() => { progressed = false; });
      const d1 = await data(pa);
      check('the sweep progresses in slices with a progress bar', progressed && tfield(d1, 'points') >= 3,
        `${d1.tyre}; ${((Date.now() - t0) / 1000).toFixed(1)} s after the click; app CPU per frame ${d1.frameMs} ms`);
      const img = await shot(pa, '14-fig-5-23.png');
      check('the sweep panel draws', regionStats(img, ...(await widget(pa, 'panel.sweep')).box).colors > 8);
      await clickWidget(pa, 'sweep.cancel');
      await pa.waitForFunction(() => /cancelled=true/.test(document.body.dataset.tyre || ''), null, { timeout: 10000 }).catch(() => {});
      await frames(pa, 2);
      const d2 = await data(pa);
      // ten frames of the page after Cancel (at any frame rate): nothing more may come
      await frames(pa, 10, 60000);
      const d3 = await data(pa);
      check('Cancel stops the sweep', /cancelled=true/.test(d2.tyre || '') && tfield(d3, 'points') === tfield(d2, 'points') && tfield(d3, 'sweepBusyS') === tfield(d2, 'sweepBusyS'),
        `${d2.tyre} → ${d3.tyre}`);
      // the first up-sweep point (v = 0.2 m/s, decayed: A ≈ 0)
      const before = d3.params;
      const at = await plotPoint(pa, 'sweep.diagram', 0.2, 0.0);
      await pa.mouse.click(at.x, at.y);
      await pa.waitForFunction((b) => document.body.dataset.params !== b && /playing=true/.test(document.body.dataset.sim || ''), before, { timeout: 10000 }).catch(() => {});
      const d4 = await data(pa);
      check('a click on the diagram puts the point on the rig there and plays the simulation', d4.params !== before && /playing=true/.test(d4.sim || ''),
        `${before} → ${d4.params}; ${d4.sim}`);
      await shot(pa, '15-fig-5-23-picked.png');
      // the pure-rolling orbit branches of the row (mesh 20): one branch joining the two Hopf
      // speeds; a click on its large stable orbit (v = 0.5 m/s, A_ψ ≈ 0.6 rad) starts the simulation
      // on that orbit in pure rolling
      let branched = true;
      await pa.waitForFunction(() => /branchesPending=false/.test(document.body.dataset.tyre || ''), null, { timeout: 300000 }).catch(() => { branched = false; });
      const d5 = await data(pa);
      check('the orbit branches of the row are computed in the pool (one branch, over 100 points)', branched && tfield(d5, 'branches') === 1 && tfield(d5, 'branchPoints') > 100,
        `${d5.tyre}; ${((Date.now() - t0) / 1000).toFixed(1)} s after the preset`);
      check('a worker killed mid-task is restarted once and its task finishes there', !/^1 Web Worker$/.test(dw.workers || '') || (killed && /1 died and 1 restarted/.test(d5.workers || '') && !/Orbit branches:/.test(d5.notice || '')),
        `before: ${dw.workers}; killed during the branches: ${killed}; after: ${d5.workers}; notice: ${d5.notice || 'none'}`);
      // where the panel shows its plots behind tabs (a laptop's height), the orbits' tab first
      const shown = JSON.parse((await data(pa)).widgets || '{}');
      if (Array.isArray(shown['sweep.tab2'])) { await clickWidget(pa, 'sweep.tab2'); await frames(pa, 3, 30000); }
      const orbitAt = await plotPoint(pa, 'sweep.branches', 0.5, 0.597);
      await pa.mouse.click(orbitAt.x, orbitAt.y);
      await pa.waitForFunction(() => /pick=stable-pure-rolling-orbit/.test(document.body.dataset.tyre || '') && /playing=true/.test(document.body.dataset.sim || ''), null, { timeout: 10000 }).catch(() => {});
      await frames(pa, 4);
      const d6 = await data(pa);
      check('a click on the branch picks the stable orbit and plays the simulation from it', /pick=stable-pure-rolling-orbit/.test(d6.tyre || '') && /playing=true/.test(d6.sim || '') && Number((/psimax=([\d.]+)/.exec(d6.sim || '') || [])[1]) > 0.3,
        `${d6.tyre}; ${d6.sim}`);
      await shot(pa, '16-fig-5-23-branches.png');
      // the sliding orbits' branch (issue 21): shot through the simulation in the pool, drawn
      // over the sliding sweep with its fold between the sweeps' hysteresis ends (0.36–0.38 m/s)
      let slid = true;
      await pa.waitForFunction(() => /slidingPending=false/.test(document.body.dataset.tyre || ''), null, { timeout: 300000 }).catch(() => { slid = false; });
      const d7 = await data(pa);
      check('the sliding orbits\' branch is computed in the pool (over 20 points, one fold)', slid && /sliding=true/.test(d7.tyre || '') && tfield(d7, 'slidingPoints') > 20 && tfield(d7, 'slidingFolds') === 1,
        `${d7.tyre}; ${((Date.now() - t0) / 1000).toFixed(1)} s after the preset`);
      await shot(pa, '17-fig-5-23-sliding-branch.png');
      // the exports of the sweep's plots and of the senses (the sweep diagram holds the sweep,
      // the basin edge and the sliding branch; the pure-rolling branches have their own plot)
      await pa.waitForFunction(() => { const m = /senses=(\d+)\/(\d+)/.exec(document.body.dataset.tyre || ''); return m && m[1] === m[2]; }, null, { timeout: 120000 }).catch(() => {});
      const d8 = await data(pa);
      const tabs = JSON.parse(d8.widgets || '{}');
      if (Array.isArray(tabs['sweep.tab0'])) { await clickWidget(pa, 'sweep.tab0'); await frames(pa, 3, 30000); }
      const sweepHeader = 'series,v_m_per_s,amplitude_psi_rad,frequency_hz,mean_sliding_power_w,stable,fold,mesh';
      await checkExports(pa, 'sweep.diagram', sweepHeader, (rows) => {
        const n = (k) => rowsWith(rows, 0, k).length;
        const bad = [];
        if (n('sweep_up') + n('sweep_down') !== tfield(d8, 'points')) bad.push(`${n('sweep_up')} + ${n('sweep_down')} sweep rows, the page has ${tfield(d8, 'points')} points`);
        if (n('basin_edge') !== tfield(d8, 'unstable')) bad.push(`${n('basin_edge')} basin-edge rows, the page has ${tfield(d8, 'unstable')}`);
        if (n('sliding') !== tfield(d8, 'slidingPoints') || n('sliding_fold') !== tfield(d8, 'slidingFolds')) bad.push(`${n('sliding')} sliding rows and ${n('sliding_fold')} folds, the page has ${tfield(d8, 'slidingPoints')} and ${tfield(d8, 'slidingFolds')}`);
        return bad;
      });
      if (Array.isArray(tabs['sweep.tab2'])) { await clickWidget(pa, 'sweep.tab2'); await frames(pa, 3, 30000); }
      await checkExports(pa, 'sweep.branches', sweepHeader, (rows) =>
        (rows.length === tfield(d8, 'branchPoints') && rows.every((r) => /^pure_rolling_/.test(r[0])) ? [] : [`${rows.length} rows, the page has ${tfield(d8, 'branchPoints')} branch points`]));
      if (Array.isArray(tabs['sweep.tab0'])) { await clickWidget(pa, 'sweep.tab0'); await frames(pa, 3, 30000); }
      await checkExports(pa, 'senses', 'series,part,x,y,omega,sense,l1,l1_error,amplitude_psi_rad', (rows) => {
        const h = rowsWith(rows, 0, 'hopf');
        const sensed = tfield(d8, 'super') + tfield(d8, 'sub') + tfield(d8, 'none');
        const bad = [];
        if (h.length !== sensed) bad.push(`${h.length} sensed rows, the page counts ${sensed}`);
        if (rowsWith(h, 5, 'supercritical').length !== tfield(d8, 'super') || rowsWith(h, 5, 'subcritical').length !== tfield(d8, 'sub')) bad.push('the senses differ from the page\'s counts');
        if (rowsWith(rows, 0, 'bautin').length !== tfield(d8, 'bautin')) bad.push(`${rowsWith(rows, 0, 'bautin').length} Bautin rows, the page has ${tfield(d8, 'bautin')}`);
        if (distinct(rowsWith(rows, 0, 'bistable'), 1) !== tfield(d8, 'zones')) bad.push(`${distinct(rowsWith(rows, 0, 'bistable'), 1)} bistable zones, the page has ${tfield(d8, 'zones')}`);
        return bad;
      }, 'view.chart');
      await checkReadable(pa, ['sweep.diagram', 'sweep.power', 'sweep.branches'], 'the sweep\'s three plots', '18-fig-5-23-readable', 'sweep.tab');
      await pa.close();
    }
    // a lesson from a link (#lesson=1&step=1, 1-based): the panel shows the step, the task (lower L
    // below L_cr ≈ 3.15 at V = 4) done through the L slider flips data-lesson to done=true, Next
    // advances to step 2 and sets its state; a bad lesson number gives a notice and the page goes on
    {
      const { page: p9 } = await openPage('#lesson=1&step=1');
      const lesson = async () => (await data(p9)).lesson || '';
      const d0 = await data(p9);
      const hash0 = await p9.evaluate(() => location.hash);
      let shown = true;
      await widget(p9, 'lessons.next').catch(() => { shown = false; });
      check('a lesson link opens the lessons panel at its step', shown && d0.lesson === '1/1:done=false' && /^rigid:V=4\.000000:L=4\.000000:zeta=0\.100000/.test(d0.params || '') && /&lesson=1&step=1$/.test(hash0) && !d0.notice,
        `data-lesson ${d0.lesson}, ${d0.params}, fragment ends ${hash0.slice(-20)}, notice: ${d0.notice || 'none'}`);
      // the L slider's rail spans L = 0…5: a click at 30 % sets L ≈ 1.5, below L_cr(4)
      const rail = (await widget(p9, 'slider.L')).at(0.3);
      await p9.mouse.click(rail.x, rail.y);
      let flipped = true;
      await p9.waitForFunction(() => document.body.dataset.lesson === '1/1:done=true', null, { timeout: 15000 }).catch(() => { flipped = false; });
      const d1 = await data(p9);
      check('doing the task (L below L_cr through the slider) marks the step done', flipped, `${d0.lesson} → ${d1.lesson}; ${d1.params}`);
      await shot(p9, '12-lesson.png');
      await clickWidget(p9, 'lessons.next');
      let advanced = true;
      await p9.waitForFunction(() => document.body.dataset.lesson === '1/2:done=false', null, { timeout: 10000 }).catch(() => { advanced = false; });
      const d2 = await data(p9);
      const hash2 = await p9.evaluate(() => location.hash);
      check('Next advances to step 2 and sets its state', advanced && /^rigid:V=8\.000000:L=1\.500000:zeta=0\.050000/.test(d2.params || '') && /&lesson=1&step=2$/.test(hash2),
        `${d1.lesson} → ${d2.lesson}; ${d2.params}; fragment ends ${hash2.slice(-20)}`);
      await shot(p9, '13-lesson-next.png');
      const before = Number(d2.links || 0);
      await p9.evaluate(() => { location.hash = '#lesson=99&step=1'; });
      await p9.waitForFunction((b) => Number(document.body.dataset.links || 0) > b, before, { timeout: 5000 }).catch(() => {});
      const d3 = await data(p9);
      check('a bad lesson number in a link gives a notice and the page keeps working', /lesson = `99`/.test(d3.notice || '') && /^rigid:/.test(d3.params || ''), `notice: ${d3.notice}; lesson ${d3.lesson}`);
      await p9.close();
    }
    // the classroom's screens (issue 12): a phone upright and landscape, a touch-only tablet, a
    // laptop and a 1080p projector in projector mode. The app publishes the whole rects of its main
    // views (`view.*`, `plot.*`, not clipped): each must lie inside the window with a useful size,
    // the chart and the tyre the largest. The root locus job's time is read from data-locus.
    {
      const screens = [
        { name: 'phone', width: 390, height: 844, touch: true, layout: 'tabs' },
        { name: 'phone-landscape', width: 844, height: 390, touch: true, layout: 'tabs' },
        { name: 'tablet', width: 820, height: 1180, touch: true, layout: 'tabs' },
        { name: 'laptop', width: 1400, height: 900, touch: false, layout: 'wide' },
        { name: 'projector', width: 1920, height: 1080, touch: false, layout: 'wide', projector: true },
      ];
      const sizes = [];
      // one page for the touch screens and one for the others, resized from screen to screen (a
      // page per screen cost a minute each here: the .wasm compiled, the chart and locus anew).
      // An idle page draws only the frames an input or a resize asks for: two, not four, are waited for.
      let ctx = null, pg = null;
      for (const sc of screens) {
        if (!ctx || ctx.touch !== sc.touch) {
          if (ctx) await ctx.close();
          ctx = await browser.newContext({ viewport: { width: sc.width, height: sc.height }, hasTouch: sc.touch });
          ctx.touch = sc.touch;
          pg = await ctx.newPage();
          pg.on('console', (m) => console_.push({ type: m.type(), text: m.text() }));
          pg.on('pageerror', (e) => console_.push({ type: 'pageerror', text: String(e) }));
          await pg.goto(base + '#model=string&V=0.3&L=5&zeta=0.01&Sigma=2');
          await pg.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
        } else {
          await pg.setViewportSize({ width: sc.width, height: sc.height });
          await settled(pg);
        }
        const press = async (r) => { if (sc.touch) await pg.touchscreen.tap(r.cx, r.cy); else await pg.mouse.click(r.cx, r.cy); };
        if (sc.projector) {
          await press(await widget(pg, 'check.projector'));
          await settled(pg);
        }
        await pg.waitForFunction(() => document.body.dataset.chartDone === 'true', null, { timeout: 120000 });
        let locusOk = true;
        await pg.waitForFunction(() => /done=true/.test(document.body.dataset.locus || ''), null, { timeout: 120000 }).catch(() => { locusOk = false; });
        // (the frame that published chartDone and the locus's done=true drew them: an idle page draws
        // no more, so a wait for more frames here only runs into its time-out; a frame in flight
        // gets half a second)
        await frames(pg, 1, 500);
        const d = await data(pg);
        const views = sc.layout === 'wide'
          ? [['view.chart', 300, 200], ['view.tyre', 200, 120], ['view.locus', 200, 150], ['plot.psi', 80, 50], ['plot.contact', 80, 50], ['plot.phase', 80, 50], ['plot.spectrum', 80, 50]]
          : [['view.chart', 0.8 * Math.min(sc.width, 1.4 * sc.height), 150], ['view.locus', 200, 100]];
        const measure = async (list) => {
          const all = JSON.parse((await data(pg)).widgets || '{}');
          const out = {};
          const bad = [];
          for (const [n, mw, mh] of list) {
            const r = all[n];
            if (!Array.isArray(r)) { bad.push(`${n} missing`); continue; }
            const [x, y, w, h] = r;
            out[n] = `${Math.round(w)}x${Math.round(h)}`;
            if (x < -0.5 || y < -0.5 || x + w > sc.width + 0.5 || y + h > sc.height + 0.5) bad.push(`${n} [${r.join(',')}] cut off`);
            if (w < mw || h < mh) bad.push(`${n} ${Math.round(w)}x${Math.round(h)} < ${Math.round(mw)}x${mh}`);
          }
          return { out, bad, all };
        };
        const m1 = await measure(views);
        await pg.screenshot({ path: path.join(shots, `20-${sc.name}.png`) });
        // every plot on screen carries tick numbers on both axes (issue 23)
        const plots = ['chart', 'chart.freq', 'locus.freq', 'locus.re', 'roots', 'sim.psi', 'sim.contact', 'sim.phase', 'sim.spectrum'];
        let bad = m1.bad.concat(await plotsReadable(pg, plots, true));
        let found = { ...m1.out };
        if (sc.layout === 'wide') {
          const area = (n) => { const r = m1.all[n]; return r ? r[2] * r[3] : 0; };
          const small = ['plot.psi', 'plot.contact', 'plot.phase', 'plot.spectrum'].filter((n) => area(n) > Math.min(area('view.chart'), area('view.tyre')));
          if (small.length) bad = bad.concat(small.map((n) => `${n} larger than the chart or the tyre`));
        } else {
          // the Tyre tab: the tyre view across the screen
          await press(await widget(pg, 'tab.tyre'));
          await settled(pg);
          const m2 = await measure([['view.tyre', 0.9 * sc.width, 0.3 * sc.height]]);
          bad = bad.concat(m2.bad, (await plotsReadable(pg, plots, true)).filter((b) => !/^none of/.test(b)));
          found = { ...found, ...m2.out };
          await pg.screenshot({ path: path.join(shots, `21-${sc.name}-tyre.png`) });
          await press(await widget(pg, 'tab.chart'));
          await settled(pg);
        }
        const layoutOk = (d.layout || '').startsWith(sc.layout);
        sizes.push(`${sc.name} ${sc.width}x${sc.height}: ${Object.entries(found).map(([k, v]) => `${k} ${v}`).join(', ')}`);
        console.log(`measure: ${sc.name}: root locus ${d.locus}`);
        check(`at ${sc.name} size (${sc.width}x${sc.height}) the ${sc.layout} layout shows every main view inside the window`, layoutOk && locusOk && bad.length === 0,
          `layout ${d.layout}; ${Object.entries(found).map(([k, v]) => `${k} ${v}`).join(', ')}${bad.length ? '; ' + bad.join('; ') : ''}${locusOk ? '' : '; the root locus did not finish'}`);
      }
      if (ctx) await ctx.close();
      fs.writeFileSync(path.join(shots, 'view-sizes.txt'), sizes.join('\n') + '\n');
    }
    // the tyre view as the hero: Enlarge puts it in the central area, Full screen over the whole
    // window, Back returns it beside the plots
    {
      const ph = await browser.newPage({ viewport: { width: W, height: H } });
      ph.on('console', (m) => console_.push({ type: m.type(), text: m.text() }));
      ph.on('pageerror', (e) => console_.push({ type: 'pageerror', text: String(e) }));
      await ph.goto(base + '#model=string&V=0.3&L=5&zeta=0.01&Sigma=2');
      await ph.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
      const small = await widget(ph, 'view.tyre');
      await clickWidget(ph, 'button.hero');
      await ph.waitForFunction(() => /hero=Central/.test(document.body.dataset.layout || ''), null, { timeout: 10000 }).catch(() => {});
      await quiet(ph);
      const big = await widget(ph, 'view.tyre');
      await shot(ph, '22-tyre-hero.png');
      await clickWidget(ph, 'button.fullscreen');
      await ph.waitForFunction(() => /hero=Full/.test(document.body.dataset.layout || ''), null, { timeout: 10000 }).catch(() => {});
      await quiet(ph);
      const full = await widget(ph, 'view.tyre');
      const imgFull = await shot(ph, '23-tyre-full.png');
      const drawn = regionStats(imgFull, ...full.box);
      await clickWidget(ph, 'button.hero');
      await ph.waitForFunction(() => /hero=Off/.test(document.body.dataset.layout || ''), null, { timeout: 10000 }).catch(() => {});
      const back = (await data(ph)).layout;
      check('the tyre view enlarges to the central area, then to the whole window, and goes back', big.w * big.h > 2.5 * small.w * small.h && full.w > 0.95 * W && full.h > 0.85 * H && drawn.colors > 3 && /hero=Off/.test(back || ''),
        `${Math.round(small.w)}x${Math.round(small.h)} -> ${Math.round(big.w)}x${Math.round(big.h)} -> ${Math.round(full.w)}x${Math.round(full.h)} (${drawn.colors} colours) -> ${back}`);
      await ph.close();
    }
  }
} catch (e) {
  check('browser session', false, String(e && e.stack || e));
}

// Chromium's GL driver reports a "GPU stall due to ReadPixels" when the harness takes a screenshot
// of a WebGL canvas (SwiftShader): that is the test's own doing, not the page's.
// In a Chromium whose navigator.gpu has no adapter (the WebGL2 run), the page's one probe that picks
// its build (index.html) is answered with Chromium's own warning "No available adapters.": expected
// there, once per page.
const harness = /GPU stall due to ReadPixels/;
const probes = console_.filter((m) => m.type === 'warning' && BUILD_PROBE_WARNING.test(m.text)).length;
const bad = console_.filter((m) => (m.type === 'error' || m.type === 'warning' || m.type === 'pageerror') && !harness.test(m.text) && !(build === 'webgl' && BUILD_PROBE_WARNING.test(m.text)));
if (build === 'webgl') console.log(`measure: ${probes} "No available adapters." warning(s) from the build probe`);
console.log(`measure: waits for frames that did not come: ${idleWaits.count}, ${(idleWaits.ms / 1000).toFixed(1)} s (by line: ${[...idleWaits.where].sort((a, b) => b[1] - a[1]).slice(0, 8).map(([k, v]) => `${k} ${(v / 1000).toFixed(1)} s`).join(', ')})`);
check('no console errors or warnings', bad.length === 0, bad.map((m) => `${m.type}: ${m.text}`).join(' | ').slice(0, 800));
fs.writeFileSync(path.join(shots, 'console.log'), console_.map((m) => `${m.type}: ${m.text}`).join('\n') + '\n');

await browser.close();
server.close();
const passed = results.filter((r) => r.ok).length, failed = results.length - passed;
console.log(`${process.env.SHIMMY_E2E_LABEL || 'e2e'}: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
