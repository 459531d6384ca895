// A real allocation failure (issue 12: "out of memory is an error, not a broken module"): solvers on a 10,000-link
// chain (well within the limits: 100,000 links, any number of solvers) are kept alive until the module's heap
// reaches its most (2 GiB with memory growth) and building one more fails. Each failure must be an Error that says
// what was being built, every call made on the full heap must fail the same way or work (never a bare number, never a
// trap), and once the solvers are disposed the module must work as before: the same forward kinematics, a solve, the
// heap in use and the live objects back where they were. Its own file, so its 2 GiB heap is this process's only.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadIkplay } from 'ikplay';
import { twoLink } from './fixtures.mjs';

const ik = await loadIkplay();
const LINKS = 10000;
const link = (i) => ({
  name: `l${i}`,
  parent: i ? `l${i - 1}` : null,
  origin: { xyz: [i ? 0.01 : 0, 0, 0], rpy: [0, 0, 0.001] },
  joint: { type: 'revolute', axis: [0, 0, 1] },
});
const chain = (links) =>
  JSON.stringify({
    format: 'ikplay-scene',
    version: 1,
    name: `${links}-link chain`,
    links: Array.from({ length: links }, (_, i) => link(i)),
    effectors: [{ name: 'tip', link: `l${links - 1}` }],
    targets: [{ effector: 'tip', position: [10, 20, 0] }],
  });
const chainText = chain(LINKS);
// Each ccd solver holds about 4.7 MB (its copy of the model and its workspace): about 450 fill 2 GiB; 2,000 would
// hold 9 GB, so a heap that never refused would fail the test instead of running on.
const MOST_SOLVERS = 2000;
const OUT_OF_MEMORY =
  /^out of memory while [a-z ]+ \(the module's heap is \d+ MiB and could not grow; README, "Reliability", lists the limits of one request\)$/;

/** What `call` did: { value } or { error } (whatever was thrown). */
function attempt(call) {
  try {
    return { value: call() };
  } catch (error) {
    return { error };
  }
}

/** A call on a full heap either works or throws an Error saying it ran out of memory. */
function worksOrOutOfMemory(name, call) {
  const { value, error } = attempt(call);
  if (error === undefined) return value;
  assert.ok(error instanceof Error, `${name}: threw ${typeof error} ${String(error)}, not an Error`);
  assert.match(error.message, /^out of memory while /, `${name}: ${error.message}`);
  assert.doesNotMatch(error.message, /bad_alloc/);
  return undefined;
}

test('a heap filled to its limit: allocation failures are Errors naming the work, and the module works after', (t) => {
  // A first cycle, so the baseline includes what the module allocates once (its caches), not per call.
  const warm = ik.loadScene(twoLink());
  warm.createSolver({ targets: [{ effector: 'hand', position: [1, 0.5, 0] }] }).dispose();
  warm.dispose();
  const baseline = { live: ik.liveObjects(), heap: ik.heapBytes() };

  const scene = ik.loadScene(chainText);
  const pose = Float64Array.from({ length: LINKS }, (_, i) => Math.sin(i) * 0.01);
  const fkBefore = scene.forwardKinematics(pose);
  const tipBefore = Array.from(fkBefore.effectors.subarray(0, 7));

  const kept = [];
  let failure;
  const started = performance.now();
  while (kept.length < MOST_SOLVERS) {
    const { value, error } = attempt(() => scene.createSolver({ method: 'ccd' }));
    if (error !== undefined) {
      failure = error;
      break;
    }
    kept.push(value);
  }
  const seconds = (performance.now() - started) / 1000;
  t.diagnostic(
    `${kept.length} solvers (${(ik.heapBytes() / 2 ** 20).toFixed(0)} MiB in use) in ${seconds.toFixed(1)} s`,
  );
  assert.ok(failure !== undefined, `${MOST_SOLVERS} solvers of ${LINKS} links were built: the heap never ran out`);
  assert.ok(failure instanceof Error, `threw ${typeof failure} ${String(failure)}, not an Error`);
  assert.match(failure.message, OUT_OF_MEMORY);
  assert.match(failure.message, /^out of memory while building the solver /);
  assert.equal(ik.liveObjects(), baseline.live + 1 + kept.length, 'the refused solver left nothing alive');

  // On the full heap: more of the same, the scene's calls, a new scene (its 1.2 MB of text does not fit).
  for (let i = 0; i < 3; i++) {
    const again = attempt(() => scene.createSolver({ method: 'ccd' }));
    if (again.value) kept.push(again.value);
    else assert.match(again.error.message, OUT_OF_MEMORY);
  }
  // toJSON writes the whole scene (about 1.9 MB of text). With the emulated exceptions its third try aborted the
  // module. Written through a JSON document, it aborted the module whenever its first allocation failure fell in one
  // of the document's destructors (nlohmann's allocate and are noexcept): the sixth try in a row here, and the first
  // once small scenes fill the room of a disposed solver (the failures then fall elsewhere in the writing).
  let refused = 0;
  for (let i = 0; i < 10; i++) {
    if (worksOrOutOfMemory(`toJSON, try ${i + 1}`, () => scene.toJSON()) === undefined) refused++;
  }
  assert.equal(refused, 10, 'every toJSON on the full heap fails (else this part tests nothing)');
  kept.pop().dispose();
  const fillers = [];
  for (;;) {
    const filler = attempt(() => ik.loadScene(twoLink()));
    if (filler.error !== undefined) {
      // Refused in the JS face (its text does not fit) or in the module: either way the heap's size as it is.
      assert.match(filler.error.message, /^out of memory while .+ \(the module's heap is \d+ MiB and could not grow; /);
      break;
    }
    fillers.push(filler.value);
  }
  t.diagnostic(`${fillers.length} small scenes in the room of a disposed solver`);
  for (let i = 0; i < 10; i++) {
    if (worksOrOutOfMemory(`toJSON among small scenes, try ${i + 1}`, () => scene.toJSON()) === undefined) refused++;
  }
  t.diagnostic(`${refused} of 20 toJSON calls on the full heap failed as Errors, the module usable after each`);
  // runBenchmark as the room grows (5 small scenes disposed before each try): its results (3,000 solutions) were
  // built as nlohmann documents, whose destructors allocate (as above); now written as text. Each try fails as an
  // Error naming the work, until one returns every solution.
  const set = {
    scene: twoLink(),
    seed: [0.1, 0.1],
    targets: Array.from({ length: 3000 }, (_, i) => ({ position: [1 + 0.0001 * i, 0.5, 0] })),
    positionOnly: true,
  };
  let benchRefused = 0;
  while (fillers.length > 500) {
    for (const filler of fillers.splice(-5)) filler.dispose();
    const run = worksOrOutOfMemory(`runBenchmark, ${fillers.length} small scenes left`, () => ik.runBenchmark(set));
    if (run === undefined) benchRefused++;
    else {
      assert.equal(run.solutions.length, 3000);
      break;
    }
  }
  t.diagnostic(`${benchRefused} runBenchmark calls of 3,000 targets refused before one fitted`);
  assert.ok(benchRefused > 0, 'the first runBenchmark fitted (this part tests nothing)');
  // Reading on a heap with a little more room each time (25 small scenes disposed before each try): a 2,000-link
  // chain (240 kB of text) whose text fits and whose document at first does not. While the reader built the document
  // with nlohmann's builder, an object growing copied its members and destroyed the old ones (those destructors
  // allocate, as above), and a failure there aborted the module; and so did destroying a big document afterwards.
  const midText = chain(2000);
  let refusedLoads = 0;
  while (fillers.length) {
    for (const filler of fillers.splice(-25)) filler.dispose();
    const loaded = worksOrOutOfMemory(`loadScene of 2,000 links, ${fillers.length} small scenes left`, () =>
      ik.loadScene(midText),
    );
    if (loaded === undefined) refusedLoads++;
    else {
      loaded.dispose();
      break;
    }
  }
  t.diagnostic(`${refusedLoads} loadScene calls of 2,000 links refused before one fitted`);
  assert.ok(refusedLoads > 0, 'the first loadScene of 2,000 links fitted (this part tests nothing)');
  worksOrOutOfMemory('forwardKinematics', () => scene.forwardKinematics(pose));
  worksOrOutOfMemory('defaultPose', () => scene.defaultPose());
  worksOrOutOfMemory('loadScene', () => ik.loadScene(chainText)?.dispose());
  worksOrOutOfMemory('a small scene', () => {
    const small = ik.loadScene(twoLink());
    try {
      const solver = small.createSolver({ targets: [{ effector: 'hand', position: [1, 0.5, 0] }] });
      try {
        return solver.solve().status;
      } finally {
        solver.dispose();
      }
    } finally {
      small.dispose();
    }
  });

  for (const filler of fillers) filler.dispose();
  for (const solver of kept) solver.dispose();
  assert.equal(ik.liveObjects(), baseline.live + 1);

  // After: the same frames as before, a solver on the big scene, another copy of it, and a solve to convergence.
  const fkAfter = scene.forwardKinematics(pose);
  assert.deepEqual(Array.from(fkAfter.effectors.subarray(0, 7)), tipBefore);
  assert.deepEqual(fkAfter.links, fkBefore.links);
  const big = scene.createSolver({ method: 'ccd', maxIterations: 3 });
  assert.ok(Number.isFinite(big.step().error));
  big.dispose();
  const copy = ik.loadScene(chainText);
  assert.equal(copy.links.length, LINKS);
  copy.dispose();
  scene.dispose();
  const small = ik.loadScene(twoLink());
  const solver = small.createSolver({ targets: [{ effector: 'hand', position: [1, 0.5, 0] }] });
  assert.equal(solver.solve().status, 'converged');
  solver.dispose();
  small.dispose();

  assert.equal(ik.liveObjects(), baseline.live, 'every object freed');
  // Every byte comes back: a failure anywhere unwinds through destructors (WebAssembly exceptions in every file;
  // with the JS emulation confined to the readers, 3.4 to 6.4 MB stayed allocated after the fill).
  const residue = ik.heapBytes() - baseline.heap;
  t.diagnostic(`heap in use ${residue} bytes above the baseline after the fill and the disposals`);
  assert.ok(residue <= 4096, `${residue} bytes stay allocated`);
});
