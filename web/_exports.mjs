// ad-hoc: downloads a plot's exports and renders its SVG for a look (not part of the tests)
import fs from 'node:fs';
import { launchChromium } from './chromium.mjs';
import { serveDist } from './static_server.mjs';
const [hash, plot, wait, out] = [process.argv[2], process.argv[3], process.argv[4], process.argv[5]];
const { server, base } = await serveDist();
const browser = await launchChromium('webgpu');
const page = await browser.newPage({ viewport: { width: 1400, height: 900 }, acceptDownloads: true });
await page.goto(base + hash);
await page.waitForFunction(() => document.body.dataset.eframe === 'ready', null, { timeout: 60000 });
await page.waitForFunction(new Function(`return ${wait};`), null, { timeout: 300000 });
const click = async (name) => {
  const r = await page.evaluate((n) => { const c = document.querySelector('canvas').getBoundingClientRect(); const w = JSON.parse(document.body.dataset.widgets || '{}')[n]; return w ? [w[0] + c.left + w[2] / 2, w[1] + c.top + w[3] / 2] : null; }, name);
  if (!r) throw new Error('no ' + name);
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), page.mouse.click(r[0], r[1])]);
  const p = `${out}.${name.split('.').pop()}`;
  fs.copyFileSync(await dl.path(), p);
  return p;
};
await page.waitForTimeout(1500);
for (const f of ['csv', 'png', 'svg']) console.log(await click(`${plot}.${f}`));
await page.screenshot({ path: `${out}-page.png` });
const svg = fs.readFileSync(`${out}.svg`, 'utf8');
const p2 = await browser.newPage({ viewport: { width: 700, height: 500 } });
await p2.setContent(`<body style="margin:0">${svg}</body>`);
await p2.screenshot({ path: `${out}-svg.png` });
await browser.close(); server.close();
