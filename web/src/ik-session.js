// Inverse kinematics mode: the targets drive the solvers; their recorded iterations drive the view (pose, ghosts, race
// competitor, elbow solutions), the plot, the Jacobian tables, the manipulability ellipsoid and the HUD.
import { SolverRunner } from './solver-runner.js';
import { STATUS_WORDS } from './solver-status.js';
import { OVERLAY_COLORS } from './scene-view.js';
import { raceVerdict } from './race-verdict.js';
import { twoLinkGeometry, annulusObject, ellipsoidObject, placeEllipsoid, solutionCount } from './overlays.js';

const GHOSTS = 6;
const hex = (c) => `#${c.toString(16).padStart(6, '0')}`;

export class IkSession {
  constructor({ app, view, panel, plot, jacobian, posePanel, scrubber, hud }) {
    Object.assign(this, { app, view, panel, plot, jacobian, posePanel, scrubber, hud });
    this.runner = new SolverRunner();
    this.scrub = 0; // index into the primary run's trace
    this.follow = true; // the scrubber stays at the latest iteration
    this.options = { ghosts: true, ellipsoid: true, annulus: true };
    this.dirty = false;
    this.#jacobianTime = 0;

    app.addEventListener('scene', () => this.configure());
    app.addEventListener('mode', () => this.#modeChanged());
    app.addEventListener('pose', (e) => {
      if (e.detail.source === 'slider' && app.mode === 'ik') {
        this.runner.reset(app.pose);
        this.follow = true;
      }
    });
    app.addEventListener('targets', () => {
      this.view.setTargets(this.app.targets, this.view.activeTarget, this.app.mode === 'ik');
      this.runner.setTargets(this.app.targets);
      this.#solutionCase();
    });
    view.addEventListener('target-move', (e) => {
      const { index, ...value } = e.detail;
      app.setTargetValue(index, value);
    });
    view.addEventListener('target-commit', () => app.document.commit());
    panel.addEventListener('step', () => this.step());
    panel.addEventListener('play-toggle', () => (this.runner.playing ? this.pause() : this.play()));
    panel.addEventListener('solve', () => this.solve());
    panel.addEventListener('reset', () => this.reset());
    panel.addEventListener('rate', (e) => (this.runner.rate = e.detail));
    panel.addEventListener('change', () => {
      this.app.setSolver(panel.section());
      this.configure({ keepSection: true });
    });
    this.runner.addEventListener('update', (e) => {
      if (this.follow || e.detail.reason === 'configure' || e.detail.reason === 'reset') this.scrub = this.#lastIndex();
      this.dirty = true;
      this.panel.setPlaying(this.runner.playing);
    });
  }

  #jacobianTime;
  #raceTimings = new WeakMap(); // per run: its timed fresh solve (race-verdict.js)
  #ghosts = []; // the trace entries the ghosts show
  #shown = { entry: null, pose: null }; // the trace entry the figure shows, and the pose array it set
  #raceEntry = null; // the trace entry the race competitor shows

  #lastIndex() {
    return Math.max(0, (this.runner.primary?.trace.length ?? 1) - 1);
  }

  /** New solvers for the current scene, targets and pose (after an edit, a preset, a parameter change). */
  configure({ keepSection = false } = {}) {
    const { app } = this;
    if (!keepSection) this.panel.setSection(app.doc.solver ?? {});
    const start = app.mode === 'ik' && this.runner.primary ? this.runner.primary.start : app.pose;
    const poseOk = start.length === app.scene.dof;
    this.runner.configure(
      app.scene,
      this.panel.specs(app.scene, poseOk ? start : app.pose),
      app.targets,
      poseOk ? start : app.pose,
    );
    this.follow = true;
    this.view.setTargets(app.targets, 0, app.mode === 'ik');
    this.#annulus();
    this.dirty = true;
  }

  #modeChanged() {
    const ik = this.app.mode === 'ik';
    if (!ik) this.pause();
    this.view.setTargets(this.app.targets, this.view.activeTarget ?? 0, ik);
    if (ik) {
      this.runner.reset(this.app.pose);
      this.follow = true;
    } else {
      this.view.clearGhosts();
      for (const key of ['raceB', 'solutionA', 'solutionB', 'ellipsoid']) this.view.setOverlay(key, null);
    }
    this.#annulus();
    this.dirty = true;
  }

  #annulus() {
    const { scene } = this.app;
    const twoLink = twoLinkGeometry(scene);
    this.panel.showAnnulus(twoLink);
    const geometry = this.app.mode === 'ik' && this.options.annulus ? twoLink : null;
    this.view.setOverlay('annulus', geometry ? annulusObject(geometry) : null);
    this.annulus = geometry ? { inner: geometry.inner, outer: geometry.outer } : null;
    this.twoLink = twoLink;
    this.#solutionCase();
  }

  /** The two-link arm's solution count for its target, in words beside the annulus. */
  #solutionCase() {
    const target = this.app.targets.find((t) => t.enabled !== false && t.position);
    const c = this.twoLink && target ? solutionCount(this.app.scene, this.twoLink, target.position) : null;
    this.panel.showSolutionCase(c);
    const words = { 0: 'none (outside)', 1: 'one (boundary)', 2: 'two (inside)', Infinity: 'infinitely many' };
    this.hud.set({ solutions: c && this.app.mode === 'ik' ? words[c.count] : null });
  }

  step() {
    this.follow = true;
    const reports = this.runner.step();
    return reports[0];
  }

  play() {
    this.follow = true;
    this.runner.play();
  }

  pause() {
    this.runner.pause();
  }

  async solve() {
    this.follow = true;
    const [result] = await this.runner.solve();
    return result;
  }

  reset() {
    this.runner.reset();
    this.follow = true;
  }

  /**
   * Called per animation frame: runs the solvers' slice and redraws what changed. A frame without a new step does
   * nothing but, when due, the Jacobian tables that the last step's display left for later (at most ten a second).
   */
  tick(now) {
    this.runner.tick(now);
    // While the solvers play or solve, a software renderer draws the view's frames lighter (scene-view.js); the step
    // that stops them is drawn in full.
    this.view.setMoving('solver', (this.runner.playing && !this.runner.done) || this.runner.solving);
    if (this.dirty) this.display(now);
    else if (this.#analysisDue && (now - this.#jacobianTime > 100 || !this.runner.playing)) this.#analyze(now);
  }

  scrubTo(index) {
    this.scrub = index;
    this.follow = index >= this.#lastIndex();
    this.dirty = true;
  }

  display(now = performance.now()) {
    this.dirty = false;
    const { app, runner, view } = this;
    const [a, b] = runner.runs;
    this.panel.showStatus(runner.runs, app.scene, runner.error, raceVerdict(app.scene, a, b, this.#raceTimings));
    if (app.mode !== 'ik') return;
    if (!a) {
      this.hud.set({ status: 'error', iteration: 0, error: null });
      return;
    }
    const k = Math.min(this.scrub, a.trace.length - 1);
    const entry = a.trace[k];
    // The pose is shown again only when the iteration shown changed (or something else showed another pose).
    if (entry !== this.#shown.entry || app.pose !== this.#shown.pose) {
      app.setPose(entry.pose, 'solver');
      this.#shown = { entry, pose: app.pose };
    }
    // Ghost poses: earlier iterations, evenly spread over the ones before the scrubbed one: 0, s, 2s, ... below k
    // with s = ceil(k / GHOSTS), so that a step adds one ghost or none and the others move only when s grows. A
    // recorded iteration's pose never changes, so its FK is computed once (kept on the entry) and the view redraws
    // only the ghosts whose entry changed.
    const fkOf = (e) => (e.fk ??= app.scene.forwardKinematics(e.pose));
    const picks = [];
    if (this.options.ghosts && k > 0) {
      const stride = Math.ceil(k / GHOSTS);
      for (let i = 0; i < k; i += stride) picks.push(a.trace[i]);
    }
    const shown = view.ghosts.length === this.#ghosts.length; // the view drops its ghosts with a new scene or mode
    if (!shown || picks.length !== this.#ghosts.length || picks.some((e, i) => e !== this.#ghosts[i])) {
      this.#ghosts = picks;
      if (picks.length) view.setGhosts(picks.map(fkOf));
      else view.clearGhosts();
    }
    if (b) {
      const entryB = b.trace[Math.min(k, b.trace.length - 1)];
      if (entryB !== this.#raceEntry || !view.extra.raceB)
        view.setFigure('raceB', fkOf(entryB), OVERLAY_COLORS.raceB, `B \u00b7 ${b.method}`);
      this.#raceEntry = entryB;
    } else {
      view.setOverlay('raceB', null);
      this.#raceEntry = null;
    }
    const solutions = a.solutions && k > 0 ? a.solutions : null;
    if (solutions?.length === 2) {
      view.setFigure('solutionA', app.scene.forwardKinematics(solutions[0]), OVERLAY_COLORS.solutionA, 'elbow 1');
      view.setFigure('solutionB', app.scene.forwardKinematics(solutions[1]), OVERLAY_COLORS.solutionB, 'elbow 2');
    } else {
      view.setOverlay('solutionA', null);
      view.setOverlay('solutionB', null);
    }
    const atLimit = k === a.trace.length - 1 ? (a.last?.atLimit ?? []) : [];
    view.figure.setAtLimit(atLimit.map((i) => app.scene.joints[i]?.link));
    this.posePanel.setAtLimit(atLimit);
    this.plot.update(
      runner.runs.map((run, i) => ({
        label: `${'AB'[i]} ${run.method}`,
        color: hex(i ? OVERLAY_COLORS.raceB : OVERLAY_COLORS.raceA),
        errors: run.trace.map((t) => t.error),
      })),
    );
    this.scrubber.show({
      caption: 'iteration',
      min: 0,
      max: a.trace.length - 1,
      step: 1,
      value: k,
      label: `${entry.iteration} / ${a.trace[a.trace.length - 1].iteration}`,
      onInput: (i) => this.scrubTo(i),
      onPlay: () => (this.runner.playing ? this.pause() : this.play()),
    });
    this.scrubber.setPlaying(runner.playing);
    const word = STATUS_WORDS[a.status];
    // At the latest iteration the HUD shows where the solver stands now: a target moved while paused changes the
    // error without an iteration (the runner's last report is then the core's report()).
    const error = k === a.trace.length - 1 ? (a.last?.error ?? entry.error) : entry.error;
    this.hud.set({ status: a.status, word, iteration: entry.iteration, error, ms: runner.msPerFrame });
    // The ellipsoid follows every step it belongs to (drawn in the same render); the Jacobian tables are rebuilt
    // at most ten times a second while iterating, and a frame that only catches them up draws nothing.
    const current = k === a.trace.length - 1;
    const report = current ? this.#jacobianReport(a) : null;
    if (report) this.#ellipsoid(report);
    this.#analysisDue = current;
    if (now - this.#jacobianTime > 100 || !runner.playing) this.#analyze(now, report);
  }

  #analysisDue = false;

  /** The Jacobian tables for the latest iteration (`report`: its solver.jacobian(), taken now if not given). */
  #analyze(now, report = null) {
    this.#analysisDue = false;
    this.#jacobianTime = now;
    const a = this.runner.primary;
    if (this.app.mode !== 'ik' || !a || Math.min(this.scrub, a.trace.length - 1) !== a.trace.length - 1) return;
    report ??= this.#jacobianReport(a);
    if (report) this.jacobian.show(report, this.app.scene);
  }

  /** The run's solver.jacobian() now, or null with the reason in the Jacobian tab. */
  #jacobianReport(run) {
    try {
      return run.solver.jacobian();
    } catch (error) {
      this.jacobian.clear(`No Jacobian: ${error.message}`);
      return null;
    }
  }

  /** The manipulability ellipsoid at the effector, from `report`. */
  #ellipsoid(report) {
    if (this.options.ellipsoid && report.ellipsoid) {
      const shown = this.view.extra.ellipsoid;
      if (shown?.userData.ellipsoid) (placeEllipsoid(shown, report.ellipsoid, 0.12), this.view.requestRender());
      else this.view.setOverlay('ellipsoid', ellipsoidObject(report.ellipsoid, 0.12));
    } else this.view.setOverlay('ellipsoid', null);
  }

  /** What window.ikplay.state() reports. */
  state() {
    const a = this.runner.primary;
    const last = a?.trace[a.trace.length - 1];
    return {
      iteration: a?.solver.iteration ?? 0,
      error: last?.error ?? null,
      status: a?.status ?? 'running',
      pose: Array.from(this.app.mode === 'ik' && a ? a.pose : this.app.pose),
      solver: a?.method ?? this.panel.params.method,
      playing: this.runner.playing,
      mode: this.app.mode,
    };
  }
}
