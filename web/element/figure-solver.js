// A figure's solver: one method and its parameters (the `solver` and `solver-params` attributes, or setSolver), in
// the place the playground's solver panel takes in IkSession, without the panel's controls. It shows the run's state
// in words (the `status` control) and drives the Play button's label.
import { h } from '../src/elements.js';
import { describeRun } from '../src/solver-status.js';

// The page records every step itself, so solve()'s trace option has nothing to show here (as in the panel).
const PAGE_RECORDS = new Set(['recordTrace']);

export class FigureSolver extends EventTarget {
  /**
   * `status`: the element the run's state is written into; `playButton`: the Play/Pause button; `otherwise()`: the
   * status line's text outside IK mode (null in IK mode).
   */
  constructor(ik, status, playButton, otherwise) {
    super();
    this.otherwise = otherwise;
    this.methods = new Map(ik.solverMethods.map((m) => [m.name, m]));
    this.status = status;
    this.playButton = playButton;
    this.params = { method: 'dls' };
    this.chosen = {};
    this.solutionText = '';
  }

  #method(name) {
    const method = this.methods.get(name);
    if (!method) throw new Error(`solver: unknown method "${name}" (allowed: ${[...this.methods.keys()].join(', ')})`);
    return method;
  }

  get method() {
    return this.#method(this.params.method);
  }

  /** Method and parameters from a scene's solver section, the attributes or setSolver. */
  setSection(section = {}) {
    const { method = this.params.method, ...rest } = section;
    this.#method(method);
    this.params = { method };
    this.chosen = structuredClone(rest);
  }

  section() {
    return { method: this.params.method, ...structuredClone(this.chosen) };
  }

  /**
   * The solver options of a section: every parameter its method reads (the method's own default where none was
   * chosen), so that nothing of the solver section the scene was loaded with outlives the figure's choice.
   */
  paramsFor({ method: name = this.params.method, ...chosen }) {
    const method = this.#method(name);
    const params = { method: method.name, nullspaceGains: [], restPose: [] };
    for (const p of method.parameters)
      if (p.kind !== 'numbers' && !PAGE_RECORDS.has(p.name)) params[p.name] = p.default;
    return Object.assign(params, chosen);
  }

  /** One run (no race in a figure). */
  specs() {
    return [{ method: this.params.method, params: this.paramsFor(this.section()) }];
  }

  setPlaying(playing) {
    if (!this.playButton) return;
    this.playButton.textContent = playing ? '\u275a\u275a Pause' : '\u25b6 Play';
    this.playButton.setAttribute('aria-pressed', String(playing));
  }

  showAnnulus() {}

  /** The two-link arm's solution count for its target, in the status line. */
  showSolutionCase(c) {
    this.solutionText = c ? `${c.word} ${c.text}` : '';
  }

  showStatus(runs, scene, error) {
    const other = this.otherwise();
    if (other !== null) {
      this.status.className = 'status';
      delete this.status.dataset.status;
      return this.status.replaceChildren(h('span', {}, other));
    }
    if (error) {
      this.status.className = 'status error';
      this.status.replaceChildren(h('b', {}, 'Cannot solve'), h('span', {}, String(error.message ?? error)));
      return;
    }
    const [run] = runs;
    if (!run) return this.status.replaceChildren();
    const { word, text } = describeRun(run, scene);
    this.status.className = `status ${run.status}`;
    this.status.dataset.status = run.status;
    this.status.replaceChildren(
      h('span', { class: 'tag' }, run.method),
      h('b', {}, word),
      h('span', {}, text),
      this.solutionText ? h('span', { class: 'solutions' }, this.solutionText) : '',
    );
  }
}
