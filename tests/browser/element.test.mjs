// <ik-figure> as a lesson author uses it: plain HTML pages with no bundler and no import map, served with only the
// files `npm pack` ships (packed and unpacked here) and the pages themselves. A figure draws and answers step(); a
// page of 20 figures keeps every figure drawable and fetches the .wasm once; the keyboard works it; its events; bad
// attributes. Screenshots (light and dark, 1280 and 390 wide) go to tests/artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtemp, writeFile, rm, readdir, copyFile, readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startBrowser, artifacts } from './harness.mjs';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const ELEMENT = 'node_modules/ikplay/wasm_bindings/dist/ikplay-element.js';

const READY = `<script type="module">
  await customElements.whenDefined('ik-figure');
  await Promise.all([...document.querySelectorAll('ik-figure')].map((f) => f.ready));
  document.body.dataset.ready = 'true';
</script>`;

/** A page: the one script tag, the body, and a flag once every figure is ready (for the harness' open()). */
const page = (body, { title = 'figure', style = '' } = {}) => `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>${title}</title><link rel="icon" href="data:,">
<script>
  // The figures' events, from the first one on (they bubble out of the shadow DOM).
  window.ikEvents = [];
  for (const type of ['ik-step', 'ik-stop', 'ik-pose', 'ik-error'])
    document.addEventListener(type, (e) => window.ikEvents.push({ type, id: e.target.id, detail: e.detail }));
</script>
<script type="module" src="${ELEMENT}"></script>
<style>body { font: 16px/1.5 Georgia, serif; max-width: 46rem; margin: 2rem auto; padding: 0 12px; } ${style}</style>
</head><body>
${body}
${READY}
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
  'url.html': page(
    `<ik-figure id="f" scene="scenes/arm.json" mode="ik" solver="pinv"></ik-figure>
<ik-figure id="urdf" scene="scenes/ur5.urdf" mode="ik" solver="lm"></ik-figure>`,
  ),
  'bad.html': page(
    `<p id="before">The page around the figure.</p>
<ik-figure id="bad" preset="two-link" target="1,two,0"></ik-figure>
<ik-figure id="good" preset="two-link"></ik-figure>
<button id="after">still works</button>`,
  ),
  'views.html': page(
    `<ik-figure id="top" preset="ur5" view="top" mode="fk"></ik-figure>
<ik-figure id="front" preset="ur5" view="front" mode="fk"></ik-figure>
<ik-figure id="interp" preset="ur5" mode="interp" autoplay controls="play scrubber sliders status formula"></ik-figure>`,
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
  await copyFile(join(repo, 'tests/data/urdf/ur5.urdf'), join(dir, 'scenes/ur5.urdf'));
  for (const [name, html] of Object.entries(PAGES)) await writeFile(join(dir, name), html);
  // The README's lesson page as it is printed there, with a flag for the harness once its figures are ready.
  const readme = await readFile(join(repo, 'README.md'), 'utf8');
  const lesson = /```html\n(<!doctype html>[^]*?)```/.exec(readme)[1];
  await writeFile(join(dir, 'readme.html'), lesson.replace('</html>', `${READY}</html>`));
  await writeFile(join(dir, 'favicon.ico'), ''); // what a browser asks a page without an icon link for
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
  // Down to 320 px wide nothing sticks out sideways.
  await p.setViewportSize({ width: 320, height: 700 });
  await waitDrawn(p);
  assert.ok((await p.evaluate(() => document.documentElement.scrollWidth)) <= 320);
  await p.close();
});

const events = (p, type) => p.evaluate((t) => window.ikEvents.filter((e) => e.type === t), type);
const figureCall = (p, id, method, ...args) =>
  p.evaluate(([i, m, a]) => document.getElementById(i)[m](...a), [id, method, args]);

test('20 figures on a page: one .wasm request, off-screen figures neither draw nor iterate, every one draws in view', async () => {
  const wasm = [];
  const p = await browser.context.newPage();
  p.on('request', (r) => r.url().endsWith('.wasm') && wasm.push(r.url()));
  const errors = [];
  p.on('pageerror', (e) => errors.push(String(e)));
  p.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  // Counts the WebGL contexts the page makes.
  await p.addInitScript(() => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    window.webglContexts = 0;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      if (/^(webgl|webgl2|experimental-webgl)$/.test(type)) window.webglContexts++;
      return getContext.call(this, type, ...rest);
    };
  });
  await p.setViewportSize({ width: 1280, height: 800 });
  await p.goto(`${browser.url}twenty.html`);
  await p.waitForSelector('body[data-ready=true]', { timeout: 30000 });
  const ids = await p.evaluate(() => [...document.querySelectorAll('ik-figure')].map((f, i) => (f.id = `f${i + 1}`)));
  assert.equal(ids.length, 20);
  assert.deepEqual(wasm.length, 1, `one .wasm request (${wasm})`);
  // Figure 20 is far below: it has not drawn, and playing it does nothing while figure 1, in view, iterates.
  await waitDrawn(p, '#f1');
  assert.equal(await drawn(p, '#f20'), 0);
  await figureCall(p, 'f1', 'play');
  await figureCall(p, 'f20', 'play');
  await p.waitForFunction(
    () =>
      document.getElementById('f1').state().iteration >= 3 ||
      document.getElementById('f1').state().status !== 'running',
  );
  assert.equal((await figureCall(p, 'f20', 'state')).iteration, 0, 'an off-screen figure does not iterate');
  await figureCall(p, 'f1', 'pause');
  await figureCall(p, 'f20', 'pause');
  // Every figure answers step() and draws once scrolled into view; none has lost its picture at the end.
  for (const id of ids) {
    assert.equal((await figureCall(p, id, 'step')).iteration >= 1, true, `${id} steps`);
    await p.evaluate((i) => document.getElementById(i).scrollIntoView({ block: 'center' }), id);
    await waitDrawn(p, `#${id}`);
  }
  for (const id of ids) assert.ok((await drawn(p, `#${id}`)) > 0.01, `${id} still shows its picture`);
  await p.evaluate(() => document.getElementById('f1').scrollIntoView());
  await p.waitForFunction(() => document.getElementById('f1').state().iteration >= 1);
  assert.deepEqual(errors, []);
  assert.equal(wasm.length, 1);
  assert.equal(await p.evaluate(() => window.webglContexts), 1, 'one WebGL context for the 20 figures');
  await p.close();
});

test('keyboard: Tab reaches Step, Enter and Space press it, arrow keys move the focused target', async () => {
  const p = await browser.open('one.html');
  await waitDrawn(p);
  const focused = () =>
    p.evaluate(() => {
      const a = document.querySelector('#f').shadowRoot.activeElement;
      return a ? (a.dataset.action ?? a.tagName.toLowerCase()) : null;
    });
  await p.keyboard.press('Tab');
  assert.equal(await focused(), 'canvas', 'the view is the first stop (its target moves with the arrow keys)');
  const label = await p.evaluate(() =>
    document.querySelector('#f').shadowRoot.activeElement.getAttribute('aria-label'),
  );
  assert.match(label, /arrow keys move the target/);
  const at = async () => (await figureCall(p, 'f', 'scene')).targets[0].position;
  const start = await at();
  await p.keyboard.press('ArrowRight');
  const right = await at();
  await p.keyboard.press('ArrowUp');
  const up = await at();
  // The two-link arm is seen from above: right is +x, up is +y, the same step each.
  const dx = right[0] - start[0];
  assert.ok(dx > 0.01, `x ${start[0]} → ${right[0]}`);
  assert.ok(Math.abs(right[1] - start[1]) < 1e-6 && Math.abs(up[0] - right[0]) < 1e-6, `${start} → ${right} → ${up}`);
  assert.ok(Math.abs(up[1] - right[1] - dx) < 1e-6, `y ${right[1]} → ${up[1]}`);
  assert.equal((await figureCall(p, 'f', 'state')).iteration, 0, 'a moved target is a new problem, not an iteration');
  await p.keyboard.press('Tab');
  assert.equal(await focused(), 'step');
  await p.keyboard.press('Enter');
  await p.waitForFunction(() => document.querySelector('#f').state().iteration === 1);
  await p.keyboard.press('Space');
  await p.waitForFunction(() => document.querySelector('#f').state().iteration === 2);
  assert.deepEqual(p.consoleErrors, []);
  await p.close();
});

test('events: ik-step per step, ik-stop once with the status, ik-pose when a slider moves the pose', async () => {
  const p = await browser.open('one.html');
  await figureCall(p, 'f', 'step');
  const solved = await figureCall(p, 'f', 'solve');
  const steps = await events(p, 'ik-step');
  assert.ok(steps.length >= 2);
  assert.equal(steps[0].detail.iteration, 1);
  assert.ok(Array.isArray(steps[0].detail.pose), 'plain arrays in the report');
  const stops = await events(p, 'ik-stop');
  assert.equal(stops.length, 1);
  assert.equal(stops[0].detail.status, 'converged');
  assert.equal(stops[0].detail.iteration, solved.iterations);
  await p.close();

  const q = await browser.open('inline.html');
  assert.equal((await figureCall(q, 'f', 'scene')).name, 'inline two-link arm');
  assert.equal((await figureCall(q, 'f', 'state')).mode, 'fk');
  await q.locator('#f input[data-joint="0"]').fill('0.5');
  const poses = await events(q, 'ik-pose');
  assert.equal(poses.length, 1);
  const [t1, t2] = poses[0].detail.pose;
  assert.ok(
    Math.abs(t1 - 0.5) < 0.01 && t2 === 0,
    `pose ${poses[0].detail.pose} (the slider's step is 1/1000 of its range)`,
  );
  // The core's FK of that pose: the hand of the 1 + 0.8 arm turned by θ1, as the status line says.
  const hand = (await figureCall(q, 'f', 'frames')).effectors[0].position;
  assert.ok(Math.hypot(hand[0] - 1.8 * Math.cos(t1), hand[1] - 1.8 * Math.sin(t1)) < 1e-9, `${hand}`);
  const f3 = (v) => String(Number(v.toFixed(3)));
  // The status line follows the pose on the figure's next redraw, which may come after the ik-pose event.
  const words = `hand at (${f3(hand[0])}, ${f3(hand[1])}, 0)`;
  let status = '';
  for (let tries = 0; tries < 100 && !status.includes(words); tries++) {
    if (tries > 0) await q.waitForTimeout(50);
    status = await q.locator('#f [part=status]').innerText();
  }
  assert.ok(status.includes(words), `status "${status}" says ${words}`);
  // The inline scene is live: a new script text reloads the figure.
  await q.evaluate((doc) => {
    document.querySelector('#f script').textContent = JSON.stringify({ ...doc, name: 'edited inline arm' });
  }, TWO_LINK_SCENE);
  await q.waitForFunction(() => document.querySelector('#f').scene().name === 'edited inline arm');
  assert.deepEqual(q.consoleErrors, []);
  await q.close();

  // Scenes from URLs: a scene JSON file, and a URDF file read by the package's sceneFromURDF.
  const r = await browser.open('url.html');
  assert.equal((await figureCall(r, 'f', 'scene')).name, 'arm from a URL');
  assert.equal((await figureCall(r, 'f', 'state')).solver, 'pinv');
  assert.equal((await figureCall(r, 'f', 'step')).iteration, 1);
  const ur5 = await figureCall(r, 'urdf', 'scene');
  assert.equal(ur5.name, 'ur5');
  assert.equal((await figureCall(r, 'urdf', 'state')).pose.length, 6);
  assert.equal((await figureCall(r, 'urdf', 'step')).iteration, 1);
  await r.evaluate(() => document.getElementById('urdf').scrollIntoView());
  await r.screenshot({ path: join(artifacts, 'element-urdf.png') });
  await waitDrawn(r, '#urdf');
  assert.deepEqual(r.consoleErrors, []);
  await r.close();
});

test('bad attributes: the error inside the figure, field path first, ik-error, and the page keeps working', async () => {
  const p = await browser.open('bad.html');
  const errorText = (id) => p.locator(`#${id} [part=error]`).innerText();
  const [first] = await events(p, 'ik-error');
  assert.equal(first.id, 'bad');
  assert.equal(first.detail.path, 'target');
  assert.match(await errorText('bad'), /^target must be three numbers "x,y,z" \(got "1,two,0"\)/);
  // The bad figure still shows its preset and steps; the good one and the page are untouched.
  await waitDrawn(p, '#bad');
  assert.equal((await figureCall(p, 'bad', 'step')).iteration, 1);
  assert.equal((await figureCall(p, 'good', 'step')).iteration, 1);
  assert.equal(await p.locator('#good [part=error]').isHidden(), true);
  await p.click('#after');
  // Fixing the attribute clears the error and applies it.
  await p.evaluate(() => document.getElementById('bad').setAttribute('target', '1,0.5,0'));
  await p.waitForFunction(() => document.getElementById('bad').shadowRoot.querySelector('[part=error]').hidden);
  assert.deepEqual((await figureCall(p, 'bad', 'scene')).targets[0].position, [1, 0.5, 0]);
  // Each kind of bad value names its field; the core's own paths for what the core checks.
  const cases = [
    ['mode', 'xyz', 'mode', /"xyz" is not one of fk, ik, interp/],
    ['controls', 'step dance', 'controls', /"dance" is not one of step, play/],
    ['solver', 'newton', 'solver', /unknown method "newton"/],
    ['solver-params', '{"damping": -1}', 'solver.damping', /./],
    ['solver-params', '{damping', 'solver-params', /not valid JSON/],
    ['preset', 'robot9', 'preset', /unknown "robot9"/],
    ['view', 'below', 'view', /"below" is not one of iso, top, front, side/],
    ['theme', 'pink', 'theme', /"pink" is not one of light, dark/],
    ['rate', '-3', 'rate', /positive number/],
    ['height', 'tall', 'height', /length/],
  ];
  for (const [attribute, value, path, message] of cases) {
    const count = (await events(p, 'ik-error')).length;
    await p.evaluate(([a, v]) => document.getElementById('good').setAttribute(a, v), [attribute, value]);
    await p.waitForFunction((n) => window.ikEvents.filter((e) => e.type === 'ik-error').length > n, count);
    const error = (await events(p, 'ik-error')).at(-1);
    assert.equal(error.id, 'good');
    assert.equal(error.detail.path, path, `${attribute}="${value}"`);
    assert.match(error.detail.message, message);
    assert.ok((await errorText('good')).startsWith(path), 'field path first');
    await p.evaluate((a) => document.getElementById('good').removeAttribute(a), attribute);
    assert.equal((await figureCall(p, 'good', 'step')).iteration >= 1, true, `still steps after ${attribute}`);
  }
  // A scene the core refuses, through loadScene: rejected with the core's field path, shown and fired.
  const message = await p.evaluate(async () => {
    const doc = document.getElementById('good').scene();
    doc.links[0].joint.axis = [0, 0, 0];
    return document
      .getElementById('good')
      .loadScene(doc)
      .then(
        () => 'loaded',
        (e) => e.message,
      );
  });
  assert.match(message, /^links\[0\]\.joint\.axis: /);
  assert.equal((await events(p, 'ik-error')).at(-1).detail.path, 'links[0].joint.axis');
  await p.screenshot({ path: join(artifacts, 'element-bad-attribute.png'), fullPage: true });
  assert.deepEqual(p.consoleErrors, []);
  await p.close();
});

test('dark theme screenshots at 1280 and 390, and a still image for print', async () => {
  const p = await browser.open('dark.html');
  await waitDrawn(p);
  await figureCall(p, 'f', 'solve');
  await p.waitForFunction(() => document.querySelector('#f').shadowRoot.querySelector('.jacobian table'));
  await p.screenshot({ path: join(artifacts, 'element-dark-1280.png'), fullPage: true });
  await p.setViewportSize({ width: 390, height: 844 });
  await waitDrawn(p);
  await p.screenshot({ path: join(artifacts, 'element-dark-390.png'), fullPage: true });
  await p.emulateMedia({ media: 'print' });
  await p.waitForFunction(() =>
    document.querySelector('#f').shadowRoot.querySelector('img.print').src.startsWith('data:image/png'),
  );
  const shown = await p.evaluate(() => {
    const root = document.querySelector('#f').shadowRoot;
    return [
      getComputedStyle(root.querySelector('canvas')).display,
      getComputedStyle(root.querySelector('img.print')).display,
    ];
  });
  assert.deepEqual(shown, ['none', 'block']);
  await p.screenshot({ path: join(artifacts, 'element-print.png'), fullPage: true });
  assert.deepEqual(p.consoleErrors, []);
  await p.close();
});

test('views: top and front are orthographic along z and y; interp with autoplay moves through the poses', async () => {
  const p = await browser.open('views.html');
  const screen = (id, point) => figureCall(p, id, 'screenOf', point);
  const apart = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);
  // Seen from above, a point and the point above it coincide; from the front, a point and the one behind it.
  assert.ok(apart(await screen('top', [0.3, 0.2, 0]), await screen('top', [0.3, 0.2, 1])) < 0.5);
  assert.ok(apart(await screen('top', [0.3, 0.2, 0]), await screen('top', [0.3, 0.5, 0])) > 5);
  assert.ok(apart(await screen('front', [0.3, 0, 0.2]), await screen('front', [0.3, 1, 0.2])) < 0.5);
  assert.ok(apart(await screen('front', [0.3, 0, 0.2]), await screen('front', [0.3, 0, 0.5])) > 5);
  // Changing the attribute changes the view.
  await p.evaluate(() => document.getElementById('front').setAttribute('view', 'side'));
  await p.waitForFunction(() => {
    const f = document.getElementById('front');
    const [a, b] = [f.screenOf([1, 0.3, 0.2]), f.screenOf([0, 0.3, 0.2])];
    return Math.hypot(a.x - b.x, a.y - b.y) < 0.5;
  });
  // Interpolation plays from its start pose with autoplay, and its formula is shown.
  await p.evaluate(() => document.getElementById('interp').scrollIntoView());
  const start = (await figureCall(p, 'interp', 'state')).pose;
  await p.waitForFunction(
    (s) =>
      document
        .getElementById('interp')
        .state()
        .pose.some((v, i) => Math.abs(v - s[i]) > 1e-3),
    start,
  );
  assert.equal((await figureCall(p, 'interp', 'state')).mode, 'interp');
  assert.match(await p.locator('#interp [part=formula]').getAttribute('data-tex'), /^\\theta\(t\) = \(1-t\)/);
  assert.ok(await p.locator('#interp [part=formula] math').count(), 'typeset as MathML');
  assert.deepEqual(p.consoleErrors, []);
  await p.close();
});

test("the README's ten-line lesson page works as printed", async () => {
  const p = await browser.open('readme.html', { width: 390, height: 844 });
  const ids = await p.evaluate(() => [...document.querySelectorAll('ik-figure')].map((f, i) => (f.id = `r${i}`)));
  assert.equal(ids.length, 2);
  for (const id of ids) {
    await p.evaluate((i) => document.getElementById(i).scrollIntoView(), id);
    await waitDrawn(p, `#${id}`);
    assert.equal((await figureCall(p, id, 'step')).iteration, 1);
  }
  assert.deepEqual(p.consoleErrors, []);
  await p.screenshot({ path: join(artifacts, 'element-readme-390.png'), fullPage: true });
  await p.close();
});
