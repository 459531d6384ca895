// <ik-figure> as a lesson author uses it: plain HTML pages with no bundler and no import map, served with only the
// files `npm pack` ships (packed and unpacked here) and the pages themselves. A figure draws and answers step(); a
// page of 20 figures keeps every figure drawable and fetches the .wasm once; the keyboard works it; its events; bad
// attributes. Screenshots (light and dark, 1280 and 390 wide) go to tests/artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtemp, writeFile, rm, readdir } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startBrowser, artifacts } from './harness.mjs';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const ELEMENT = 'node_modules/ikplay/wasm_bindings/dist/ikplay-element.js';

/** A page: the one script tag, the body, and a flag once every figure is ready (for the harness' open()). */
const page = (body, { title = 'figure', style = '' } = {}) => `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>${title}</title><link rel="icon" href="data:,">
<script type="module" src="${ELEMENT}"></script>
<style>body { font: 16px/1.5 Georgia, serif; max-width: 46rem; margin: 2rem auto; padding: 0 12px; } ${style}</style>
</head><body>
${body}
<script type="module">
  await customElements.whenDefined('ik-figure');
  await Promise.all([...document.querySelectorAll('ik-figure')].map((f) => f.ready));
  document.body.dataset.ready = 'true';
</script>
</body></html>`;

const TWO_LINK_SCENE = {
  format: 'ikplay-scene',
  version: 1,
  name: 'inline two-link arm',
  links: [
    {
      name: 'upper',
      parent: null,
      origin: { xyz: [0, 0, 0], rpy: [0, 0, 0] },
      joint: { type: 'revolute', axis: [0, 0, 1] },
    },
    {
      name: 'fore',
      parent: 'upper',
      origin: { xyz: [1, 0, 0], rpy: [0, 0, 0] },
      joint: { type: 'revolute', axis: [0, 0, 1] },
    },
  ],
  effectors: [{ name: 'hand', link: 'fore', offset: [0.8, 0, 0] }],
};

const PAGES = {
  'one.html': page(
    `<h1>The two-link arm</h1><p>Press Step to take one iteration of damped least squares.</p>
<ik-figure id="f" preset="two-link" mode="ik" solver="dls" target="1.2,0.6,0" controls="step play solve reset status plot formula"></ik-figure>`,
  ),
  'twenty.html': page(
    Array.from(
      { length: 20 },
      (_, i) =>
        `<h2>Figure ${i + 1}</h2><ik-figure preset="${['two-link', 'snake', 'ur5', 'double-y'][i % 4]}" height="220" controls="step status"></ik-figure>`,
    ).join('\n'),
  ),
  'inline.html': page(
    `<ik-figure id="f" mode="fk" controls="sliders status"><script type="application/json">${JSON.stringify(TWO_LINK_SCENE)}</script></ik-figure>`,
  ),
  'url.html': page(`<ik-figure id="f" scene="scenes/arm.json" mode="ik" solver="pinv"></ik-figure>`),
  'bad.html': page(
    `<p id="before">The page around the figure.</p>
<ik-figure id="bad" preset="two-link" target="1,two,0"></ik-figure>
<ik-figure id="good" preset="two-link"></ik-figure>
<button id="after">still works</button>`,
  ),
  'dark.html': page(
    `<h1>Dark</h1><ik-figure id="f" preset="ur5" theme="dark" mode="ik" controls="step play solve reset status plot jacobian"></ik-figure>`,
    { style: 'body { background: #0b0d10; color: #e4e8ee; }' },
  ),
};

let browser;
let dir;
before(async () => {
  dir = await mkdtemp(join(tmpdir(), 'ikplay-element-'));
  // The package exactly as it ships: npm pack, then the tarball unpacked where a page's node_modules would hold it.
  execFileSync('npm', ['pack', '--silent', '--pack-destination', dir], { cwd: repo, stdio: 'pipe' });
  const [tarball] = (await readdir(dir)).filter((f) => f.endsWith('.tgz'));
  execFileSync('mkdir', ['-p', join(dir, 'node_modules/ikplay')]);
  execFileSync('tar', ['xzf', join(dir, tarball), '-C', join(dir, 'node_modules/ikplay'), '--strip-components=1']);
  execFileSync('mkdir', ['-p', join(dir, 'scenes')]);
  await writeFile(join(dir, 'scenes/arm.json'), JSON.stringify({ ...TWO_LINK_SCENE, name: 'arm from a URL' }));
  for (const [name, html] of Object.entries(PAGES)) await writeFile(join(dir, name), html);
  browser = await startBrowser({ root: dir });
});
after(async () => {
  await browser?.close();
  if (dir) await rm(dir, { recursive: true, force: true });
});

/** Fraction of the figure's view pixels that differ from its background: something is drawn. */
function drawn(p, selector = '#f') {
  return p.evaluate((sel) => {
    const canvas = document.querySelector(sel).shadowRoot.querySelector('canvas');
    const g = canvas.getContext('2d');
    const { data } = g.getImageData(0, 0, canvas.width, canvas.height);
    const [r0, g0, b0] = data; // the corner is background
    let n = 0;
    for (let i = 0; i < data.length; i += 4)
      if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 30) n++;
    return n / (data.length / 4);
  }, selector);
}

/** Waits until the figure's view has been drawn (the page renders on animation frames). */
async function waitDrawn(p, selector = '#f', min = 0.01) {
  await p.waitForFunction(
    ([sel, m]) => {
      const canvas = document.querySelector(sel)?.shadowRoot?.querySelector('canvas');
      if (!canvas?.width) return false;
      const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
      let n = 0;
      for (let i = 0; i < data.length; i += 4)
        if (Math.abs(data[i] - data[0]) + Math.abs(data[i + 1] - data[1]) + Math.abs(data[i + 2] - data[2]) > 30) n++;
      return n / (data.length / 4) > m;
    },
    [selector, min],
    { timeout: 10000 },
  );
}

test('a plain page with one script tag shows a working figure from the packed files', async () => {
  const p = await browser.open('one.html');
  const wasm = [];
  p.on('request', (r) => r.url().endsWith('.wasm') && wasm.push(r.url()));
  await waitDrawn(p);
  assert.ok((await drawn(p)) > 0.01);
  const steps = [];
  await p.evaluate(() => {
    window.stepEvents = [];
    document.querySelector('#f').addEventListener('ik-step', (e) => window.stepEvents.push(e.detail));
  });
  const before = await p.evaluate(() => document.querySelector('#f').state());
  assert.equal(before.iteration, 0);
  assert.equal(before.playing, false, 'paused after load');
  const report = await p.evaluate(() => document.querySelector('#f').step());
  assert.equal(report.iteration, 1);
  assert.ok(report.error < before.error, `one step lowers the error (${before.error} → ${report.error})`);
  steps.push(...(await p.evaluate(() => window.stepEvents)));
  assert.equal(steps.length, 1);
  assert.equal(steps[0].iteration, 1);
  // The target attribute is the first effector's target; a solve reaches it.
  const scene = await p.evaluate(() => document.querySelector('#f').scene());
  assert.deepEqual(scene.targets[0].position, [1.2, 0.6, 0]);
  const solved = await p.evaluate(() => document.querySelector('#f').solve());
  assert.equal(solved.status, 'converged');
  const hand = await p.evaluate(() => document.querySelector('#f').frames().effectors[0].position);
  assert.ok(Math.hypot(hand[0] - 1.2, hand[1] - 0.6, hand[2]) < 1e-3, `effector at ${hand}`);
  assert.deepEqual(p.consoleErrors, []);
  await p.screenshot({ path: join(artifacts, 'element-light-1280.png'), fullPage: true });
  await p.setViewportSize({ width: 390, height: 844 });
  await waitDrawn(p);
  await p.screenshot({ path: join(artifacts, 'element-light-390.png'), fullPage: true });
  await p.close();
});
