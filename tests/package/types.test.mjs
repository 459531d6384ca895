// The hand-written TypeScript declarations compile against a usage file, as a TypeScript user would see them, and
// say exactly what the runtime has: the method table's methods and parameters, and the statuses solvers report.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { loadIkplay } from 'ikplay';
import { twoLink } from './fixtures.mjs';

const ik = await loadIkplay();
const tsc = fileURLToPath(new URL('../../node_modules/typescript/bin/tsc', import.meta.url));
const declarations = fileURLToPath(new URL('../../wasm_bindings/index.js', import.meta.url)); // tsc reads index.d.ts

/** Runs tsc on `project`; a failure quotes the lines of `source` that tsc names (check.ts(line,column)). */
function typeCheck(project, source = '') {
  const r = spawnSync(process.execPath, [tsc, '--noEmit', '-p', project], { encoding: 'utf8' });
  const lines = source.split('\n');
  const quoted = [...r.stdout.matchAll(/check\.ts\((\d+),\d+\)/g)].map((m) => lines[m[1] - 1]?.slice(0, 160));
  assert.equal(r.status, 0, [r.stdout + r.stderr, ...new Set(quoted)].join('\n'));
}

/** Type-checks `source` (TypeScript importing the declarations as `./ikplay`'s path) in a scratch project. */
function typeCheckSource(source) {
  const dir = mkdtempSync(join(tmpdir(), 'ikplay-types-'));
  try {
    const from = relative(dir, declarations).split('\\').join('/');
    const text = source.replaceAll('IKPLAY', from);
    writeFileSync(join(dir, 'check.ts'), text);
    writeFileSync(
      join(dir, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: {
          target: 'es2022',
          module: 'nodenext',
          moduleResolution: 'nodenext',
          strict: true,
          types: [],
        },
        files: ['check.ts'],
      }),
    );
    typeCheck(join(dir, 'tsconfig.json'), text);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

const union = (names) => [...names].map((n) => JSON.stringify(n)).join(' | ');

/**
 * The TypeScript types a parameter of the table may be declared with, from its kind: at least `lower`, at most
 * `upper` (a list is also read as one number for every joint, which only some lists can use).
 */
function declaredTypes(parameter) {
  switch (parameter.kind) {
    case 'number':
    case 'integer':
      return ['number', 'number'];
    case 'boolean':
      return ['boolean', 'boolean'];
    case 'choice':
      return [union(parameter.choices), union(parameter.choices)];
    case 'numbers':
      return ['number[]', 'number | number[]'];
    default:
      throw new Error(`${parameter.name}: unknown kind ${parameter.kind}`);
  }
}

/** Every status, each from a problem that stops that way (the core has no list of them to read). */
function statusesSeen() {
  const scene = ik.loadScene(twoLink());
  const near = [{ effector: 'hand', position: [0.9, 0.8, 0] }];
  const problems = [
    { method: 'dls' },
    { method: 'dls', targets: [{ effector: 'hand', position: [5, 0, 0] }] },
    { method: 'dls', damping: 2, stallIterations: 1, stallTolerance: 1 },
    { method: 'transpose', stepSize: 50, stallIterations: 1, maxTargetDistance: 0, maxJointStep: 0 },
    { method: 'dls', maxIterations: 1 },
    { method: 'pinv', pose: [0, 0], targets: [{ effector: 'hand', position: [1, 1, 0] }] },
    { method: 'dls', damping: 2, stallTolerance: 0, maxIterations: 1e6, timeBudgetMs: 1e-9 },
  ];
  const seen = new Map();
  for (const problem of problems) {
    const solver = scene.createSolver({ targets: near, ...problem });
    if (!seen.has(solver.status)) seen.set(solver.status, 'before any iteration');
    const result = solver.solve();
    seen.set(result.status, JSON.stringify(problem));
    solver.dispose();
  }
  scene.dispose();
  return seen;
}

test('index.d.ts type-checks the usage file with tsc --noEmit', () => {
  typeCheck(fileURLToPath(new URL('./tsconfig.json', import.meta.url)));
});

test('the declared SolverOptions are exactly the parameters of the method table, with their kinds', () => {
  const parameters = new Map();
  for (const method of ik.solverMethods) for (const p of method.parameters) parameters.set(p.name, p);
  assert.deepEqual(
    [...parameters.keys()].sort(),
    Object.keys(ik.solverDefaults)
      .filter((k) => k !== 'method')
      .sort(),
  );
  const members = [...parameters.values()].map((p) => {
    const [lower, upper] = declaredTypes(p);
    return `const ${p.name}: Within<NonNullable<SolverOptions['${p.name}']>, ${lower}, ${upper}> = true;`;
  });
  typeCheckSource(`import type { SolverOptions, SolverParameterName } from 'IKPLAY';
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
type Within<T, Lower, Upper> = [Lower] extends [T] ? ([T] extends [Upper] ? true : false) : false;
const names: Same<SolverParameterName, ${union(parameters.keys())}> = true;
const keys: Same<keyof SolverOptions, 'method' | SolverParameterName> = true;
${members.join('\n')}
`);
});

test('the declared method names and descriptions are the table’s, and the declared statuses are those solvers report', () => {
  const statuses = statusesSeen();
  assert.equal(statuses.size, 8, `one problem per status: ${JSON.stringify([...statuses])}`);
  typeCheckSource(`import type { SolverMethodName, SolverMethodDescription, SolverName, SolverStatus, Ikplay } from 'IKPLAY';
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
const methods: Same<SolverMethodName, ${union(ik.solverMethods.map((m) => m.name))}> = true;
const alias: Same<SolverName, SolverMethodName> = true;
const statuses: Same<SolverStatus, ${union(statuses.keys())}> = true;
const table: Same<Ikplay['solverMethods'][number]['name'], SolverMethodName> = true;
const described: SolverMethodDescription[] = ${JSON.stringify(ik.solverMethods)};
`);
});

test('the declared reports have exactly the keys the runtime’s step(), report(), solve() and jacobian() return', () => {
  const scene = ik.loadScene({ ...twoLink(), targets: [{ effector: 'hand', position: [0.9, 0.8, 0] }] });
  const solver = scene.createSolver({ method: 'dls' });
  const steps = [solver.report(), solver.step()];
  const results = [solver.solve()];
  const jacobian = solver.jacobian();
  const closedForm = scene.createSolver({ method: 'analytic2', targets: [{ effector: 'hand', position: [5, 0, 0] }] });
  results.push(closedForm.solve()); // with nearestReachable
  solver.dispose();
  closedForm.dispose();
  scene.dispose();
  const keys = (objects) => union(new Set(objects.flatMap((o) => Object.keys(o))));
  typeCheckSource(`import type { StepReport, SolveResult, JacobianReport } from 'IKPLAY';
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
const step: Same<keyof StepReport, ${keys(steps)}> = true;
const result: Same<keyof SolveResult, ${keys(results)}> = true;
const jacobian: Same<keyof JacobianReport, ${keys([jacobian])}> = true;
`);
});

/**
 * A consumer project in a scratch folder with `ikplay` installed as a link to this package, and three with its types
 * (@types/three) linked from the repository's node_modules.
 */
function consumerProject(packageJson, tsconfig, files) {
  const dir = mkdtempSync(join(tmpdir(), 'ikplay-consumer-'));
  mkdirSync(join(dir, 'node_modules', '@types'), { recursive: true });
  symlinkSync(fileURLToPath(new URL('../..', import.meta.url)), join(dir, 'node_modules', 'ikplay'), 'dir');
  for (const name of ['three', '@types/three']) {
    symlinkSync(fileURLToPath(new URL(`../../node_modules/${name}`, import.meta.url)), join(dir, 'node_modules', name));
  }
  writeFileSync(join(dir, 'package.json'), JSON.stringify(packageJson));
  writeFileSync(join(dir, 'tsconfig.json'), JSON.stringify(tsconfig));
  for (const [name, text] of Object.entries(files)) writeFileSync(join(dir, name), text);
  return dir;
}

// What a TypeScript user writes: the loader with options, new ik.Scene(json), targets as three-style vectors, a batch,
// forwardKinematics into a buffer; it prints what it computed.
const CONSUMER = `import { loadIkplay, readVector, type BatchResults, type SceneJson, type Scene, type URDFScene } from 'ikplay';
const json: SceneJson = {
  format: 'ikplay-scene',
  version: 1,
  links: [
    { name: 'a', parent: null, joint: { type: 'revolute', axis: [0, 0, 1] } },
    { name: 'b', parent: 'a', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
  ],
  effectors: [{ name: 'hand', link: 'b', offset: [1, 0, 0] }],
};
async function main(): Promise<void> {
  const ik = await loadIkplay({});
  const scene: Scene = new ik.Scene(json);
  const solver = scene.createSolver({ targets: [{ effector: 'hand', position: { x: 1, y: 1, z: 0 } }] });
  const method: string = solver.method;
  const result = solver.solve();
  const batch: BatchResults = scene.solveMany({ positions: new Float64Array([1, 1, 0]) }, { method: 'dls', warmStart: true });
  const out = scene.forwardKinematics([0, 0], { links: new Float64Array(14), effectors: new Float64Array(7) });
  const v = readVector({ x: 1, y: 2, z: 3 }, 3, 'v');
  const urdf: URDFScene | null = null; // a class of the package, as a type
  console.log(JSON.stringify({ method, status: result.status, batch: batch.statusNames[batch.statuses[0]], x: out.effectors[0], v: Array.from(v) }));
  solver.dispose();
  scene.dispose();
}
main();
`;
const EXPECTED = { method: 'dls', status: 'converged', batch: 'converged', x: 2, v: [1, 2, 3] };

// ikplay/three as a three.js user writes it: three's CCDIKSolver data (typed with @types/three's IK) handed to IKSolver,
// the helper, and sceneFromObject3D + applyPose; it prints how far the effector ended from the target and how far the
// core's forward kinematics is from three's own world matrices.
const THREE_CONSUMER = `import { loadIkplay } from 'ikplay';
import { IKSolver, applyPose, sceneFromObject3D, type IKSolverOptions, type Object3DScene } from 'ikplay/three';
import { Bone, BufferGeometry, MeshBasicMaterial, Skeleton, SkinnedMesh, Vector3 } from 'three';
import type { CCDIKHelper, IK } from 'three/addons/animation/CCDIKSolver.js';
async function main(): Promise<void> {
  const ik = await loadIkplay();
  // A root bone, a chain of three segments of 1 up the y axis ending in the effector bone, and a target bone.
  const bones: Bone[] = [new Bone()];
  for (let i = 0; i < 4; i++) {
    const bone = new Bone();
    bone.position.y = i === 0 ? 0 : 1;
    bones[i].add(bone);
    bones.push(bone);
  }
  const target = new Bone();
  target.position.set(1, 1.5, 0.5);
  bones[0].add(target);
  bones.push(target);
  const mesh = new SkinnedMesh(new BufferGeometry(), new MeshBasicMaterial());
  mesh.add(bones[0]);
  mesh.bind(new Skeleton(bones));
  const iks: IK[] = [
    {
      target: 5,
      effector: 4,
      links: [
        { index: 3, rotationMin: new Vector3(-2, -2, -2), rotationMax: new Vector3(2, 2, 2) },
        { index: 2, limitation: new Vector3(0, 0, 1) },
        { index: 1 },
      ],
      iteration: 200,
    },
  ];
  const options: IKSolverOptions = { method: 'lm', solver: { positionTolerance: 1e-7 } };
  const solver = new IKSolver(mesh, iks, options);
  // update() is once per frame within the solver's time budget; the very first frames may run on wasm code not yet
  // optimised by the engine and stop on the budget, so a few frames are given, as an animation loop would.
  for (let frame = 0; frame < 10; frame++) solver.update();
  const helper: CCDIKHelper = solver.createHelper(0.05);
  mesh.updateMatrixWorld(true);
  const at = (i: number): Vector3 => new Vector3().setFromMatrixPosition(bones[i].matrixWorld);
  const distance = at(4).distanceTo(at(5));
  const hingeOff = Math.hypot(bones[2].quaternion.x, bones[2].quaternion.y); // a hinge about z keeps x = y = 0

  const arm: Object3DScene = sceneFromObject3D(bones[0], {
    joints: [bones[1], { object: bones[2], limitation: new Vector3(0, 0, 1) }, bones[3]],
    effectors: [{ object: bones[4], name: 'tip' }],
  });
  const scene = ik.loadScene(arm.scene);
  const pose = Float64Array.from({ length: arm.dof }, (_, i) => 0.2 * (i + 1) * (i % 2 ? -1 : 1));
  applyPose(bones[0], arm, pose);
  const [x, y, z] = scene.frames(pose).effectors[0].position;
  const fkGap = new Vector3(x, y, z).distanceTo(at(4)); // the root bone is at the world's origin
  console.log(JSON.stringify({ method: solver.method, distance, hingeOff, helper: helper.isObject3D, dof: arm.dof, fkGap }));
  solver.dispose();
  scene.dispose();
}
main();
`;

// <ik-figure> as a lesson page's script uses it: the tag name typed through HTMLElementTagNameMap, the events'
// details, the methods' results (compiled only: the element needs a browser; its surface is checked against the
// built element in tests/packed/examples.test.mjs).
const ELEMENT_CONSUMER = `import 'ikplay/element';
import type { IkFigure, IkFigureErrorDetail, IkFigureStepReport } from 'ikplay/element';
import type { SolverStatus } from 'ikplay';
export async function lesson(root: ParentNode): Promise<string> {
  const figure = root.querySelector('ik-figure');
  if (!figure) throw new Error('no figure');
  const made: IkFigure = document.createElement('ik-figure');
  made.setAttribute('preset', 'two-link');
  const errors: number[] = [];
  figure.addEventListener('ik-step', (event) => errors.push(event.detail.error));
  figure.addEventListener('ik-error', (event) => {
    const detail: IkFigureErrorDetail = event.detail;
    console.log(detail.attribute, detail.path, detail.message);
  });
  figure.addEventListener('ik-stop', (event) => {
    const status: SolverStatus = event.detail.status;
    console.log(status, event.detail.iteration);
  });
  figure.addEventListener('ik-pose', (event) => console.log(event.detail.pose.join(', ')));
  figure.addEventListener('ik-target', (event) => console.log(event.detail[0]?.position));
  await figure.ready;
  await figure.setSolver('dls', { damping: 0.1 });
  const target = await figure.setTarget('hand', { position: [1.2, 0.6, 0] });
  const report: IkFigureStepReport = await figure.step();
  const result = await figure.solve();
  const pose: number[] = result.pose;
  await figure.setMode('fk');
  const state = figure.state();
  const hand = figure.frames()?.effectors[0];
  const where = figure.screenOf('hand');
  const plotted = figure.plotData()?.[0]?.length ?? 0;
  const attributes = (customElements.get('ik-figure') as typeof IkFigure).observedAttributes;
  return [report.iteration, result.status, result.iterations, pose.length, target.effector, state?.mode, hand?.name,
    where?.x, plotted, attributes.length, errors.length].join(' ');
}
`;

const SETTINGS = [
  ['bundler', 'module', { module: 'esnext', moduleResolution: 'bundler' }],
  ['node16', 'module', { module: 'node16', moduleResolution: 'node16' }],
  ['CommonJS', 'commonjs', { module: 'node16', moduleResolution: 'node16' }],
];

/** Compiles `source` as main.ts of a fresh consumer project under one of SETTINGS (into out/); returns its folder. */
function compileConsumer(type, compilerOptions, source, lib) {
  const tsconfig = {
    compilerOptions: {
      target: 'es2022',
      strict: true,
      outDir: 'out',
      types: [],
      ...(lib && { lib }),
      ...compilerOptions,
    },
  };
  const dir = consumerProject({ name: 'consumer', type }, tsconfig, { 'main.ts': source });
  try {
    typeCheckIn(dir, source, false);
  } catch (error) {
    rmSync(dir, { recursive: true, force: true });
    throw error;
  }
  return dir;
}

for (const [label, type, compilerOptions] of SETTINGS) {
  test(`a consumer compiles with tsc --strict (${label}) and runs`, () => {
    const dir = compileConsumer(type, compilerOptions, CONSUMER);
    try {
      const run = spawnSync(process.execPath, [join(dir, 'out', 'main.js')], { encoding: 'utf8' });
      assert.equal(run.status, 0, run.stderr);
      assert.deepEqual(JSON.parse(run.stdout), EXPECTED);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  test(`an ikplay/three consumer (@types/three, CCDIKSolver's data) compiles with tsc --strict (${label}) and runs`, () => {
    // Under CommonJS settings @types/three 0.187 needs two things of its own: its addons are ES modules only, so a type
    // import of one names its resolution mode, and its CommonJS entry (build/three.d.cts re-exports an ES module)
    // fails TS1479 by itself, so the library check is skipped (the declarations are checked in the other settings).
    const commonjs = type === 'commonjs';
    const source = commonjs
      ? THREE_CONSUMER.replace(/(from 'three\/addons\/[\w/.]+')/, "$1 with { 'resolution-mode': 'import' }")
      : THREE_CONSUMER;
    assert.ok(!commonjs || source !== THREE_CONSUMER);
    const dir = compileConsumer(type, { ...compilerOptions, ...(commonjs && { skipLibCheck: true }) }, source);
    try {
      const run = spawnSync(process.execPath, [join(dir, 'out', 'main.js')], { encoding: 'utf8' });
      assert.equal(run.status, 0, run.stderr);
      const out = JSON.parse(run.stdout);
      assert.equal(out.method, 'lm');
      assert.equal(out.helper, true);
      assert.equal(out.dof, 7); // two bones of three Euler joints and one hinge
      assert.ok(out.distance < 1e-6, `the effector bone ends ${out.distance} from the target bone`);
      assert.ok(out.hingeOff < 1e-12, `the hinge bone turned off its axis: ${out.hingeOff}`);
      assert.ok(out.fkGap < 1e-12, `the core's FK is ${out.fkGap} from three's world matrix`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  test(`an ikplay/element consumer (HTMLElementTagNameMap, the events' details) compiles with tsc --strict (${label})`, () => {
    rmSync(compileConsumer(type, compilerOptions, ELEMENT_CONSUMER, ['es2022', 'dom']), {
      recursive: true,
      force: true,
    });
  });
}

test('three.d.ts declares exactly the members IKSolver and Object3DScene have at run time', async () => {
  const THREE = await import('three');
  const { IKSolver, Object3DScene, sceneFromObject3D } = await import('ikplay/three');
  const bones = [new THREE.Bone(), new THREE.Bone(), new THREE.Bone()];
  bones[0].add(bones[1]);
  bones[1].add(bones[2]);
  bones[2].position.y = 1;
  const mesh = new THREE.SkinnedMesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial());
  mesh.add(bones[0]);
  mesh.bind(new THREE.Skeleton(bones));
  const solver = new IKSolver(mesh, [{ target: 0, effector: 2, links: [{ index: 1 }] }]);
  const euler = sceneFromObject3D(bones[0], { joints: [bones[1]], effectors: [bones[2]] });
  const hinge = sceneFromObject3D(bones[0], { joints: [{ object: bones[1], limitation: new THREE.Vector3(0, 0, 1) }] });
  solver.dispose();
  // Fields named with a leading underscore are the class's own bookkeeping, not declared.
  const fields = (o) => Object.keys(o).filter((k) => !k.startsWith('_'));
  const methods = (C) => Object.getOwnPropertyNames(C.prototype).filter((k) => k !== 'constructor');
  const source = `import type { IKSolver, Object3DScene } from 'ikplay/three';
type Same<A, B> = [A] extends [B] ? ([B] extends [A] ? true : false) : false;
type MethodsOf<T> = { [K in keyof T]: T[K] extends (...args: never[]) => unknown ? K : never }[keyof T];
type FieldsOf<T> = Exclude<keyof T, MethodsOf<T>>;
export const solverMethods: Same<MethodsOf<IKSolver>, ${union(methods(IKSolver))}> = true;
export const solverFields: Same<FieldsOf<IKSolver>, ${union(fields(solver))}> = true;
export const sceneMethods: Same<MethodsOf<Object3DScene>, ${union(methods(Object3DScene))}> = true;
export const sceneFields: Same<FieldsOf<Object3DScene>, ${union(fields(euler))}> = true;
export const joint: Same<keyof Object3DScene['joints'][number], ${union(new Set([...fields(euler.joints[0]), ...fields(hinge.joints[0])]))}> = true;
`;
  const tsconfig = {
    compilerOptions: { target: 'es2022', strict: true, noEmit: true, types: [], module: 'nodenext' },
  };
  const dir = consumerProject({ name: 'consumer', type: 'module' }, tsconfig, { 'main.ts': source });
  try {
    typeCheckIn(dir, source, true);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('the element’s declarations refuse what the element does not have: an unknown mode, a detail field, a method', () => {
  const files = {
    'mode.ts': `import type {} from 'ikplay/element';\nexport const m = document.createElement('ik-figure').setMode('walk');\n`,
    'detail.ts': `import type {} from 'ikplay/element';\ndocument.createElement('ik-figure').addEventListener('ik-stop', (e) => e.detail.pose);\n`,
    'method.ts': `import type {} from 'ikplay/element';\nexport const j = document.createElement('ik-figure').jacobian();\n`,
  };
  const tsconfig = {
    compilerOptions: {
      target: 'es2022',
      strict: true,
      noEmit: true,
      types: [],
      lib: ['es2022', 'dom'],
      module: 'nodenext',
    },
  };
  const dir = consumerProject({ name: 'consumer', type: 'module' }, tsconfig, files);
  try {
    const r = spawnSync(process.execPath, [tsc, '-p', dir], { encoding: 'utf8' });
    assert.match(r.stdout, /mode\.ts\(2,\d+\): error TS2345/, r.stdout); // not assignable to IkFigureMode
    assert.match(r.stdout, /detail\.ts\(2,\d+\): error TS2339/, r.stdout); // no `pose` on IkFigureStopDetail
    assert.match(r.stdout, /method\.ts\(2,\d+\): error TS2339/, r.stdout); // no such method
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('what does not exist at run time does not typecheck: a value import of Scene, new ik.Scene() without json', () => {
  const files = {
    'value.ts': `import { Scene } from 'ikplay';\nexport const s = new Scene({ format: 'ikplay-scene', version: 1 });\n`,
    'noJson.ts': `import { loadIkplay } from 'ikplay';\nexport const s = loadIkplay().then((ik) => new ik.Scene());\n`,
  };
  const tsconfig = { compilerOptions: { target: 'es2022', strict: true, noEmit: true, types: [], module: 'nodenext' } };
  const dir = consumerProject({ name: 'consumer', type: 'module' }, tsconfig, files);
  try {
    const r = spawnSync(process.execPath, [tsc, '-p', dir], { encoding: 'utf8' });
    assert.match(r.stdout, /value\.ts\(2,\d+\): error TS2693/, r.stdout); // 'Scene' only refers to a type
    assert.match(r.stdout, /noJson\.ts\(2,\d+\): error TS2554/, r.stdout); // expected 1 argument
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

for (const [entry, file] of [
  ['ikplay', 'index.d.cts'],
  ['ikplay/three', 'three.d.cts'],
]) {
  test(`the CommonJS declarations (${file}) declare exactly the values ${entry} exports`, async () => {
    const runtime = Object.keys(await import(entry)).sort();
    const text = readFileSync(new URL(`../../wasm_bindings/${file}`, import.meta.url), 'utf8');
    const declared = [...text.matchAll(/^export declare const (\w+)/gm)].map((m) => m[1]);
    if (/^export default /m.test(text)) declared.push('default');
    assert.deepEqual(declared.sort(), runtime);
  });
}

/** Compiles the project in `dir` (emitting unless `noEmit`); a failure quotes tsc's output. */
function typeCheckIn(dir, source, noEmit) {
  const r = spawnSync(process.execPath, [tsc, '-p', dir, ...(noEmit ? ['--noEmit'] : [])], { encoding: 'utf8' });
  const lines = source.split('\n');
  const quoted = [...r.stdout.matchAll(/main\.ts\((\d+),\d+\)/g)].map((m) => lines[m[1] - 1]?.slice(0, 160));
  assert.equal(r.status, 0, [r.stdout + r.stderr, ...new Set(quoted)].join('\n'));
}
