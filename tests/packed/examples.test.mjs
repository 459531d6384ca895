// The package as users get it: `npm pack` once, the tarball installed into fresh projects, and every example of
// examples/ run from there: the Node ones with node, the browser ones built by Vite and by esbuild and opened in
// headless Chromium, the batch example type-checked with tsc --strict against the tarball's declarations, the bin run.
// The npm cache holds the tarball's own dependencies (from the repository's `npm ci`) but no registry metadata for
// three or vite, so an offline install cannot resolve those: three is linked from the repository's node_modules and
// the repository's vite, esbuild and tsc run against the projects.
import assert from 'node:assert/strict';
import { execFile as execFileCallback, execFileSync, spawnSync } from 'node:child_process';
import {
  cpSync,
  copyFileSync,
  mkdirSync,
  mkdtempSync,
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
  execFileSync('npm', ['install', tarball, '--offline', ...quiet], { cwd: dir });
  for (const example of exampleNames) cpSync(join(examples, example), join(dir, example), { recursive: true });
  return dir;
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
  await Promise.all([vite('three-arm'), vite('skinned-mesh'), vite('web-worker'), esbuild]);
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

test('node-batch: every reachable target converged (the printed pose puts the hand there), the far one unreachable', () => {
  const out = execFileSync(process.execPath, ['node-batch/batch.mjs'], { cwd: node, encoding: 'utf8' });
  const rows = [...out.matchAll(/^target (\d) \[(.+?)\]: (\S+), distance (\S+), pose (.+)$/gm)];
  assert.equal(rows.length, 9, out);
  for (const [, i, target, status, , pose] of rows) {
    const [x, y] = target.split(',').map(Number);
    // Planar forward kinematics of the 1, 0.8, 0.5 arm, by hand.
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

test('skinned-mesh (Vite): ikplay/three’s IKSolver, swapped in for CCDIKSolver, keeps the effector on the moving target', async () => {
  const page = await open('skinned-mesh/dist/index.html');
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
  await page.screenshot({ path: join(artifacts, 'packed-skinned-mesh.png') });
  assert.deepEqual(page.errors, []);
  await page.close();
});

for (const [bundler, path] of [
  ['Vite', 'web-worker/dist/index.html'],
  ['esbuild', 'web-worker/esbuild/index.html'],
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
