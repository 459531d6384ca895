// The solver controls: method and its parameters (lil-gui), a second solver for a race, Step / Play-Pause / Solve /
// Reset with the play rate, and the status in words.
import GUI from 'lil-gui';
import { h, formatNumber, parseNumber } from './elements.js';
import { tex, TEX } from './math.js';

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
const NULLSPACE_METHODS = new Set(['transpose', 'pinv', 'pinv-svd', 'dls', 'sdls']);
const STEP = ['stepSize', 'maxJointStep', 'maxTargetDistance'];
const REST_KINDS = ['mid-limits', 'zero', 'start pose', 'custom'];

/** Each method's update rule, typeset above its parameters. */
const METHOD_TEX = {
  analytic2: [String.raw`\cos(\pi - \theta_2) = \dfrac{L_1^2 + L_2^2 - (X^2 + Y^2)}{2L_1L_2}`],
  transpose: [TEX.transpose, String.raw`${TEX.bussAlpha}\quad\text{(Buss)}`],
  pinv: [String.raw`\dot\theta = J^{+}e`, TEX.pseudoinverse],
  'pinv-svd': [String.raw`\dot\theta = J^{+}e`, String.raw`J^{+} = V\Sigma^{+}U^{\mathsf T}`],
  dls: [String.raw`\dot\theta = ${TEX.dls}\,e`],
  sdls: [
    String.raw`\dot\theta = \textstyle\sum_i \operatorname{clamp}_{\gamma_i}\!\big(\sigma_i^{-1} v_i u_i^{\mathsf T} e\big)`,
  ],
  lm: [String.raw`\Delta\theta = (J^{\mathsf T}J + \mu I)^{-1} J^{\mathsf T} e`],
  ccd: [],
  fabrik: [],
};
const METHOD_NOTES = {
  analytic2: 'Closed form for a planar two-link arm: both elbow solutions at once.',
  ccd: 'One joint at a time, leaf to root, each turned to best align the effector with its target.',
  fabrik: 'Forward and backward passes over the joint positions, then joint values fitted to them.',
  lm: 'Nielsen\u2019s damping update; random restarts when it stalls.',
  sdls: 'Each singular direction damped by how far it would move the effectors (Buss and Kim).',
};
/** Methods whose step is a joint velocity integrated by an Euler step θ ← θ + hθ̇. */
const EULER = NULLSPACE_METHODS;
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
  nullspaceGain: { args: [0, 1, 0.01], name: 'gain \u03b1 (all joints)' },
  restPoseKind: { args: [REST_KINDS], name: 'rest pose \u03b8\u1d63\u2091\u209b\u209c' },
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
      return {
        word,
        text: `Within tolerance after ${last.iteration} iteration${last.iteration === 1 ? '' : 's'}; error ${err}.${limits}`,
      };
    case 'unreachable': {
      const near = run.nearestReachable
        ? ` Nearest reachable point (${Array.from(run.nearestReachable, (v) => formatNumber(v, 3)).join(', ')}).`
        : '';
      return {
        word,
        text: `The target is out of reach; stalled at the closest approach, error ${err}.${near}${limits}`,
      };
    }
    case 'max-iterations':
      return { word, text: `Stopped at ${options.maxIterations} iterations with error ${err}.${limits}` };
    case 'singular':
      return {
        word,
        text: `The Jacobian is singular here: no progress possible (error ${err}). Try damping (DLS) or move off the singular pose.`,
      };
    case 'timeout':
      return { word, text: `The time budget ran out; error ${err}.${limits}` };
    default:
      return {
        word,
        text: last.iteration
          ? `Iteration ${last.iteration}, error ${err}.${limits}`
          : `Ready: error ${err}. Step, Play or Solve.`,
      };
  }
}

export class SolverPanel extends EventTarget {
  /** `container`: the transport and the status; `paramsContainer`: the update rule and the parameters. */
  constructor(container, ik, paramsContainer = container) {
    super();
    this.ik = ik;
    this.defaults = ik.solverDefaults;
    this.methods = ik.solverMethods.map((m) => m.name);
    this.params = { method: 'dls', ...this.#paramDefaults() };
    // Per-joint null-space gains (null: the one gain applies to all) and the custom rest pose.
    this.perJoint = { gains: null, rest: null };
    this.context = { scene: null, start: null }; // the scene and start pose of the last options()
    this.race = { enabled: false, method: 'ccd' };
    this.rate = 20;
    this.container = container;
    this.status = h('div', { class: 'status', role: 'status', 'aria-live': 'polite' });
    this.raceStatus = h('div', { class: 'status race' });
    this.formula = h('div', { class: 'formula', 'aria-label': 'update rule' });
    this.annulus = h('div', { class: 'formula annulus', hidden: true });
    this.solutionCase = h('div', { class: 'solution-case', role: 'status', dataset: { solutionCase: '' } });
    this.playButton = h(
      'button',
      { dataset: { action: 'play' }, onclick: () => this.#emit('play-toggle') },
      '\u25b6 Play',
    );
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
        h(
          'button',
          {
            class: 'primary',
            dataset: { action: 'step' },
            title: 'exactly one iteration',
            onclick: () => this.#emit('step'),
          },
          'Step',
        ),
        this.playButton,
        h(
          'button',
          { dataset: { action: 'solve' }, title: 'iterate to a stop', onclick: () => this.#emit('solve') },
          'Solve',
        ),
        h(
          'button',
          { dataset: { action: 'reset' }, title: 'back to the start pose', onclick: () => this.#emit('reset') },
          'Reset',
        ),
      ),
      h('label', { class: 'rate' }, h('span', {}, 'rate'), rate, rateLabel),
      this.status,
      this.raceStatus,
    );
    paramsContainer.append(this.formula, this.annulus, guiHost);
    this.gui = new GUI({ container: guiHost, title: 'Solver' });
    this.gui.domElement.style.width = '100%';
    this.#build();
  }

  #paramDefaults() {
    const d = this.defaults;
    const pick = Object.fromEntries([...COMMON, ...Object.keys(CONTROLS)].filter((k) => k in d).map((k) => [k, d[k]]));
    // The core's rest pose by default is the middle of each joint's limits (0 without limits).
    return { ...pick, nullspaceGain: 0, restPoseKind: 'mid-limits' };
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }

  #build() {
    this.gui.controllersRecursive().forEach((c) => c.destroy());
    this.gui.foldersRecursive().forEach((f) => f.destroy());
    const options = Object.fromEntries(this.methods.map((m) => [METHOD_LABELS[m] ?? m, m]));
    this.gui
      .add(this.params, 'method', options)
      .name('method')
      .onChange(() => {
        this.#build();
        this.#emit('change');
      });
    const method = this.params.method;
    this.#showFormula(method);
    const keys = [...(METHOD_PARAMS[method] ?? []), ...COMMON].filter((k) => !NULLSPACE.includes(k));
    const params = this.gui.addFolder(`Parameters: ${METHOD_LABELS[method] ?? method}`);
    for (const key of keys) {
      if (!(key in this.params)) continue;
      const spec = CONTROLS[key] ?? {};
      params
        .add(this.params, key, ...(spec.args ?? []))
        .name(spec.name ?? key)
        .onFinishChange(() => this.#emit('change'));
    }
    if (NULLSPACE_METHODS.has(method)) this.#nullspaceFolder();
    const race = this.gui.addFolder('Race a second solver').close();
    race
      .add(this.race, 'enabled')
      .name('race')
      .onChange(() => this.#emit('change'));
    race
      .add(this.race, 'method', options)
      .name('second method')
      .onChange(() => this.#emit('change'));
    if (this.race.enabled) race.open();
  }

  #showFormula(method) {
    const rules = [...(METHOD_TEX[method] ?? [])];
    if (EULER.has(method)) rules.push(`${TEX.euler}\\quad(h:\\ \\text{Euler step})`);
    this.formula.replaceChildren(
      ...rules.map((r) => h('div', {}, tex(r))),
      METHOD_NOTES[method] ? h('p', { class: 'hint' }, METHOD_NOTES[method]) : '',
    );
    this.formula.hidden = !this.formula.childElementCount;
  }

  /** The null space folder: one gain α by default, per-joint gains and the rest pose in an expander. */
  #nullspaceFolder() {
    const folder = this.gui.addFolder('Null space: the lecture\u2019s control expression');
    const perJointGains = Array.isArray(this.perJoint.gains);
    folder.$children.append(
      h('div', { class: 'formula inset' }, h('div', {}, tex(TEX.nullspace)), h('div', {}, tex(TEX.bias))),
    );
    const gain = folder
      .add(this.params, 'nullspaceGain', ...CONTROLS.nullspaceGain.args)
      .name(CONTROLS.nullspaceGain.name)
      .onFinishChange(() => this.#emit('change'));
    if (perJointGains) gain.disable().name('gain \u03b1: per joint');
    folder
      .add(this.params, 'restPoseKind', ...CONTROLS.restPoseKind.args)
      .name(CONTROLS.restPoseKind.name)
      .onChange(() => {
        if (this.params.restPoseKind === 'custom') this.perJoint.rest ??= this.#restValues();
        this.#build();
        this.#emit('change');
      });
    folder.$children.append(this.#perJointTable(perJointGains));
    folder.$children.append(
      h(
        'p',
        { class: 'hint inset' },
        'Moves joints toward \u03b8\u1d63\u2091\u209b\u209c without moving the effectors: visible only on redundant chains (more joints than goal rows).',
      ),
    );
  }

  #perJointTable(perJointGains) {
    const scene = this.context.scene;
    const details = h('details', { class: 'per-joint', open: perJointGains || this.params.restPoseKind === 'custom' });
    details.append(h('summary', {}, 'per joint: gains \u03b1\u1d62 and rest pose'));
    if (!scene?.dof) {
      details.append(h('p', { class: 'hint' }, 'No joints.'));
      return details;
    }
    const gains = this.#gainValues();
    const rest = this.#restValues();
    const body = scene.joints.map((joint, i) =>
      h(
        'tr',
        {},
        h(
          'th',
          { title: `${joint.name} (${joint.type})` },
          `\u03b8${i + 1}`,
          h('span', { class: 'muted' }, ` ${joint.name}`),
        ),
        h(
          'td',
          {},
          h('input', {
            class: 'num',
            type: 'text',
            inputmode: 'decimal',
            value: formatNumber(gains[i]),
            'aria-label': `null-space gain joint ${i + 1}`,
            dataset: { gain: String(i) },
            onchange: (e) => this.#setJointValue('gains', i, e.target.value),
          }),
        ),
        h(
          'td',
          {},
          h('input', {
            class: 'num',
            type: 'text',
            inputmode: 'decimal',
            value: formatNumber(rest[i]),
            'aria-label': `rest pose joint ${i + 1}`,
            dataset: { rest: String(i) },
            onchange: (e) => this.#setJointValue('rest', i, e.target.value),
          }),
        ),
      ),
    );
    details.append(
      h(
        'div',
        { class: 'table-scroll' },
        h(
          'table',
          { class: 'per-joint-table' },
          h('tr', {}, h('th', {}, 'joint'), h('th', {}, 'gain \u03b1\u1d62'), h('th', {}, 'rest \u03b8\u1d62')),
          ...body,
        ),
      ),
      h(
        'div',
        { class: 'button-row' },
        perJointGains
          ? h(
              'button',
              {
                dataset: { action: 'one-gain' },
                onclick: () => {
                  this.params.nullspaceGain = this.perJoint.gains[0] ?? 0;
                  this.perJoint.gains = null;
                  this.#build();
                  this.#emit('change');
                },
              },
              'One gain for all',
            )
          : '',
        h(
          'button',
          {
            title: 'the pose shown now becomes the rest pose',
            dataset: { action: 'rest-from-start' },
            onclick: () => {
              this.perJoint.rest = this.#restValues('start pose');
              this.params.restPoseKind = 'custom';
              this.#build();
              this.#emit('change');
            },
          },
          'Rest pose = start pose',
        ),
      ),
    );
    return details;
  }

  #setJointValue(kind, i, text) {
    const value = parseNumber(text);
    if (typeof value !== 'number' || !Number.isFinite(value)) return this.#build(); // back to the last value
    if (kind === 'gains') {
      this.perJoint.gains = this.#gainValues();
      this.perJoint.gains[i] = value;
    } else {
      this.perJoint.rest = this.#restValues();
      this.perJoint.rest[i] = value;
      this.params.restPoseKind = 'custom';
    }
    this.#build();
    this.#emit('change');
  }

  /** One gain per joint of the current scene (the one gain repeated unless set per joint). */
  #gainValues() {
    const dof = this.context.scene?.dof ?? 0;
    const g = this.perJoint.gains;
    return Array.from({ length: dof }, (_, i) =>
      Array.isArray(g) ? (g[i] ?? g[g.length - 1] ?? 0) : this.params.nullspaceGain,
    );
  }

  /** The rest pose for `kind` over the current scene. */
  #restValues(kind = this.params.restPoseKind) {
    const { scene, start } = this.context;
    if (!scene) return [];
    return scene.joints.map((j, i) => {
      if (kind === 'custom' && this.perJoint.rest) return this.perJoint.rest[i] ?? 0;
      if (kind === 'zero') return 0;
      if (kind === 'start pose' && start?.length === scene.dof) return start[i];
      return j.limits ? (j.limits[0] + j.limits[1]) / 2 : 0;
    });
  }

  #nullspaceOn() {
    return NULLSPACE_METHODS.has(this.params.method) && this.#gainValues().some((g) => g !== 0);
  }

  /** Shows the reachable annulus of a two-link arm (null: not a two-link scene). */
  showAnnulus(geometry) {
    this.annulus.hidden = !geometry;
    if (!geometry) return this.annulus.replaceChildren();
    const { L1, L2 } = geometry;
    const f = (v) => formatNumber(v, 3);
    this.annulus.replaceChildren(
      h('div', { class: 'k' }, 'reachable annulus (teal ring in the view)'),
      h('div', {}, tex(TEX.annulus)),
      h(
        'div',
        {},
        tex(String.raw`${f(Math.abs(L1 - L2))} \le r \le ${f(L1 + L2)}\quad (L_1 = ${f(L1)},\ L_2 = ${f(L2)})`),
      ),
      this.solutionCase,
    );
  }

  /** The number of solutions for the target where it is now, in words (see solutionCount). */
  showSolutionCase(c) {
    if (!c) return this.solutionCase.replaceChildren();
    this.solutionCase.dataset.count = String(c.count);
    this.solutionCase.className = `solution-case ${c.count === 0 ? 'none' : c.count === 1 ? 'one' : 'many'}`;
    this.solutionCase.replaceChildren(
      h('span', { class: 'muted' }, `target r = ${formatNumber(c.r, 3)}: `),
      h('b', {}, c.word),
      ` ${c.text}`,
    );
  }

  /** Sets method and parameters (from a preset's or a scene's solver section, or automation). */
  setSection(section = {}) {
    const { method, nullspaceGains, restPose, ...rest } = section;
    this.params = { ...this.params, ...this.#paramDefaults(), ...rest, method: method ?? this.params.method };
    this.perJoint = { gains: null, rest: null };
    if (typeof nullspaceGains === 'number') this.params.nullspaceGain = nullspaceGains;
    else if (Array.isArray(nullspaceGains) && nullspaceGains.length) {
      if (nullspaceGains.every((g) => g === nullspaceGains[0])) this.params.nullspaceGain = nullspaceGains[0];
      else this.perJoint.gains = nullspaceGains.slice();
    }
    if (Array.isArray(restPose) && restPose.length) {
      this.perJoint.rest = restPose.slice();
      this.params.restPoseKind = 'custom';
    }
    this.#build();
  }

  /** The scene's solver section for the current settings: the method and what differs from the defaults. */
  section() {
    const { method, nullspaceGain, restPoseKind, ...rest } = this.params;
    const out = { method };
    for (const [k, v] of Object.entries(rest)) if (this.defaults[k] !== v) out[k] = v;
    if (this.perJoint.gains) out.nullspaceGains = this.#gainValues();
    else if (nullspaceGain) out.nullspaceGains = nullspaceGain;
    // Mid-limits is the core's default; other rest poses are written out (a start pose as its values).
    if (out.nullspaceGains !== undefined && restPoseKind !== 'mid-limits' && this.context.scene)
      out.restPose = this.#restValues();
    return out;
  }

  /** Solver options for `method` over `scene` whose runs start at `start`. */
  options(scene, start, method = this.params.method) {
    const rebuild = scene !== this.context.scene;
    this.context = { scene, start: Array.from(start) };
    if (rebuild) this.#build(); // the per-joint table follows the scene
    const { nullspaceGain, restPoseKind, ...rest } = this.params;
    const options = { ...rest, method };
    if (this.#nullspaceOn() && NULLSPACE_METHODS.has(method)) {
      options.nullspaceGains = this.perJoint.gains ? this.#gainValues() : nullspaceGain;
      options.restPose = this.#restValues();
    }
    return options;
  }

  specs(scene, start) {
    const specs = [{ method: this.params.method, params: this.options(scene, start) }];
    if (this.race.enabled)
      specs.push({ method: this.race.method, params: this.options(scene, start, this.race.method) });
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
      el.replaceChildren(
        h('span', { class: 'tag' }, `${tag} \u00b7 ${run.method}`),
        h('b', {}, word),
        h('span', {}, text),
      );
    };
    show(this.status, a, 'A');
    show(this.raceStatus, b, 'B');
  }
}
