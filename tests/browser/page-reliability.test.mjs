// The page against bad links (issue 12.12): each bad URL parameter or Share-link field is named in the view's notice
// and the page keeps working (the solver steps, the view draws, a preset loads); a chain above the core's link limit
// is refused at once; the traversal of a 10,000-link chain stays O(links) in memory; and every page is served with its
// security headers and runs under its Content-Security-Policy (the playground, the lessons, the <ik-figure> module on a
// plain page).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readdir, mkdtemp, copyFile, writeFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import LZString from 'lz-string';
import { drawnFraction } from './harness.mjs';
import { useServedPages } from './served-pages.mjs';
import { createStaticServer } from '../../scripts/serve.mjs';

let site;
useServedPages((s) => (site = s));

const share = (state) => `#scene=${LZString.compressToEncodedURIComponent(JSON.stringify(state))}`;
const link = (name, parent, x) => ({
  name,
  parent,
  origin: { xyz: [x, 0, 0], rpy: [0, 0, 0] },
  joint: { type: 'revolute', axis: [0, 0, 1] },
});
const TWO_LINK = {
  format: 'ikplay-scene',
  version: 1,
  name: 'shared arm',
  links: [link('a', null, 0), link('b', 'a', 1)],
  effectors: [{ name: 'tip', link: 'b', offset: [1, 0, 0] }],
};
const chain = (n) => ({
  format: 'ikplay-scene',
  version: 1,
  name: `${n}-link chain`,
  links: Array.from({ length: n }, (_, i) => link(`l${i}`, i ? `l${i - 1}` : null, i ? 0.01 : 0)),
  effectors: [{ name: 'tip', link: `l${n - 1}` }],
});

/** Per case: the URL after the page's address, and the field paths the notice must name. */
const CASES = {
  'pose of the wrong length': [share({ scene: TWO_LINK, pose: [1], mode: 'fk' }), ['#scene.pose']],
  'pose with strings': [share({ scene: TWO_LINK, pose: ['a', 'b'], mode: 'fk' }), ['#scene.pose[0]']],
  'pose of 1e300': [share({ scene: TWO_LINK, pose: [1e300, 0], mode: 'ik' }), ['#scene.pose[0]']],
  'mode bogus': [share({ scene: TWO_LINK, pose: [0.1, 0.2], mode: 'bogus' }), ['#scene.mode']],
  'an undecodable hash': ['#scene=%%%not-a-link', ['#scene']],
  'a 20,000-link chain': [share({ scene: chain(20000) }), ['links']],
  'bad query parameters': [
    '?preset=nope&mode=bogus&solver=newton&target=1,2&panels=menu&embed=yes&allow-origin=https://a.example/x&x=1',
    ['x', 'preset', 'mode', 'solver', 'target', 'panels', 'embed', 'allow-origin'],
  ],
};

for (const [name, [url, paths]] of Object.entries(CASES)) {
  test(`a link with ${name}: the notice names ${paths.join(', ')} and the page keeps working`, async () => {
    const page = await site.open(`${site.origin}/${url}`);
    const named = await page.$$eval('.url-notice li', (items) => items.map((li) => li.dataset.path));
    assert.deepEqual(named, paths, await page.locator('.url-notice').innerText());
    const state = await page.evaluate(() => window.ikplay.state());
    assert.ok(['fk', 'ik', 'interp'].includes(state.mode));
    assert.ok(state.pose.every(Number.isFinite));
    assert.ok((await drawnFraction(page)) > 0.005, 'the view draws');
    // The page works on: a step, a mode switch from the top bar, a preset.
    const step = await page.evaluate(() => window.ikplay.step());
    assert.ok(Number.isFinite(step.error));
    await page.click('#modes button[data-mode=fk]');
    assert.equal(await page.evaluate(() => document.querySelector('#panel-pose').hidden), false);
    await page.selectOption('#preset', 'ur5');
    assert.equal((await page.evaluate(() => window.ikplay.scene())).dh.joints.length, 6);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  });
}

test('the traversal of a 10,000-link chain: every event, its stack, in bounded memory', () => {
  // In Node with a small heap: a copy of the stack per event (10⁸ entries) runs out of memory there.
  const script = `
    import { loadIkplay } from ${JSON.stringify(fileURLToPath(new URL('../../wasm_bindings/node.mjs', import.meta.url)))};
    import { traversal } from ${JSON.stringify(fileURLToPath(new URL('../../web/src/kinematics.js', import.meta.url)))};
    const n = 10000;
    const link = (name, parent) => ({ name, parent, origin: { xyz: [0.01, 0, 0], rpy: [0, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } });
    const ik = await loadIkplay();
    const scene = ik.loadScene({ format: 'ikplay-scene', version: 1, links: Array.from({ length: n }, (_, i) => link('l' + i, i ? 'l' + (i - 1) : null)) });
    const events = traversal(scene);
    const check = (k, depth, top) => {
      const s = events[k].stack;
      if (s.length !== depth || (depth && s[depth - 1] !== top) || (depth && s[0] !== 0)) throw new Error('event ' + k);
    };
    for (let k = 1; k <= n; k++) check(k, k, k - 1); // down the chain: push l0 .. l(n-1)
    for (let k = n + 1; k <= 2 * n; k++) check(k, 2 * n - k, 2 * n - k - 1); // back up: pop l(n-1) .. l0
    console.log(events.length, events[n].op, events[n + 1].op);
  `;
  const out = execFileSync(process.execPath, ['--max-old-space-size=192', '--input-type=module', '-e', script], {
    encoding: 'utf8',
  });
  assert.equal(out.trim(), '20002 push pop');
});

test('the traversal steps through a tree with the stack the depth-first walk has', async () => {
  const page = await site.open(`${site.origin}/?preset=double-y`);
  await page.click('[role=tab][data-tab=pose]');
  await page.click('[data-action=traverse]');
  const scene = await page.evaluate(() => window.ikplay.scene());
  const parent = new Map(scene.links.map((l) => [l.name, l.parent]));
  // Walk the steps; every push adds its node on top of the previous stack, every pop removes it.
  let stack = [];
  for (;;) {
    const step = await page.evaluate(() => ({
      op: document.querySelector('.walk-caption').dataset.op,
      depth: Number(document.querySelector('.fk-stack').dataset.depth),
      top: document.querySelector('.fk-stack li.top')?.textContent.trim().split(' ').pop(),
      done: document.querySelector('[data-action=walk-step]').disabled,
    }));
    if (step.op === 'push') stack.push(step.top);
    if (step.op === 'pop') stack.pop();
    assert.equal(step.depth, stack.length, JSON.stringify(step));
    if (stack.length) assert.equal(parent.get(stack.at(-1)), stack.at(-2) ?? null);
    if (step.done) break;
    await page.click('[data-action=walk-step]');
  }
  assert.deepEqual(stack, []);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});

test('npm start sends the security headers with every response', async () => {
  const page = await site.open(`${site.origin}/`);
  const assets = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
  const wasm = assets.find((u) => u.endsWith('.wasm'));
  const script = assets.find((u) => u.endsWith('.js'));
  assert.ok(wasm && script);
  for (const url of [`${site.origin}/`, `${site.origin}/lessons/`, script, wasm, `${site.origin}/missing`]) {
    const response = await fetch(url);
    const csp = response.headers.get('content-security-policy');
    assert.ok(csp, `${url}: a Content-Security-Policy`);
    const directives = Object.fromEntries(csp.split(/;\s*/).map((d) => [d.split(' ')[0], d.split(' ').slice(1)]));
    assert.deepEqual(directives['script-src'], ["'self'", "'wasm-unsafe-eval'"], 'no inline or eval');
    assert.deepEqual(directives['object-src'], ["'none'"]);
    assert.ok(directives['frame-ancestors'], 'frame-ancestors for the embed mode');
    assert.equal(response.headers.get('x-content-type-options'), 'nosniff');
  }
  assert.equal((await fetch(wasm)).headers.get('content-type'), 'application/wasm');
  await page.close();
});

/** Opens `url` collecting Content-Security-Policy violations (from the page's start) into page.violations. */
async function openWatched(url) {
  const page = await site.context.newPage();
  page.consoleErrors = [];
  page.on('console', (m) => m.type() === 'error' && page.consoleErrors.push(m.text()));
  page.on('pageerror', (e) => page.consoleErrors.push(String(e)));
  await page.addInitScript(() => {
    window.violations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      window.violations.push(`${e.violatedDirective} ${e.blockedURI}`),
    );
  });
  await page.goto(url);
  // The playground marks itself ready; a lesson's figures each have a `ready` promise.
  await page.waitForFunction(
    () =>
      document.body?.dataset.ready === 'true' ||
      (customElements.get('ik-figure') && document.querySelectorAll('ik-figure').length > 0) ||
      !document.querySelector('ik-figure, #viewport'),
    null,
    { timeout: 30000 },
  );
  await page.evaluate(() => Promise.all([...document.querySelectorAll('ik-figure')].map((f) => f.ready)));
  return page;
}

test('the playground and every lesson run under the Content-Security-Policy', async () => {
  const dist = fileURLToPath(new URL('../../web/dist/', import.meta.url));
  const lessons = (await readdir(join(dist, 'lessons')).catch(() => [])).filter((f) => f.endsWith('.html'));
  for (const path of ['', ...lessons.map((f) => `lessons/${f}`)]) {
    const page = await openWatched(`${site.origin}/${path}`);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.deepEqual(await page.evaluate(() => window.violations), [], `/${path}`);
    assert.deepEqual(page.consoleErrors, [], `/${path}`);
    await page.close();
  }
});

test('<ik-figure> on a plain page (its module and .wasm only) runs under the Content-Security-Policy', async () => {
  const built = fileURLToPath(new URL('../../wasm_bindings/dist/', import.meta.url));
  const dir = await mkdtemp(join(tmpdir(), 'ikplay-csp-'));
  for (const file of ['ikplay-element.js', 'ikplay_core.wasm']) await copyFile(join(built, file), join(dir, file));
  await writeFile(
    join(dir, 'index.html'),
    '<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><title>figure</title><script type="module" src="./ikplay-element.js"></script>' +
      '<ik-figure id="f" preset="two-link" mode="ik" controls="step status"></ik-figure>',
  );
  const server = createStaticServer(dir);
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  try {
    const page = await openWatched(`http://127.0.0.1:${server.address().port}/`);
    const report = await page.evaluate(() => document.getElementById('f').step());
    assert.ok(Number.isFinite(report.error));
    assert.deepEqual(await page.evaluate(() => window.violations), []);
    assert.deepEqual(page.consoleErrors, []);
    await page.close();
  } finally {
    server.close();
    await rm(dir, { recursive: true, force: true });
  }
});
