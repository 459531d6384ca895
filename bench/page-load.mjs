// How the playground loads a big scene from a Share link (issue 12: "work on big scenes in slices or a worker, never
// a frozen page"), in headless Chromium as `npm start` serves the page: per scene, the time from navigation to the
// first animation frame that draws it, to the page's setup being complete (every panel built), the longest
// main-thread task (PerformanceObserver 'longtask') and the animation frames that ran meanwhile; then what the view
// asks of WebGL (draw calls, triangles, dots, line segments, multisampling) and how many slices the load took, and
// the longest task while the scene is used (sliders, IK steps, an orbit drag).
//   node bench/page-load.mjs [--root web/dist] [--runs 1] [chain1000 chain10000 tree10000 ...]
// Prints one line per scene; figures, not a test (the machine's load, printed first, moves them).
import { loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import LZString from 'lz-string';
import { startBrowser } from '../tests/browser/harness.mjs';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 ? args.splice(at, 2)[1] : fallback;
};
const root = option('--root', fileURLToPath(new URL('../web/dist/', import.meta.url)));
const runs = Number(option('--runs', '1'));

const link = (name, parent) => ({
  name,
  parent,
  origin: { xyz: parent === null ? [0, 0, 0] : [0.01, 0, 0], rpy: [0, 0, 0.002] },
  joint: { type: 'revolute', axis: [0, 0, 1] },
});
/** An n-link serial chain with its effector at the tip. */
export const chainScene = (n) => ({
  format: 'ikplay-scene',
  version: 1,
  name: `${n}-link chain`,
  links: Array.from({ length: n }, (_, i) => link(`l${i}`, i ? `l${i - 1}` : null)),
  effectors: [{ name: 'tip', link: `l${n - 1}` }],
});
/** An n-link binary tree (link i hangs from link (i-1)/2), effectors on its last four leaves. */
export const treeScene = (n) => ({
  format: 'ikplay-scene',
  version: 1,
  name: `${n}-link tree`,
  links: Array.from({ length: n }, (_, i) => {
    const l = link(`n${i}`, i ? `n${(i - 1) >> 1}` : null);
    l.origin.rpy = [0, 0, i % 2 ? 0.4 : -0.4];
    l.origin.xyz = i ? [0.05, 0, 0.01] : [0, 0, 0];
    return l;
  }),
  effectors: [1, 2, 3, 4].map((k) => ({ name: `leaf${k}`, link: `n${n - k}` })),
});
export const shareHash = (scene) =>
  `#scene=${LZString.compressToEncodedURIComponent(JSON.stringify({ scene, mode: 'fk' }))}`;

const SCENES = {
  chain10: () => chainScene(10), // the baseline: what any scene costs the page here
  chain1000: () => chainScene(1000),
  chain10000: () => chainScene(10000),
  tree10000: () => treeScene(10000),
};

/**
 * Before the page's scripts: a rAF counter, and a long-task observer. `window.__load.firstFrame` is when the frame
 * after the first one that began with the scene in the view starts (the page marked itself ready, or its setup
 * "building" or "done"): the page's frame loop has drawn the scene by then.
 */
function instrument() {
  const load = { frames: 0, longest: 0, longTasks: 0, firstFrame: null, frameTimes: [] };
  window.__load = load;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) {
      load.longTasks++;
      load.longest = Math.max(load.longest, e.duration);
    }
  }).observe({ type: 'longtask', buffered: true });
  let readySeen = false;
  const tick = (now) => {
    load.frames++;
    load.frameTimes.push(now);
    // The frame after the first one that began with the page ready: that one has rendered the scene.
    if (readySeen && load.firstFrame === null) load.firstFrame = performance.now();
    const setup = document.body?.dataset.setup;
    readySeen ||= document.body?.dataset.ready === 'true' || setup === 'building' || setup === 'done';
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

// The browser tests' server and Chromium; pages come from its context, since open() would wait for a ready page.
const browser = await startBrowser({ root });
console.log(
  `load average ${loadavg()
    .map((v) => v.toFixed(2))
    .join(' ')}; ${root}`,
);
const names = args.length ? args : Object.keys(SCENES);
for (const name of names) {
  const hash = shareHash(SCENES[name]());
  for (let run = 0; run < runs; run++) {
    const page = await browser.context.newPage();
    await page.addInitScript(instrument);
    await page.goto(`${browser.url}${hash}`);
    await page.waitForSelector('body[data-ready=true]', { timeout: 300000 });
    // Setup is complete when the page says so (data-setup="done", if it has that state) and a frame has run.
    await page.waitForFunction(
      () => window.__load.firstFrame !== null && (document.body.dataset.setup ?? 'done') === 'done',
      null,
      { timeout: 300000, polling: 100 },
    );
    const done = await page.evaluate(() => performance.now());
    await page.waitForTimeout(300); // the long-task observer reports after the task
    const r = await page.evaluate(() => {
      const { firstFrame, longest, longTasks, frameTimes } = window.__load;
      const gaps = frameTimes.slice(1).map((t, i) => t - frameTimes[i]);
      return { firstFrame, longest, longTasks, frames: frameTimes.length, worstGap: Math.max(0, ...gaps) };
    });
    const links = await page.evaluate(() => window.ikplay.scene().links.length);
    const view = await page.evaluate(() => ({
      ...document.querySelector('#viewport').dataset,
      slices: document.body.dataset.loadSlices ?? '1',
      msaa: document.querySelector('#viewport canvas').getContext('webgl2').getContextAttributes().antialias,
    }));
    console.log(
      `${name.padEnd(11)} ${links} links: first frame ${(r.firstFrame / 1000).toFixed(2)} s, setup done ${(done / 1000).toFixed(2)} s, longest task ${Math.round(r.longest)} ms (${r.longTasks} long tasks), ${r.frames} frames, worst frame gap ${Math.round(r.worstGap)} ms`,
    );
    // A build from before the view reported its draws (data-draw-*) or loaded in slices says so.
    const draws =
      view.drawCalls === undefined
        ? `${view.figureTriangles} triangles`
        : `${view.drawCalls} draw calls, ${view.drawTriangles} triangles, ${view.drawPoints} dots, ${view.drawLines} line segments`;
    console.log(
      `${''.padEnd(11)} ${view.figureDetail} figure: ${draws}, multisampling ${view.msaa ? 'on' : 'off'}; loaded in ${view.slices} slices`,
    );
    // Interaction on the loaded scene: three slider moves, IK mode and three solver steps, an orbit drag; the
    // longest task and the longest frame gap meanwhile.
    await page.evaluate(() => Object.assign(window.__load, { longest: 0, longTasks: 0, frameTimes: [] }));
    const frames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    for (const v of [0.3, -0.2, 0.5]) await page.locator('input[data-joint="0"]').fill(String(v)).then(frames);
    await page.click('#modes button[data-mode=ik]').then(frames);
    for (let i = 0; i < 3; i++) await page.getByRole('button', { name: 'Step', exact: true }).click().then(frames);
    const box = await page.locator('#viewport canvas').boundingBox();
    await page.mouse.move(box.x + 300, box.y + 300);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(box.x + 300 + 20 * i, box.y + 300).then(frames);
    await page.mouse.up();
    await page.waitForTimeout(300);
    const u = await page.evaluate(() => {
      const { longest, longTasks, frameTimes } = window.__load;
      const gaps = frameTimes.slice(1).map((t, i) => t - frameTimes[i]);
      return { longest, longTasks, worstGap: Math.max(0, ...gaps) };
    });
    console.log(
      `${''.padEnd(11)} interaction (3 slider moves, IK mode, 3 steps, an orbit drag): longest task ${Math.round(u.longest)} ms (${u.longTasks} long tasks), worst frame gap ${Math.round(u.worstGap)} ms`,
    );
    await page.close();
  }
}
console.log(
  `load average ${loadavg()
    .map((v) => v.toFixed(2))
    .join(' ')} at the end`,
);
await browser.close();
