// The view's drawing quality by renderer (issue 11.8, web/src/scene-view.js: MOVING_PIXEL_RATIO). Headless Chromium
// draws WebGL with SwiftShader, a software renderer: the view draws without multisampling, says so in its status box,
// and draws the frames in motion (a solver playing, a camera drag) at half resolution with its ghosts as lines, the
// still image at full resolution with its ghosts as tubes. A renderer that names a GPU (the renderer string faked
// before the page loads) keeps multisampling and full resolution throughout. Checked by the canvas's drawing-buffer
// size and context attributes and by what the figures draw, not by clocks.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground, frames, artifacts } from './harness.mjs';

let browser;
usePlayground(async (started) => (browser = started));

/** The view's canvas: its drawing buffer against its CSS size, its multisampling, and the view's data attributes. */
const canvas = (page) =>
  page.evaluate(() => {
    const el = document.querySelector('#viewport canvas');
    const view = document.querySelector('#viewport');
    return {
      width: el.width,
      cssWidth: el.clientWidth,
      antialias: el.getContext('webgl2').getContextAttributes().antialias,
      software: view.dataset.softwareRenderer,
      moving: view.dataset.drawnMoving ?? 'false',
      lines: Number(view.dataset.drawLines),
    };
  });

/** Waits (frame by frame) until `predicate(state)` holds for the solver's state. */
const until = (page, predicate) =>
  page.waitForFunction(`(${predicate})(window.ikplay.state())`, null, { polling: 'raf', timeout: 60000 });

test('on a software renderer: no multisampling, said in the status box; half resolution while playing, full at rest', async () => {
  const page = await browser.open('?preset=humanoid&mode=ik');
  await frames(page);
  const still = await canvas(page);
  assert.equal(still.software, 'true', 'headless Chromium draws with SwiftShader');
  assert.equal(still.antialias, false, 'no multisampling on a software renderer');
  assert.equal(still.width, still.cssWidth, 'the still image at full resolution');
  assert.equal(
    await page.locator('#hud .hud-note').textContent(),
    'Software WebGL (SwiftShader): no antialiasing; half resolution in motion',
  );

  // A few steps at 2 per second: the frames in motion draw at half resolution, the ghosts' bones as line segments.
  await page.locator('input[aria-label="iterations per second"]').fill('2');
  await page.evaluate(() => window.ikplay.play());
  await until(page, (s) => s.iteration >= 3);
  await frames(page);
  const moving = await canvas(page);
  assert.equal(moving.moving, 'true');
  assert.equal(moving.width, Math.floor(moving.cssWidth / 2), 'half the pixels across while the solver plays');
  assert.ok(moving.lines > still.lines + 3 * 20, `the ghosts' bones as lines: ${still.lines} then ${moving.lines}`);
  await page.screenshot({ path: `${artifacts}render-quality-playing.png` });

  // Paused: the still image in full at once, the ghosts as tubes again.
  await page.evaluate(() => window.ikplay.pause());
  await frames(page);
  const paused = await canvas(page);
  assert.equal(paused.moving, 'false');
  assert.equal(paused.width, paused.cssWidth);
  assert.ok(paused.lines < moving.lines, 'no ghost lines at rest');

  // Played to convergence: the step that stops the solver is drawn in full.
  await page.locator('input[aria-label="iterations per second"]').fill('20');
  await page.evaluate(() => window.ikplay.play());
  await until(page, (s) => s.status !== 'running');
  await frames(page);
  const done = await canvas(page);
  assert.deepEqual([done.moving, done.width], ['false', done.cssWidth], 'converged: drawn in full');
  await page.screenshot({ path: `${artifacts}render-quality-converged.png` });

  // A camera drag moves the view: half resolution from its first change until the button is released.
  const box = await page.locator('#viewport canvas').boundingBox();
  const [x, y] = [box.x + box.width * 0.85, box.y + box.height * 0.85]; // empty floor, away from the figure
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x - 60, y - 10, { steps: 4 });
  await frames(page);
  const dragging = await canvas(page);
  assert.deepEqual([dragging.moving, dragging.width], ['true', Math.floor(dragging.cssWidth / 2)]);
  await page.mouse.up();
  await frames(page);
  const dropped = await canvas(page);
  assert.deepEqual([dropped.moving, dropped.width], ['false', dropped.cssWidth]);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a renderer that names a GPU keeps multisampling and full resolution while playing, with no note', async () => {
  const page = await browser.context.newPage();
  page.consoleErrors = [];
  page.on('pageerror', (e) => page.consoleErrors.push(String(e)));
  // Before the page's scripts: WebGL says a GPU's name where it would say SwiftShader's.
  await page.addInitScript(() => {
    for (const proto of [WebGLRenderingContext.prototype, WebGL2RenderingContext.prototype]) {
      const getParameter = proto.getParameter;
      proto.getParameter = function (name) {
        const value = getParameter.call(this, name);
        return typeof value === 'string' && /SwiftShader/i.test(value)
          ? 'ANGLE (Test Vendor, Test GPU, OpenGL)'
          : value;
      };
    }
  });
  await page.goto(`${browser.url}?preset=three-link&mode=ik`);
  await page.waitForSelector('body[data-ready=true]');
  await frames(page);
  const still = await canvas(page);
  assert.equal(still.software, 'false');
  assert.equal(still.antialias, true, 'multisampling on a GPU');
  assert.equal(await page.locator('#hud .hud-note').count(), 0, 'no note');
  await page.locator('input[aria-label="iterations per second"]').fill('2');
  await page.evaluate(() => window.ikplay.play());
  await until(page, (s) => s.iteration >= 2);
  await frames(page);
  const playing = await canvas(page);
  assert.deepEqual([playing.moving, playing.width], ['false', playing.cssWidth], 'full resolution while playing');
  await page.evaluate(() => window.ikplay.pause());
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('on a software renderer the real-time motion and the interpolation draw in motion, and in full once stopped', async () => {
  const page = await browser.open('?preset=hundred');
  await frames(page);
  assert.equal((await canvas(page)).moving, 'false');
  await page.click('[data-realtime] button');
  await page.waitForFunction(() => document.querySelector('[data-realtime]').dataset.clock !== undefined);
  await frames(page);
  const playing = await canvas(page);
  assert.equal(playing.moving, 'true', 'the real-time motion plays in motion');
  assert.equal(playing.width, Math.floor(playing.cssWidth / 2));
  await page.click('[data-realtime] button');
  await frames(page);
  const paused = await canvas(page);
  assert.deepEqual([paused.moving, paused.width], ['false', paused.cssWidth], 'paused: drawn in full');

  await page.evaluate(() => window.ikplay.setMode('interp'));
  await frames(page);
  await page.click('#scrubber button[aria-label=play]');
  await frames(page);
  const interpolating = await canvas(page);
  assert.equal(interpolating.moving, 'true', 'the interpolation plays in motion');
  await page.click('#scrubber button[aria-label=play]');
  await frames(page);
  const stopped = await canvas(page);
  assert.deepEqual([stopped.moving, stopped.width], ['false', stopped.cssWidth], 'stopped: drawn in full');
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
