// The README's picture of the page (media/viewer.png): crater view on a run folder, the
// state at a fraction of the run, force chains on, one disk picked. Not a test.
//   node screenshot.mjs CRATER RUN_DIR OUT.png [FRACTION]
// (run it where playwright-core is installed: scripts/setup-browser.sh DIR, then from DIR)
import { spawn } from 'node:child_process';
import { chromium } from 'playwright-core';

const [crater, runDir, out, fraction = '0.25'] = process.argv.slice(2);
const child = spawn(crater, ['view', runDir, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => {
  let text = '';
  child.stdout.on('data', (d) => {
    text += d;
    const m = text.match(/at (http:\S+\/)/);
    if (m) resolve(m[1]);
  });
});
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking'],
});
const page = await browser.newPage({ viewport: { width: 1200, height: 680 } });
await page.goto(url);
const frames = () => page.evaluate(() => Number(document.getElementById('view').dataset.frames || 0));
const settle = async (n) => {
  await page.waitForFunction((k) => Number(document.getElementById('view').dataset.frames || 0) > k, n);
  await page.waitForTimeout(400);
};
await settle(0);
let n = await frames();
await page.check('#chains');
await settle(n);
n = await frames();
await page.evaluate((f) => {
  const slider = document.getElementById('slider');
  slider.value = String(Math.round(Number(slider.max) * Number(f)));
  slider.dispatchEvent(new Event('input'));
}, fraction);
await settle(n);
// Pick the projectile: the disk at the trajectory's point at the time shown.
const target = await page.evaluate(() => {
  const t = state.trajectory;
  let k = 0;
  while (k + 1 < t.t.length && t.t[k + 1] <= state.time) ++k;
  const [px, py] = toPixel(t.x[k], t.y[k]);
  const ratio = window.devicePixelRatio || 1;
  return [px / ratio, py / ratio];
});
const box = await page.locator('#stage').boundingBox();
await page.mouse.click(box.x + target[0], box.y + target[1]);
await page.waitForTimeout(600);
await page.screenshot({ path: out });
await browser.close();
child.kill('SIGTERM');
