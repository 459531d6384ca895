// Runs one or two solvers (a race) on the current scene: single steps, play at a rate, solve to a stop, all in slices
// that keep each frame within its budget. Records every iteration (error and pose) for the plot and the scrubber.
import { TERMINAL } from './solver-status.js';

/** One competitor: a core Solver and the iterations it has recorded. */
class SolverRun {
  constructor(scene, { method, params, targets, pose }) {
    this.method = method;
    this.solver = scene.createSolver({ ...params, method, targets, pose });
    this.start = Float64Array.from(pose);
    this.#restart();
  }

  // Iteration 0 is the core's own report: the weighted error over the enabled targets, the steps' scale, and a
  // status that is already `converged` when the start pose reaches the targets.
  #restart() {
    const report = this.solver.report();
    const { error, errors, status } = report;
    this.trace = [{ n: 0, iteration: 0, error, errors, pose: Float64Array.from(this.start), status }];
    this.status = status;
    this.last = report;
    this.solutions = null;
    this.nearestReachable = null;
  }

  get pose() {
    return this.trace[this.trace.length - 1].pose;
  }

  get done() {
    return TERMINAL.has(this.status);
  }

  /** One iteration (analytic2 solves in closed form and keeps both elbows). */
  step() {
    if (this.method === 'analytic2') return this.#analytic();
    const report = this.solver.step();
    this.#record(report);
    return report;
  }

  #analytic() {
    const result = this.solver.solve();
    const report = { ...result, iteration: result.iterations, stepNorm: 0, delta: new Float64Array(0), atLimit: [] };
    this.solutions = result.solutions;
    this.nearestReachable = result.nearestReachable ?? null;
    this.#record(report);
    return report;
  }

  #record(report) {
    this.last = report;
    this.status = report.status;
    const pose = Float64Array.from(report.pose ?? this.solver.pose());
    this.trace.push({
      n: this.trace.length,
      iteration: report.iteration,
      error: report.error,
      errors: report.errors,
      pose,
      status: report.status,
    });
  }

  /** New targets, going on from the current pose: the core restarts its count there (converged if reached). */
  setTargets(targets) {
    this.solver.setTargets(targets);
    this.last = this.solver.report();
    this.status = this.last.status;
  }

  reset(pose) {
    this.start = Float64Array.from(pose);
    this.solver.reset(this.start);
    this.#restart();
  }

  dispose() {
    this.solver.dispose();
  }
}

export class SolverRunner extends EventTarget {
  constructor() {
    super();
    this.runs = [];
    this.playing = false;
    this.rate = 20; // iterations per second while playing
    this.budgetMs = 8; // solver time per frame
    this.msPerFrame = 0;
    this.error = null;
    this.#credit = 0;
  }

  #credit;
  #solving = null;
  #lastTick = 0;

  /** New solvers for `specs` = [{ method, params }] (two for a race) over `scene` from `pose`. */
  configure(scene, specs, targets, pose) {
    this.dispose();
    this.error = null;
    try {
      this.runs = specs.map((spec) => new SolverRun(scene, { ...spec, targets, pose }));
    } catch (error) {
      this.dispose();
      this.error = error;
    }
    this.#changed('configure');
  }

  get primary() {
    return this.runs[0] ?? null;
  }

  get done() {
    return this.runs.every((r) => r.done);
  }

  /** Exactly one iteration of every solver still running. */
  step() {
    const reports = this.runs.map((run) => (run.done ? null : run.step()));
    this.#changed('step');
    return reports;
  }

  play() {
    this.playing = true;
    this.#lastTick = performance.now();
    this.#changed('play');
  }

  pause() {
    this.playing = false;
    this.#changed('pause');
  }

  /** Runs every solver to a stop, in slices of `budgetMs` per frame; resolves when all have stopped. */
  solve() {
    if (this.#solving) return this.#solving;
    let resolve;
    this.#solving = new Promise((r) => (resolve = r));
    const slice = () => {
      const t0 = performance.now();
      while (!this.done && performance.now() - t0 < this.budgetMs)
        for (const run of this.runs) if (!run.done) run.step();
      this.msPerFrame = performance.now() - t0;
      if (this.done || !this.runs.length) {
        this.#solving = null;
        resolve(this.runs.map((r) => r.last));
      } else requestAnimationFrame(slice);
      this.#changed('step');
    };
    slice();
    return this.#solving ?? Promise.resolve(this.runs.map((r) => r.last));
  }

  get solving() {
    return this.#solving !== null;
  }

  /** Called once per animation frame: while playing, runs the iterations due at `rate`, within the budget. */
  tick(now) {
    if (!this.playing || this.#solving || this.done) {
      this.#lastTick = now;
      return;
    }
    this.#credit = Math.min(this.#credit + ((now - this.#lastTick) / 1000) * this.rate, Math.max(1, this.rate / 10));
    this.#lastTick = now;
    if (this.#credit < 1) return;
    const t0 = performance.now();
    let stepped = false;
    while (this.#credit >= 1 && !this.done && performance.now() - t0 < this.budgetMs) {
      for (const run of this.runs) if (!run.done) run.step();
      this.#credit -= 1;
      stepped = true;
    }
    this.msPerFrame = performance.now() - t0;
    if (stepped) this.#changed('step');
  }

  /** New targets for every solver; they go on from their current poses (live re-solve while playing). */
  setTargets(targets) {
    try {
      for (const run of this.runs) run.setTargets(targets);
      this.error = null;
    } catch (error) {
      this.error = error;
    }
    this.#changed('targets');
  }

  /** Back to the start pose (or a new one). */
  reset(pose) {
    for (const run of this.runs) run.reset(pose ?? run.start);
    this.#changed('reset');
  }

  #changed(reason) {
    this.dispatchEvent(new CustomEvent('update', { detail: { reason } }));
  }

  dispose() {
    for (const run of this.runs) run.dispose();
    this.runs = [];
  }
}
