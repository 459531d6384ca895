// The Jacobian tab of the lecture's planar arms: figures over the plane the arm moves in, said so on the page.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { artifacts, usePlayground } from './harness.mjs';

let browser;
usePlayground((b) => (browser = b));

test('a planar two-link arm shows its 2×n in-plane Jacobian with a non-zero manipulability', async () => {
  const page = await browser.open();
  await page.evaluate(async () => {
    await window.ikplay.loadPreset('two-link');
    await window.ikplay.setMode('ik');
    await window.ikplay.step();
  });
  await page.click('[role=tab][data-tab=jacobian]');
  const shown = await page.evaluate(() => ({
    space: document.querySelector('[data-space]')?.dataset.space,
    hint: document.querySelector('[data-space]')?.textContent,
    rows: document.querySelectorAll('.matrix')[0]?.querySelectorAll('tr').length,
    measures: [...document.querySelectorAll('.measures b')].map((b) => b.textContent),
  }));
  assert.equal(shown.space, 'planar');
  assert.match(shown.hint, /plane x-y/);
  assert.equal(shown.rows, 1 + 2, 'a header row and the two in-plane rows');
  const manipulability = Number(shown.measures[0]);
  assert.ok(manipulability > 0.01, `manipulability ${shown.measures[0]}`);
  assert.ok(!/∞/.test(shown.measures[1]), `condition ${shown.measures[1]}`);
  await page.screenshot({ path: join(artifacts, 'jacobian-two-link.png') });
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
