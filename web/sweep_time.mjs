// One-off measurement (not part of web/test.sh): the Fig 5.23 preset's sweep (15 speeds up and down,
// the bisections) run to its end in the page, senses off; prints the page's data-tyre.
import { launchChromium } from './chromium.mjs';
import { serveDist } from './static_server.mjs';
const { server, base } = await serveDist();
const browser = await launchChromium(process.env.SHIMMY_BUILD || 'webgpu');
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(base);
  await page.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
  await page.waitForFunction(() => document.body.dataset.chartDone === 'true', null, { timeout: 120000 });
  const w = await page.evaluate(() => JSON.parse(document.body.dataset.widgets || '{}')['preset.fig523']);
  await page.mouse.click(w[0] + w[2] / 2, w[1] + w[3] / 2);
  await page.waitForTimeout(2000);
  const hash = await page.evaluate(() => location.hash);
  await page.evaluate((h) => { location.hash = h.replace('senses=1', 'senses=0'); }, hash);
  const t0 = Date.now();
  const minutes = Number(process.env.MINUTES || 40);
  await page.waitForFunction(() => /pending=false/.test(document.body.dataset.tyre || ''), null, { timeout: minutes * 60000, polling: 5000 }).catch(() => {});
  const d = await page.evaluate(() => ({ ...document.body.dataset }));
  console.log(`after ${((Date.now() - t0) / 1000).toFixed(0)} s: ${d.tyre}; frame CPU ${d.frameMs} ms`);
  await page.screenshot({ path: new URL('./screenshots/16-fig-5-23-sweep-done.png', import.meta.url).pathname });
} finally {
  await browser.close();
  server.close();
}
