// A scene of the page's largest size (10,000 links, PAGE_MAX_LINKS) from a Share link (issue 12: "work on big scenes
// in slices or a worker, never a frozen page"): the page paints a notice saying what it is doing before the core
// reads the scene, loads it in slices (keys pressed meanwhile are handled between them), into the core once, draws it
// as lines and dots in a few draw calls (picked by a click), keeps at most FRAME_LABEL_CAP frame labels and says
// which, and builds the joint sliders and the link tree as virtual lists whose rows exist when scrolled to and work.
// No time is asserted: slices, frames, draw calls and handled keys are counted and rows looked for. A screenshot is
// left in tests/artifacts/.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import LZString from 'lz-string';
import { artifacts } from './harness.mjs';
import { useServedPages } from './served-pages.mjs';

let site;
useServedPages((s) => (site = s));

const LINKS = 10000;
const link = (i) => ({
  name: `l${i}`,
  parent: i ? `l${i - 1}` : null,
  origin: { xyz: [i ? 0.01 : 0, 0, 0], rpy: [0, 0, 0.0006] },
  joint: { type: 'revolute', axis: [0, 0, 1] },
});
const SCENE = {
  format: 'ikplay-scene',
  version: 1,
  name: `${LINKS}-link chain`,
  links: Array.from({ length: LINKS }, (_, i) => link(i)),
  effectors: [{ name: 'tip', link: `l${LINKS - 1}` }],
};
const hash = `#scene=${LZString.compressToEncodedURIComponent(JSON.stringify({ scene: SCENE, mode: 'fk' }))}`;

/**
 * Before the page's scripts: counts animation frames that run while the loading notice is in the page and the steps
 * it named, and notes for each key press the page handled how many slices of the load were done then (null: no load).
 */
function countFramesWhileLoading() {
  window.__frames = { withNotice: 0, notice: null, steps: [], keys: [] };
  const tick = () => {
    const notice = document.querySelector('.load-progress');
    if (notice) {
      window.__frames.withNotice++;
      window.__frames.notice = notice.textContent;
      if (!window.__frames.steps.includes(notice.dataset.step)) window.__frames.steps.push(notice.dataset.step);
    }
    if (document.body?.dataset.setup !== 'done') requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  // The slice of the load a key was handled after (the notice counts them), or null outside the load.
  window.addEventListener('keydown', () =>
    window.__frames.keys.push(document.querySelector('.load-progress')?.dataset.slices ?? null),
  );
}

const scrollTo = (page, selector, top) =>
  page.evaluate(
    ([selector, top]) => {
      document.querySelector(selector).scrollTop = top;
      return new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    },
    [selector, top],
  );

test('a 10,000-link scene: a notice while it loads, one load, capped labels, sliders and tree rows when scrolled to', async () => {
  const page = await site.context.newPage();
  page.consoleErrors = [];
  page.on('console', (m) => m.type() === 'error' && page.consoleErrors.push(m.text()));
  page.on('pageerror', (e) => page.consoleErrors.push(String(e.stack ?? e)));
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.addInitScript(countFramesWhileLoading);
  await page.goto(`${site.origin}/${hash}`);
  // The page answers input while it loads: keys pressed from the start until the load ends, each press waiting
  // until the page took it; some are handled with the notice in the page (the load is slices with paints between;
  // one long task would hold every key until it ended). (Waiting for the notice first would not do: the test's own
  // look-ups are answered late while the page loads.)
  const done = () => page.evaluate(() => document.body?.dataset.setup === 'done');
  for (let i = 0; i < 1000 && !(await done()); i++) await page.keyboard.press('Shift');
  // The machine may be loaded: the wait is generous, and nothing below depends on how long it took.
  await page.waitForSelector('body[data-ready=true][data-setup=done]', { timeout: 300000 });

  const frames = await page.evaluate(() => window.__frames);
  assert.ok(frames.withNotice >= 1, 'the page drew a frame with the notice before the core read the scene');
  assert.match(frames.notice, /10,000-link scene/);
  // Loading yields to the event loop between its slices (page-start.js: copy, the core's read, the view, each panel).
  const slices = Number(await page.evaluate(() => document.body.dataset.loadSlices));
  assert.ok(slices >= 6, `the load took ${slices} slices`);
  assert.ok(frames.withNotice >= 3, `${frames.withNotice} frames painted during the load`);
  assert.deepEqual(frames.steps, ['copy', 'core', 'view'], 'the notice named each step');
  const between = new Set(frames.keys.filter((k) => k !== null));
  assert.ok(between.size >= 2, `keys handled after slices ${[...between]} of the load (${frames.keys.length} pressed)`);
  assert.equal(await page.locator('.load-progress').count(), 0, 'the notice is gone once loaded');
  assert.equal(await page.evaluate(() => window.ikplay.sceneLoads()), 1, 'the scene went into the core once');
  assert.equal((await page.evaluate(() => window.ikplay.scene())).links.length, LINKS);

  // Labels: at most the cap of frame labels in the page, and the note says which.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const frameLabels = await page.locator('.labels-layer .label.frame').count();
  assert.ok(frameLabels > 0 && frameLabels <= 302, `${frameLabels} frame labels in the page`);
  assert.equal(
    await page.locator('.label-note').textContent(),
    'Frame labels: every 50th of 10,000 frames (K50, K100, …), K0, the selected link’s and the effectors’',
  );
  assert.ok(await page.locator('.label-note').isVisible());
  // Lines and dots from LINES_FROM_LINKS (chain-figure.js): a handful of draw calls whatever the length, the bones one
  // segment each, the joints one dot each, triangles only for the few effector marks and the grid has none; no
  // multisampling (scene-view.js: software WebGL pays it per sample).
  const view = await page.locator('#viewport').evaluate((el) => ({ ...el.dataset }));
  assert.equal(view.figureDetail, 'lines');
  assert.ok(Number(view.drawCalls) <= 8, `${view.drawCalls} draw calls`);
  assert.ok(Number(view.drawTriangles) < 2000, `${view.drawTriangles} triangles drawn`);
  assert.equal(Number(view.drawPoints), LINKS + 1, 'a dot per joint and one per effector');
  // A segment per bone (10,000 and the effector's), three per labelled frame's axes (at most the 300 kept, K0, the
  // effector's and the selected link's) and the grid's 42: not the 30,003 of every frame's axes.
  assert.ok(Number(view.drawLines) < LINKS + 1 + 3 * 310 + 42 + 1, `${view.drawLines} line segments drawn`);
  assert.equal(
    await page.evaluate(
      () => document.querySelector('#viewport canvas').getContext('webgl2').getContextAttributes().antialias,
    ),
    false,
  );
  await page.screenshot({ path: join(artifacts, 'big-scene-10000.png') });

  // A click on a joint's dot picks a link there: at link 4,010's frame (no label over it; the chain coils over itself,
  // so a link whose bone or dot lies under the same pixel may win: the one picked lies within a few pixels).
  const frame = (await page.evaluate(() => window.ikplay.frames())).links[4010];
  const at = await page.evaluate((p) => window.ikplay.screenOf(p), frame.position);
  await page.mouse.click(at.x, at.y);
  const picked = Number(await page.locator('[data-fk=frame]').inputValue()) - 1;
  assert.notEqual(picked, LINKS - 1, 'the click selected a link (the FK panel showed the last one before)');
  const pickedAt = await page.evaluate((i) => window.ikplay.screenOf(window.ikplay.frames().links[i].position), picked);
  assert.ok(Math.hypot(pickedAt.x - at.x, pickedAt.y - at.y) < 8, `link ${picked} at ${JSON.stringify(pickedAt)}`);

  // The sliders: a virtual list of every joint, a screenful of rows in the page; joint 9,000's row when scrolled to.
  await page.click('[role=tab][data-tab=pose]');
  const sliders = '#pose-sliders .virtual-list.sliders';
  assert.equal(await page.locator(sliders).getAttribute('data-rows'), String(LINKS));
  assert.ok((await page.locator(`${sliders} .slider-row`).count()) < 100, 'only the rows near the view exist');
  assert.equal(await page.locator('input[data-joint="9000"]').count(), 0);
  await scrollTo(page, sliders, 9000 * 28 - 50);
  const slider = page.locator('input[data-joint="9000"]');
  assert.equal(await slider.count(), 1, "joint 9,000's slider once scrolled to");
  await slider.fill('0.5');
  const pose = (await page.evaluate(() => window.ikplay.state())).pose;
  assert.equal(pose[9000], Number(await slider.inputValue()), 'the pose took the slider value (on its step grid)');
  assert.ok(Math.abs(pose[9000] - 0.5) < 0.01);
  assert.match(await page.locator('input[data-joint="9000"] ~ .value').textContent(), /^0\.50/);
  assert.match(
    await page.locator('#pose-sliders .pose-vector').textContent(),
    /\(10,000 values; the first 60 shown\)$/,
  );

  // The link tree: a virtual list too; the last link's row when scrolled to the end, and it selects that link.
  await page.click('[role=tab][data-tab=chain]');
  const tree = '#chain-editor .virtual-list.tree';
  assert.equal(await page.locator(tree).getAttribute('data-rows'), String(LINKS + 1));
  await scrollTo(page, tree, 1e9);
  await page.click(`${tree} [data-link="${LINKS - 1}"]`);
  assert.equal(await page.locator(`${tree} [data-link="${LINKS - 1}"]`).getAttribute('aria-pressed'), 'true');
  await page.click('[role=tab][data-tab=pose]');
  assert.equal(await page.locator('[data-fk=frame]').inputValue(), String(LINKS), 'the FK panel shows K10000');

  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('below LINES_FROM_LINKS a big chain keeps its coarse meshes (1,500 links), drawn without multisampling', async () => {
  const n = 1500;
  const scene = {
    ...SCENE,
    name: `${n}-link chain`,
    links: SCENE.links.slice(0, n),
    effectors: [{ name: 'tip', link: `l${n - 1}` }],
  };
  const page = await site.context.newPage();
  await page.goto(
    `${site.origin}/#scene=${LZString.compressToEncodedURIComponent(JSON.stringify({ scene, mode: 'fk' }))}`,
  );
  await page.waitForSelector('body[data-ready=true][data-setup=done]', { timeout: 300000 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const view = await page.locator('#viewport').evaluate((el) => ({ ...el.dataset }));
  assert.equal(view.figureDetail, 'coarse');
  assert.equal(Number(view.drawPoints), 0, 'no dots');
  assert.ok(Number(view.drawTriangles) > 40 * n, `${view.drawTriangles} triangles: bones, spheres and discs`);
  const antialias = await page.evaluate(
    () => document.querySelector('#viewport canvas').getContext('webgl2').getContextAttributes().antialias,
  );
  assert.equal(antialias, false, 'big figures are drawn without multisampling (scene-view.js says why)');
  await page.close();
});

test('a big scene opened as a file loads as from a link: behind the notice, in slices, drawn as lines', async () => {
  const n = 3000;
  const scene = {
    ...SCENE,
    name: `${n}-link file`,
    links: SCENE.links.slice(0, n),
    effectors: [{ name: 'tip', link: `l${n - 1}` }],
  };
  const page = await site.open(`${site.origin}/`);
  const chooser = page.waitForEvent('filechooser');
  await page.click('#open');
  await (
    await chooser
  ).setFiles({ name: 'big.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
  await page.waitForFunction((name) => document.querySelector('#scene-name').textContent === name, scene.name, {
    timeout: 300000,
  });
  await page.waitForFunction(
    () => document.body.dataset.loadSlices !== undefined && !document.querySelector('.load-progress'),
    null,
    {
      timeout: 300000,
    },
  );
  assert.ok(Number(await page.evaluate(() => document.body.dataset.loadSlices)) >= 6);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  assert.equal(await page.locator('#viewport').getAttribute('data-figure-detail'), 'lines');
  assert.equal((await page.evaluate(() => window.ikplay.scene())).links.length, n);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
