// The solver panel is built from the core's method table: every method with its label, each method's parameters
// with the table's labels and defaults, and the status in words with the core's own reason for stopping.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadIkplay } from 'ikplay';
import { usePlayground, artifacts } from './harness.mjs';

let page;
usePlayground(async (browser) => {
  page = await browser.open();
});

// The same table the page reads, from the package in this process.
const ik = await loadIkplay();
const method = (name) => ik.solverMethods.find((m) => m.name === name);
const ikplay = (fn, ...args) => page.evaluate(fn, ...args);
const menu = () => page.locator('.lil-controller[data-parameter=method] select');

test('the method menu lists every method of ik.solverMethods by its label, in the table’s order', async () => {
  await page.selectOption('#preset', 'three-link');
  const labels = await menu().locator('option').allTextContents();
  assert.deepEqual(
    labels,
    ik.solverMethods.map((m) => m.label),
  );
});

test('choosing dogleg shows its parameters with the table’s labels and defaults, trustRadius among them', async () => {
  await page.selectOption('#preset', 'three-link');
  await page.click('[role=tab][data-tab=solver]');
  const dogleg = method('dogleg');
  await menu().selectOption({ label: dogleg.label });
  assert.equal((await ikplay(() => window.ikplay.scene())).solver.method, 'dogleg');
  const trust = page.locator('.lil-controller[data-parameter=trustRadius]');
  assert.equal(await trust.isVisible(), true);
  const table = dogleg.parameters.find((p) => p.name === 'trustRadius');
  assert.match(await trust.textContent(), new RegExp(table.label));
  assert.equal(Number(await trust.locator('input[type=text], input[type=number]').first().inputValue()), table.default);
  // Every scalar parameter the method reads has its control (recordTrace aside: the page records every step).
  const shown = await page
    .locator('.lil-controller[data-parameter]')
    .evaluateAll((els) => els.map((e) => e.dataset.parameter));
  const expected = dogleg.parameters.filter((p) => p.kind !== 'numbers' && p.name !== 'recordTrace').map((p) => p.name);
  assert.deepEqual(shown.filter((n) => n !== 'method').sort(), expected.sort());
  const limits = dogleg.parameters.find((p) => p.name === 'limits');
  const choices = await page.locator('.lil-controller[data-parameter=limits] select option').allTextContents();
  assert.deepEqual(choices, limits.choices);
  assert.equal(await page.locator('.lil-gui', { hasText: 'Null space' }).count(), 0, 'dogleg has no null-space bias');
  assert.match(await page.locator('#panel-solver .formula .hint').textContent(), /trust region/);
  await page.locator('#panel-solver').screenshot({ path: `${artifacts}solver-panel-dogleg-1280x800.png` });
  await menu().selectOption({ label: method('dls').label });
  assert.equal(await trust.count(), 0, 'the next method shows its own parameters');
  assert.equal(await page.locator('.lil-controller[data-parameter=damping]').isVisible(), true);
  assert.equal(await page.locator('.lil-controller[data-parameter=adaptiveDamping] input[type=checkbox]').count(), 1);
  assert.deepEqual(page.consoleErrors, []);
});

test('a Solve on the reachable two-link target says "Converged" with the core’s reason', async () => {
  await page.selectOption('#preset', 'two-link');
  await page.click('#modes button[data-mode=ik]');
  await ikplay(() => window.ikplay.setSolver('dls'));
  await page.click('[data-action=solve]');
  await page.waitForFunction(() => window.ikplay.state().status !== 'running');
  const status = page.locator('#solver-panel .status').first();
  assert.equal(await status.locator('b').textContent(), 'Converged');
  assert.match(await status.textContent(), /Every goal is within tolerance\. Iteration \d+/);
  assert.equal(await page.locator('.hud-status b').textContent(), 'Converged');
  assert.deepEqual(page.consoleErrors, []);
});

test('a target out of reach is called unreachable in the words the core gives for it', async () => {
  await page.selectOption('#preset', 'two-link');
  await page.click('#modes button[data-mode=ik]');
  const doc = await ikplay(async () => {
    const effector = window.ikplay.scene().targets[0].effector;
    await window.ikplay.setTarget(effector, { position: [5, 0, 0] });
    await window.ikplay.setSolver('dls');
    await window.ikplay.solve();
    return window.ikplay.scene();
  });
  const scene = ik.loadScene(doc);
  const solver = scene.createSolver({ method: 'dls' });
  const { status, reason } = solver.solve();
  solver.dispose();
  scene.dispose();
  assert.equal(status, 'unreachable');
  const panel = page.locator('#solver-panel .status').first();
  assert.equal(await panel.locator('b').textContent(), 'Unreachable');
  const words = reason.replace(/^unreachable: /, '');
  assert.ok((await panel.textContent()).includes(words[0].toUpperCase() + words.slice(1)), reason);
  assert.deepEqual(page.consoleErrors, []);
});
