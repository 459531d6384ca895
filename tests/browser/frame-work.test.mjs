// The playground's work per frame is bounded (issue 11.8), pinned by counts rather than clocks: WebGL draw calls per
// render (counted by wrapping the context's draw functions before the page loads) stay a few dozen whatever the
// chain's length, ghosts included; and while a solver plays, a frame without a new iteration draws nothing and
// changes nothing in the page (a MutationObserver's records, taken every frame).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground, frames } from './harness.mjs';

let page;
usePlayground(async (browser) => {
  // Before any page script: every WebGL context counts its draw calls and its clears (three clears once per render).
  await browser.context.addInitScript(() => {
    const counts = { draws: 0, renders: 0 };
    window.__glCounts = counts;
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      const gl = getContext.call(this, type, ...rest);
      if (gl && /webgl/.test(type) && !gl.__counted) {
        gl.__counted = true;
        for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced']) {
          const draw = gl[name].bind(gl);
          gl[name] = (...args) => (counts.draws++, draw(...args));
        }
        const clear = gl.clear.bind(gl);
        gl.clear = (...args) => (counts.renders++, clear(...args));
      }
      return gl;
    };
  });
  page = await browser.open();
});

/** Draw calls and renders over the next two frames, after `steps` solver steps taken at once (in one task). */
const countFrames = (steps = 0) =>
  page.evaluate(async (steps) => {
    for (let i = 0; i < steps; i++) await window.ikplay.step();
    const before = { ...window.__glCounts };
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return { draws: window.__glCounts.draws - before.draws, renders: window.__glCounts.renders - before.renders };
  }, steps);

for (const [preset, links] of [
  ['three-link', 3],
  ['snake', 40],
  ['hundred', 100],
]) {
  test(`${preset} (${links} links) with its ghosts is drawn in a few dozen draw calls, not one per link`, async () => {
    await page.evaluate((id) => window.ikplay.loadPreset(id), preset);
    await page.evaluate(() => window.ikplay.setMode('ik'));
    for (let i = 0; i < 8; i++) await page.evaluate(() => window.ikplay.step());
    await frames(page);
    const state = await page.evaluate(() => window.ikplay.state());
    assert.ok(state.iteration >= 6 || state.status !== 'running', 'enough iterations for the ghosts');
    await page.evaluate(() => window.ikplay.reset());
    await frames(page);
    const { draws, renders } = await countFrames(8);
    assert.equal(renders, 1, `the steps are drawn in one render on the next frame (${renders} renders)`);
    // One mesh per link, joint, glyph, axes and ghost bone drew 6 × links + 6 ghosts × links; here the figure, each
    // ghost and each target is a handful of calls, and the gizmo a dozen.
    assert.ok(draws > 5 && draws <= 64, `${draws} draw calls for one render of ${links} links`);
    const idle = await countFrames();
    assert.deepEqual(idle, { draws: 0, renders: 0 }, 'a paused page draws nothing');
  });
}

// At 2 iterations per second many frames fall between steps; at 20 (the default) the Jacobian tables wait up to 100 ms
// after a step, and those frames must not redo the step's display (on a loaded machine every frame may have a step).
for (const rate of [2, 20])
  test(`while playing at ${rate} it/s, a frame without a new iteration draws nothing and changes nothing in the page`, async () => {
    await page.evaluate(() => window.ikplay.loadPreset('humanoid'));
    await page.evaluate(() => window.ikplay.setMode('ik'));
    await page.locator('input[aria-label="iterations per second"]').fill(String(rate));
    await page.evaluate(() => window.ikplay.play());
    const samples = await page.evaluate(
      () =>
        new Promise((resolve) => {
          let changes = 0;
          const observer = new MutationObserver((records) => (changes += records.length));
          observer.observe(document.body, { subtree: true, childList: true, attributes: true, characterData: true });
          const out = [];
          let last = null;
          let started = false;
          const end = performance.now() + 3000;
          const tick = (now) => {
            // Registered after the page's own frame loop, so this runs after it in every frame.
            const iteration = window.ikplay.state().iteration;
            const mutations = changes + observer.takeRecords().length;
            changes = 0;
            const renders = window.__glCounts.renders;
            if (last && started)
              out.push({ stepped: iteration !== last.iteration, mutations, renders: renders - last.renders });
            if (last && iteration !== last.iteration) started = true; // from the first step on (play() itself redraws)
            last = { iteration, renders };
            if (now < end || out.filter((s) => s.stepped).length < 2) requestAnimationFrame(tick);
            else (observer.disconnect(), resolve(out));
          };
          requestAnimationFrame(tick);
        }),
    );
    await page.evaluate(() => window.ikplay.pause());
    const steps = samples.filter((s) => s.stepped);
    const still = samples.filter((s) => !s.stepped);
    assert.ok(
      steps.length >= 2 && still.length >= (rate === 2 ? 10 : 0),
      `${steps.length} step frames, ${still.length} others`,
    );
    assert.ok(
      steps.every((s) => s.renders === 1 && s.mutations > 0),
      `a step is drawn once and shown in the panels: ${JSON.stringify(steps)}`,
    );
    const busy = still.filter((s) => s.renders || s.mutations);
    assert.deepEqual(busy, [], 'frames between steps do no drawing and no DOM changes');
  });
