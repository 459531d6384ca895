// The real-time presets in headless Chromium: `hundred` plays (its pose, when paused, puts the five effectors on the
// benchmark's targets for the frame shown, checked here by the package's forward kinematics under Node) and `crowd`
// plays in its workers (the arms drawn, nearly all on target), with no console errors.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { usePlayground, drawnFraction, artifacts } from './harness.mjs';
import { loadIkplay } from '../../wasm_bindings/node.mjs';
import { motionPose } from '../../bench/realtime/motion.mjs';

const robots = new URL('../../bench/robots/', import.meta.url);
const realtime = JSON.parse(readFileSync(new URL('realtime.json', robots), 'utf8'));

let page;
usePlayground(async (browser) => {
  page = await browser.open();
});

/** Plays the preset until `frames` frames have been shown, then pauses; returns the bar's data attributes. */
async function play(id, frames) {
  await page.selectOption('#preset', id);
  await page.evaluate(() => delete document.querySelector('[data-realtime]').shown);
  await page.click('[data-realtime] button');
  await page.waitForFunction(
    (n) => {
      const bar = document.querySelector('[data-realtime]');
      if (bar.dataset.clock === undefined) return false;
      bar.shown = (bar.shown ?? 0) + (bar.dataset.clock !== bar.last ? 1 : 0);
      bar.last = bar.dataset.clock;
      return bar.shown >= n;
    },
    frames,
    { timeout: 60000, polling: 'raf' },
  );
  await page.click('[data-realtime] button');
  return page.evaluate(() => ({ ...document.querySelector('[data-realtime]').dataset }));
}

test('hundred plays: the pose shown puts every effector on its moving target', async () => {
  const bar = await play('hundred', 5);
  assert.equal(bar.playing, 'false');
  assert.equal(Number(bar.reached), 5);
  const { pose } = await page.evaluate(() => window.ikplay.state());
  const ik = await loadIkplay();
  const scene = ik.loadScene(readFileSync(new URL('hundred.json', robots), 'utf8'));
  try {
    const spec = realtime.hundred;
    const goal = scene.forwardKinematics(motionPose(spec.motion, Number(bar.clock))).effectors;
    const at = scene.forwardKinematics(pose).effectors;
    for (let e = 0; e < scene.effectors.length; e++) {
      const d = Math.hypot(...[0, 1, 2].map((c) => at[7 * e + c] - goal[7 * e + c]));
      assert.ok(d <= spec.solver.positionTolerance, `${scene.effectors[e].name} is ${d} from its target`);
    }
  } finally {
    scene.dispose();
  }
  assert.deepEqual(page.consoleErrors, []);
});

test('crowd plays in its workers: the arms are drawn and nearly all on target', async () => {
  const bar = await play('crowd', 1);
  assert.ok(Number(bar.reached) >= 0.99 * realtime.crowd.arms, `${bar.reached} arms on target`);
  assert.ok((await drawnFraction(page)) > 0.05, 'the arms are drawn');
  await page.screenshot({ path: `${artifacts}crowd-1280x800.png` });
  assert.deepEqual(page.consoleErrors, []);
});
