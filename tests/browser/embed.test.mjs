// Embed mode (issue 9.2): the URL parameters read on load and kept in Share links, the chrome-less layout in a
// 760×480 iframe, and window.ikplay driven over postMessage from a page of another origin (allowed and refused).
// Screenshots of the embed layout go to tests/artifacts/.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { artifacts } from './harness.mjs';
import { useServedPages } from './served-pages.mjs';

let site;
useServedPages((s) => (site = s));

const visibleTabs = (page) =>
  page.evaluate(() => [...document.querySelectorAll('[role=tab]')].filter((t) => !t.hidden).map((t) => t.dataset.tab));

test('URL parameters: preset, mode, solver, target and panels are applied on load', async () => {
  const page = await site.open(
    `${site.origin}/?preset=ur5&mode=ik&solver=dls&target=0.3,0.2,0.4&panels=solver,jacobian`,
  );
  const state = await page.evaluate(() => window.ikplay.state());
  const scene = await page.evaluate(() => window.ikplay.scene());
  assert.equal(state.mode, 'ik');
  assert.equal(state.solver, 'dls');
  assert.equal(scene.solver.method, 'dls');
  assert.match(scene.name, /UR5/);
  assert.deepEqual(scene.targets[0].position, [0.3, 0.2, 0.4]);
  assert.deepEqual(await visibleTabs(page), ['solver', 'jacobian']);
  assert.equal(await page.locator('.url-notice').count(), 0);
  const step = await page.evaluate(() => window.ikplay.step());
  assert.ok(Number.isFinite(step.error));
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('a scene URL is fetched and loaded; a missing one is reported and the default preset loads', async () => {
  const scene = {
    format: 'ikplay-scene',
    version: 1,
    name: 'from a URL',
    links: [{ name: 'a', parent: null, joint: { type: 'revolute', axis: [0, 0, 1] } }],
    effectors: [{ name: 'tip', link: 'a', offset: [1, 0, 0] }],
  };
  const page = await site.open(`${site.origin}/`);
  await page.route('**/scenes/one.json', (route) =>
    route.fulfill({ contentType: 'application/json', body: JSON.stringify(scene) }),
  );
  await page.goto(`${site.origin}/?scene=/scenes/one.json&mode=ik`);
  await page.waitForSelector('body[data-ready=true]');
  assert.equal((await page.evaluate(() => window.ikplay.scene())).name, 'from a URL');
  assert.equal((await page.evaluate(() => window.ikplay.state())).mode, 'ik');
  const missing = await site.open(`${site.origin}/?scene=/scenes/missing.json`);
  assert.match(await missing.locator('.url-notice li[data-path=scene]').innerText(), /HTTP 404/);
  assert.ok((await missing.evaluate(() => window.ikplay.scene())).links.length > 0);
  await missing.close();
  await page.close();
});

/** The parent page (another origin) with the playground in a 760×480 iframe at `query`; resolves once it is ready. */
async function embedIn(query) {
  const page = await site.open(`${site.parentOrigin}/`, { width: 800, height: 520 }, { ready: false });
  await page.evaluate(
    (src) =>
      new Promise((resolve) => {
        const frame = document.createElement('iframe');
        Object.assign(frame, { src, width: 760, height: 480, title: 'ikplay' });
        frame.style.border = '0';
        window.readyMessage = new Promise((r) =>
          addEventListener('message', (e) => e.data?.type === 'ikplay-ready' && r(e.data)),
        );
        frame.addEventListener('load', resolve);
        document.body.append(frame);
      }),
    `${site.origin}/${query}`,
  );
  const frame = page.frames().find((f) => f.url().startsWith(site.origin));
  await frame.waitForSelector('body[data-ready=true]', { timeout: 30000 });
  return { page, frame };
}

test('embed=1 in a 760×480 iframe: no top bar, the view takes nearly all of the frame', async () => {
  const { page, frame } = await embedIn(`?preset=ur5&embed=1&allow-origin=${site.parentOrigin}`);
  const box = await frame.evaluate(() => {
    const r = document.getElementById('viewport').getBoundingClientRect();
    return { width: r.width, height: r.height, topbar: getComputedStyle(document.querySelector('.topbar')).display };
  });
  assert.equal(box.topbar, 'none');
  assert.ok(box.width >= 0.98 * 760, `view ${box.width} px wide`);
  assert.ok(box.height >= 0.9 * 480, `view ${box.height} px tall`);
  await page.screenshot({ path: join(artifacts, 'embed-760x480.png') });
  // With a panel asked for, it sits beside the view, which keeps the frame's height.
  const { page: withPanel, frame: f2 } = await embedIn(`?preset=ur5&mode=ik&embed=1&panels=solver`);
  const sized = await f2.evaluate(() => {
    const v = document.getElementById('viewport').getBoundingClientRect();
    const s = document.querySelector('.sidebar').getBoundingClientRect();
    return {
      view: v.width,
      height: v.height,
      sidebar: s.width,
      tabs: document.querySelectorAll('[role=tab]:not([hidden])').length,
    };
  });
  assert.equal(sized.tabs, 1);
  assert.ok(sized.view >= 400 && sized.sidebar >= 250 && sized.height >= 0.8 * 480, JSON.stringify(sized));
  await withPanel.screenshot({ path: join(artifacts, 'embed-760x480-solver-panel.png') });
  assert.deepEqual([...page.consoleErrors, ...withPanel.consoleErrors], []);
  await page.close();
  await withPanel.close();
});

test('a Share link keeps the scene, pose, mode, solver, target and the view parameters', async () => {
  const query = `?preset=ur5&mode=ik&solver=dls&target=0.3,0.2,0.4&embed=1&panels=solver`;
  const page = await site.open(`${site.origin}/${query}`);
  await page.evaluate(() => window.ikplay.step());
  await page.waitForFunction(() => location.hash.startsWith('#scene='));
  await page.evaluate(() => window.ikplay.setMode('fk'));
  const before = await page.evaluate(() => ({ scene: window.ikplay.scene(), state: window.ikplay.state() }));
  // The address bar is written a quarter second after the last change: the link once it stops changing.
  const link = await page.evaluate(async () => {
    for (let last = location.href; ;) {
      await new Promise((r) => setTimeout(r, 400));
      if (location.href === last) return last;
      last = location.href;
    }
  });
  const url = new URL(link);
  assert.equal(url.searchParams.get('embed'), '1');
  assert.equal(url.searchParams.get('panels'), 'solver');
  assert.equal(url.searchParams.get('preset'), null, 'the hash carries the scene, the query no longer does');
  const copy = await site.open(link);
  const after = await copy.evaluate(() => ({ scene: window.ikplay.scene(), state: window.ikplay.state() }));
  assert.deepEqual(after.scene, before.scene);
  assert.equal(after.state.mode, 'fk');
  assert.deepEqual(after.state.pose, before.state.pose);
  assert.equal(after.scene.solver.method, 'dls');
  assert.deepEqual(after.scene.targets[0].position, [0.3, 0.2, 0.4]);
  assert.ok(await copy.evaluate(() => document.body.classList.contains('embed')));
  assert.deepEqual(await visibleTabs(copy), ['solver']);
  assert.deepEqual([...page.consoleErrors, ...copy.consoleErrors], []);
  await page.close();
  await copy.close();
});

/** Calls window.ikplay[method](...args) in the frame over postMessage; resolves to the answer message. */
const call = (page, method, args = []) =>
  page.evaluate(
    ({ method, args }) =>
      new Promise((resolve) => {
        const id = Math.random().toString(36).slice(2);
        const onAnswer = (e) => {
          if (e.data?.id !== id) return;
          removeEventListener('message', onAnswer);
          resolve({ ...e.data, origin: e.origin });
        };
        addEventListener('message', onAnswer);
        document.querySelector('iframe').contentWindow.postMessage({ type: 'ikplay-call', id, method, args }, '*');
      }),
    { method, args },
  );

test('postMessage from an allowed origin drives the iframe: results, and errors as error answers', async () => {
  const { page } = await embedIn(`?preset=two-link&embed=1&allow-origin=${site.parentOrigin}`);
  const ready = await page.evaluate(() => window.readyMessage);
  assert.ok(ready.methods.includes('step') && ready.methods.includes('loadScene'));
  const state = await call(page, 'state');
  assert.equal(state.type, 'ikplay-result');
  assert.equal(state.origin, site.origin);
  assert.equal(state.result.mode, 'fk');
  const loaded = await call(page, 'loadPreset', ['three-link']);
  assert.equal(loaded.type, 'ikplay-result');
  assert.equal(loaded.result.links.length, 3);
  const step = await call(page, 'step');
  assert.equal(step.type, 'ikplay-result');
  assert.equal(step.result.iteration, 1);
  assert.ok(Number.isFinite(step.result.error));
  assert.equal((await call(page, 'state')).result.mode, 'ik');
  const badMode = await call(page, 'setMode', ['bogus']);
  assert.equal(badMode.type, 'ikplay-error');
  assert.equal(badMode.error.path, 'mode');
  const badScene = await call(page, 'loadScene', [{ format: 'ikplay-scene', version: 1, links: 'x' }]);
  assert.equal(badScene.type, 'ikplay-error');
  assert.match(badScene.error.path, /^links/);
  const unknown = await call(page, 'eval', ['1']);
  assert.equal(unknown.type, 'ikplay-error');
  assert.match(unknown.error.message, /^method: unknown "eval"/);
  // Still usable after the errors.
  const again = await call(page, 'step');
  assert.equal(again.type, 'ikplay-result');
  assert.ok(again.result.iteration >= 1 && Number.isFinite(again.result.error));
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('postMessage from an origin that allow-origin does not list is refused, with nothing of the state', async () => {
  const { page, frame } = await embedIn(`?preset=two-link&embed=1&allow-origin=https://lessons.example.org`);
  const refused = await call(page, 'state');
  assert.equal(refused.type, 'ikplay-error');
  assert.equal(refused.error.path, 'allow-origin');
  assert.equal(refused.result, undefined);
  const step = await call(page, 'step');
  assert.equal(step.type, 'ikplay-error');
  assert.equal((await frame.evaluate(() => window.ikplay.state())).iteration, 0, 'the refused step did not run');
  await page.close();
});
