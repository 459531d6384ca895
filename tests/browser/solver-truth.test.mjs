// The playground tells the truth about a new chain: a new effector's automatic target lies in the chain's plane and
// within reach, so the first Solve converges; a target moved while paused updates the error in the HUD; a race says
// what it compares (time to tolerance under one stop rule).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground, frames, artifacts } from './harness.mjs';

let page;
usePlayground(async (browser) => {
  page = await browser.open();
});

const ikplay = (fn, ...args) => page.evaluate(fn, ...args);
const LINK = 0.5; // the chain editor's default new link length, along x

/** The hand of the two-link chain built below (links of LINK about z), by trigonometry rather than the core. */
const hand = ([a, b]) => [LINK * (Math.cos(a) + Math.cos(a + b)), LINK * (Math.sin(a) + Math.sin(a + b)), 0];
const distance = (p, q) => Math.hypot(...p.map((v, i) => v - q[i]));

/** Blank preset, one child link and an effector at its end, through the chain editor: a planar two-link arm. */
async function buildTwoLinkFromBlank() {
  await page.selectOption('#preset', 'blank');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="0"]');
  await page.fill('input[data-add=length]', String(LINK));
  await page.click('[data-action=add-child]');
  await page.click('.tree-item[data-link="1"]');
  await page.click('[data-action=add-effector]');
  return ikplay(() => window.ikplay.scene());
}

async function solveByButton() {
  await page.click('#modes button[data-mode=ik]');
  await page.click('[data-action=solve]');
  await page.waitForFunction(() => window.ikplay.state().status !== 'running', null, { timeout: 10000 });
  await frames(page);
}

const hudError = async () => Number(await page.locator('.hud-error b').textContent());

test('a chain built from Blank gets a target in its plane and within reach, and the first Solve converges', async () => {
  const scene = await buildTwoLinkFromBlank();
  assert.deepEqual(scene.effectors, [{ name: 'effector1', link: 'link2', offset: [LINK, 0, 0] }]);
  assert.equal(scene.targets.length, 1, 'the new effector gets a target');
  const target = scene.targets[0].position;
  assert.ok(Math.abs(target[2]) < 1e-6, `in the plane z = 0: ${target}`);
  const radius = Math.hypot(target[0], target[1]);
  assert.ok(radius < 2 * LINK - 1e-3 && radius > 1e-3, `inside the annulus: ${radius}`);
  await solveByButton();
  const state = await ikplay(() => window.ikplay.state());
  assert.equal(state.status, 'converged');
  assert.equal(await page.locator('.hud-status b').textContent(), 'Converged');
  assert.equal(await page.locator('.status[data-status]').first().getAttribute('data-status'), 'converged');
  assert.ok(distance(hand(state.pose), target) < 1e-5, `the hand reaches it: ${hand(state.pose)}`);
  await page.screenshot({ path: `${artifacts}blank-chain-solved-1280x800.png` });
  assert.deepEqual(page.consoleErrors, []);
});

test('a target moved while paused changes the error in the HUD to the new distance', async () => {
  await buildTwoLinkFromBlank();
  await solveByButton();
  const { pose, playing } = await ikplay(() => window.ikplay.state());
  assert.equal(playing, false, 'paused');
  const before = await hudError();
  assert.ok(before <= 1e-5 + 5e-7, `converged, shown to 6 decimals: ${before}`);
  for (const position of [
    [0.3, 0.6, 0],
    [-0.4, 0.2, 0],
  ]) {
    await ikplay((p) => window.ikplay.setTarget('effector1', { position: p }), position);
    await frames(page);
    const shown = await hudError();
    const expected = distance(hand(pose), position);
    assert.ok(Math.abs(shown - expected) < 1e-5, `HUD error ${shown}, distance ${expected}`);
    assert.deepEqual((await ikplay(() => window.ikplay.state())).pose, pose, 'no iteration ran');
  }
  assert.deepEqual(page.consoleErrors, []);
});

test('a race compares time to tolerance with one stop rule for both solvers, and says so', async () => {
  await page.selectOption('#preset', 'three-link');
  await page.click('#modes button[data-mode=ik]');
  await page.click('.lil-gui .lil-title:has-text("Race a second solver")');
  await page.locator('.lil-controller:has-text("second method") select').selectOption({ label: 'Jacobian transpose' });
  await page.locator('.lil-controller:has-text("race") input[type=checkbox]').check();
  await page.click('[data-action=solve]');
  const verdict = page.locator('[data-race-verdict]');
  await verdict.waitFor({ timeout: 10000 });
  const text = await verdict.textContent();
  assert.match(text, /^Time to tolerance, same stop rule \(tolerance 0\.00001 \/ 0\.00001 rad/);
  assert.match(text, /A pinv-svd [\d.]+ ms \(\d+ iterations\); B transpose [\d.]+ ms \(\d+ iterations\)/);
  assert.match(text, /(A|B) first, [\d.]+× faster\.|wins: only it reached|Neither reached/);
  await page.screenshot({ path: `${artifacts}race-verdict-1280x800.png` });
  await page.locator('.lil-controller:has-text("race") input[type=checkbox]').uncheck();
  assert.deepEqual(page.consoleErrors, []);
});
