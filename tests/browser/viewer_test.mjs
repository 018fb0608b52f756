// End-to-end test of `crater view` in a real browser: Debian's chromium driven by
// Playwright. Run by run_browser_test.sh (which makes the run and installs what is needed):
//   node viewer_test.mjs CRATER RUN_DIR LIVE_SCENE WORK_DIR [--set KEY=VALUE for the live run]...
// Checks, each against something the page does not compute itself:
//   - moving the time slider, zooming (wheel) and changing the colour mode each change the
//     picture (compared pixel for pixel);
//   - clicking the grain nearest the view's centre, taken from final_state.csv of the run
//     (the last stored state is the final state), shows that grain's id;
//   - live mode: pause holds the simulation (no new states), step adds one stored state and
//     the picture changes;
//   - the PNG and MP4 exports download a PNG and an MP4;
//   - the server exits with 0 on SIGTERM.
// Writes WORK_DIR/viewer.png (a screenshot of the page).
import { spawn } from 'node:child_process';
import { readFileSync, statSync } from 'node:fs';
import { chromium } from 'playwright-core';

const [crater, runDir, liveScene, workDir, ...liveArgs] = process.argv.slice(2);
const failures = [];
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
}

/** Starts `crater view ARGS --port 0` and resolves with {child, url} once it listens. */
function startViewer(args) {
  return new Promise((resolve, reject) => {
    const child = spawn(crater, ['view', ...args, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error(`crater view did not start: ${out}`)), 60000);
    const onData = (data) => {
      out += data;
      const match = out.match(/at (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (match) {
        clearTimeout(timer);
        resolve({ child, url: match[1] });
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('exit', (code) => reject(new Error(`crater view exited with ${code}: ${out}`)));
  });
}

function stopViewer(child) {
  return new Promise((resolve) => {
    child.removeAllListeners('exit');
    child.on('exit', (code, signal) => resolve({ code, signal }));
    child.kill('SIGTERM');
  });
}

const frames = (page) => page.evaluate(() => Number(document.getElementById('view').dataset.frames || 0));
const picture = (page) => page.evaluate(() => document.getElementById('view').toDataURL('image/png'));

/** Does `action`, then waits until the page has shown a newer picture than before it. */
async function afterNewFrame(page, action) {
  const before = await frames(page);
  await action();
  await page.waitForFunction((n) => Number(document.getElementById('view').dataset.frames || 0) > n,
                             before, { timeout: 30000 });
  // Let a coalesced follow-up request (several events folded into one) settle too.
  await page.waitForFunction(() => !document.getElementById('status').textContent.includes('...'),
                             null, { timeout: 30000 });
  await page.waitForTimeout(300);
  return picture(page);
}

function finalGrains(dir) {
  const lines = readFileSync(`${dir}/final_state.csv`, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const col = (name) => header.indexOf(name);
  return lines.slice(1).map((line) => {
    const v = line.split(',');
    return { id: Number(v[col('id')]), kind: v[col('kind')], x: Number(v[col('x')]),
             y: Number(v[col('y')]), radius: Number(v[col('radius')]) };
  }).filter((g) => g.kind === 'grain');
}

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking'],
});
try {
  // ---- a stored run --------------------------------------------------------------------
  const viewer = await startViewer([runDir]);
  const page = await browser.newPage({ viewport: { width: 1100, height: 640 } });
  page.on('pageerror', (error) => failures.push(`page error: ${error.message}`));
  await page.goto(viewer.url);
  await page.waitForFunction(() => Number(document.getElementById('view').dataset.frames || 0) > 0,
                             null, { timeout: 30000 });
  await page.waitForTimeout(500);
  const count = await page.evaluate(() => state.count);
  check(count > 10, `the page lists the run's ${count} stored states`);

  const first = await picture(page);
  const later = await afterNewFrame(page, () => page.evaluate(() => {
    const slider = document.getElementById('slider');
    slider.value = String(Math.floor(Number(slider.max) * 0.75));
    slider.dispatchEvent(new Event('input'));
  }));
  check(later !== first, 'moving the time slider changes the picture');

  const box = await page.locator('#stage').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height * 0.7);
  const zoomed = await afterNewFrame(page, () => page.mouse.wheel(0, -600));
  check(zoomed !== later, 'zooming with the wheel changes the picture');
  const ppm = await page.evaluate(() => state.view.ppm);

  // The last stored state is the run's final state: click the grain nearest the centre.
  await afterNewFrame(page, () => page.evaluate(() => {
    const slider = document.getElementById('slider');
    slider.value = slider.max;
    slider.dispatchEvent(new Event('input'));
  }));
  const view = await page.evaluate(() => state.view);
  check(view.ppm > ppm * 0.999, `the zoom is kept across time steps (${view.ppm.toFixed(0)} px/m)`);
  const grains = finalGrains(runDir);
  let target = grains[0];
  for (const g of grains) {
    if (Math.hypot(g.x - view.cx, g.y - view.cy) < Math.hypot(target.x - view.cx, target.y - view.cy)) target = g;
  }
  const ratio = await page.evaluate(() => window.devicePixelRatio || 1);
  const clickX = box.x + (view.width / 2 + (target.x - view.cx) * view.ppm) / ratio;
  const clickY = box.y + (view.height / 2 - (target.y - view.cy) * view.ppm) / ratio;
  await page.mouse.click(clickX, clickY);
  await page.waitForFunction(() => document.getElementById('disk').dataset.id !== undefined &&
                                   document.getElementById('disk').dataset.id !== '',
                             null, { timeout: 10000 });
  const shownId = await page.evaluate(() => document.getElementById('disk').dataset.id);
  check(Number(shownId) === target.id,
        `clicking grain ${target.id} (final_state.csv) shows id ${shownId}`);

  const forceColours = await picture(page);
  const speedColours = await afterNewFrame(page, () => page.selectOption('#colour', 'speed'));
  check(speedColours !== forceColours, 'switching the colour mode to speed changes the picture');

  // Export: the view as PNG, states 0..5 as MP4, both as downloads.
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#export-png')]);
  const pngBytes = readFileSync(await png.path());
  check(pngBytes.subarray(1, 4).toString() === 'PNG' && pngBytes.length > 1000,
        `export PNG downloads a PNG (${pngBytes.length} bytes)`);
  await page.fill('#movie-first', '0');
  await page.fill('#movie-last', '5');
  const [mp4] = await Promise.all([page.waitForEvent('download', { timeout: 60000 }),
                                   page.click('#export-mp4')]);
  const mp4Bytes = readFileSync(await mp4.path());
  check(mp4Bytes.subarray(4, 8).toString() === 'ftyp', `export MP4 downloads an MP4 (${mp4Bytes.length} bytes)`);

  // The README's screenshot: the whole box at a moment of the impact, force chains on.
  await page.selectOption('#colour', 'force');
  await page.click('#reset');
  await afterNewFrame(page, () => page.check('#chains'));
  await afterNewFrame(page, () => page.evaluate(() => {
    const slider = document.getElementById('slider');
    slider.value = String(Math.floor(Number(slider.max) * 0.3));
    slider.dispatchEvent(new Event('input'));
  }));
  await page.screenshot({ path: `${workDir}/viewer.png` });
  check(statSync(`${workDir}/viewer.png`).size > 10000, 'a screenshot of the page was saved');

  const stopped = await stopViewer(viewer.child);
  check(stopped.code === 0, `crater view exits with 0 on SIGTERM (got ${stopped.code}, ${stopped.signal})`);
  await page.close();

  // ---- a live run ----------------------------------------------------------------------
  const live = await startViewer([liveScene, '--out', `${workDir}/live`, ...liveArgs]);
  const livePage = await browser.newPage({ viewport: { width: 1000, height: 600 } });
  livePage.on('pageerror', (error) => failures.push(`live page error: ${error.message}`));
  await livePage.goto(live.url);
  await livePage.waitForFunction(() => !document.getElementById('live-bar').hidden, null, { timeout: 30000 });
  await livePage.waitForFunction(() => state.count >= 3, null, { timeout: 60000 });
  await livePage.click('#live-pause');
  await livePage.waitForFunction(() => document.getElementById('live-status').dataset.phase === 'paused',
                                 null, { timeout: 30000 });
  await livePage.waitForTimeout(1500);  // pushes of the states written before the pause
  const heldCount = await livePage.evaluate(() => state.count);
  await livePage.waitForTimeout(1500);
  const stillCount = await livePage.evaluate(() => state.count);
  check(stillCount === heldCount && heldCount > 0,
        `paused, the live run writes no states (${heldCount} then ${stillCount})`);
  const beforeStep = await afterNewFrame(livePage, () => livePage.evaluate(() => showState(state.count - 1)));
  const afterStep = await afterNewFrame(livePage, () => livePage.click('#live-step'));
  const steppedCount = await livePage.evaluate(() => state.count);
  check(steppedCount === heldCount + 1, `step writes one more state (${heldCount} -> ${steppedCount})`);
  check(afterStep !== beforeStep, 'step changes the live picture');
  // After its one step the run holds again: the page shows `paused`, the server's own
  // status (GET /api/live) says so, and no further state is written.
  const pausedAgain = await livePage
    .waitForFunction(() => document.getElementById('live-status').dataset.phase === 'paused',
                     null, { timeout: 30000 })
    .then(() => true, () => false);
  const serverPhase = await livePage.evaluate(async () => (await (await fetch('/api/live')).json()).phase);
  await livePage.waitForTimeout(1500);
  const afterStepCount = await livePage.evaluate(() => state.count);
  check(pausedAgain && serverPhase === 'paused' && afterStepCount === steppedCount,
        `after the step the live run is paused again (page ${pausedAgain ? 'paused' : 'not paused'}, ` +
        `server ${serverPhase}, states ${steppedCount} then ${afterStepCount})`);
  const liveStopped = await stopViewer(live.child);
  check(liveStopped.code === 0, `live crater view exits with 0 on SIGTERM (got ${liveStopped.code})`);
} finally {
  await browser.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed:\n  ${failures.join('\n  ')}`);
  process.exit(1);
}
console.log('all browser checks passed');
