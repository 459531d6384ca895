// The playground's frame times in headless Chromium (issue 11.8): per preset, the 95th percentile of the intervals
// between animation frames while idle (paused in IK mode) and while playing its solver, as `npm start` serves the page.
//   node bench/page-frames.mjs [--seconds 3] [--root web/dist] [preset ...]
// Prints one line per preset; figures, not a test (the machine's load moves them).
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
  rows.push({ id, idle, playing, status: state.status, iteration: state.iteration });
  const ratio = playing.p95 / idle.p95;
  console.log(
    `${id.padEnd(11)} idle p95 ${idle.p95.toFixed(1).padStart(6)} ms (${idle.frames} frames)  playing p95 ${playing.p95
      .toFixed(1)
      .padStart(6)} ms (${playing.frames} frames)  ratio ${ratio.toFixed(2)}  ${state.status} after ${state.iteration}`,
  );
}
await browser.close();
