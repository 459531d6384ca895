// The solver controls: method and its parameters (lil-gui), a second solver for a race, Step / Play-Pause / Solve /
// Reset with the play rate, and the status in words.
import GUI from 'lil-gui';
import { h, formatNumber } from './elements.js';

export const METHOD_LABELS = {
  analytic2: 'Analytic two-link (closed form)',
  transpose: 'Jacobian transpose',
  pinv: 'Pseudoinverse J\u207a (LU)',
  'pinv-svd': 'Pseudoinverse J\u207a (SVD)',
  dls: 'Damped least squares',
  sdls: 'Selectively damped LS',
  lm: 'Levenberg\u2013Marquardt',
  ccd: 'Cyclic coordinate descent',
  fabrik: 'FABRIK',
};

const NULLSPACE = ['nullspaceGain', 'restPoseKind'];
const STEP = ['stepSize', 'maxJointStep', 'maxTargetDistance'];
/** Which parameters each method reads, besides the common ones. */
const METHOD_PARAMS = {
  analytic2: [],
  transpose: [...STEP, ...NULLSPACE],
  pinv: [...STEP, ...NULLSPACE],
  'pinv-svd': ['svdCutoff', ...STEP, ...NULLSPACE],
  dls: ['damping', 'adaptiveDamping', 'adaptiveThreshold', ...STEP, ...NULLSPACE],
  sdls: ['maxJointStep', 'stepSize', ...NULLSPACE],
  lm: ['damping', 'maxRestarts', 'timeBudgetMs', 'seed'],
  ccd: [],
  fabrik: [],
};
const COMMON = ['maxIterations', 'positionTolerance', 'orientationTolerance', 'limits'];

const CONTROLS = {
  damping: { args: [0, 2, 0.001], name: 'damping \u03bb' },
  adaptiveDamping: { name: 'adaptive \u03bb' },
  adaptiveThreshold: { args: [0, 1, 0.01], name: 'adaptive threshold' },
  svdCutoff: { name: 'SVD cutoff' },
  stepSize: { args: [0.01, 1, 0.01], name: 'Euler step h' },
  maxJointStep: { args: [0, 1, 0.01], name: 'max joint step (0: off)' },
  maxTargetDistance: { args: [0, 2, 0.01], name: 'max target distance (0: off)' },
  nullspaceGain: { args: [0, 1, 0.01], name: 'null-space gain \u03b1' },
  restPoseKind: { args: [['zero', 'mid-limits', 'start pose']], name: 'rest pose \u03b8_rest' },
  maxRestarts: { args: [0, 200, 1], name: 'random restarts' },
  timeBudgetMs: { args: [0, 50, 1], name: 'time budget ms (0: none)' },
  seed: { args: [0, 1000, 1], name: 'random seed' },
  maxIterations: { args: [1, 2000, 1], name: 'max iterations' },
  positionTolerance: { name: 'position tolerance' },
  orientationTolerance: { name: 'orientation tolerance (rad)' },
  limits: { args: [['clamp', 'nullspace', 'off']], name: 'joint limits' },
};

const STATUS_TEXT = {
  running: 'Running',
  converged: 'Converged',
  unreachable: 'Unreachable',
  'max-iterations': 'Iteration cap reached',
  singular: 'Singular',
  timeout: 'Time budget spent',
};

/** The status of one run in words, for the panel and the HUD. */
export function describeRun(run, scene, options) {
  if (!run) return { word: '\u2014', text: '' };
  const last = run.trace[run.trace.length - 1];
  const err = formatNumber(last.error, 6);
  const atLimit = (run.last?.atLimit ?? []).map((i) => `\u03b8${i + 1} ${scene.joints[i]?.name ?? ''}`.trim());
  const word = STATUS_TEXT[run.status] ?? run.status;
  const limits = atLimit.length ? ` At a joint limit: ${atLimit.join(', ')}.` : '';
  switch (run.status) {
    case 'converged':
      return { word, text: `Within tolerance after ${last.iteration} iterations; error ${err}.${limits}` };
    case 'unreachable': {
      const near = run.nearestReachable ? ` Nearest reachable point (${Array.from(run.nearestReachable, (v) => formatNumber(v, 3)).join(', ')}).` : '';
      return { word, text: `The target is out of reach; stalled at the closest approach, error ${err}.${near}${limits}` };
    }
    case 'max-iterations':
      return { word, text: `Stopped at ${options.maxIterations} iterations with error ${err}.${limits}` };
    case 'singular':
      return { word, text: `The Jacobian is singular here: no progress possible (error ${err}). Try damping (DLS) or move off the singular pose.` };
    case 'timeout':
      return { word, text: `The time budget ran out; error ${err}.${limits}` };
    default:
      return { word, text: last.iteration ? `Iteration ${last.iteration}, error ${err}.${limits}` : `Ready: error ${err}. Step, Play or Solve.` };
  }
}

export class SolverPanel extends EventTarget {
  constructor(container, ik) {
    super();
    this.ik = ik;
    this.defaults = ik.solverDefaults;
    this.methods = ik.solverMethods;
    this.params = { method: 'dls', ...this.#paramDefaults() };
    this.race = { enabled: false, method: 'ccd' };
    this.rate = 20;
    this.container = container;
    this.status = h('div', { class: 'status', role: 'status', 'aria-live': 'polite' });
    this.raceStatus = h('div', { class: 'status race' });
    this.playButton = h('button', { dataset: { action: 'play' }, onclick: () => this.#emit('play-toggle') }, '\u25b6 Play');
    const rate = h('input', {
      type: 'range',
      min: '1',
      max: '240',
      value: String(this.rate),
      'aria-label': 'iterations per second',
      oninput: (e) => {
        this.rate = Number(e.target.value);
        rateLabel.textContent = `${this.rate} it/s`;
        this.#emit('rate', this.rate);
      },
    });
    const rateLabel = h('span', { class: 'muted' }, `${this.rate} it/s`);
    const guiHost = h('div', { class: 'gui-host' });
    container.append(
      h(
        'div',
        { class: 'transport' },
        h('button', { class: 'primary', dataset: { action: 'step' }, title: 'exactly one iteration', onclick: () => this.#emit('step') }, 'Step'),
        this.playButton,
        h('button', { dataset: { action: 'solve' }, title: 'iterate to a stop', onclick: () => this.#emit('solve') }, 'Solve'),
        h('button', { dataset: { action: 'reset' }, title: 'back to the start pose', onclick: () => this.#emit('reset') }, 'Reset'),
      ),
      h('label', { class: 'rate' }, h('span', {}, 'rate'), rate, rateLabel),
      this.status,
      this.raceStatus,
      guiHost,
    );
    this.gui = new GUI({ container: guiHost, title: 'Solver' });
    this.#build();
  }

  #paramDefaults() {
    const d = this.defaults;
    const pick = Object.fromEntries([...COMMON, ...Object.keys(CONTROLS)].filter((k) => k in d).map((k) => [k, d[k]]));
    return { ...pick, nullspaceGain: 0, restPoseKind: 'zero' };
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }

  #build() {
    this.gui.controllersRecursive().forEach((c) => c.destroy());
    this.gui.foldersRecursive().forEach((f) => f.destroy());
    const options = Object.fromEntries(this.methods.map((m) => [METHOD_LABELS[m] ?? m, m]));
    this.gui.add(this.params, 'method', options).name('method').onChange(() => {
      this.#build();
      this.#emit('change');
    });
    const method = this.params.method;
    const keys = [...(METHOD_PARAMS[method] ?? []), ...COMMON];
    const params = this.gui.addFolder(`Parameters: ${METHOD_LABELS[method] ?? method}`);
    for (const key of keys) {
      if (!(key in this.params)) continue;
      const spec = CONTROLS[key] ?? {};
      params.add(this.params, key, ...(spec.args ?? [])).name(spec.name ?? key).onFinishChange(() => this.#emit('change'));
    }
    const race = this.gui.addFolder('Race a second solver').close();
    race.add(this.race, 'enabled').name('race').onChange(() => this.#emit('change'));
    race.add(this.race, 'method', options).name('second method').onChange(() => this.#emit('change'));
    if (this.race.enabled) race.open();
  }

  /** Sets method and parameters (from a preset's or a scene's solver section, or automation). */
  setSection(section = {}) {
    const { method, nullspaceGains, restPose, ...rest } = section;
    this.params = { ...this.params, ...this.#paramDefaults(), ...rest, method: method ?? this.params.method };
    if (typeof nullspaceGains === 'number') this.params.nullspaceGain = nullspaceGains;
    else if (Array.isArray(nullspaceGains) && nullspaceGains.length) this.params.nullspaceGain = nullspaceGains[0];
    this.#build();
  }

  /** The scene's solver section for the current settings: the method and what differs from the defaults. */
  section() {
    const { method, nullspaceGain, restPoseKind, ...rest } = this.params;
    const out = { method };
    for (const [k, v] of Object.entries(rest)) if (this.defaults[k] !== v) out[k] = v;
    if (nullspaceGain) out.nullspaceGains = nullspaceGain;
    return out;
  }

  /** Solver options for `method` over `scene` whose runs start at `start`. */
  options(scene, start, method = this.params.method) {
    const { nullspaceGain, restPoseKind, ...rest } = this.params;
    const options = { ...rest, method };
    if (nullspaceGain > 0) {
      options.nullspaceGains = nullspaceGain;
      options.restPose = scene.joints.map((j, i) =>
        restPoseKind === 'mid-limits' ? (j.limits ? (j.limits[0] + j.limits[1]) / 2 : 0) : restPoseKind === 'start pose' ? start[i] : 0,
      );
    }
    return options;
  }

  specs(scene, start) {
    const specs = [{ method: this.params.method, params: this.options(scene, start) }];
    if (this.race.enabled) specs.push({ method: this.race.method, params: this.options(scene, start, this.race.method) });
    return specs;
  }

  setPlaying(playing) {
    this.playButton.textContent = playing ? '\u275a\u275a Pause' : '\u25b6 Play';
    this.playButton.classList.toggle('active', playing);
  }

  showStatus(runs, scene, error) {
    if (error) {
      this.status.className = 'status error';
      this.status.replaceChildren(h('b', {}, 'Cannot solve'), h('span', {}, String(error.message ?? error)));
      this.raceStatus.replaceChildren();
      return;
    }
    const [a, b] = runs;
    const show = (el, run, tag) => {
      if (!run) return el.replaceChildren();
      const { word, text } = describeRun(run, scene, this.params);
      el.className = `status ${run.status}${tag === 'B' ? ' race' : ''}`;
      el.dataset.status = run.status;
      el.replaceChildren(h('span', { class: 'tag' }, `${tag} \u00b7 ${run.method}`), h('b', {}, word), h('span', {}, text));
    };
    show(this.status, a, 'A');
    show(this.raceStatus, b, 'B');
  }
}
