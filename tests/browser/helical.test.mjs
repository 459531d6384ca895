// The helical joint and the declared complex joints in the playground, as a user builds them: the chain editor's
// menus offer the core's joint types plus spherical and universal, a helical link has a pitch field the core
// validates, its slider (radians, the registry's default range) screws the effector up by pitch × angle, the view
// draws its own glyph, and a spherical joint added in the editor is one declared link the core records as a complex
// joint (a universal one has axis and axis2). Screenshots: the pitch error at its field, the three glyphs side by
// side, a declared universal link's form.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadIkplay } from 'ikplay';
import { usePlayground, frames, artifacts, canvasPixels } from './harness.mjs';

const ik = await loadIkplay();
const registry = Object.fromEntries(ik.jointTypes.map((t) => [t.name, t]));

let page;
usePlayground(async (browser) => {
  page = await browser.open();
});

const ikplay = (fn, ...args) => page.evaluate(fn, ...args);
const doc = () => ikplay(() => window.ikplay.scene());
const near = (actual, expected, tolerance, what) =>
  assert.ok(Math.abs(actual - expected) < tolerance, `${what}: expected ${expected}, got ${actual}`);

/** The blank preset's one revolute link (about z at the origin), selected in the chain tab. */
async function blankChainWithLink1Selected() {
  await page.selectOption('#preset', 'blank');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="0"]');
}

/** Adds a child of the selected link through the "add" form; the new link is selected afterwards. */
async function addChild(type, { axis = 'z', direction = 'x', length = '0.6' } = {}) {
  await page.selectOption('select[data-add=type]', type);
  if (!(await page.locator('select[data-add=axis]').isDisabled()))
    await page.selectOption('select[data-add=axis]', axis);
  await page.selectOption('select[data-add=direction]', direction);
  await page.fill('input[data-add=length]', length);
  await page.click('[data-action=add-child]');
}

const toggleFrames = () => page.click('#view-tools [data-toggle=frames]');

/** Canvas pixels (of 160×100) in the helical glyph's lime: green well above red and far above blue. */
async function limePixels() {
  const data = await canvasPixels(page);
  let n = 0;
  for (let i = 0; i < data.length; i += 4) {
    const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
    if (g > 90 && g > r + 12 && g > b + 60) n++;
  }
  return n;
}

test('both joint menus offer the registry types plus spherical and universal, with DOF from the registry', async () => {
  await blankChainWithLink1Selected();
  const expected = [...ik.jointTypes.map((t) => t.name), 'spherical', 'universal'];
  const options = (selector) => page.$$eval(`${selector} option`, (os) => os.map((o) => [o.value, o.textContent]));
  const add = await options('select[data-add=type]');
  assert.deepEqual(
    add.map(([v]) => v),
    expected,
  );
  for (const [name, label] of add) {
    const dof = registry[name]?.values ?? { spherical: 3, universal: 2 }[name];
    assert.equal(label, `${name} \u00b7 ${dof} DOF`);
  }
  assert.deepEqual(
    (await options('select[data-path="links[0].joint.type"]')).map(([v]) => v),
    expected,
  );
  assert.deepEqual(page.consoleErrors, []);
});

test('a helical child built in the editor: pitch validated at its field, its slider lifts the effector by p·θ', async () => {
  await blankChainWithLink1Selected();
  await addChild('helical', { axis: 'z' });
  const pitch = page.locator('input[data-path="links[1].joint.pitch"]');
  assert.equal(await pitch.inputValue(), '0.05', 'a new screw starts at pitch 0.05');
  assert.equal(await page.locator('select[data-path="links[1].joint.type"]').inputValue(), 'helical');
  // An invalid pitch is the core's error, shown at the field; the valid document keeps the old pitch.
  await pitch.fill('fast');
  assert.match(
    await page.locator('#chain-editor .field-error').textContent(),
    /^links\[1\]\.joint\.pitch: must be a number, got "fast"/,
  );
  assert.equal(await pitch.getAttribute('aria-invalid'), 'true');
  await page.locator('#chain-editor .link-form').screenshot({ path: `${artifacts}helical-pitch-error.png` });
  assert.equal((await doc()).links[1].joint.pitch, 0.05);
  const p = 0.08;
  await pitch.fill(String(p));
  assert.equal(await page.locator('#chain-editor .field-error').count(), 0);
  assert.deepEqual((await doc()).links[1].joint, { type: 'helical', axis: [0, 0, 1], pitch: p });
  // The tree row: the registry's letter and DOF.
  const row = page.locator('.tree-item[data-link="1"]');
  assert.equal(await row.locator('.badge.helical').textContent(), 'H');
  assert.match(await row.locator('.dof').textContent(), /^1 DOF$/);
  // Not periodic: without limits it is "unlimited", and a limit switched on is the registry's default range.
  const limits = page.locator('.link-form .vec label.check');
  assert.equal((await limits.textContent()).trim(), 'unlimited');
  await limits.locator('input').check();
  assert.deepEqual((await doc()).links[1].joint.limits, registry.helical.defaultRange);
  await limits.locator('input').uncheck();
  await page.click('[data-action=add-effector]'); // 0.6 along the helical link's x

  await page.click('[role=tab][data-tab=pose]');
  assert.equal(await page.getAttribute('body', 'data-mode'), 'fk');
  const slider = page.locator('#pose-sliders input[type=range]').nth(1);
  assert.deepEqual(
    [Number(await slider.getAttribute('min')), Number(await slider.getAttribute('max'))],
    registry.helical.defaultRange,
    'a helical joint without limits slides over its type default range',
  );
  const effectorAt = async () => (await ikplay(() => window.ikplay.frames())).effectors[0].position;
  const start = await effectorAt();
  await slider.fill('1.5');
  const theta = (await ikplay(() => window.ikplay.state())).pose[1];
  near(theta, 1.5, 0.01, 'θ2 (within the slider step)');
  assert.match(await page.locator('#pose-sliders .slider-row').nth(1).locator('.value').textContent(), / rad$/);
  // Link1 stays at 0: the helical frame sits 0.6 along x, turns by θ about z and rises by p·θ; the tip 0.6 further.
  const [x, y, z] = await effectorAt();
  near(z - start[2], p * theta, 1e-9, 'the effector rises by pitch × angle');
  near(x, 0.6 + 0.6 * Math.cos(theta), 1e-9, 'effector x');
  near(y, 0.6 * Math.sin(theta), 1e-9, 'effector y');
  // The FK panel's world matrix of the helical frame K2: Rz(θ) and the origin (0.6, 0, p·θ).
  await page.selectOption('select[data-fk=frame]', '1');
  const world = await page.$$eval('table[data-fk=world] td', (tds) => tds.map((td) => Number(td.dataset.value)));
  const [c, s] = [Math.cos(theta), Math.sin(theta)];
  const expected = [c, -s, 0, 0.6, s, c, 0, 0, 0, 0, 1, p * theta, 0, 0, 0, 1];
  expected.forEach((v, i) => near(world[i], v, 1e-9, `world matrix cell ${i}`));
  assert.match(await page.locator('.fk-detail').textContent(), /screw motion/);
  assert.deepEqual(page.consoleErrors, []);
});

test('the helical glyph is drawn in its own colour next to revolute and prismatic ones (screenshot)', async () => {
  await blankChainWithLink1Selected();
  await toggleFrames(); // the axes' green y would count as lime
  await frames(page);
  const before = await limePixels();
  await addChild('helical', { axis: 'z' });
  await addChild('prismatic', { axis: 'y', length: '0.5' });
  await page.click('[data-action=add-effector]');
  await page.click('#view-tools button[title="fit the chain in view"]');
  await frames(page);
  const withScrew = await limePixels();
  assert.ok(withScrew > before + 15, `lime pixels: ${before} without the screw, ${withScrew} with it`);
  await toggleFrames();
  await page.click('[role=tab][data-tab=pose]');
  await page.locator('#pose-sliders input[type=range]').nth(1).fill('2.5');
  await page.click('#view-tools button[title="fit the chain in view"]');
  await frames(page);
  await page.screenshot({ path: `${artifacts}helical-glyphs-1280x800.png` });
  // The same chain with the screw turned into a revolute joint: no lime left.
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="1"]');
  await page.selectOption('select[data-path="links[1].joint.type"]', 'revolute');
  await toggleFrames();
  await frames(page);
  const without = await limePixels();
  assert.ok(without < withScrew / 4, 'the lime is the helical glyph');
  await toggleFrames();
  assert.deepEqual(page.consoleErrors, []);
});

test('a spherical joint added in the editor is one declared link the core records; universal has axis and axis2', async () => {
  await blankChainWithLink1Selected();
  await addChild('spherical');
  const links = (await doc()).links;
  assert.deepEqual(links[1].joint, { type: 'spherical' }, 'one declared link, no axis');
  const recorded = () => doc().then((d) => ik.loadScene(d));
  let scene = await recorded();
  assert.deepEqual(scene.complexJoints, [{ name: links[1].name, kind: 'spherical', links: [1, 2, 3] }]);
  assert.deepEqual(
    scene.links.slice(1).map((l) => [l.name, l.joint.axis]),
    [
      [`${links[1].name}.1`, [1, 0, 0]],
      [`${links[1].name}.2`, [0, 1, 0]],
      [links[1].name, [0, 0, 1]],
    ],
  );
  scene.dispose();
  // Its form: type "spherical", no axis fields, continuous angles (the revolute joints the core built).
  assert.equal(await page.locator('select[data-path="links[1].joint.type"]').inputValue(), 'spherical');
  assert.equal(await page.locator('input[data-path^="links[1].joint.axis"]').count(), 0);
  const limits = page.locator('.link-form .vec label.check');
  assert.equal((await limits.textContent()).trim(), 'continuous');
  await limits.locator('input').check();
  assert.deepEqual((await doc()).links[1].joint, { type: 'spherical', limits: registry.revolute.defaultRange });
  // As universal: axis and axis2 fields, two recorded links, the limits kept.
  await page.selectOption('select[data-path="links[1].joint.type"]', 'universal');
  assert.deepEqual((await doc()).links[1].joint, {
    type: 'universal',
    axis: [0, 0, 1],
    axis2: [1, 0, 0],
    limits: registry.revolute.defaultRange,
  });
  assert.equal(await page.locator('input[data-path^="links[1].joint.axis["]').count(), 3);
  assert.equal(await page.locator('input[data-path^="links[1].joint.axis2["]').count(), 3);
  await page.fill('input[data-path="links[1].joint.axis2[1]"]', '1');
  assert.deepEqual((await doc()).links[1].joint.axis2, [1, 1, 0]);
  scene = await recorded();
  assert.deepEqual(scene.complexJoints, [{ name: links[1].name, kind: 'universal', links: [1, 2] }]);
  scene.dispose();
  assert.equal(await page.locator('.tree-item[data-group=U]').getAttribute('data-dof'), '2');
  await page.screenshot({ path: `${artifacts}declared-universal-1280x800.png` });
  // Back to a one-DOF type: a helical joint with the starting pitch, the axis kept; no complex joint left.
  await page.selectOption('select[data-path="links[1].joint.type"]', 'helical');
  assert.deepEqual((await doc()).links[1].joint, {
    type: 'helical',
    axis: [0, 0, 1],
    pitch: 0.05,
    limits: registry.revolute.defaultRange,
  });
  assert.equal(await page.locator('input[data-path="links[1].joint.pitch"]').count(), 1);
  scene = await recorded();
  assert.deepEqual(scene.complexJoints, []);
  scene.dispose();
  assert.deepEqual(page.consoleErrors, []);
});
