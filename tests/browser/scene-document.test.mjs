// The scene document has one owner: edits from the chain editor, the DH table and window.ikplay are each one undo
// step that undo and redo restore (in the document and in what the page draws), typing in a field is one step, a
// newly limited joint gets one default range wherever it is limited, and nothing handed out can change the document
// (the last case also runs the page's SceneDocument module in Node, on the package, to see an in-place edit throw).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadIkplay } from 'ikplay';
import { usePlayground } from './harness.mjs';
import { SceneDocument } from '../../web/src/scene-document.js';
import { defaultJointRange } from '../../web/src/default-joint-range.js';

let page;
usePlayground(async (browser) => {
  page = await browser.open();
});

const ikplay = (fn, ...args) => page.evaluate(fn, ...args);
const scene = () => ikplay(() => window.ikplay.scene());
/** Distance of link `i`'s world frame from the origin, from the core's forward kinematics of the pose shown. */
const linkDistance = (i) => ikplay((k) => Math.hypot(...window.ikplay.frames().links[k].position), i);
const undo = () => page.click('#undo');
const redo = () => page.click('#redo');
const near = (actual, expected, what) =>
  assert.ok(Math.abs(actual - expected) < 1e-9, `${what}: expected ${expected}, got ${actual}`);

/** The two-link arm (upper at the origin, fore 1 along upper's x) with the chain tab open and fore selected. */
async function twoLinkWithForeSelected() {
  await page.selectOption('#preset', 'two-link');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="1"]');
  return page.locator('input[data-path="links[1].origin.xyz[0]"]');
}

test('an arc edited in the chain editor is undone by undo and redone by redo, in the document and the view', async () => {
  const field = await twoLinkWithForeSelected();
  const before = await scene();
  // fore's frame sits at upper's rotation of its attachment [x, 0, 0]: its distance from the root is x.
  near(await linkDistance(1), 1, 'fore before the edit');
  await field.fill('0.6');
  assert.equal((await scene()).links[1].origin.xyz[0], 0.6);
  near(await linkDistance(1), 0.6, 'fore after the edit');
  await undo();
  assert.deepEqual(await scene(), before, 'undo restores the whole document');
  near(await linkDistance(1), 1, 'fore after undo');
  assert.equal(await page.locator('input[data-path="links[1].origin.xyz[0]"]').inputValue(), '1', 'the form follows');
  await redo();
  assert.equal((await scene()).links[1].origin.xyz[0], 0.6);
  near(await linkDistance(1), 0.6, 'fore after redo');
  assert.deepEqual(page.consoleErrors, []);
});

// Keystrokes typed in one go: each prefix an input event, all within one task, so the grouping of keystrokes that
// come within a second of each other is tested without depending on how fast a loaded machine delivers key presses.
const typeQuickly = (field, text) =>
  field.evaluate((input, typed) => {
    for (let n = 0; n <= typed.length; n++) {
      input.value = typed.slice(0, n);
      input.dispatchEvent(new Event('input', { bubbles: true }));
    }
  }, text);

test('typing in one field is one undo step, and typing after an undo does not overwrite the restored state', async () => {
  const field = await twoLinkWithForeSelected();
  await typeQuickly(field, '0.65');
  assert.equal((await scene()).links[1].origin.xyz[0], 0.65);
  await undo();
  assert.equal((await scene()).links[1].origin.xyz[0], 1, 'one undo undoes the whole typing');
  await typeQuickly(page.locator('input[data-path="links[1].origin.xyz[0]"]'), '0.5');
  assert.equal((await scene()).links[1].origin.xyz[0], 0.5);
  await undo();
  assert.equal((await scene()).links[1].origin.xyz[0], 1, 'the state undo restored is still in the history');
  assert.deepEqual(page.consoleErrors, []);
});

test('window.ikplay.setTarget is one undo step that undo and redo restore', async () => {
  await ikplay(() => window.ikplay.loadPreset('two-link'));
  const before = await scene();
  await ikplay(() => window.ikplay.setTarget('hand', { position: [0.4, 1.2, 0] }));
  assert.deepEqual((await scene()).targets[0].position, [0.4, 1.2, 0]);
  await undo();
  assert.deepEqual(await scene(), before);
  await redo();
  assert.deepEqual((await scene()).targets[0].position, [0.4, 1.2, 0]);
  assert.deepEqual(page.consoleErrors, []);
});

test('window.ikplay.setSolver is one undo step; undo also puts the solver panel back', async () => {
  await ikplay(() => window.ikplay.loadPreset('two-link'));
  const before = await scene();
  assert.equal(before.solver.method, 'analytic2');
  await ikplay(() => window.ikplay.setSolver('dls', { damping: 0.3 }));
  assert.deepEqual((await scene()).solver, { method: 'dls', damping: 0.3 });
  await undo();
  assert.deepEqual((await scene()).solver, before.solver);
  assert.equal((await ikplay(() => window.ikplay.state())).solver, 'analytic2', 'the panel shows the old method');
  await redo();
  assert.deepEqual((await scene()).solver, { method: 'dls', damping: 0.3 });
  assert.equal((await ikplay(() => window.ikplay.state())).solver, 'dls');
  assert.deepEqual(page.consoleErrors, []);
});

const ONE_LINK = {
  format: 'ikplay-scene',
  version: 1,
  name: 'one link',
  links: [{ name: 'only', parent: null, origin: { xyz: [0, 0, 0], rpy: [0, 0, 0] }, joint: { type: 'revolute' } }],
  effectors: [{ name: 'tip', link: 'only', offset: [0.8, 0, 0] }],
};

test('window.ikplay.loadScene is one undo step that undo and redo restore', async () => {
  await ikplay(() => window.ikplay.loadPreset('three-link'));
  const before = await scene();
  await ikplay((doc) => window.ikplay.loadScene(doc), ONE_LINK);
  assert.equal((await scene()).name, 'one link');
  assert.equal((await ikplay(() => window.ikplay.frames())).links.length, 1);
  await undo();
  assert.deepEqual(await scene(), before);
  assert.equal((await ikplay(() => window.ikplay.frames())).links.length, 3, 'the view shows three links again');
  await redo();
  assert.equal((await scene()).name, 'one link');
  assert.equal((await ikplay(() => window.ikplay.frames())).links.length, 1);
  assert.deepEqual(page.consoleErrors, []);
});

test('nothing window.ikplay hands out or takes in can change the document in place', async () => {
  await ikplay(() => window.ikplay.loadPreset('two-link'));
  const before = await scene();
  const frames = await ikplay(() => window.ikplay.frames());
  const seen = await ikplay(async (doc) => {
    const { ikplay } = window;
    const mutate = (s) => {
      s.name = 'changed';
      s.links[1].origin.xyz[0] = 5;
      s.targets[0].position[0] = 9;
    };
    mutate(ikplay.scene()); // a copy of the document
    const afterCopy = ikplay.scene();
    const loaded = structuredClone(doc);
    await ikplay.loadScene(loaded);
    mutate(loaded); // the caller's object, after the call
    const afterLoad = ikplay.scene();
    const target = await ikplay.setTarget('hand', { position: [0.5, 0.5, 0] });
    target.position[0] = 7;
    const solver = await ikplay.setSolver('dls', { damping: 0.2 });
    solver.damping = 0.9;
    return { afterCopy, afterLoad, afterResults: ikplay.scene() };
  }, before);
  assert.deepEqual(seen.afterCopy, before, 'changing a copy from scene() leaves the document');
  assert.deepEqual(seen.afterLoad, before, 'changing the object given to loadScene leaves the document');
  assert.deepEqual(seen.afterResults.targets[0].position, [0.5, 0.5, 0], 'setTarget returns a copy');
  assert.deepEqual(seen.afterResults.solver, { method: 'dls', damping: 0.2 }, 'setSolver returns a copy');
  assert.deepEqual((await ikplay(() => window.ikplay.frames())).links, frames.links, 'the chain drawn is the same');
  assert.deepEqual(page.consoleErrors, []);
});

/** The range the playground gives a newly limited joint: the core's joint-type table when the package has one. */
async function expectedRange(type) {
  const ik = await loadIkplay();
  const fallback = { revolute: [-Math.PI, Math.PI], prismatic: [-0.5, 0.5] };
  return ik.jointTypes ? ik.jointTypes.find((t) => t.name === type).defaultRange : fallback[type];
}

test('a newly limited joint gets the same default range in the chain editor and in the DH table', async () => {
  const [revolute, prismatic] = [await expectedRange('revolute'), await expectedRange('prismatic')];
  await page.selectOption('#preset', 'three-link');
  await page.click('[role=tab][data-tab=chain]');
  await page.click('.tree-item[data-link="1"]');
  const limits = () => scene().then((s) => s.links[1].joint.limits);
  const checkbox = page.locator('.link-form input[type=checkbox]');
  await checkbox.check();
  assert.deepEqual(await limits(), revolute, 'revolute');
  await checkbox.uncheck();
  await page.selectOption('select[aria-label="joint type"]', 'prismatic');
  await page.locator('.link-form input[type=checkbox]').check();
  assert.deepEqual(await limits(), prismatic, 'prismatic');

  await page.selectOption('#preset', 'puma560');
  const min = page.locator('input[aria-label="row 2 limit min"]');
  await min.fill('');
  assert.equal((await scene()).dh.joints[1].limits, undefined, 'an empty limit makes the joint continuous');
  await min.fill('-1');
  assert.deepEqual((await scene()).dh.joints[1].limits, [-1, revolute[1]], 'the other end is the revolute default');
  await page.selectOption('select[aria-label="row 2 type"]', 'prismatic');
  await min.fill('');
  await min.fill('-0.2');
  assert.deepEqual((await scene()).dh.joints[1].limits, [-0.2, prismatic[1]], 'the other end is the prismatic default');
  assert.deepEqual(page.consoleErrors, []);
});

test('the document SceneDocument hands out is frozen: an edit in place throws, an edit through it is an undo step', async () => {
  const ik = await loadIkplay();
  const document = new SceneDocument(ik, new Set(['format', 'version', 'name', 'links', 'effectors', 'targets']));
  const given = structuredClone(ONE_LINK);
  document.replace(given);
  given.effectors[0].offset[0] = 3;
  assert.equal(document.doc.effectors[0].offset[0], 0.8, 'the document keeps its own copy');
  // Test modules are strict code, like the page's: assigning to a frozen object throws.
  assert.throws(() => (document.doc.name = 'changed'), TypeError);
  assert.throws(() => document.doc.links[0].origin.xyz.push(1), TypeError);
  assert.throws(() => (document.draft.effectors[0].offset[0] = 2), TypeError);
  assert.equal(document.doc.name, 'one link');

  const tip = () => document.scene.frames().effectors[0].position;
  assert.ok(document.edit((d) => (d.effectors[0].offset[0] = 0.5)));
  near(tip()[0], 0.5, 'the edited offset is loaded');
  assert.equal(Object.isFrozen(document.doc.effectors[0].offset), true);
  document.undo();
  near(tip()[0], 0.8, 'undo reloads the offset before');
  document.redo();
  near(tip()[0], 0.5, 'redo reloads the edit');

  const loaded = document.scene;
  document.setTargets([{ effector: 'tip', position: [0, 0.5, 0] }], { record: true });
  assert.equal(document.scene, loaded, 'targets do not reload the scene');
  assert.throws(() => (document.doc.targets[0].position[1] = 1), TypeError);
  document.undo();
  assert.equal(document.doc.targets, undefined, 'the targets were one undo step');
  document.scene.dispose();
});

test('the default range comes from the core joint-type table, and without one is ±π for angles, ±0.5 for lengths', async () => {
  const ik = await loadIkplay();
  for (const { name, defaultRange } of ik.jointTypes ?? [])
    assert.deepEqual(defaultJointRange(ik, name), defaultRange, `${name} from the table`);
  const withoutTable = {};
  assert.deepEqual(defaultJointRange(withoutTable, 'revolute'), [-Math.PI, Math.PI]);
  assert.deepEqual(defaultJointRange(withoutTable, 'helical'), [-Math.PI, Math.PI]);
  assert.deepEqual(defaultJointRange(withoutTable, 'prismatic'), [-0.5, 0.5]);
  assert.throws(() => defaultJointRange(withoutTable, 'screw'), /joint\.type: no default range for "screw"/);
  const table = { jointTypes: [{ name: 'revolute', defaultRange: [-1, 2] }] };
  assert.deepEqual(defaultJointRange(table, 'revolute'), [-1, 2], 'the table decides when present');
  assert.throws(() => defaultJointRange(table, 'prismatic'), /no default range for "prismatic"/);
});

test('removing a link takes its effector targets and per-joint solver lists along, so the edit applies', async () => {
  await twoLinkWithForeSelected();
  await ikplay(async () => {
    await window.ikplay.setTarget('hand', { position: [0.9, 0.8, 0] });
    await window.ikplay.setSolver('dls', { nullspaceGains: [0.1, 0.2], restPose: [0.3, 0.4] });
  });
  await page
    .getByRole('button', { name: /remove/i })
    .first()
    .click();
  const after = await scene();
  assert.deepEqual(
    after.links.map((l) => l.name),
    ['upper'],
    'fore is removed',
  );
  assert.deepEqual(after.effectors, [], 'its effector with it');
  assert.ok(!(after.targets ?? []).some((t) => t.effector === 'hand'), 'and the target of that effector');
  assert.equal(after.solver.restPose, undefined, 'a rest pose for the old joints is dropped');
  assert.equal(after.solver.nullspaceGains, undefined, 'so are per-joint gains');
  assert.equal(await page.locator('.field-error, [role=alert]:not([hidden])').count(), 0, 'no error shown');
  assert.deepEqual(page.consoleErrors, []);
});
