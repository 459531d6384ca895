// The solver controls, built from the core's method table (ik.solverMethods): the method menu, its update rule and
// summary, its parameters (lil-gui), the null-space editor, a second solver for a race, Step / Play-Pause / Solve /
// Reset with the play rate, and the status in words.
import GUI from 'lil-gui';
import { h, formatNumber, parseNumber } from './elements.js';
import { tex, TEX } from './math.js';
import { describeRun } from './solver-status.js';

const DEFAULT_METHOD = 'dls';
const REST_KINDS = ['mid-limits', 'zero', 'start pose', 'custom'];
// The page records every step itself, so solve()'s trace option has nothing to show here.
const PAGE_RECORDS = new Set(['recordTrace']);
// A slider across more steps than this (tolerances: 1e-8 to 1e-2) is a number field instead.
const MAX_SLIDER_STEPS = 5000;

/** The parameters of a method the generic controls show: the per-joint lists have the null-space editor. */
const controlled = (method) => method.parameters.filter((p) => p.kind !== 'numbers' && !PAGE_RECORDS.has(p.name));

export class SolverPanel extends EventTarget {
  /** `container`: the transport and the status; `paramsContainer`: the update rule and the parameters. */
  constructor(container, ik, paramsContainer = container) {
    super();
    this.ik = ik;
    this.methods = new Map(ik.solverMethods.map((m) => [m.name, m]));
    // The parameters every method reads (tolerances, limits of a run), shown apart from a method's own.
    this.common = new Set(
      ik.solverMethods[0].parameters
        .map((p) => p.name)
        .filter((name) => ik.solverMethods.every((m) => m.parameters.some((p) => p.name === name))),
    );
    // What the user or the scene's solver section set; every other parameter is the method's own default.
    this.chosen = {};
    // The values lil-gui shows and edits: the method, its parameters, and the null-space editor's one gain and
    // rest-pose kind.
    this.params = { method: DEFAULT_METHOD, nullspaceGain: 0, restPoseKind: 'mid-limits' };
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
    // Its stylesheet comes as a file (main.js) rather than an injected <style>, which the page's CSP refuses.
    this.gui = new GUI({ container: guiHost, title: 'Solver', injectStyles: false });
    this.gui.domElement.style.width = '100%';
    this.#build();
  }

  /** The method's entry in the table; an unknown name is an error naming the field. */
  #method(name = this.params.method) {
    const method = this.methods.get(name);
    if (!method) throw new Error(`solver.method: unknown method "${name}" (allowed: ${[...this.methods.keys()]})`);
    return method;
  }

  /** The parameter `name` of the table (the null-space editor's labels and slider). */
  #parameter(name) {
    for (const method of this.methods.values()) {
      const p = method.parameters.find((q) => q.name === name);
      if (p) return p;
    }
    throw new Error(`solver: the method table has no parameter "${name}"`);
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }

  #build() {
    this.gui.controllersRecursive().forEach((c) => c.destroy());
    this.gui.foldersRecursive().forEach((f) => f.destroy());
    const method = this.#method();
    for (const p of controlled(method)) this.params[p.name] = this.chosen[p.name] ?? p.default;
    const menu = Object.fromEntries([...this.methods.values()].map((m) => [m.label, m.name]));
    const choice = this.gui
      .add(this.params, 'method', menu)
      .name('method')
      .onChange(() => {
        this.#build();
        this.#emit('change');
      });
    choice.domElement.dataset.parameter = 'method';
    this.#showFormula(method);
    const own = this.gui.addFolder(`Parameters: ${method.label}`);
    const stopping = this.gui.addFolder('When to stop');
    for (const p of controlled(method)) this.#control(this.common.has(p.name) ? stopping : own, p);
    if (!own.controllers.length) own.destroy();
    if (method.supports.nullspace) this.#nullspaceFolder();
    const race = this.gui.addFolder('Race a second solver').close();
    race
      .add(this.race, 'enabled')
      .name('race')
      .onChange(() => this.#emit('change'));
    race
      .add(this.race, 'method', menu)
      .name('second method')
      .onChange(() => this.#emit('change'));
    if (this.race.enabled) race.open();
  }

  /** The control of parameter `p`: a checkbox, a dropdown of its choices, a slider or a number field. */
  #control(folder, p) {
    const [low, high, step] = p.slider;
    let control;
    if (p.kind === 'boolean') control = folder.add(this.params, p.name);
    else if (p.kind === 'choice') control = folder.add(this.params, p.name, p.choices);
    else if ((high - low) / step <= MAX_SLIDER_STEPS) control = folder.add(this.params, p.name, low, high, step);
    // A field: lil-gui draws a slider whenever both ends are set.
    else control = folder.add(this.params, p.name).min(p.min).step(step);
    control.name(p.label).onFinishChange((value) => {
      this.chosen[p.name] = value;
      this.#emit('change');
    });
    control.domElement.title = p.doc;
    control.domElement.dataset.parameter = p.name;
    return control;
  }

  #showFormula(method) {
    const rules = [...method.formulas];
    if (method.supports.velocityStep) rules.push(`${TEX.euler}\\quad(h:\\ \\text{Euler step})`);
    this.formula.replaceChildren(
      ...rules.map((r) => h('div', {}, tex(r))),
      h('p', { class: 'hint', dataset: { summary: method.name } }, method.summary),
    );
  }

  /** The null space folder: one gain α by default, per-joint gains and the rest pose in an expander. */
  #nullspaceFolder() {
    const folder = this.gui.addFolder('Null space: the lecture\u2019s control expression');
    const perJointGains = Array.isArray(this.perJoint.gains);
    folder.$children.append(
      h('div', { class: 'formula inset' }, h('div', {}, tex(TEX.nullspace)), h('div', {}, tex(TEX.bias))),
    );
    const gains = this.#parameter('nullspaceGains');
    const gain = folder
      .add(this.params, 'nullspaceGain', ...gains.slider)
      .name(`${gains.label} (all joints)`)
      .onFinishChange(() => this.#emit('change'));
    gain.domElement.title = gains.doc;
    if (perJointGains) gain.disable().name(`${gains.label}: per joint`);
    const rest = this.#parameter('restPose');
    folder
      .add(this.params, 'restPoseKind', REST_KINDS)
      .name(rest.label)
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
    const row = (joint, i) =>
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
      );
    const table = h(
      'table',
      { class: 'per-joint-table' },
      h('tr', {}, h('th', {}, 'joint'), h('th', {}, 'gain \u03b1\u1d62'), h('th', {}, 'rest \u03b8\u1d62')),
    );
    // The rows are made when the table is first opened: a closed table on a 10,000-joint chain would otherwise cost
    // 20,000 fields every time the panel is rebuilt.
    const fill = () => table.append(...scene.joints.map(row));
    if (details.open) fill();
    else details.addEventListener('toggle', () => details.open && table.rows.length === 1 && fill());
    details.append(
      h('div', { class: 'table-scroll' }, table),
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

  #nullspaceOn(method) {
    return method.supports.nullspace && this.#gainValues().some((g) => g !== 0);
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
    const { method = this.params.method, nullspaceGains, restPose, ...rest } = section;
    this.#method(method);
    this.params = { method, nullspaceGain: 0, restPoseKind: 'mid-limits' };
    this.chosen = rest;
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

  /** The parameters chosen for `method` that it reads, where they differ from its own defaults. */
  #chosenFor(method) {
    const out = {};
    for (const p of controlled(method)) {
      if (p.name in this.chosen && this.chosen[p.name] !== p.default) out[p.name] = this.chosen[p.name];
    }
    return out;
  }

  /** The null-space bias for `method`: its gains and rest pose when it has one and a gain is not 0, else none. */
  #nullspaceFor(method) {
    if (!this.#nullspaceOn(method)) return { nullspaceGains: [], restPose: [] };
    return {
      nullspaceGains: this.perJoint.gains ? this.#gainValues() : this.params.nullspaceGain,
      restPose: this.#restValues(),
    };
  }

  /** The scene's solver section for the current settings: the method and what differs from its defaults. */
  section() {
    const method = this.#method();
    const out = { method: method.name, ...this.#chosenFor(method) };
    if (!method.supports.nullspace) return out;
    if (this.perJoint.gains) out.nullspaceGains = this.#gainValues();
    else if (this.params.nullspaceGain) out.nullspaceGains = this.params.nullspaceGain;
    // Mid-limits is the core's default; other rest poses are written out (a start pose as its values).
    if (out.nullspaceGains !== undefined && this.params.restPoseKind !== 'mid-limits' && this.context.scene)
      out.restPose = this.#restValues();
    return out;
  }

  /**
   * Solver options for `method` over `scene` whose runs start at `start`: every parameter it reads, so that nothing
   * of the solver section the scene was loaded with (createSolver's defaults) outlives the panel's settings.
   */
  options(scene, start, name = this.params.method) {
    const rebuild = scene !== this.context.scene;
    this.context = { scene, start: Array.from(start) };
    if (rebuild) this.#build(); // the per-joint table follows the scene
    const method = this.#method(name);
    const values = controlled(method).map((p) => [p.name, this.chosen[p.name] ?? p.default]);
    return { method: name, ...Object.fromEntries(values), ...this.#nullspaceFor(method) };
  }

  specs(scene, start) {
    const specs = [{ method: this.params.method, params: this.options(scene, start) }];
    // B runs to A's stop rule (the parameters every method reads), so that the race's verdict compares like with like.
    const shared = Object.fromEntries([...this.common].map((name) => [name, specs[0].params[name]]));
    if (this.race.enabled)
      specs.push({ method: this.race.method, params: { ...this.options(scene, start, this.race.method), ...shared } });
    return specs;
  }

  setPlaying(playing) {
    this.playButton.textContent = playing ? '\u275a\u275a Pause' : '\u25b6 Play';
    this.playButton.classList.toggle('active', playing);
  }

  /** `verdict`: the race's verdict in words (race-verdict.js), shown under B. */
  showStatus(runs, scene, error, verdict = null) {
    if (error) {
      this.status.className = 'status error';
      this.status.replaceChildren(h('b', {}, 'Cannot solve'), h('span', {}, String(error.message ?? error)));
      this.raceStatus.replaceChildren();
      return;
    }
    const [a, b] = runs;
    const show = (el, run, tag) => {
      if (!run) return el.replaceChildren();
      const { word, text } = describeRun(run, scene);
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
    if (b && verdict) this.raceStatus.append(h('p', { class: 'verdict', dataset: { raceVerdict: '' } }, verdict));
  }
}
