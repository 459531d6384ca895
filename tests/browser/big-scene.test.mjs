// A scene of the page's largest size (10,000 links, PAGE_MAX_LINKS) from a Share link (issue 12: "work on big scenes
// in slices or a worker, never a frozen page"): the page paints a notice saying what it is doing before the core
// reads the scene, loads it into the core once, keeps at most FRAME_LABEL_CAP frame labels and says which, and builds
// the joint sliders and the link tree as virtual lists whose rows exist when scrolled to and work. No time is
// asserted: frames are counted and rows looked for. A screenshot is left in tests/artifacts/.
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

/** Before the page's scripts: counts animation frames that run while the loading notice is in the page. */
function countFramesWhileLoading() {
  window.__frames = { withNotice: 0, notice: null };
  const tick = () => {
    const notice = document.querySelector('.load-progress');
    if (notice) {
      window.__frames.withNotice++;
      window.__frames.notice = notice.textContent;
    }
    if (document.body?.dataset.setup !== 'done') requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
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
  // The machine may be loaded: the wait is generous, and nothing below depends on how long it took.
  await page.waitForSelector('body[data-ready=true][data-setup=done]', { timeout: 300000 });

  const frames = await page.evaluate(() => window.__frames);
  assert.ok(frames.withNotice >= 1, 'the page drew a frame with the notice before the core read the scene');
  assert.match(frames.notice, /10,000-link scene/);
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
  // Coarse geometry above COARSE_FROM_LINKS (chain-figure.js): under 100 triangles a link, where the full set is 400+.
  const view = await page.locator('#viewport').evaluate((el) => ({ ...el.dataset }));
  assert.equal(view.figureDetail, 'coarse');
  assert.ok(Number(view.figureTriangles) / LINKS < 100, `${view.figureTriangles} triangles for ${LINKS} links`);
  await page.screenshot({ path: join(artifacts, 'big-scene-10000.png') });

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
