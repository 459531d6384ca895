// The package as users get it: `npm pack`, install the tarball into an empty project, import it and run its bin.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { twoLink } from './fixtures.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));

test('the packed tarball installs into an empty project, imports in Node and runs `ikplay fk`', () => {
  const work = mkdtempSync(join(tmpdir(), 'ikplay-pack-'));
  const quiet = ['--silent', '--no-audit', '--no-fund'];
  const tarball = execFileSync('npm', ['pack', '--pack-destination', work, ...quiet], {
    cwd: root,
    encoding: 'utf8',
  }).trim();
  const project = join(work, 'project');
  execFileSync('mkdir', [project]);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'user-project', private: true, type: 'module' }));
  execFileSync('npm', ['install', join(work, tarball), '--offline', ...quiet], { cwd: project });

  writeFileSync(
    join(project, 'use.mjs'),
    `import { loadIkplay } from 'ikplay';
     const ik = await loadIkplay();
     const scene = ik.loadScene(${JSON.stringify(JSON.stringify(twoLink()))});
     console.log(JSON.stringify(Array.from(scene.forwardKinematics([0, 0]).effectors.subarray(0, 3))));`,
  );
  assert.deepEqual(
    JSON.parse(execFileSync(process.execPath, ['use.mjs'], { cwd: project, encoding: 'utf8' })),
    [1.7, 0, 0],
  );

  writeFileSync(join(project, 'scene.json'), JSON.stringify(twoLink()));
  const out = execFileSync(join(project, 'node_modules/.bin/ikplay'), ['fk', 'scene.json', '--pose', '0,0'], {
    cwd: project,
    encoding: 'utf8',
  });
  assert.deepEqual(JSON.parse(out).effectors[0].position, [1.7, 0, 0]);
});
