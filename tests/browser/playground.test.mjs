// The playground in headless Chromium: loading, presets, building a chain through the UI, stepping a solver, the
// two-link solutions, DH validation at the field, sharing by URL, and window.ikplay.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground, drawnFraction, frames, artifacts } from './harness.mjs';

let browser;
let page;
usePlayground(async (started) => {
  browser = started;
  page = await browser.open();
});

const ikplay = (fn, ...args) => page.evaluate(fn, ...args);

test('the page loads with no console errors and draws the default chain', async () => {
  await frames(page);
  assert.deepEqual(page.consoleErrors, []);
  assert.ok((await drawnFraction(page)) > 0.02, 'the canvas shows something besides the background');
  // A small scene keeps the full geometry (chain-figure.js: coarse only from COARSE_FROM_LINKS links).
  assert.equal(await page.locator('#viewport').getAttribute('data-figure-detail'), 'full');
  await page.screenshot({ path: `${artifacts}playground-1280x800.png` });
});

test('every preset loads from the preset menu and renders a non-blank canvas', async () => {
  const ids = await ikplay(() => window.ikplay.presets());
  assert.ok(ids.length >= 9);
  for (const id of ids) {
    await page.selectOption('#preset', id);
    await frames(page);
    const scene = await ikplay(() => window.ikplay.scene());
    assert.ok(scene.links || scene.dh, `${id} has a chain`);
    assert.ok((await drawnFraction(page)) > 0.01, `${id} renders`);
  }
  assert.deepEqual(page.consoleErrors, []);
});

test('a scene that is no preset shows as a custom scene, not as the preset before it', async () => {
  await page.selectOption('#preset', 'ur5');
  assert.notEqual(await page.textContent('#scene-about'), '', 'a preset has its description');
  const doc = await ikplay(() => window.ikplay.scene());
  doc.name = 'my arm';
  await ikplay((d) => window.ikplay.loadScene(d), doc);
  assert.equal(await page.textContent('#scene-name'), 'my arm');
  assert.equal(await page.textContent('#scene-about'), '', "the UR5's description is gone");
  assert.equal(await page.$eval('#preset', (select) => select.selectedOptions[0].textContent), 'custom scene');
  await page.selectOption('#preset', 'ur5');
  assert.equal(await page.$eval('#preset', (select) => select.value), 'ur5', 'the presets stay selectable');
});

test('a three-link chain with an effector is built through the chain editor', async () => {
  await page.selectOption('#preset', 'blank');
  await page.click('[role=tab][data-tab=chain]');
  for (let i = 1; i <= 2; i++) {
    await page.click(`.tree-item[data-link="${i - 1}"]`);
    await page.fill('input[data-add=length]', '0.6');
    await page.click('[data-action=add-child]');
  }
  await page.click('.tree-item[data-link="2"]');
  await page.click('[data-action=add-effector]');
  await page.fill('input[aria-label="link name"]', 'wrist');
  await page.press('input[aria-label="link name"]', 'Enter');
  const scene = await ikplay(() => window.ikplay.scene());
  assert.deepEqual(
    scene.links.map((l) => [l.name, l.parent, l.joint.type]),
    [
      ['link1', null, 'revolute'],
      ['link2', 'link1', 'revolute'],
      ['wrist', 'link2', 'revolute'],
    ],
  );
  assert.deepEqual(scene.links[1].origin.xyz, [0.6, 0, 0]);
  assert.deepEqual(scene.effectors, [{ name: 'effector1', link: 'wrist', offset: [0.6, 0, 0] }]);
  assert.equal(scene.targets.length, 1, 'the new effector gets a target');
  assert.equal(await page.locator('.tree-item').count(), 3);
  await page.click('#undo');
  assert.equal((await ikplay(() => window.ikplay.scene())).links[2].name, 'link3', 'undo restores the old name');
  await page.click('#redo');
  assert.equal((await ikplay(() => window.ikplay.scene())).links[2].name, 'wrist');
  await page.screenshot({ path: `${artifacts}chain-editor-1280x800.png` });
});

test('after a target moves, ten DLS steps (Step button) make the plotted error fall', async () => {
  await page.selectOption('#preset', 'three-link');
  await ikplay(() => window.ikplay.setSolver('dls', { damping: 0.2, maxJointStep: 0.04 }));
  await page.click('#modes button[data-mode=ik]');
  await ikplay(() => window.ikplay.setTarget('hand', { position: [1.2, 1.3, 0] }));
  for (let i = 0; i < 10; i++) await page.click('[data-action=step]');
  await frames(page);
  const [iterations, errors] = await ikplay(() => window.ikplay.plotData());
  assert.equal(iterations.length, 11, 'the start and ten iterations are plotted');
  assert.ok(errors[10] < errors[0] * 0.6, `error fell from ${errors[0]} to ${errors[10]}`);
  for (let i = 1; i < errors.length; i++) assert.ok(errors[i] <= errors[i - 1] + 1e-12, `no rise at ${i}`);
  const state = await ikplay(() => window.ikplay.state());
  assert.equal(state.iteration, 10);
  assert.equal(state.solver, 'dls');
  await page.click('[role=tab][data-tab=jacobian]');
  assert.equal(await page.locator('table.matrix').count(), 2, 'J and its damped inverse are shown');
  await page.screenshot({ path: `${artifacts}dls-steps-1280x800.png` });
});

test('the two-link preset shows both elbow solutions', async () => {
  await page.selectOption('#preset', 'two-link');
  await page.click('#modes button[data-mode=ik]');
  await page.click('[data-action=solve]');
  await page.waitForFunction(() => window.ikplay.state().status === 'converged');
  await frames(page);
  const tags = await page.locator('.label.tag').allTextContents();
  assert.deepEqual(tags.sort(), ['elbow 1', 'elbow 2']);
  const result = await ikplay(() => window.ikplay.solve());
  assert.equal(result.solutions.length, 2);
  assert.notDeepEqual(result.solutions[0], result.solutions[1]);
  await page.screenshot({ path: `${artifacts}two-link-solutions-1280x800.png` });
});

test('an invalid DH value is shown at its field and the page keeps working', async () => {
  await page.selectOption('#preset', 'puma560');
  await page.click('[role=tab][data-tab=chain]');
  const field = page.locator('input[data-path="dh.joints[1].a"]');
  await field.fill('0.4x');
  await assert.doesNotReject(field.waitFor());
  assert.match((await field.getAttribute('class')) ?? '', /invalid/);
  assert.match(await page.locator('.field-error').first().textContent(), /dh\.joints\[1\]\.a: must be a number/);
  assert.equal(await page.locator('#error-banner').isVisible(), true);
  await field.fill('0.5');
  assert.doesNotMatch((await field.getAttribute('class')) ?? '', /invalid/);
  assert.equal((await ikplay(() => window.ikplay.scene())).dh.joints[1].a, 0.5, 'the fixed value applies');
  await page.locator('input[data-path="dh.joints[2].alpha"]').fill('-pi/2');
  assert.equal((await ikplay(() => window.ikplay.scene())).dh.joints[2].alpha, -Math.PI / 2);
  assert.deepEqual(page.consoleErrors, []);
  await page.screenshot({ path: `${artifacts}dh-error-1280x800.png` });
});

test('a shared URL reproduces the scene', async () => {
  await page.selectOption('#preset', 'double-y');
  await page.locator('input[aria-label="joint 3 armL1"]').evaluate((el) => {
    el.value = '0.7';
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  // Share writes the state the page holds: wait until it holds the slider's pose (applied on the next frame; a
  // fresh-clone run once shared the pose before it).
  await page.waitForFunction(() => window.ikplay.state().pose.some((v) => Math.abs(v - 0.7) < 0.01));
  await page.click('#share');
  const url = await page.evaluate(() => location.href);
  const scene = await ikplay(() => window.ikplay.scene());
  const pose = (await ikplay(() => window.ikplay.state())).pose;
  const other = await browser.open(url.slice(browser.url.length));
  assert.deepEqual(await other.evaluate(() => window.ikplay.scene()), scene);
  const otherPose = await other.evaluate(() => window.ikplay.state().pose);
  assert.deepEqual(otherPose, pose);
  assert.deepEqual(other.consoleErrors, []);
  await other.close();
});

test('window.ikplay: paused after loadScene, step/solve/play/pause/reset/state as documented', async () => {
  const scene = {
    format: 'ikplay-scene',
    version: 1,
    name: 'api arm',
    links: [
      { name: 'a', parent: null, joint: { type: 'revolute', axis: [0, 0, 1] } },
      { name: 'b', parent: 'a', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
      { name: 'c', parent: 'b', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
    ],
    effectors: [{ name: 'tip', link: 'c', offset: [0.5, 0, 0] }],
  };
  const loaded = await ikplay((s) => window.ikplay.loadScene(s), scene);
  assert.equal(loaded.name, 'api arm');
  await page.waitForTimeout(200);
  let state = await ikplay(() => window.ikplay.state());
  assert.equal(state.iteration, 0, 'nothing iterates after loadScene');
  assert.equal(state.playing, false);
  await ikplay(() => window.ikplay.setSolver('dls', { damping: 0.05 }));
  await ikplay(() => window.ikplay.setTarget('tip', { position: [1, 1.5, 0] }));
  const report = await ikplay(() => window.ikplay.step());
  assert.equal(report.iteration, 1);
  assert.equal(typeof report.error, 'number');
  const result = await ikplay(() => window.ikplay.solve());
  assert.equal(result.status, 'converged');
  assert.ok(result.error < 1e-5);
  await ikplay(() => window.ikplay.reset());
  state = await ikplay(() => window.ikplay.state());
  assert.equal(state.iteration, 0);
  assert.deepEqual(state.pose, [0, 0, 0]);
  await ikplay(() => window.ikplay.setSolver('transpose'));
  await ikplay(() => window.ikplay.play());
  await page.waitForFunction(() => window.ikplay.state().iteration >= 3);
  await ikplay(() => window.ikplay.pause());
  const paused = (await ikplay(() => window.ikplay.state())).iteration;
  await page.waitForTimeout(300);
  assert.equal((await ikplay(() => window.ikplay.state())).iteration, paused, 'pause stops iterating');
  await assert.rejects(
    ikplay(() =>
      window.ikplay.loadScene({ format: 'ikplay-scene', version: 1, links: [{ name: 'x', parent: 'nope' }] }),
    ),
    /links\[0\]/,
  );
  assert.equal((await ikplay(() => window.ikplay.scene())).name, 'api arm', 'a bad scene leaves the current one');
});

test('the 40-link snake plays without blocking the page', async () => {
  await page.selectOption('#preset', 'snake');
  await page.click('#modes button[data-mode=ik]');
  await ikplay(() => window.ikplay.setTarget('head', { position: [2.2, 1.6, 0.8] }));
  await ikplay(() => window.ikplay.play());
  // Counted in frames, not milliseconds: playing, the iterations come one frame at a time (the runner's slices), so
  // the page's animation frames go on between them. A solve that blocked the page would advance the iteration in one
  // frame and then stop, and this would see fewer than 4 frames that stepped within its 600 frames.
  const { frameCount, stepped } = await page.evaluate(
    () =>
      new Promise((resolve) => {
        let frameCount = 0;
        let stepped = 0;
        let last = window.ikplay.state().iteration;
        const tick = () => {
          frameCount++;
          const { iteration } = window.ikplay.state();
          if (iteration !== last) stepped++;
          last = iteration;
          if (stepped < 4 && frameCount < 600) requestAnimationFrame(tick);
          else resolve({ frameCount, stepped });
        };
        requestAnimationFrame(tick);
      }),
  );
  await ikplay(() => window.ikplay.pause());
  const state = await ikplay(() => window.ikplay.state());
  assert.ok(state.iteration > 3, `it iterated (${state.iteration})`);
  assert.equal(stepped, 4, `the iterations came in separate frames (${stepped} of ${frameCount} frames stepped)`);
  await page.screenshot({ path: `${artifacts}snake-ik-1280x800.png` });
});

test('narrow screen: the view and the panels stack and stay readable', async () => {
  const phone = await browser.open('', { width: 390, height: 844 });
  await frames(phone);
  await phone.screenshot({ path: `${artifacts}playground-390x844.png` });
  await phone.selectOption('#preset', 'panda');
  await phone.click('#modes button[data-mode=ik]');
  await phone.click('[data-action=solve]');
  await phone.waitForFunction(() => window.ikplay.state().status !== 'running');
  await frames(phone);
  await phone.screenshot({ path: `${artifacts}panda-ik-390x844.png`, fullPage: true });
  const overflow = await phone.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 1, `no sideways scrolling (${overflow}px)`);
  assert.deepEqual(phone.consoleErrors, []);
  await phone.close();
});
