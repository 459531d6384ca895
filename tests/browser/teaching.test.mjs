// The lecture made visible: the forward-kinematics product of a selected frame (checked number by number against the
// core's frames), the depth-first traversal with its stack, complex joints added through the chain editor, and the
// two-link arm's solution count as the target moves. Screenshots at 1280×800 and 390×844.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground, frames, artifacts } from './harness.mjs';

let browser;
let page;
usePlayground(async (started) => {
  browser = started;
  page = await browser.open();
});

const ikplay = (fn, ...args) => page.evaluate(fn, ...args);

/** Row-major 4×4 of a frame { position, quaternion [x, y, z, w] }. */
function frameMatrix({ position: [px, py, pz], quaternion: [x, y, z, w] }) {
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), px],
    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), py],
    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y), pz],
    [0, 0, 0, 1],
  ].flat();
}

function multiply(a, b) {
  return Array.from({ length: 16 }, (_, i) => {
    const r = i >> 2;
    const c = i & 3;
    return a[r * 4] * b[c] + a[r * 4 + 1] * b[4 + c] + a[r * 4 + 2] * b[8 + c] + a[r * 4 + 3] * b[12 + c];
  });
}

const maxDiff = (a, b) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));

/** What the FK card shows: the world matrix's cells and each factor's matrix, as numbers from the DOM. */
const shown = () =>
  page.evaluate(() => ({
    world: [...document.querySelectorAll('table[data-fk=world] td')].map((td) => Number(td.dataset.value)),
    factors: [...document.querySelectorAll('.fk-product .factor[data-matrix]')].map((b) =>
      JSON.parse(b.dataset.matrix),
    ),
    frame: document.querySelector('select[data-fk=frame]').value,
  }));

test('the FK product of a selected link matches the core frames of the current pose, live', async () => {
  await page.selectOption('#preset', 'double-y');
  await page.click('[role=tab][data-tab=pose]');
  await page.click('#pose-sliders button:has-text("Random")');
  const scene = await ikplay(() => window.ikplay.scene());
  const k = scene.links.findIndex((l) => l.name === 'twigLb2'); // four arcs deep, off a branch
  await page.selectOption('select[data-fk=frame]', String(k));
  const check = async () => {
    const { world, factors, frame } = await shown();
    assert.equal(frame, String(k));
    const expected = frameMatrix((await ikplay(() => window.ikplay.frames())).links[k]);
    assert.equal(world.length, 16);
    assert.ok(maxDiff(world, expected) < 1e-9, `world matrix off by ${maxDiff(world, expected)}`);
    const product = factors.reduce(multiply);
    assert.ok(maxDiff(product, expected) < 1e-9, `product of the factors off by ${maxDiff(product, expected)}`);
    return factors.length;
  };
  const depth = await check();
  assert.equal(
    depth,
    1 + 6,
    'T0 and one factor per arc from the root (trunk1, trunk2, armL1, armL2, twigLb1, twigLb2)',
  );
  // A slider moves: the numbers follow.
  await page.locator('#pose-sliders input[type=range]').nth(2).fill('1.1');
  const moved = (await ikplay(() => window.ikplay.state())).pose[2];
  assert.ok(Math.abs(moved - 1.1) < 0.01, `θ3 = ${moved} (the slider's step)`);
  await check();
  // A factor shows its attachment (the link's origin) and articulation (rotation by its θ).
  const parent = scene.links[k].parent;
  const parentIndex = scene.links.findIndex((l) => l.name === parent);
  await page.hover(`.fk-product .factor[data-factor="${parentIndex}"]`);
  const attachment = await page.$$eval('table[data-fk=attachment] td', (tds) =>
    tds.map((td) => Number(td.dataset.value)),
  );
  assert.deepEqual([attachment[3], attachment[7], attachment[11]], scene.links[parentIndex].origin.xyz);
  assert.match(await page.locator('.fk-detail').textContent(), /rotation about [xyz] by θ\d+ = /);
  assert.deepEqual(page.consoleErrors, []);
});

test('the depth-first traversal pushes on the way down and pops on the way up', async () => {
  await page.selectOption('#preset', 'double-y');
  await page.click('[role=tab][data-tab=pose]');
  await page.click('[data-action=traverse]');
  const scene = await ikplay(() => window.ikplay.scene());
  const depth = (name) => {
    let d = 0;
    for (let l = scene.links.find((x) => x.name === name); l; l = scene.links.find((x) => x.name === l.parent)) d++;
    return d;
  };
  const seen = [];
  for (;;) {
    const op = await page.getAttribute('.walk-caption', 'data-op');
    const stack = Number(await page.getAttribute('.fk-stack', 'data-depth'));
    const top = await page.locator('.fk-stack li.top').textContent();
    seen.push(op);
    if (op === 'push') assert.equal(stack, depth(top.trim().split(/\s+/).pop()), `the stack holds the path to ${top}`);
    if (op === 'end') break;
    await page.click('[data-action=walk-step]');
  }
  assert.equal(seen.filter((o) => o === 'push').length, scene.links.length, 'every node visited once');
  assert.equal(seen.filter((o) => o === 'pop').length, scene.links.length);
  assert.equal(Number(await page.getAttribute('.fk-stack', 'data-depth')), 0, 'back to T0 alone');
  await page.click('[data-action=traverse]'); // closes it
  assert.equal(await page.locator('.walk-caption').count(), 0);
  assert.deepEqual(page.consoleErrors, []);
});

test('a spherical joint added through the chain editor adds 3 DOF, 3 sliders and one S row', async () => {
  await page.selectOption('#preset', 'blank');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="0"]');
  // The pose vector's length: the core's count of joint values.
  const dof = () => ikplay(() => window.ikplay.state().pose.length);
  const before = await dof();
  await page.selectOption('select[data-add=type]', 'spherical');
  await page.fill('input[data-add=length]', '0.4');
  await page.click('[data-action=add-child]');
  const added = (await ikplay(() => window.ikplay.scene())).links.at(-1);
  assert.equal(await dof(), before + 3);
  assert.deepEqual([added.joint, added.origin.xyz], [{ type: 'spherical' }, [0.4, 0, 0]], 'one declared link');
  const built = (await ikplay(() => window.ikplay.frames())).links.slice(-3).map((l) => l.name);
  assert.deepEqual(built, [`${added.name}.1`, `${added.name}.2`, added.name], 'the core builds three');
  const row = page.locator('.tree-item[data-group=S]');
  assert.equal(await row.count(), 1, 'the three links are one complex joint in the tree');
  assert.equal(await row.getAttribute('data-dof'), '3');
  assert.match(await row.textContent(), /S.*3 DOF/);
  assert.match(await page.locator('.group-note').textContent(), /spherical joint .*3 DOF/);
  // A universal joint on the new link: 2 more.
  await page.selectOption('select[data-add=type]', 'universal');
  await page.click('[data-action=add-child]');
  assert.equal(await dof(), before + 5);
  assert.equal(await page.locator('.tree-item[data-group=U]').getAttribute('data-dof'), '2');
  await page.click('[role=tab][data-tab=pose]');
  assert.equal(await page.locator('#pose-sliders input[type=range]').count(), before + 5);
  assert.equal(await page.locator('#pose-sliders .badge.complex').count(), 5, 'the sliders carry their S or U');
  await page.screenshot({ path: `${artifacts}complex-joints-1280x800.png` });
  assert.deepEqual(page.consoleErrors, []);
});

test('the two-link arm names its solution count as the target moves', async () => {
  await page.selectOption('#preset', 'two-link');
  await page.click('#modes button[data-mode=ik]');
  const count = async (position) => {
    await ikplay((p) => window.ikplay.setTarget('hand', { position: p }), position);
    return page.getAttribute('[data-solution-case]', 'data-count');
  };
  // L1 = 1, L2 = 0.7: the annulus 0.3 ≤ r ≤ 1.7.
  assert.equal(await count([2.2, 0.4, 0]), '0');
  assert.equal(await count([0.1, 0.05, 0]), '0');
  assert.equal(await count([0, 1.7, 0]), '1');
  assert.equal(await count([0.3, 0, 0]), '1');
  assert.equal(await count([0.8, 0.6, 0]), '2');
  assert.match(await page.locator('#hud').textContent(), /solutions\s*two \(inside\)/);
  assert.equal(await count([0.8, 0.6, 0.3]), '0', 'off the plane');
  await ikplay(() => window.ikplay.setTarget('hand', { position: [0.8, 0.6, 0] }));
  await page.click('[role=tab][data-tab=solver]');
  await page.locator('[data-solution-case]').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${artifacts}solution-count-1280x800.png` });
  assert.deepEqual(page.consoleErrors, []);
});

test('screenshots of the FK card and the traversal at 1280×800 and 390×844', async () => {
  for (const [width, height] of [
    [1280, 800],
    [390, 844],
  ]) {
    const p = await browser.open('', { width, height });
    await p.selectOption('#preset', 'double-y');
    await p.click('[role=tab][data-tab=pose]');
    await p.click('[data-action=traverse]');
    for (let i = 0; i < 5; i++) await p.click('[data-action=walk-step]');
    await p.locator('#fk-product').scrollIntoViewIfNeeded();
    await frames(p);
    await p.screenshot({ path: `${artifacts}fk-product-${width}x${height}.png` });
    await p.click('[data-toggle=workspace]');
    await frames(p);
    await p.evaluate(() => window.scrollTo(0, 0));
    await p.screenshot({ path: `${artifacts}workspace-${width}x${height}.png` });
    assert.deepEqual(p.consoleErrors, []);
    await p.close();
  }
});
