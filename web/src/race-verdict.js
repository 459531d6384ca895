// The verdict of a race between two solvers: which reaches the tolerance first in time, both run to the same stop rule
// from the same start. Iteration counts are not compared across methods: an iteration of CCD (a sweep over every
// joint) and one of LM (a factorisation) cost different amounts, so the page times fresh solves of each.
import { formatNumber } from './elements.js';

// Solves are timed in batches long enough for the browser's clock (coarsened to 0.1 ms without cross-origin
// isolation), and the fastest batch counts: a batch the machine interrupted says nothing about the method.
const BATCH_MS = 2;
const MAX_BATCH = 256;
const BATCHES = 5;

/** Time per fresh solve() of `run`'s method, options and targets from its start pose, and its outcome. */
export function timeSolve(scene, run) {
  const { options, targets } = run.solver;
  const solver = scene.createSolver({ ...options, targets, pose: run.start, recordTrace: false });
  const batch = (size) => {
    const t0 = performance.now();
    for (let i = 0; i < size; i++) {
      solver.reset(run.start);
      solver.solve();
    }
    return performance.now() - t0;
  };
  try {
    const result = solver.solve(); // untimed: compiled code and warm caches for the timed batches; its outcome
    let size = 1;
    while (size < MAX_BATCH && batch(size) < BATCH_MS) size *= 2;
    const fastest = Math.min(...Array.from({ length: BATCHES }, () => batch(size)));
    return { ms: fastest / size, status: result.status, iterations: result.iterations };
  } finally {
    solver.dispose();
  }
}

const ms = (value) => `${formatNumber(value, 3)} ms`;

/** A run's stop rule in words (the solver panel gives B the parameters of A that every method reads). */
function stopRule({ positionTolerance, orientationTolerance, maxIterations, timeBudgetMs }) {
  const budget = timeBudgetMs > 0 ? `, ${formatNumber(timeBudgetMs, 3)} ms budget` : '';
  return `tolerance ${positionTolerance} / ${orientationTolerance} rad, at most ${maxIterations} iterations${budget}`;
}

/**
 * The race of runs `a` and `b` (solver-runner.js) in words, by time to tolerance: null until both have stopped.
 * `timings` caches timeSolve per run for as long as its start pose and targets stay, so a race is timed once.
 */
export function raceVerdict(scene, a, b, timings = new WeakMap()) {
  if (!a || !b || !a.done || !b.done) return null;
  const timed = (run) => {
    const problem = JSON.stringify([Array.from(run.start), run.solver.targets]);
    if (timings.get(run)?.problem !== problem) timings.set(run, { problem, ...timeSolve(scene, run) });
    return timings.get(run);
  };
  const [ta, tb] = [timed(a), timed(b)];
  const line = (tag, run, t) =>
    t.status === 'converged'
      ? `${tag} ${run.method} ${ms(t.ms)} (${t.iterations} iterations)`
      : `${tag} ${run.method} did not reach it (${t.status} after ${ms(t.ms)})`;
  const both = `${line('A', a, ta)}; ${line('B', b, tb)}`;
  const [ra, rb] = [stopRule(a.solver.options), stopRule(b.solver.options)];
  const rules = ra === rb ? `same stop rule (${ra})` : `different stop rules (A: ${ra}; B: ${rb})`;
  const rule = `Time to tolerance, ${rules}, fastest of ${BATCHES} timed batches of fresh solves`;
  const converged = [ta, tb].map((t) => t.status === 'converged');
  let winner;
  if (converged[0] && converged[1]) {
    const [fast, slow, tag] = ta.ms <= tb.ms ? [ta, tb, 'A'] : [tb, ta, 'B'];
    winner = `${tag} first, ${formatNumber(slow.ms / fast.ms, 2)}\u00d7 faster.`;
  } else if (converged[0] || converged[1]) winner = `${converged[0] ? 'A' : 'B'} wins: only it reached the tolerance.`;
  else winner = 'Neither reached the tolerance.';
  return `${rule}: ${both}. ${winner}`;
}
