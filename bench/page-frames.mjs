// The playground's frame times in headless Chromium (issue 11.8): per preset, the 95th percentile of the intervals
// between animation frames while idle (paused in IK mode) and while playing its solver, as `npm start` serves the page.
//   node bench/page-frames.mjs [--seconds 3] [--root web/dist] [preset ...]
// Then, after the play, the render alone (the median of 7 renders of the view with its ghosts, each waited for by a
// one-pixel read-back) at rest and in motion: on a software renderer the view draws its frames in motion at half
// resolution with lighter shapes (web/src/scene-view.js, MOVING_PIXEL_RATIO); on a GPU the two are the same.
// Prints one line per preset and the load average; figures, not a test (the machine's load moves them).
import { loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { startBrowser } from '../tests/browser/harness.mjs';

const args = process.argv.slice(2);
const at = args.indexOf('--seconds');
const seconds = at >= 0 ? Number(args.splice(at, 2)[1]) : 3;
const rootAt = args.indexOf('--root');
const root = rootAt >= 0 ? args.splice(rootAt, 2)[1] : fileURLToPath(new URL('../web/dist/', import.meta.url));

// The browser tests' server and Chromium (the playground, 1280 x 800, once it is ready).
const browser = await startBrowser({ root });
const page = await browser.open();
const presets = args.length ? args : await page.evaluate(() => window.ikplay.presets());
const load = () =>
  loadavg()
    .map((l) => l.toFixed(2))
    .join(' ');
console.log(
  `load average ${load()}; WebGL renderer: ${await page.locator('#viewport').evaluate((el) => ({ true: 'software', false: 'hardware' })[el.dataset.softwareRenderer] ?? 'not said by this build')}`,
);

/** p95 of the frame intervals (ms) over `ms` of animation frames, and the frame count. */
const sample = (ms) =>
  page.evaluate(
    (ms) =>
      new Promise((resolve) => {
        const gaps = [];
        let last = performance.now();
        const end = last + ms;
        const tick = (now) => {
          gaps.push(now - last);
          last = now;
          if (now < end) requestAnimationFrame(tick);
          else {
            gaps.sort((a, b) => a - b);
            resolve({ p95: gaps[Math.floor(0.95 * (gaps.length - 1))], frames: gaps.length });
          }
        };
        requestAnimationFrame(tick);
      }),
    ms,
  );

const rows = [];
for (const id of presets) {
  await page.goto(`${browser.url}?preset=${id}&mode=ik`);
  await page.waitForSelector('body[data-ready=true]');
  await sample(500); // settle after load
  const idle = await sample(seconds * 1000);
  await page.evaluate(() => window.ikplay.play());
  const playing = await sample(seconds * 1000);
  const state = await page.evaluate(() => window.ikplay.state());
  await page.evaluate(() => window.ikplay.pause());
  // (A page built before renderTime existed, given as --root, has no render figures.)
  const render = await page.evaluate(() => ({
    still: window.ikplay.renderTime?.() ?? NaN,
    moving: window.ikplay.renderTime?.({ moving: true }) ?? NaN,
  }));
  rows.push({ id, idle, playing, status: state.status, iteration: state.iteration, render });
  const ratio = playing.p95 / idle.p95;
  const ms = (x) => x.toFixed(1).padStart(6);
  const renders = Number.isNaN(render.still)
    ? ''
    : `  render ${render.still.toFixed(1)} ms still, ${render.moving.toFixed(1)} in motion`;
  console.log(
    `${id.padEnd(11)} idle p95 ${ms(idle.p95)} ms (${idle.frames} frames)  playing p95 ${ms(playing.p95)} ms ` +
      `(${playing.frames} frames)  ratio ${ratio.toFixed(2)}  ${state.status} after ${state.iteration}${renders}`,
  );
}
console.log(`load average ${load()}`);
await browser.close();
