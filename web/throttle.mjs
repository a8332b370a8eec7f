// Time to the first chart on a slow connection (issue 12): serves dist/ on 127.0.0.1 like e2e.mjs
// and opens the page in headless Chromium with Chromium's network emulation (CDP
// Network.emulateNetworkConditions: 10 Mbit/s down = 1.25e6 bytes/s, 40 ms latency, cache off),
// twice: the files as they are (any static file server), and with the .wasm, .js and .html sent
// gzip-encoded (what a school's web server typically does). For each it prints the time from
// navigation to the loading indicator's first progress text, to the end of the .wasm's download,
// to the first (coarse, 40×40) chart and to the finest (300×300, refinement done) chart, and checks
// that the loading indicator showed the download's progress ("N of M MB", more than one value).
// It does so for each of the page's two builds (web/build.sh): the WebGPU one in a Chromium with a
// WebGPU adapter (SwiftShader's, `--enable-unsafe-webgpu`), the WebGL2 one in a Chromium without.
// Prints "throttle: N passed, N failed" and exits non-zero on any failure.
//   SHIMMY_THROTTLE_MODES=plain,gzip (default both)   SHIMMY_THROTTLE_BPS=1250000   SHIMMY_THROTTLE_LATENCY=40
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { BUILD_PROBE_WARNING, backendOf, launchChromium } from './chromium.mjs';
import { dist, serveDist, warmGzip } from './static_server.mjs';

const bps = Number(process.env.SHIMMY_THROTTLE_BPS || 1.25e6);
const latency = Number(process.env.SHIMMY_THROTTLE_LATENCY || 40);
const modes = (process.env.SHIMMY_THROTTLE_MODES || 'plain,gzip').split(',').filter(Boolean);
const builds = (process.env.SHIMMY_THROTTLE_BUILDS || 'webgpu,webgl').split(',').filter(Boolean);

const results = [];
const check = (name, ok, detail = '') => { results.push({ name, ok }); console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ' — ' + detail : ''}`); };

// runs in the page before its own scripts: notes when each thing first appears (ms since navigation)
const recorder = () => {
  const t = {};
  const texts = [];
  window.__shimmyTimes = t;
  window.__shimmyTexts = texts;
  const note = (k) => { if (!(k in t)) t[k] = Math.round(performance.now()); };
  const poll = () => {
    const d = document.body ? document.body.dataset : {};
    if (d.loading && texts[texts.length - 1] !== d.loading) texts.push(d.loading);
    if (/\d of [\d.]+ MB|[\d.]+ MB/.test(d.loading || '')) note('progress');
    if (d.wasmLoaded) note('downloaded');
    if (d.eframe === 'ready') note('ready');
    const c = d.chart || '';
    if (/^\d+x\d+:/.test(c)) note('firstChart');
    if (/^300x300:/.test(c) && d.chartDone === 'true') note('finestChart');
    if (!('finestChart' in t)) setTimeout(poll, 10);
  };
  poll();
};

const consoleBad = [];
const summary = [];
for (const build of builds) {
  const wasmFile = path.join(dist, `shimmy_explorer_${build}_bg.wasm`);
  const wasmBytes = fs.statSync(wasmFile).size;
  const wasmGz = zlib.gzipSync(fs.readFileSync(wasmFile), { level: 9 }).length;
  console.log(`throttle, ${build} build: ${(bps * 8 / 1e6).toFixed(1)} Mbit/s down, ${latency} ms latency, cache disabled; .wasm ${(wasmBytes / 1e6).toFixed(2)} MB (${(wasmGz / 1e6).toFixed(2)} MB gzip -9)`);
  const browser = await launchChromium(build);
  try {
    for (const mode0 of modes) {
      const mode = `${build} ${mode0}`;
      const { server, base } = await serveDist({ gzip: mode0 === 'gzip' });
      if (mode0 === 'gzip') warmGzip();
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') consoleBad.push({ build, text: m.text(), line: `${mode}: ${m.type()}: ${m.text()}` }); });
      page.on('pageerror', (e) => consoleBad.push({ build, text: String(e), line: `${mode}: pageerror: ${e}` }));
      const cdp = await page.context().newCDPSession(page);
      await cdp.send('Network.enable');
      await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
      await cdp.send('Network.emulateNetworkConditions', { offline: false, latency, downloadThroughput: bps, uploadThroughput: bps / 4 });
      await page.addInitScript(recorder);
      const wall0 = Date.now();
      await page.goto(base, { waitUntil: 'commit' });
      let finished = true;
      await page.waitForFunction(() => 'finestChart' in (window.__shimmyTimes || {}), null, { timeout: 150000, polling: 100 }).catch(() => { finished = false; });
      const t = await page.evaluate(() => window.__shimmyTimes || {});
      const texts = await page.evaluate(() => window.__shimmyTexts || []);
      // the .wasm's network timing: when its last byte arrived, and how many bytes came over the wire
      const res = await page.evaluate(() => {
        const e = performance.getEntriesByType('resource').find((r) => /\.wasm$/.test(r.name));
        return e ? { end: Math.round(e.responseEnd), encoded: e.encodedBodySize, decoded: e.decodedBodySize } : null;
      });
      const wasmEnd = res ? res.end : null;
      const wasmTransfer = res ? res.encoded : 0;
      const s = (k) => (k in t ? `${(t[k] / 1000).toFixed(2)} s` : 'never');
      const line = `${mode}: .wasm ${(wasmTransfer / 1e6).toFixed(2)} MB over the wire; first progress text ${s('progress')}, .wasm downloaded ` +
        `${wasmEnd !== null ? `${(wasmEnd / 1000).toFixed(2)} s` : '?'} (all of it handed to the compiler by ${s('downloaded')}), app ready ${s('ready')}, first chart ${s('firstChart')}, finest chart ${s('finestChart')}` +
        ` (wall ${((Date.now() - wall0) / 1000).toFixed(1)} s)`;
      console.log(`measure: ${line}`);
      summary.push(line);
      const progressTexts = texts.filter((x) => /[\d.]+ of [\d.]+ MB/.test(x));
      const last = progressTexts[progressTexts.length - 1] || '';
      // the last text the 10 ms poll saw reaches the total within the display's 0.1 MB (the very last
      // chunk and "Starting…" can come in one task)
      const m = /([\d.]+) of ([\d.]+) MB/.exec(last) || [];
      check(`${mode}: the loading indicator shows the download's progress`, progressTexts.length >= 3 && Number(m[2]) - Number(m[1]) <= 0.1 + 1e-9 && texts.includes('Starting…'),
        `${progressTexts.length} progress texts, first "${progressTexts[0] || ''}", last "${last}", then ${JSON.stringify(texts.slice(-1)[0] || '')}`);
      check(`${mode}: the page reaches the finest chart under throttling`, finished && t.progress < wasmEnd && t.downloaded <= t.firstChart && t.firstChart <= t.finestChart,
        JSON.stringify(t));
      const gone = await page.evaluate(() => !document.getElementById('loading'));
      check(`${mode}: the loading indicator is gone once the app runs`, gone);
      if (mode0 === 'gzip') check(`${mode}: the .wasm went over the wire gzip-encoded`, wasmTransfer > 0 && wasmTransfer < 0.8 * wasmBytes, `${wasmTransfer} of ${wasmBytes} bytes`);
      const ran = await page.evaluate(() => ({ build: document.body.dataset.build, backend: document.body.dataset.gpuBackend }));
      check(`${mode}: the page loaded the ${build} build and runs on its backend`, ran.build === build && ran.backend === backendOf(build), JSON.stringify(ran));
      await page.close();
      server.close();
    }
  } catch (e) {
    check(`${build}: browser session`, false, String(e && e.stack || e));
  }
  await browser.close();
}
// as in e2e.mjs: SwiftShader's "GPU stall due to ReadPixels" is the GL driver's note, not the page's
// and the WebGL2 run's build probe is answered with Chromium's "No available adapters." (e2e.mjs)
const harness = /GPU stall due to ReadPixels/;
consoleBad.splice(0, consoleBad.length, ...consoleBad.filter((m) => !harness.test(m.text) && !(m.build === 'webgl' && BUILD_PROBE_WARNING.test(m.text))));
check('no console errors or warnings', consoleBad.length === 0, consoleBad.map((m) => m.line).join(' | ').slice(0, 800));
const passed = results.filter((r) => r.ok).length, failed = results.length - passed;
console.log(`throttle: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
