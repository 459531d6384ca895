// The lessons (web/lessons/): every page loads without a console error, every <ik-figure> on it draws and answers
// step(), and each exercise's check is exercised once: the figures are driven to the goal as a reader would (sliders,
// the page's own controls, the figures' methods) and the page must say it is solved. Screenshots of each lesson at
// 1280 and 390 px wide go to tests/artifacts/lessons/, with no horizontal overflow at 390 px.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { join } from 'node:path';
import { usePlayground, artifacts } from './harness.mjs';
import { LESSONS } from '../../web/lessons/pages.js';

const shots = join(artifacts, 'lessons');
let browser;
let page;
usePlayground(async (started) => {
  browser = started;
  await mkdir(shots, { recursive: true });
});

/** Sets a figure's joint slider (by joint name or pose index) as a drag would: value, then an input event. */
const slide = (id, joint, value) =>
  page.evaluate(
    ([id, joint, value]) => {
      const inputs = [...document.getElementById(id).shadowRoot.querySelectorAll('input[data-joint]')];
      const input =
        typeof joint === 'number'
          ? inputs.find((i) => i.dataset.joint === String(joint))
          : inputs.find((i) => i.getAttribute('aria-label').endsWith(` ${joint}`));
      input.value = String(value);
      input.dispatchEvent(new Event('input', { bubbles: true, composed: true }));
    },
    [id, joint, value],
  );

/** Sets one of the page's own range inputs (outside the figures). */
const pageSlider = (selector, value) =>
  page.evaluate(
    ([selector, value]) => {
      const input = document.querySelector(selector);
      input.value = String(value);
      input.dispatchEvent(new Event('input', { bubbles: true }));
    },
    [selector, value],
  );

const call = (id, method, ...args) =>
  page.evaluate(([id, method, args]) => document.getElementById(id)[method](...args), [id, method, args]);

/** Waits until fn(figure's scene document) holds, e.g. after a page control changed a figure's solver. */
const sceneHolds = (id, fn) =>
  page.waitForFunction(
    ([id, body]) => new Function('doc', `return ${body}`)(document.getElementById(id).scene()),
    [id, fn],
  );

/** Per lesson: how a reader reaches the exercise's goal. */
const DRIVE = {
  '01-hierarchies': () => slide('body', 'leftShoulder.1', 2.8),
  '02-forward-kinematics': () => slide('tree', 'armL1', 0.6),
  '03-pose-vector': async () => {
    await slide('arm', 'upper', Math.PI / 2);
    await slide('arm', 'fore', 0);
  },
  '04-denavit-hartenberg': async () => {
    for (const id of ['standard', 'modified']) for (const [i, v] of [0.5, -0.8, 1].entries()) await slide(id, i, v);
  },
  '05-workspace': async () => {
    await call('arm', 'setTarget', 'hand', { position: [2.8, 0.6, 0] });
    await call('arm', 'solve');
  },
  '06-analytic-two-link': () =>
    call('arm', 'setTarget', 'hand', { position: [1.695 * Math.cos(0.4), 1.695 * Math.sin(0.4), 0] }),
  '07-pose-interpolation': () =>
    page.evaluate(() => {
      const t = Number(document.querySelector('svg.plot').dataset.tFarthest);
      const range = document.getElementById('arm').shadowRoot.querySelector('[part=scrubber] input[type=range]');
      range.value = String(t);
      range.dispatchEvent(new Event('input', { bubbles: true, composed: true }));
    }),
  '08-jacobian': () => slide('arm', 'fore', 2.36),
  '09-inverse-and-singular-poses': () => slide('arm', 'fore', 0),
  '10-pseudoinverse': async () => {
    await call('lu', 'solve');
    await call('svd', 'solve');
  },
  '11-step-size': async () => {
    await pageSlider('#h', 0.4);
    await sceneHolds('small', 'doc.solver.stepSize === 0.4');
    await call('small', 'solve');
  },
  '12-null-space': async () => {
    await pageSlider('#rest', Math.PI / 2);
    await sceneHolds('arm', 'Math.abs(doc.solver.restPose[0] - Math.PI / 2) < 0.01');
    await call('arm', 'solve');
  },
  '13-damped-least-squares': async () => {
    await pageSlider('#r', 1.709);
    for (const id of ['pinv', 'dls']) {
      await sceneHolds(id, 'Math.abs(Math.hypot(...doc.targets[0].position) - 1.709) < 1e-3');
      await call(id, 'solve');
    }
  },
  '14-ccd-and-fabrik': async () => {
    await pageSlider('#x', -1);
    await pageSlider('#y', 0.5);
    for (const id of ['ccd', 'fabrik']) {
      await sceneHolds(id, 'doc.targets[0].position[0] === -1 && doc.targets[0].position[1] === 0.5');
      await call(id, 'solve');
    }
  },
  '15-real-time': async () => {
    await page.selectOption('#rate', '120');
    await page.click('#go');
  },
};

/** Scrolls each figure into view and returns the share of its canvas' pixels that differ from the view's background. */
const drawn = () =>
  page.evaluate(async () => {
    const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const shares = [];
    for (const fig of document.querySelectorAll('ik-figure')) {
      fig.scrollIntoView({ block: 'center' });
      let share = 0;
      for (let tries = 0; tries < 30 && share < 0.01; tries++) {
        await frame();
        const src = fig.shadowRoot.querySelector('canvas');
        const c = document.createElement('canvas');
        c.width = 160;
        c.height = 100;
        const g = c.getContext('2d');
        g.drawImage(src, 0, 0, c.width, c.height);
        const data = g.getImageData(0, 0, c.width, c.height).data;
        const [r0, g0, b0] = [data[0], data[1], data[2]]; // a corner: the background
        let n = 0;
        for (let i = 0; i < data.length; i += 4)
          if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 30) n++;
        share = n / (data.length / 4);
      }
      shares.push(share);
    }
    window.scrollTo(0, 0);
    return shares;
  });

/**
 * A screenshot of the whole page at `width`: the viewport is made as tall as the page, so that every figure is in
 * view and draws (a full-page capture beyond the viewport would show figures that were never asked to draw).
 */
async function screenshot(slug, width) {
  await page.setViewportSize({ width, height: 900 });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 0, `${slug} at ${width} px: ${overflow} px of horizontal overflow`);
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  await page.setViewportSize({ width, height });
  const shares = await drawn();
  for (const [i, share] of shares.entries()) assert.ok(share > 0.01, `${slug} at ${width} px: figure ${i + 1} blank`);
  await page.screenshot({ path: join(shots, `${slug}-${width}.png`) });
}

test('the lessons index lists every lesson, linked from the playground', async () => {
  page = await browser.open('lessons/');
  const links = await page.$$eval('#lessons a', (as) => as.map((a) => a.getAttribute('href')));
  assert.deepEqual(
    links,
    LESSONS.map((l) => `./${l.slug}.html`),
  );
  await page.screenshot({ path: join(shots, 'index-1280.png'), fullPage: true });
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
  page = await browser.open('');
  assert.ok(await page.$('a[href="./lessons/"]'), 'the playground links to the lessons');
  await page.close();
});

for (const [n, { slug }] of LESSONS.entries()) {
  test(`lesson ${n + 1} (${slug}): loads, draws, answers step() and checks its exercise`, async () => {
    page = await browser.open(`lessons/${slug}.html`);
    try {
      const rendered = await page.$$eval('main .katex', (m) => m.length);
      assert.ok(rendered > 0, 'formulas typeset');
      assert.equal(await page.$$eval('main .katex-error', (m) => m.length), 0, 'no TeX errors');
      const figures = await page.$$eval('ik-figure', (f) => f.length);
      assert.ok(figures >= 1 && figures <= 3, `${figures} figures`);
      // The pager: a previous and a next lesson where there are ones.
      assert.equal(await page.$$eval('.pager a[rel=prev]', (a) => a.length), n > 0 ? 1 : 0);
      assert.equal(await page.$$eval('.pager a[rel=next]', (a) => a.length), n < LESSONS.length - 1 ? 1 : 0);

      assert.equal(await page.getAttribute('.exercise', 'data-done'), null, 'the exercise starts unsolved');
      await DRIVE[slug]();
      await page.waitForSelector('.exercise[data-done=true]', { timeout: 20000 });

      await screenshot(slug, 1280);
      await screenshot(slug, 390);

      const reports = await page.evaluate(() =>
        Promise.all([...document.querySelectorAll('ik-figure')].map((f) => f.pause().then(() => f.step()))),
      );
      for (const r of reports) assert.ok(Number.isInteger(r.iteration) && typeof r.status === 'string');
      assert.deepEqual(page.consoleErrors, []);
    } finally {
      await page.close();
    }
  });
}
