// The package as users get it: `npm pack` once, the tarball installed into fresh projects, and every example of
// examples/ run from there: the Node ones with node (node-batch also as a webpack 5 bundle for Node), the browser
// ones built by Vite, by webpack 5 and by esbuild and opened in headless Chromium, the batch example type-checked with
// tsc --strict against the tarball's declarations, the bin run, and ikplay/element's declarations checked against the
// built element's surface in Chromium. The tarball's one dependency (@xmldom/xmldom) comes from the npm cache where
// the repository's `npm ci` left it (`--prefer-offline`: `npm ci` caches the package but not always its registry
// metadata, which an `--offline` install needs). Nothing else is installed into the projects: three is linked from
// the repository's node_modules and the repository's vite, webpack, esbuild and tsc run against the projects.
import assert from 'node:assert/strict';
import { execFile as execFileCallback, execFileSync, spawnSync } from 'node:child_process';
import {
  cpSync,
  copyFileSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  rmSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { artifacts, startBrowser } from '../browser/harness.mjs';

const execFile = promisify(execFileCallback);
const repo = fileURLToPath(new URL('../..', import.meta.url));
const examples = join(repo, 'examples');
const bin = (tool, path) => join(repo, 'node_modules', tool, path);
const quiet = ['--silent', '--no-audit', '--no-fund'];

let work;
let tarball;
let node; // the Node project: node-batch and urdf-robot
let web; // the browser project: three-arm, skinned-mesh, web-worker
let browser;

/** A fresh project with the tarball installed and the named examples copied in. */
function project(name, exampleNames) {
  const dir = join(work, name);
  mkdirSync(dir);
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: `user-${name}`, private: true, type: 'module' }));
  execFileSync('npm', ['install', tarball, '--prefer-offline', ...quiet], { cwd: dir });
  for (const example of exampleNames) cpSync(join(examples, example), join(dir, example), { recursive: true });
  return dir;
}

/**
 * webpack 5 with nothing but an entry and an output folder (`webpack/` in the example), as a user's first config: the
 * package must need no loader, rule or copy step. A web build gets the example's index.html beside its bundle.
 * Anything webpack warns about fails the build.
 */
async function webpack(dir, example, { target = 'web', entry = './main.js', filename = 'main.js' } = {}) {
  const cwd = join(dir, example);
  const config = {
    mode: 'production',
    target,
    entry,
    // A .cjs bundle for Node: the projects are `"type": "module"`, and webpack's Node output is CommonJS.
    output: { path: join(cwd, 'webpack'), filename, chunkFilename: filename.replace(/^[^.]+/, '[id]') },
    performance: { hints: false }, // three.js alone is past webpack's size hint
    stats: 'errors-warnings',
  };
  writeFileSync(join(cwd, 'webpack.config.cjs'), `module.exports = ${JSON.stringify(config, null, 2)};\n`);
  const { stdout, stderr } = await execFile(
    process.execPath,
    [bin('webpack-cli', 'bin/cli.js'), '--config', 'webpack.config.cjs'],
    { cwd },
  );
  assert.doesNotMatch(stdout + stderr, /WARNING|ERROR/, `webpack ${example}: ${stdout}${stderr}`);
  if (target === 'web') copyFileSync(join(cwd, 'index.html'), join(cwd, 'webpack', 'index.html'));
}

before(async () => {
  work = mkdtempSync(join(tmpdir(), 'ikplay-packed-'));
  const file = execFileSync('npm', ['pack', '--pack-destination', work, ...quiet], { cwd: repo, encoding: 'utf8' });
  tarball = join(work, file.trim());
  node = project('node', ['node-batch', 'urdf-robot']);
  web = project('web', ['three-arm', 'skinned-mesh', 'web-worker']);
  symlinkSync(join(repo, 'node_modules', 'three'), join(web, 'node_modules', 'three'), 'dir');
  // The builds: Vite for each browser example, esbuild for the worker one (the .wasm copied where the bundle's
  // `new URL('./dist/ikplay_core.wasm', import.meta.url)` points, as the examples' README says).
  const vite = (example) =>
    execFile(process.execPath, [bin('vite', 'bin/vite.js'), 'build', '--base', './', '--logLevel', 'warn'], {
      cwd: join(web, example),
    });
  const out = join(web, 'web-worker', 'esbuild');
  const esbuild = execFile(
    bin('esbuild', 'bin/esbuild'),
    ['main.js', 'solver.worker.js', '--bundle', '--format=esm', '--log-level=warning', `--outdir=${out}`],
    { cwd: join(web, 'web-worker') },
  );
  await Promise.all([
    vite('three-arm'),
    vite('skinned-mesh'),
    vite('web-worker'),
    esbuild,
    webpack(node, 'node-batch', { target: 'node', entry: './batch.mjs', filename: 'batch.cjs' }),
    webpack(web, 'skinned-mesh'),
    webpack(web, 'web-worker'),
  ]);
  mkdirSync(join(out, 'dist'));
  copyFileSync(
    join(web, 'node_modules/ikplay/wasm_bindings/dist/ikplay_core.wasm'),
    join(out, 'dist/ikplay_core.wasm'),
  );
  copyFileSync(join(web, 'web-worker', 'index.html'), join(out, 'index.html'));
  browser = await startBrowser({ root: web });
});

after(async () => {
  await browser?.close();
  if (work) rmSync(work, { recursive: true, force: true });
});

/** node-batch's output checked by planar forward kinematics of its 1, 0.8, 0.5 arm, by hand. */
function checkBatch(out) {
  const rows = [...out.matchAll(/^target (\d) \[(.+?)\]: (\S+), distance (\S+), pose (.+)$/gm)];
  assert.equal(rows.length, 9, out);
  for (const [, i, target, status, , pose] of rows) {
    const [x, y] = target.split(',').map(Number);
    let angle = 0;
    let hand = [0, 0];
    pose.split(',').forEach((q, j) => {
      angle += Number(q);
      hand = [hand[0] + [1, 0.8, 0.5][j] * Math.cos(angle), hand[1] + [1, 0.8, 0.5][j] * Math.sin(angle)];
    });
    const distance = Math.hypot(hand[0] - x, hand[1] - y);
    if (i === '8') {
      assert.equal(status, 'unreachable');
      assert.ok(Math.abs(distance - 0.7) < 1e-3, `the closest approach to [3, 0] is 0.7 away: ${distance}`);
    } else {
      assert.equal(status, 'converged', rows[0].input);
      assert.ok(distance < 1e-3 + 1e-5, `target ${i}: ${distance}`); // targets printed to 3 decimals
    }
  }
  assert.match(out, /^Error: effectors\[0\]: must name an effector of the scene, got "claw"$/m);
}

test('node-batch: every reachable target converged (the printed pose puts the hand there), the far one unreachable', () => {
  checkBatch(execFileSync(process.execPath, ['node-batch/batch.mjs'], { cwd: node, encoding: 'utf8' }));
});

test('node-batch (webpack 5, target node): the bundle, run from another folder, loads the .wasm webpack emitted', () => {
  const out = join(node, 'node-batch', 'webpack');
  const emitted = readdirSync(out).filter((f) => f.endsWith('.wasm'));
  assert.equal(emitted.length, 1, `one .wasm beside the bundle: ${readdirSync(out)}`);
  checkBatch(execFileSync(process.execPath, [join(out, 'batch.cjs')], { cwd: work, encoding: 'utf8' }));
});

test('urdf-robot: the UR5 converges, its joints printed by URDF name in document order and the tool on target', () => {
  const out = execFileSync(process.execPath, ['urdf-robot/robot.mjs'], { cwd: node, encoding: 'utf8' });
  assert.match(out, /^ur5: converged after \d+ iterations$/m);
  const joints = [...out.matchAll(/^(\w+_joint) (-?\d+\.\d+)$/gm)];
  const urdf = readFileSync(join(examples, 'urdf-robot', 'ur5.urdf'), 'utf8');
  const moving = [...urdf.matchAll(/<joint name="(\w+)" type="(?:revolute|continuous|prismatic)"/g)].map((m) => m[1]);
  assert.deepEqual(
    joints.map((m) => m[1]),
    moving,
  );
  for (const [, , value] of joints) assert.ok(Math.abs(Number(value)) <= 2 * Math.PI);
  const at = out
    .match(/^ee_link at (.+)$/m)[1]
    .split(', ')
    .map(Number);
  [0.4, 0.2, 0.3].forEach((v, i) => assert.ok(Math.abs(at[i] - v) < 1e-5, `ee_link ${at}`));
});

test('the batch example type-checks with tsc --strict against the tarball’s declarations', () => {
  writeFileSync(
    join(node, 'tsconfig.json'),
    JSON.stringify({
      compilerOptions: {
        target: 'es2022',
        module: 'nodenext',
        moduleResolution: 'nodenext',
        lib: ['es2022', 'dom'],
        strict: true,
        allowJs: true,
        checkJs: true,
        noEmit: true,
        types: [],
      },
      files: ['node-batch/batch.mjs'],
    }),
  );
  const tsc = spawnSync(process.execPath, [bin('typescript', 'bin/tsc'), '-p', node], { encoding: 'utf8' });
  assert.equal(tsc.status, 0, tsc.stdout + tsc.stderr);
});

test('the installed bin runs: `ikplay fk` on a scene file', () => {
  writeFileSync(
    join(node, 'scene.json'),
    JSON.stringify({
      format: 'ikplay-scene',
      version: 1,
      links: [{ name: 'a', parent: null, joint: { type: 'revolute', axis: [0, 0, 1] } }],
      effectors: [{ name: 'hand', link: 'a', offset: [1.7, 0, 0] }],
    }),
  );
  const out = execFileSync(join(node, 'node_modules/.bin/ikplay'), ['fk', 'scene.json', '--pose', '0'], {
    cwd: node,
    encoding: 'utf8',
  });
  assert.deepEqual(JSON.parse(out).effectors[0].position, [1.7, 0, 0]);
});

/** A page of the web project; console errors and failed requests are collected in page.errors. */
async function open(path) {
  const page = await browser.context.newPage();
  page.errors = [];
  // A failed request is counted by its URL (the favicon the examples do not have aside), not by its console line.
  page.on(
    'console',
    (m) => m.type() === 'error' && !/^Failed to load resource/.test(m.text()) && page.errors.push(m.text()),
  );
  page.on('pageerror', (e) => page.errors.push(String(e.stack ?? e)));
  page.on('response', (r) => {
    if (r.status() >= 400 && !r.url().endsWith('/favicon.ico')) page.errors.push(`HTTP ${r.status()} ${r.url()}`);
  });
  await page.goto(browser.url + path);
  return page;
}
const statusText = (page) => page.locator('#status').textContent();

test('three-arm (Vite): the hand follows the mouse onto the target', async () => {
  const page = await open('three-arm/dist/index.html');
  await page.waitForFunction(() => /^converged/.test(document.getElementById('status').textContent));
  const first = await statusText(page);
  await page.mouse.move(760, 330);
  await page.waitForFunction((before) => document.getElementById('status').textContent !== before, first);
  const text = await statusText(page);
  const [hx, hy, tx, ty] = text.match(/-?\d+\.\d+/g).map(Number);
  assert.match(text, /^converged: /);
  assert.ok(Math.hypot(hx - tx, hy - ty) <= 0.0015, text); // printed to 3 decimals
  assert.ok(Math.hypot(tx - 1.5, ty - 1.5) > 0.1, `the target moved: ${text}`);
  await page.screenshot({ path: join(artifacts, 'packed-three-arm.png') });
  assert.deepEqual(page.errors, []);
  await page.close();
});

for (const [bundler, folder] of [
  ['Vite', 'dist'],
  ['webpack 5', 'webpack'],
]) {
  test(`skinned-mesh (${bundler}): ikplay/three’s IKSolver, swapped in for CCDIKSolver, keeps the effector on the moving target`, async () => {
    const page = await open(`skinned-mesh/${folder}/index.html`);
    // Twenty frames in a row with the effector within 0.05 (the chain is 24 long) of the target bone.
    const distances = await page.evaluate(
      () =>
        new Promise((resolve) => {
          const seen = [];
          const read = () => {
            const m = document.getElementById('status').textContent.match(/^dls: effector (\S+) from the target$/);
            if (m) seen.push(Number(m[1]));
            if (seen.length < 20) requestAnimationFrame(read);
            else resolve(seen);
          };
          read();
        }),
    );
    assert.ok(Math.max(...distances) < 0.05, JSON.stringify(distances));
    await page.screenshot({ path: join(artifacts, `packed-skinned-mesh${folder === 'dist' ? '' : '-webpack'}.png`) });
    assert.deepEqual(page.errors, []);
    await page.close();
  });
}

for (const [bundler, path] of [
  ['Vite', 'web-worker/dist/index.html'],
  ['esbuild', 'web-worker/esbuild/index.html'],
  ['webpack 5', 'web-worker/webpack/index.html'],
]) {
  test(`web-worker (${bundler}): 2,000 targets solved in a module worker`, async () => {
    const page = await open(path);
    await page.waitForFunction(() => /^(\d+ of|error)/.test(document.getElementById('status').textContent));
    const text = await statusText(page);
    const [, converged, count, worst] = text.match(/^(\d+) of (\d+) converged, largest distance (\S+),/) ?? [text];
    assert.equal(count, '2000', text);
    assert.equal(converged, '2000', text);
    assert.ok(Number(worst) < 1e-4, text);
    assert.deepEqual(page.errors, []);
    await page.close();
  });
}

// ikplay/element's declarations (element.d.ts, element.d.cts) against the element the tarball ships, as Chromium sees
// it: the module's exports, the class's own methods, getters and statics, observedAttributes, the values mode, view,
// theme and controls take (read from the errors an unknown value gets: they list the allowed ones), the keys of what
// step(), solve() and state() return and of each event's detail. tsc then checks that the declarations name exactly
// these. The event names are the ones ik-figure.js emits (its one #emit helper dispatches every event).
const SURFACE_PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>ik-figure surface</title><link rel="icon" href="data:,"></head>
<body>
<ik-figure id="figure" preset="two-link" mode="ik" solver="dls" target="1.2,0.6,0" controls="step play reset status sliders"></ik-figure>
<script type="module">
  const events = JSON.parse(document.body.dataset.events);
  window.surface = (async () => {
    const element = await import('./node_modules/ikplay/wasm_bindings/dist/ikplay-element.js');
    const { IkFigure } = element;
    const figure = document.getElementById('figure');
    await figure.ready;
    const details = {};
    for (const type of events) figure.addEventListener(type, (e) => (details[type] ??= Object.keys(e.detail)));
    const step = await figure.step();
    const solved = await figure.solve();
    const state = figure.state();
    await figure.setMode('fk');
    const slider = figure.shadowRoot.querySelector('input[type=range][data-joint]');
    slider.value = '0.5';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    const allowed = {};
    for (const name of ['mode', 'view', 'theme', 'controls']) {
      const error = new Promise((resolve) => figure.addEventListener('ik-error', (e) => resolve(e.detail), { once: true }));
      figure.setAttribute(name, 'nope');
      const { path, message } = await error;
      allowed[name] = { path, values: message.match(/is not one of (.+)$/)?.[1].split(', ') ?? message };
      figure.removeAttribute(name);
    }
    const own = (o) => Object.getOwnPropertyNames(o).map((n) => [n, Object.getOwnPropertyDescriptor(o, n)]);
    const members = own(IkFigure.prototype).filter(([n]) => n !== 'constructor');
    return {
      exports: Object.keys(element),
      defined: customElements.get('ik-figure') === IkFigure,
      methods: members.filter(([, d]) => typeof d.value === 'function').map(([n]) => n),
      getters: members.filter(([, d]) => d.get).map(([n]) => n),
      statics: own(IkFigure).map(([n]) => n).filter((n) => !['length', 'name', 'prototype'].includes(n)),
      observed: IkFigure.observedAttributes,
      allowed,
      keys: { step: Object.keys(step), solved: Object.keys(solved), state: Object.keys(state) },
      details,
    };
  })();
</script>
</body></html>`;

test('ikplay/element’s declarations name exactly the built <ik-figure>’s surface (Chromium) and type-check it', async () => {
  const source = readFileSync(join(repo, 'web/element/ik-figure.js'), 'utf8');
  const events = [...new Set([...source.matchAll(/#emit\('([\w-]+)'/g)].map((m) => m[1]))];
  assert.ok(events.length >= 5, `ik-figure.js emits ${events}`);
  writeFileSync(
    join(web, 'element-surface.html'),
    SURFACE_PAGE.replace('<body>', `<body data-events='${JSON.stringify(events)}'>`),
  );
  const page = await open('element-surface.html');
  const surface = await page.evaluate(() => window.surface);
  await page.close();
  assert.deepEqual(page.errors, []);
  assert.deepEqual(surface.exports, ['IkFigure']);
  assert.ok(surface.defined, 'importing ikplay/element defines <ik-figure> as its IkFigure');
  for (const [name, { path, values }] of Object.entries(surface.allowed)) {
    assert.equal(path, name);
    assert.ok(Array.isArray(values) && values.length > 1, `${name}: the error lists the allowed values: ${values}`);
  }
  // The four events a figure fires here (ik-target needs a drag of the gizmo: its detail is checked by type only).
  assert.deepEqual(Object.keys(surface.details).sort(), ['ik-error', 'ik-pose', 'ik-step', 'ik-stop']);

  const union = (names) => (names.length ? names.map((n) => JSON.stringify(n)).join(' | ') : 'never');
  const check = `import type * as E from 'ikplay/element';
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
type Own<T> = Exclude<keyof T, keyof HTMLElement>;
type MethodsOf<T> = { [K in Own<T>]: T[K] extends (...args: never[]) => unknown ? K : never }[Own<T>];
const methods: Same<MethodsOf<E.IkFigure>, ${union(surface.methods)}> = true;
const getters: Same<Exclude<Own<E.IkFigure>, MethodsOf<E.IkFigure>>, ${union(surface.getters)}> = true;
const statics: Same<Exclude<keyof typeof E.IkFigure, 'prototype'>, ${union(surface.statics)}> = true;
const observed: Same<(typeof E.IkFigure)['observedAttributes'][number], ${union(surface.observed)}> = true;
const observedType: Same<E.IkFigureObservedAttribute, ${union(surface.observed)}> = true;
const modes: Same<E.IkFigureMode, ${union(surface.allowed.mode.values)}> = true;
const views: Same<E.IkFigureView, ${union(surface.allowed.view.values)}> = true;
const themes: Same<E.IkFigureTheme, ${union(surface.allowed.theme.values)}> = true;
const controls: Same<E.IkFigureControl, ${union(surface.allowed.controls.values)}> = true;
const events: Same<Exclude<keyof E.IkFigureEventMap, keyof HTMLElementEventMap>, ${union(events)}> = true;
const step: Same<keyof E.IkFigureStepReport, ${union(surface.keys.step)}> = true;
const solved: Same<keyof E.IkFigureSolveResult, ${union(surface.keys.solved)}> = true;
const state: Same<keyof E.IkFigureState, ${union(surface.keys.state)}> = true;
const stepEvent: Same<keyof E.IkFigureEventMap['ik-step']['detail'], ${union(surface.details['ik-step'])}> = true;
const stop: Same<keyof E.IkFigureEventMap['ik-stop']['detail'], ${union(surface.details['ik-stop'])}> = true;
const pose: Same<keyof E.IkFigureEventMap['ik-pose']['detail'], ${union(surface.details['ik-pose'])}> = true;
const error: Same<keyof E.IkFigureEventMap['ik-error']['detail'], ${union(surface.details['ik-error'])}> = true;
const tag: Same<HTMLElementTagNameMap['ik-figure'], E.IkFigure> = true;
`;
  writeFileSync(join(web, 'element-check.ts'), check);
  writeFileSync(
    join(web, 'tsconfig.json'),
    JSON.stringify({
      compilerOptions: {
        target: 'es2022',
        module: 'esnext',
        moduleResolution: 'bundler',
        lib: ['es2022', 'dom'],
        strict: true,
        noEmit: true,
        types: [],
      },
      files: ['element-check.ts'],
    }),
  );
  const tsc = spawnSync(process.execPath, [bin('typescript', 'bin/tsc'), '-p', web], { encoding: 'utf8' });
  const lines = check.split('\n');
  const quoted = [...tsc.stdout.matchAll(/element-check\.ts\((\d+),\d+\)/g)].map((m) => lines[m[1] - 1]);
  assert.equal(tsc.status, 0, [tsc.stdout, ...quoted].join('\n'));

  // The CommonJS declarations declare the same values.
  const cts = readFileSync(join(web, 'node_modules/ikplay/wasm_bindings/element.d.cts'), 'utf8');
  assert.deepEqual(
    [...cts.matchAll(/^export declare const (\w+)/gm)].map((m) => m[1]),
    surface.exports,
  );
});
