// <ik-figure>: one kinematic chain on a lesson page, built from the playground's own parts (App, IkSession,
// Interpolation, PosePanel, Scrubber, ConvergencePlot, JacobianView, Hud) around a FigureView. Attributes are read
// live; the methods are window.ikplay's (automation.js); events: ik-step, ik-stop, ik-pose, ik-error.
import katex from 'katex';
import uplotCss from 'uplot/dist/uPlot.min.css?inline';
import labelsCss from '../src/view-labels.css?inline';
import slidersCss from '../src/pose-sliders.css?inline';
import figureCss from './figure.css?inline';
import { App } from '../src/app.js';
import { IkSession } from '../src/ik-session.js';
import { Interpolation } from '../src/interpolation.js';
import { PosePanel } from '../src/pose-panel.js';
import { Scrubber } from '../src/scrubber.js';
import { ConvergencePlot } from '../src/convergence-plot.js';
import { JacobianView } from '../src/jacobian-view.js';
import { Hud } from '../src/hud.js';
import { automationApi, plainReport } from '../src/automation.js';
import { TERMINAL } from '../src/solver-status.js';
import { h, formatNumber } from '../src/elements.js';
import { presets, DEFAULT_PRESET } from '../src/presets/index.js';
import { sceneFromURDF } from 'ikplay';
import { FigureView } from './figure-view.js';
import { FigureSolver } from './figure-solver.js';
import { loadCore } from './core.js';
import { watch, unwatch } from './visibility.js';
import * as read from './attributes.js';

const MODE_NAMES = { fk: 'forward kinematics', ik: 'inverse kinematics', interp: 'pose interpolation' };
/** Formulas of the modes without a method (IK shows its method's update rule, from the core's table). */
const MODE_TEX = {
  fk: String.raw`T_{0k}(\theta) = T_0\,T_1(\theta_1)\cdots T_k(\theta_k)`,
  interp: String.raw`\theta(t) = (1-t)\,\theta_{\mathrm{start}} + t\,\theta_{\mathrm{end}}`,
};
/** Which attributes a figure's scene hangs on: when it is reloaded they are applied again. */
const SOURCE = ['preset', 'scene', 'inline'];
const ON_SCENE = ['solver', 'solver-params', 'target', 'mode', 'autoplay'];
const APPEARANCE = ['theme', 'height', 'controls', 'view', 'rate'];

/** The view's colours per theme, when the page does not set --ik-view-background. */
const THEME_COLORS = {
  light: { background: 0xf5f7fa, gridCenter: 0xaab4c0, grid: 0xdce2e9, axis: '#5b6674', plotGrid: '#e3e8ee' },
  dark: { background: 0x12161c, gridCenter: 0x3a4656, grid: 0x252c36, axis: '#9aa6b5', plotGrid: '#2a313b' },
};

const sheet = new CSSStyleSheet();
sheet.replaceSync([uplotCss, labelsCss, slidersCss, figureCss].join('\n'));

/** Where an error came from, in words: an attribute, the inline scene, or a method call. */
const where = (attribute) =>
  attribute === 'inline'
    ? 'inline scene'
    : attribute === 'wasm' || IkFigure.observedAttributes.includes(attribute)
      ? `${attribute} attribute`
      : `${attribute}()`;

const mathml = (source) => katex.renderToString(source, { output: 'mathml', throwOnError: false });

export class IkFigure extends HTMLElement {
  static observedAttributes = [
    'preset',
    'scene',
    'mode',
    'solver',
    'solver-params',
    'target',
    'controls',
    'autoplay',
    'rate',
    'view',
    'theme',
    'height',
  ];

  #parts = null; // the shadow DOM's elements
  #live = null; // app, session, view, ... once the core has loaded
  #api = null;
  #pending = new Set(); // attributes changed since the last apply
  #scheduled = false;
  #errors = new Map(); // attribute → { path, message }
  #stopped = false; // the primary run's stop was reported
  #sourceSolver = null; // the solver section the scene came with
  #internals = this.attachInternals();
  #ready;
  #resolveReady;
  #loading = false;
  #loadError = null;
  #controlsShown = null; // the `controls` attribute's list; null: the mode's default

  constructor() {
    super();
    this.#ready = new Promise((resolve) => (this.#resolveReady = resolve));
    this.#internals.role = 'figure';
  }

  /** Resolves when the figure shows its first scene (or its error). */
  get ready() {
    return this.#ready;
  }

  connectedCallback() {
    if (!this.#parts) this.#build();
    watch(this, { frame: (now) => this.#frame(now), shown: () => this.#live?.view.requestRender() });
    if (!this.#live && !this.#loading) {
      this.#loading = true;
      this.#start().catch((error) => {
        this.#loadError = error;
        this.#showError('wasm', error);
      });
    }
  }

  disconnectedCallback() {
    unwatch(this);
    this.#live?.session.pause();
  }

  attributeChangedCallback(name) {
    this.#pending.add(name);
    this.#schedule();
  }

  // ---- the shadow DOM

  #build() {
    const root = this.attachShadow({ mode: 'open' });
    root.adoptedStyleSheets = [sheet];
    const button = (action, text, title) =>
      h('button', { part: `button ${action}`, dataset: { action }, title, onclick: () => this.#press(action) }, text);
    const p = {
      view: h('div', { class: 'view', part: 'view' }),
      hud: h('div', { class: 'hud', part: 'hud', 'aria-hidden': 'true' }),
      print: h('img', { class: 'print', part: 'print', alt: '' }),
      error: h('div', { class: 'error', part: 'error', role: 'alert', hidden: true }),
      buttons: {
        step: button('step', 'Step', 'exactly one iteration'),
        play: button('play', '\u25b6 Play', 'iterate at the rate'),
        solve: button('solve', 'Solve', 'iterate to a stop'),
        reset: button('reset', 'Reset', 'back to the start pose'),
      },
      status: h('div', { class: 'status', part: 'status', role: 'status', 'aria-live': 'polite' }),
      formula: h('div', { class: 'formula', part: 'formula', 'aria-label': 'formula' }),
      scrubber: h('div', { class: 'scrubber', part: 'scrubber' }),
      sliders: h('div', { class: 'sliders-panel', part: 'sliders' }),
      interpolation: h('div', { class: 'interpolation' }),
      plot: h('div', { class: 'plot', part: 'plot', 'aria-label': 'error against iteration' }),
      jacobian: h('div', { class: 'jacobian', part: 'jacobian' }),
    };
    p.buttons.play.setAttribute('aria-pressed', 'false');
    p.transport = h('div', { class: 'transport', part: 'controls', role: 'group', 'aria-label': 'solver' });
    p.transport.append(...Object.values(p.buttons));
    p.poses = h('div', { class: 'poses' });
    p.view.append(p.hud, p.print);
    p.figure = h('div', { class: 'figure', part: 'figure' });
    root.append(p.figure);
    p.figure.append(
      p.view,
      p.error,
      p.scrubber,
      p.transport,
      p.status,
      p.formula,
      h('div', { class: 'sliders-wrap' }, p.sliders, p.interpolation),
      p.plot,
      p.jacobian,
    );
    this.#parts = p;
    // The inline scene: edits of the <script type="application/json"> child are live too.
    new MutationObserver(() => {
      if (!this.hasAttribute('preset') && !this.hasAttribute('scene')) this.attributeChangedCallback('inline');
    }).observe(this, { childList: true, characterData: true, subtree: true });
    const print = matchMedia('print');
    print.addEventListener('change', () => print.matches && this.#snapshot());
    window.addEventListener('beforeprint', () => this.#snapshot());
  }

  async #start() {
    const ik = await loadCore(this.getAttribute('wasm'));
    const p = this.#parts;
    const colors = this.#themeColors();
    const view = new FigureView(p.view, colors);
    const canvas = view.canvas;
    canvas.setAttribute('part', 'canvas');
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'img');
    canvas.addEventListener('keydown', (e) => this.#key(e));
    canvas.addEventListener('keyup', (e) => e.key.startsWith('Arrow') && this.#live.app.document.commit());
    p.view.insertBefore(canvas, p.hud);
    const app = new App(ik, view);
    app.saveUrl = () => {}; // a figure's state is its own: it does not write the page's URL
    const scrubber = new Scrubber(p.scrubber);
    const hud = new Hud(p.hud);
    const posePanel = new PosePanel(p.sliders, app);
    const interpolation = new Interpolation(p.interpolation, app, scrubber);
    const panel = new FigureSolver(ik, p.status, p.buttons.play, () => this.#poseWords());
    const plot = new ConvergencePlot(p.plot, { height: 190, colors: { axis: colors.axis, grid: colors.plotGrid } });
    const jacobian = new JacobianView(p.jacobian);
    const session = new IkSession({ app, view, panel, plot, jacobian, posePanel, scrubber, hud });
    session.options.ghosts = true;
    this.#live = { ik, app, view, session, interpolation, plot, jacobian, hud, panel };
    this.#api = automationApi({ app, session, panel, plot, presets });
    session.runner.addEventListener('update', (e) => this.#runnerUpdate(e.detail.reason));
    app.addEventListener('pose', (e) => {
      if (e.detail.source === 'slider') this.#emit('ik-pose', { pose: Array.from(app.pose), source: 'slider' });
      if (app.mode !== 'ik') session.dirty = true; // the status line says where the effector is
    });
    app.addEventListener('mode', () => this.#modeShown());
    app.addEventListener('scene', () => this.#describe());
    view.addEventListener('target-commit', () => this.#emit('ik-target', structuredClone(app.targets)));
    for (const name of [...SOURCE, ...ON_SCENE, ...APPEARANCE]) this.#pending.add(name);
    this.#scheduled = false;
    await this.#apply();
    this.#resolveReady();
  }

  #schedule() {
    if (!this.#live || this.#scheduled) return;
    this.#scheduled = true;
    queueMicrotask(() => this.#apply());
  }

  // ---- attributes

  async #apply() {
    this.#scheduled = false;
    const names = this.#pending;
    this.#pending = new Set();
    const has = (...list) => list.some((n) => names.has(n));
    if (has('theme')) this.#attempt('theme', () => this.#theme());
    if (has('height')) this.#attempt('height', () => this.#height());
    if (has('rate'))
      this.#attempt('rate', () => {
        const rate = this.hasAttribute('rate') ? read.parseRate(this.getAttribute('rate')) : 20;
        this.#live.session.runner.rate = rate;
      });
    if (has(...SOURCE)) {
      const loaded = await this.#attemptAsync(this.#sourceName(), () => this.#loadSource());
      for (const n of SOURCE) if (n !== this.#sourceName()) this.#errors.delete(n);
      if (loaded) for (const n of ON_SCENE) names.add(n);
    }
    if (!this.#live.app.scene) return this.#showErrors();
    if (has('solver', 'solver-params')) this.#attempt('solver', () => this.#solver());
    if (has('target')) await this.#attemptAsync('target', () => this.#target());
    if (has('mode')) this.#attempt('mode', () => this.#live.app.setMode(this.#mode()));
    if (has('controls', 'mode')) this.#attempt('controls', () => this.#controls());
    if (has('view')) this.#attempt('view', () => this.#view());
    if (has('autoplay') && this.hasAttribute('autoplay')) this.#autoplay();
    this.#modeShown();
    this.#showErrors();
  }

  #sourceName() {
    if (this.hasAttribute('preset')) return 'preset';
    if (this.hasAttribute('scene')) return 'scene';
    return 'inline';
  }

  /** Runs `fn`; a thrown error is shown for `attribute` (and fired as ik-error), a success clears it. */
  #attempt(attribute, fn) {
    try {
      fn();
      this.#errors.delete(attribute);
      return true;
    } catch (error) {
      this.#fail(attribute, error);
      return false;
    }
  }

  async #attemptAsync(attribute, fn) {
    try {
      await fn();
      this.#errors.delete(attribute);
      return true;
    } catch (error) {
      this.#fail(attribute, error);
      return false;
    }
  }

  #fail(attribute, error) {
    // The core's "<field path>: <problem>", or an attribute's own ("solver-params: ...").
    const text = String(error?.message ?? error);
    const named = /^([\w.[\]-]+): ([^]*)$/.exec(text);
    const detail = { attribute, path: named?.[1] ?? attribute, message: named?.[2] ?? text };
    this.#errors.set(attribute, detail);
    this.#emit('ik-error', detail);
  }

  #showError(attribute, error) {
    this.#fail(attribute, error);
    this.#showErrors();
    this.#resolveReady();
  }

  /** Every standing error, field path first; the figure goes on showing its last good state. */
  #showErrors() {
    const box = this.#parts.error;
    box.hidden = !this.#errors.size;
    box.replaceChildren(
      ...[...this.#errors.values()].map(({ attribute, path, message }) =>
        h(
          'div',
          { dataset: { attribute, path } },
          h('code', {}, path),
          ` ${message}`,
          path === attribute ? '' : h('span', { class: 'muted' }, ` (${where(attribute)})`),
        ),
      ),
    );
  }

  async #loadSource() {
    const { app, session } = this.#live;
    session.pause();
    const name = this.#sourceName();
    if (name === 'preset') {
      const id = this.getAttribute('preset').trim();
      if (!presets[id]) throw new Error(`preset: unknown "${id}" (allowed: ${Object.keys(presets).join(', ')})`);
      app.loadPreset(id);
    } else {
      const doc = name === 'scene' ? await this.#fetchScene(this.getAttribute('scene')) : this.#inlineScene();
      if (doc) app.loadDocument(doc, { frame: true });
      else app.loadPreset(DEFAULT_PRESET);
    }
    this.#sourceSolver = structuredClone(app.doc.solver ?? {});
    this.#stopped = false;
  }

  #inlineScene() {
    const script = this.querySelector(':scope > script[type="application/json"]');
    return script ? read.parseJson('inline', script.textContent) : null;
  }

  /** A scene JSON file, or a URDF file (XML: the package's sceneFromURDF reads it). */
  async #fetchScene(url) {
    let response;
    try {
      response = await fetch(new URL(url, document.baseURI));
    } catch (error) {
      throw new Error(`scene: could not fetch "${url}" (${error.message})`);
    }
    if (!response.ok) throw new Error(`scene: could not fetch "${url}" (HTTP ${response.status})`);
    const text = await response.text();
    if (/^\s*</.test(text)) return sceneFromURDF(text).scene;
    return read.parseJson('scene', text);
  }

  #mode() {
    return this.hasAttribute('mode') ? read.parseMode(this.getAttribute('mode')) : 'ik';
  }

  #solver() {
    const { app, session, panel } = this.#live;
    const params = this.hasAttribute('solver-params') ? read.parseSolverParams(this.getAttribute('solver-params')) : {};
    const method = this.hasAttribute('solver') ? this.getAttribute('solver').trim() : this.#sourceSolver.method;
    const section = { ...(method === this.#sourceSolver.method ? this.#sourceSolver : {}), ...params };
    if (method) section.method = method;
    // Tried on a solver of its own first: a refused choice leaves the figure's runs as they were.
    app.scene.createSolver({ ...panel.paramsFor(section), targets: app.targets, pose: app.pose }).dispose();
    panel.setSection(section);
    app.setSolver(panel.section());
    session.configure({ keepSection: true });
  }

  async #target() {
    if (!this.hasAttribute('target')) return;
    const position = read.parseTarget(this.getAttribute('target'));
    const { app, session } = this.#live;
    const effector = app.scene.effectors[0]?.name;
    if (!effector) throw new Error('target: the scene has no effector');
    await this.#api.setTarget(effector, { position });
    // The figure's problem is this target: iteration 0 is measured against it, from the start pose.
    session.reset();
  }

  #controls() {
    this.#controlsShown = this.hasAttribute('controls')
      ? new Set(read.parseControls(this.getAttribute('controls')))
      : null;
    this.#modeShown();
  }

  #view() {
    this.#live.view.setViewName(this.hasAttribute('view') ? read.parseView(this.getAttribute('view')) : null);
  }

  #themeName() {
    return this.hasAttribute('theme') ? read.parseTheme(this.getAttribute('theme')) : 'light';
  }

  /** The theme's colours, the page's --ik-view-background overriding the view's. */
  #themeColors() {
    const colors = { ...THEME_COLORS[this.#themeName()] };
    const custom = getComputedStyle(this).getPropertyValue('--ik-view-background').trim();
    if (custom) colors.background = custom;
    return colors;
  }

  #theme() {
    const name = this.#themeName();
    this.#parts.figure.dataset.theme = name;
    const colors = this.#themeColors();
    const { view, plot } = this.#live;
    view.setColors(colors);
    plot.colors = { axis: colors.axis, grid: colors.plotGrid };
    plot.labels = []; // rebuilt with the new colours at the next update
    this.#live.session.dirty = true;
  }

  #height() {
    const height = this.hasAttribute('height') ? read.parseHeight(this.getAttribute('height')) : null;
    this.#parts.view.style.height = height ?? '';
  }

  #autoplay() {
    const { app, session, interpolation } = this.#live;
    if (app.mode === 'ik') session.play();
    else if (app.mode === 'interp') {
      interpolation.playing = true;
      interpolation.last = performance.now();
    }
  }

  /** Which controls show in the current mode, the formula, the labels. */
  #modeShown() {
    if (!this.#live) return;
    const p = this.#parts;
    const { app, hud, panel, jacobian } = this.#live;
    const mode = app.mode;
    const on = this.#controlsShown ?? new Set(read.DEFAULT_CONTROLS[mode]);
    for (const [name, el] of Object.entries(p.buttons)) el.hidden = !on.has(name);
    p.transport.hidden = !['step', 'play', 'solve', 'reset'].some((n) => on.has(n));
    p.status.hidden = !on.has('status');
    p.hud.hidden = !on.has('status');
    p.scrubber.classList.toggle('off', !on.has('scrubber') || mode === 'fk');
    p.sliders.hidden = !on.has('sliders');
    p.interpolation.hidden = !on.has('sliders') || mode !== 'interp';
    p.plot.hidden = !on.has('plot') || mode !== 'ik';
    p.jacobian.hidden = !on.has('jacobian');
    p.formula.hidden = !on.has('formula');
    hud.set({ mode: MODE_NAMES[mode] });
    if (mode !== 'ik' && p.figure.dataset.mode !== mode) {
      hud.set({ status: '\u2014', iteration: 0, error: null, ms: 0 });
      jacobian.clear('The Jacobian appears in inverse kinematics mode (Step).');
      this.#live.session.dirty = true;
    }
    p.figure.dataset.mode = mode;
    const method = panel.methods.get(panel.params.method);
    const tex = mode === 'ik' ? (method?.formulas ?? []) : [MODE_TEX[mode]];
    const key = tex.join('\n');
    if (p.formula.dataset.tex !== key) {
      p.formula.dataset.tex = key;
      p.formula.innerHTML = tex.map((t) => `<div>${mathml(t)}</div>`).join('');
      if (mode === 'ik' && method) p.formula.prepend(h('div', { class: 'k' }, method.label));
    }
    this.#describe();
  }

  /** The status line outside IK: the pose vector and where the first effector is (the core's FK). */
  #poseWords() {
    const { app } = this.#live;
    if (app.mode === 'ik') return null;
    if (!app.scene) return '';
    const f = (v) => formatNumber(v, 3);
    const effector = app.scene.frames(app.pose).effectors[0];
    const at = effector ? `; ${effector.name} at (${effector.position.map(f).join(', ')})` : '';
    return `\u03b8 = [${Array.from(app.pose, f).join(', ')}]${at}`;
  }

  /** Words for screen readers: what the figure shows and how to work it. */
  #describe() {
    const { app } = this.#live;
    const name = app.doc?.name ?? 'kinematic chain';
    this.#internals.ariaLabel = `${name}, ${MODE_NAMES[app.mode]}`;
    const keys = app.mode === 'ik' ? '; arrow keys move the target' : '';
    this.#live.view.canvas.setAttribute('aria-label', `3-D view of ${name} (${MODE_NAMES[app.mode]})${keys}`);
  }

  // ---- interaction

  #press(action) {
    const calls = { step: () => this.step(), solve: () => this.solve(), reset: () => this.reset() };
    if (action === 'play') return this.#togglePlay();
    calls[action]().catch(() => {});
  }

  #togglePlay() {
    const { app, session, interpolation, scrubber } = this.#live;
    if (app.mode === 'interp') {
      interpolation.playing = !interpolation.playing;
      interpolation.last = performance.now();
      scrubber.setPlaying(interpolation.playing);
      this.#parts.buttons.play.textContent = interpolation.playing ? '\u275a\u275a Pause' : '\u25b6 Play';
      this.#parts.buttons.play.setAttribute('aria-pressed', String(interpolation.playing));
    } else if (session.runner.playing) this.pause();
    else this.play();
  }

  /** Arrow keys move the active target in the view's plane (Shift: five times as far). */
  #key(e) {
    const moves = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const move = moves[e.key];
    const { app, view } = this.#live;
    if (!move || app.mode !== 'ik') return;
    e.preventDefault();
    const k = e.shiftKey ? 5 : 1;
    const moved = view.nudgeTarget(move[0] * k, move[1] * k);
    if (moved) app.setTargetValue(moved.index, { position: moved.position });
  }

  #runnerUpdate(reason) {
    const run = this.#live.session.runner.primary;
    if (reason === 'configure' || reason === 'reset' || reason === 'targets') this.#stopped = !!run?.done;
    if (reason !== 'step' || !run) return;
    this.#emit('ik-step', plainReport(run.last));
    if (TERMINAL.has(run.status) && !this.#stopped) {
      this.#stopped = true;
      const { status, reason: why, iteration, error } = run.last;
      this.#emit('ik-stop', { status, reason: why, iteration, error });
    }
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
  }

  // ---- the page's frame loop (visibility.js) and printing

  #frame(now) {
    const { app, session, interpolation, view } = this.#live ?? {};
    if (!app?.scene) return; // still loading, or its first scene failed
    session.tick(now);
    interpolation.tick(now);
    view.renderIfNeeded();
  }

  /** Paper gets a still image of the view as it is (figures never scrolled to are drawn now). */
  #snapshot() {
    if (!this.#live) return;
    const { view } = this.#live;
    view.requestRender();
    view.renderIfNeeded();
    this.#parts.print.src = view.canvas.toDataURL('image/png');
  }

  // ---- window.ikplay's methods

  async #call(name, ...args) {
    await this.#ready;
    if (!this.#api) throw new Error(`ik-figure: the WebAssembly module did not load (${this.#loadError?.message})`);
    try {
      return await this.#api[name](...args);
    } catch (error) {
      this.#fail(name, error);
      this.#showErrors();
      throw error;
    }
  }

  loadScene(json) {
    return this.#call('loadScene', json).then((doc) => {
      this.#sourceSolver = structuredClone(doc.solver ?? {});
      return doc;
    });
  }

  scene() {
    return this.#api ? this.#api.scene() : null;
  }

  setTarget(effector, value) {
    return this.#call('setTarget', effector, value);
  }

  setSolver(name, params) {
    return this.#call('setSolver', name, params);
  }

  step() {
    return this.#call('step');
  }

  solve() {
    return this.#call('solve');
  }

  play() {
    return this.#call('play');
  }

  pause() {
    return this.#call('pause');
  }

  reset() {
    return this.#call('reset');
  }

  state() {
    return this.#api ? this.#api.state() : null;
  }

  // Beyond the required interface, as on window.ikplay.
  setMode(mode) {
    return this.#call('setMode', read.parseMode(mode));
  }

  plotData() {
    return this.#api?.plotData() ?? null;
  }

  frames() {
    return this.#api?.frames() ?? null;
  }

  screenOf(point) {
    return this.#api?.screenOf(point) ?? null;
  }
}
