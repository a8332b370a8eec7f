// One-off measurement for the README (issue 20; not part of web/test.sh): the worker pool's
// figures at the lesson links whose jobs are heavy, with the pool off (?workers=0: the jobs in
// slices of the UI thread's frames), one worker and two. For each run: the jobs' wall time
// (from the link to the last result) and busy time (their steps, on the workers or in the
// frames), the UI thread's frames while the jobs run against the same page idle afterwards
// (egui's frames per second and frame CPU time; the browser's longest task, PerformanceObserver
// `longtask`), and how many frames a click needs to be answered while they run.
// Usage: node web/pool_figures.mjs [workers...]   (SHIMMY_BUILD=webgpu|webgl)
import { launchChromium } from './chromium.mjs';
import { serveDist } from './static_server.mjs';

const workerCounts = process.argv.slice(2).map(Number);
if (workerCounts.length === 0) workerCounts.push(0, 1, 2);
const only = process.env.LINKS ? process.env.LINKS.split(',') : null;
const links = [
  {
    name: 'Fig 5.23 row (lesson 5 step 6): sweep + branches',
    hash: '#lesson=5&step=6',
    done: () => { const t = document.body.dataset.tyre || ''; return /(^|:)pending=false/.test(t) && /branchesPending=false/.test(t) && /sweepS=[0-9]/.test(t) && /branchS=[0-9]/.test(t); },
    // a re-run: the speed range's end moved by 1e-7 m/s (the sweep and the branches restart)
    edit: ['swto', 0.9000001],
    figures: (d) => {
      const f = (k) => Number((d.tyre.match(new RegExp(`(^|:)${k}=([-0-9.]+)`)) || [])[2]);
      return { sweepS: f('sweepS'), sweepBusyS: f('sweepBusyS'), branchS: f('branchS'), branchBusyS: f('branchBusyS'), sensesS: f('sensesS') };
    },
  },
  {
    name: 'Fig 3.8 (lesson 4 step 2): fold chart',
    hash: '#lesson=4&step=2',
    done: () => { const n = document.body.dataset.nonlinear || ''; return /foldDone=true/.test(n) && /foldS=[0-9]/.test(n); },
    edit: ['bl', 0.5000001],
    figures: (d) => {
      const f = (k) => Number((d.nonlinear.match(new RegExp(`(^|:)${k}=([-0-9.]+)`)) || [])[2]);
      return { foldS: f('foldS'), foldBusyS: f('foldBusyS') };
    },
  },
].filter((l) => !only || only.some((o) => l.hash.includes(o)));

const recorder = () => {
  window.__long = [];
  try {
    new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__long.push([e.startTime, e.duration]); })
      .observe({ type: 'longtask', buffered: true });
  } catch (e) { window.__long = null; }
  window.__samples = [];
  setInterval(() => {
    const d = document.body ? document.body.dataset : {};
    const heard = Number(((d.poolUi || '').match(/heardMs=([0-9.]+)/) || [])[1] || 0);
    window.__samples.push([performance.now(), Number(d.frame || 0), Number(d.frameMs || 0), heard]);
  }, 50);
};

// frames per second, mean and longest egui frame CPU time, longest task, over [t0, t1] (page ms)
// (`skip`: [from, to] page-ms intervals left out: the click's frames, which step the simulation)
const stats = (samples, long, t0, t1, skip = []) => {
  const s = samples.filter(([t]) => t >= t0 && t <= t1 && !skip.some(([a, b]) => t >= a && t <= b));
  if (s.length < 2) return null;
  const frames = s[s.length - 1][1] - s[0][1];
  const seconds = (s[s.length - 1][0] - s[0][0]) / 1000;
  // one CPU time per frame: the samples where the frame number moved
  const cpu = s.filter((x, i) => i > 0 && x[1] !== s[i - 1][1]).map((x) => x[2]);
  const tasks = (long || []).filter(([t]) => t >= t0 && t <= t1).map(([, d]) => d);
  return {
    // the UI thread's time reading the workers' replies, per second of the window
    heardMsPerS: (s[s.length - 1][3] - s[0][3]) / seconds,
    fps: frames / seconds,
    cpuMs: cpu.length ? cpu.reduce((a, b) => a + b, 0) / cpu.length : 0,
    maxCpuMs: cpu.length ? Math.max(...cpu) : 0,
    medianCpuMs: cpu.length ? [...cpu].sort((a, b) => a - b)[Math.floor(cpu.length / 2)] : 0,
    frameCpuMs: cpu.map((x) => Math.round(x * 10) / 10),
    longestTaskMs: tasks.length ? Math.max(...tasks) : 0,
    longTasks: tasks.length,
  };
};

// the mouse moving over the page (10 moves a second), so that egui draws frames in both windows
// compared (an idle egui draws none)
const jiggle = (page) => {
  let on = true;
  const run = (async () => {
    for (let k = 0; on; k++) {
      await page.mouse.move(600 + (k % 2) * 40, 450).catch(() => {});
      await page.waitForTimeout(100).catch(() => {});
    }
  })();
  return async () => { on = false; await run; };
};

// pauses the live simulation (Space on the canvas) if it plays: the windows compared are then the
// page's jobs alone (a playing simulation costs the UI thread its own time in every frame)
const pause = async (page) => {
  for (let k = 0; k < 3; k++) {
    if (!/playing=true/.test(await page.evaluate(() => document.body.dataset.sim || ''))) return;
    await page.focus('canvas').catch(() => {});
    await page.keyboard.press('Space');
    await page.waitForFunction(() => !/playing=true/.test(document.body.dataset.sim || ''), null, { timeout: 10000, polling: 'raf' }).catch(() => {});
  }
};

const { server, base } = await serveDist();
const browser = await launchChromium(process.env.SHIMMY_BUILD || 'webgpu');
const rows = [];
try {
  for (const link of links) {
    for (const workers of workerCounts) {
      const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
      const errors = [];
      page.on('pageerror', (e) => errors.push(String(e)));
      await page.addInitScript(recorder);
      await page.goto(`${base}?workers=${workers}${link.hash}`);
      await page.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 120000 });
      const wait = () => page.waitForFunction(link.done, null, { timeout: 30 * 60000, polling: 200 });
      await wait();
      const first = link.figures(await page.evaluate(() => ({ ...document.body.dataset })));
      // the page idle (its jobs done), then the same jobs again from an edited link: the UI
      // thread's frames compared in the same run, without the page's start-up in either window
      await pause(page);
      await page.waitForTimeout(1000);
      let stop = jiggle(page);
      const idle0 = await page.evaluate(() => performance.now());
      await page.waitForTimeout(8000);
      const idle1 = await page.evaluate(() => performance.now());
      await stop();
      const restarts = await page.evaluate(() => `${document.body.dataset.tyre}|${document.body.dataset.nonlinear}`);
      await page.evaluate(([k, v]) => {
        const h = location.hash;
        const re = new RegExp(`([#&])${k}=[^&]*`);
        location.hash = re.test(h) ? h.replace(re, `$1${k}=${v}`) : `${h}&${k}=${v}`;
      }, link.edit);
      await page.waitForFunction((r) => `${document.body.dataset.tyre}|${document.body.dataset.nonlinear}` !== r, restarts, { timeout: 20000 });
      await pause(page);
      const busy0 = await page.evaluate(() => performance.now());
      stop = jiggle(page);
      // an input while the jobs run: Space (play/pause the simulation, on the canvas's focus),
      // answered how many frames later (where the view has a simulation)
      let click = null;
      const skip = [];
      await page.waitForTimeout(500);
      const before = await page.evaluate(() => ({ f: Number(document.body.dataset.frame), sim: document.body.dataset.sim || '', t: performance.now() }));
      if (/playing=/.test(before.sim)) {
        await page.focus('canvas').catch(() => {});
        const wasPlaying = /playing=true/.test(before.sim);
        await page.keyboard.press('Space');
        await page.waitForFunction((p) => /playing=true/.test(document.body.dataset.sim || '') !== p, wasPlaying, { timeout: 20000, polling: 'raf' }).catch(() => {});
        const after = await page.evaluate(() => ({ f: Number(document.body.dataset.frame), t: performance.now(), sim: document.body.dataset.sim || '' }));
        click = { frames: after.f - before.f, ms: Math.round(after.t - before.t), toggled: /playing=true/.test(after.sim) !== wasPlaying };
        await page.keyboard.press('Space');
        await pause(page);
        // the frames from the click to the pause again played the simulation: not the jobs' cost
        skip.push([before.t, await page.evaluate(() => performance.now() + 100)]);
      }
      await page.waitForFunction(link.done, null, { timeout: 30 * 60000, polling: 200 });
      const busy1 = await page.evaluate(() => performance.now());
      await stop();
      const d = await page.evaluate(() => ({ ...document.body.dataset }));
      const { samples, long } = await page.evaluate(() => ({ samples: window.__samples, long: window.__long }));
      const row = {
        link: link.name,
        workers,
        pool: d.workers,
        first,
        rerun: link.figures(d),
        busy: stats(samples, long, busy0, busy1, skip),
        idle: stats(samples, long, idle0, idle1),
        click,
        errors: errors.length,
      };
      rows.push(row);
      console.log(JSON.stringify(row));
      await page.close();
    }
  }
  // the chart refined to 400² (CELLS=N for another side; from the default page's 300², a `cells`
  // edit of its link), the simulation paused: with one worker and with two, three times each
  if (!only || only.includes('cells')) {
    const cells = Number(process.env.CELLS || 400);
    const chart = {};
    const job = {};
    for (const rep of [0, 1, 2]) {
      for (const workers of workerCounts.filter((w) => w > 0)) {
        const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
        await page.goto(`${base}?workers=${workers}`);
        await page.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 120000 });
        await page.waitForFunction(() => document.body.dataset.chartDone === 'true', null, { timeout: 300000 });
        await pause(page);
        await page.waitForTimeout(1000);
        const t0 = await page.evaluate((n) => { location.hash = `${location.hash}&cells=${n}`; return performance.now(); }, cells);
        await page.waitForFunction(() => document.body.dataset.chartDone !== 'true', null, { timeout: 20000 }).catch(() => {});
        await page.waitForFunction(() => document.body.dataset.chartDone === 'true', null, { timeout: 300000, polling: 50 });
        const t1 = await page.evaluate(() => performance.now());
        (chart[workers] = chart[workers] || []).push(Math.round(t1 - t0));
        // the job's own wall time (its restart to its last band in) and its bands' worker time
        const cj = await page.evaluate(() => document.body.dataset.chartJob || '');
        (job[workers] = job[workers] || []).push(cj);
        await page.close();
      }
    }
    console.log(JSON.stringify({ cells, chartMs: chart, job }));
  }
} finally {
  await browser.close();
  server.close();
}
