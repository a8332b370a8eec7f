// Memory soak of the built page (issue 11): serves dist/, opens it in headless Chromium, starts the
// live simulation at point A (Space) and keeps the stability chart refining — every 20 s the chart
// window is edited through the link (the chart restarts, the simulation keeps running) and every
// 2 minutes the ζ slider is moved (chart and simulation restart). Every --every seconds it samples the
// JS heap after a garbage collection (CDP HeapProfiler.collectGarbage, Runtime.getHeapUsage) and the
// wasm memory (`data-wasm-bytes`, the byte length of the module's WebAssembly.Memory, which the app
// publishes), prints a table and a verdict, and exits non-zero if memory grew.
//
//   node web/soak.mjs [--minutes 10] [--every 10]     (not part of web/test.sh; build dist/ first)
//
// Flat: after a one-minute warm-up, the largest value of the last third of the samples is at most
// max(10 %, 2 MiB) above the largest of the first third, for both the JS heap and the wasm memory.
import fs from 'node:fs';
import path from 'node:path';
import { launchChromium } from './chromium.mjs';
import { dist, serveDist } from './static_server.mjs';

const arg = (name, dflt) => {
  const i = process.argv.indexOf(`--${name}`);
  const v = i >= 0 ? Number(process.argv[i + 1]) : dflt;
  if (!(v > 0)) { console.error(`--${name} needs a positive number`); process.exit(2); }
  return v;
};
const minutes = arg('minutes', 10);
const every = arg('every', 10);
const WARM_UP_S = Math.min(60, minutes * 60 / 4);
const MIB = 1024 * 1024;

if (!fs.existsSync(path.join(dist, 'index.html'))) { console.error(`no ${dist}/index.html: run web/build.sh first`); process.exit(2); }
const { server, base } = await serveDist();

const browser = await launchChromium(process.env.SHIMMY_BUILD || 'webgpu');
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
const errors = [];
page.on('pageerror', (e) => errors.push(String(e)));
page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
const cdp = await page.context().newCDPSession(page);
const data = () => page.evaluate(() => ({ ...document.body.dataset }));
// a widget's rectangle by its name in data-widgets (src/app/widgets/handles.rs)
const widget = async (name) => {
  await page.waitForFunction((n) => Boolean(JSON.parse(document.body.dataset.widgets || '{}')[n]), name, { timeout: 30000 });
  const [x, y, w, h] = await page.evaluate((n) => JSON.parse(document.body.dataset.widgets)[n], name);
  return { x, y, w, h, cy: y + h / 2 };
};

await page.goto(base + '#model=string&V=0.3&L=5&zeta=0.01&Sigma=2&Vmin=0&Vmax=0.5&Lmin=0&Lmax=6');
await page.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
// the empty panel area right of the "Presets" heading takes the focus from any widget, then Space plays
const heading = await widget('heading.presets');
await page.mouse.click(heading.x + heading.w + 40, heading.cy);
await page.keyboard.press('Space');
await page.waitForFunction(() => /playing=true/.test(document.body.dataset.sim || ''), null, { timeout: 10000 })
  .catch(() => { console.error('soak: the simulation did not start'); });

const rows = [];
const t0 = Date.now();
let restarts = 0;
let zetaMoves = 0;
const sample = async () => {
  await cdp.send('HeapProfiler.collectGarbage');
  const heap = await cdp.send('Runtime.getHeapUsage');
  const d = await data();
  const sim = /t=([\d.]+).*playing=(\w+)/.exec(d.sim || '') || [];
  const row = {
    s: (Date.now() - t0) / 1000, heap: heap.usedSize, wasm: Number(d.wasmBytes || NaN),
    simT: Number(sim[1]), playing: sim[2], chart: (/gen=(\d+)/.exec(d.chart || '') || [])[1], done: d.chartDone, frameMs: d.frameMs,
  };
  rows.push(row);
  console.log(`${row.s.toFixed(0).padStart(5)} s  JS heap ${(row.heap / MIB).toFixed(2).padStart(7)} MiB  wasm ${(row.wasm / MIB).toFixed(2).padStart(7)} MiB  sim t ${String(row.simT).padStart(8)} s playing=${row.playing}  chart gen ${row.chart} done=${row.done}  restarts ${restarts}  frame ${row.frameMs} ms`);
};

console.log(`soak: ${minutes} min, a sample every ${every} s (JS heap after GC, wasm memory), ${base}`);
let nextSample = 0, nextWindow = 20, nextZeta = 120;
const end = minutes * 60;
for (;;) {
  const s = (Date.now() - t0) / 1000;
  if (s >= nextSample) { await sample(); nextSample += every; }
  if (s >= end) break;
  if (s >= nextZeta) {
    // the ζ slider (0…0.3): alternately ζ ≈ 0.015 and 0.03 — chart and simulation restart
    const rail = await widget('slider.zeta');
    await page.mouse.click(rail.x + (zetaMoves % 2 ? 0.05 : 0.1) * rail.w, rail.cy);
    await page.mouse.click(heading.x + heading.w + 40, heading.cy);
    zetaMoves += 1; restarts += 1; nextZeta += 120;
    const d = await data();
    if (!/playing=true/.test(d.sim || '')) await page.keyboard.press('Space');
  } else if (s >= nextWindow) {
    // the chart window through the link: the chart restarts, the simulation runs on
    await page.evaluate((k) => { location.hash = `${location.hash.replace(/&?Vmax=[^&]*/, '')}&Vmax=${k % 2 ? 0.5 : 0.6}`; }, restarts);
    restarts += 1; nextWindow += 20;
  }
  await page.waitForTimeout(500);
}
await browser.close();
server.close();

// the verdict
const warm = rows.filter((r) => r.s >= WARM_UP_S);
const third = Math.max(1, Math.floor(warm.length / 3));
const verdict = (key) => {
  const all = rows.map((r) => r[key]).filter(Number.isFinite);
  const first = Math.max(...warm.slice(0, third).map((r) => r[key]));
  const last = Math.max(...warm.slice(-third).map((r) => r[key]));
  const allowed = Math.max(0.1 * first, 2 * MIB);
  const ok = all.length === rows.length && Number.isFinite(first) && last - first <= allowed;
  const mib = (x) => (x / MIB).toFixed(2);
  console.log(`${key === 'heap' ? 'JS heap' : 'wasm memory'}: start ${mib(all[0])} MiB, end ${mib(all[all.length - 1])} MiB, max ${mib(Math.max(...all))} MiB; ` +
    `max of the first third after warm-up ${mib(first)}, of the last third ${mib(last)} (${last >= first ? '+' : ''}${mib(last - first)} MiB, allowed +${mib(allowed)}): ${ok ? 'flat' : 'GROWS'}`);
  return ok;
};
const heapOk = verdict('heap');
const wasmOk = verdict('wasm');
const simT = rows.map((r) => r.simT).filter(Number.isFinite);
console.log(`activity: ${restarts} chart restarts (${zetaMoves} by the ζ slider), simulated time up to ${Math.max(...simT).toFixed(1)} s between restarts; page errors: ${errors.length}${errors.length ? ' — ' + errors.slice(0, 3).join(' | ') : ''}`);
const ok = heapOk && wasmOk && errors.length === 0 && rows.length >= 3;
console.log(`soak: ${ok ? 'flat' : 'FAILED'} over ${minutes} min (${rows.length} samples)`);
process.exit(ok ? 0 : 1);
