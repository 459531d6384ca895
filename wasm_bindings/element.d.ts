// ikplay/element (wasm_bindings/dist/ikplay-element.js, built from web/element/): the <ik-figure> custom element. The
// module defines the element on import (a side effect) and exports its class. Written by hand to match
// web/element/ik-figure.js; tests/packed/examples.test.mjs checks these names against the built element's surface.
import type {
  Frame,
  SceneJson,
  SolverMethodName,
  SolverOptions,
  SolverStatus,
  StepReport,
  TargetJson,
} from './index.js';

/** The figure's modes: forward kinematics, inverse kinematics (the default), pose interpolation. */
export type IkFigureMode = 'fk' | 'ik' | 'interp';
/** The names the `controls` attribute lists (space- or comma-separated). */
export type IkFigureControl =
  'step' | 'play' | 'solve' | 'reset' | 'sliders' | 'scrubber' | 'plot' | 'status' | 'jacobian' | 'formula';
/** The `view` attribute's camera directions. */
export type IkFigureView = 'iso' | 'top' | 'front' | 'side';
/** The `theme` attribute's values. */
export type IkFigureTheme = 'light' | 'dark';
/** The attributes the figure watches: a change applies at once (the next microtask). */
export type IkFigureObservedAttribute =
  | 'preset'
  | 'scene'
  | 'mode'
  | 'solver'
  | 'solver-params'
  | 'target'
  | 'controls'
  | 'autoplay'
  | 'rate'
  | 'view'
  | 'theme'
  | 'height';
/** Every attribute the figure reads: the observed ones and `wasm` (the .wasm's URL, read by the page's first figure). */
export type IkFigureAttribute = IkFigureObservedAttribute | 'wasm';

/**
 * A step report as the figure hands it out (step(), the ik-step event): the core's StepReport with plain arrays for
 * its typed ones. `damping`, `singularValues` and `restarted` are undefined after an `analytic2` step, which solves in
 * closed form and carries that solve's fields instead (`solutions`: both elbow poses).
 */
export interface IkFigureStepReport extends Omit<
  StepReport,
  'delta' | 'singularValues' | 'pose' | 'damping' | 'restarted'
> {
  delta: number[];
  pose: number[];
  damping?: number;
  singularValues?: number[];
  restarted?: boolean;
  solutions?: number[][];
  closestPose?: number[];
  nearestReachable?: number[];
}

/** What solve() resolves to: the last step's report with the run's status, iteration count, error and pose. */
export interface IkFigureSolveResult extends IkFigureStepReport {
  iterations: number;
}

/** What state() returns. */
export interface IkFigureState {
  iteration: number;
  /** The last recorded error; null before the first scene's solver runs. */
  error: number | null;
  status: SolverStatus;
  /** The solver's pose in IK mode, else the pose shown. */
  pose: number[];
  solver: SolverMethodName;
  playing: boolean;
  mode: IkFigureMode;
}

/** ik-stop's detail: once per run, when it reaches a terminal status. */
export interface IkFigureStopDetail {
  status: SolverStatus;
  reason: string;
  iteration: number;
  error: number;
}

/** ik-pose's detail: a slider moved the pose. */
export interface IkFigurePoseDetail {
  pose: number[];
  source: 'slider';
}

/** ik-error's detail: what failed, where (`path`, the field the core or the attribute's reader named) and why. */
export interface IkFigureErrorDetail {
  /** An attribute name, `inline` (the inline scene), `wasm` (the module's load) or the method that failed. */
  attribute: string;
  path: string;
  message: string;
}

/** The figure's events; each bubbles out of the shadow DOM (`composed`). */
export interface IkFigureEventMap extends HTMLElementEventMap {
  'ik-step': CustomEvent<IkFigureStepReport>;
  'ik-stop': CustomEvent<IkFigureStopDetail>;
  'ik-pose': CustomEvent<IkFigurePoseDetail>;
  'ik-error': CustomEvent<IkFigureErrorDetail>;
  /** After a drag of the target gizmo: every target of the scene. */
  'ik-target': CustomEvent<TargetJson[]>;
}

/**
 * `<ik-figure>`: one kinematic chain on a page, paused after load. Its methods are the playground's `window.ikplay`
 * calls; those that return a Promise wait for the figure's first scene (`ready`) and reject with the core's message
 * (field path first), which the figure also shows and fires as ik-error.
 */
export declare class IkFigure extends HTMLElement {
  static observedAttributes: IkFigureObservedAttribute[];
  /** Resolves when the figure shows its first scene (or its error). */
  readonly ready: Promise<void>;
  connectedCallback(): void;
  disconnectedCallback(): void;
  attributeChangedCallback(name: string): void;
  /** Replaces the scene (JSON text or object) and pauses; resolves to the scene document. */
  loadScene(json: string | SceneJson): Promise<SceneJson>;
  /** The current scene document with its targets and solver sections; null before the module has loaded. */
  scene(): SceneJson | null;
  /** Moves (or creates) an effector's target; resolves to that target. */
  setTarget(
    effector: string,
    value?: { position?: ArrayLike<number> | Iterable<number>; quaternion?: ArrayLike<number> | Iterable<number> },
  ): Promise<TargetJson>;
  /** Picks a method and its parameters; resolves to the scene's solver section. */
  setSolver(name: SolverMethodName, params?: Omit<SolverOptions, 'method'>): Promise<SolverOptions>;
  /** Exactly one iteration (switching to IK mode). */
  step(): Promise<IkFigureStepReport>;
  /** Iterates to a stop without blocking the page. */
  solve(): Promise<IkFigureSolveResult>;
  /** Iterates at the `rate`. */
  play(): Promise<void>;
  pause(): Promise<void>;
  /** Back to the start pose, iteration 0. */
  reset(): Promise<void>;
  /** null before the module has loaded. */
  state(): IkFigureState | null;
  /** Throws (synchronously) an Error naming `mode` for a name outside IkFigureMode. */
  setMode(mode: IkFigureMode): Promise<void>;
  /** The plotted numbers, [iterations, errors, errors of a race's second solver?]; null before the module has loaded. */
  plotData(): number[][] | null;
  /** World frames of every link and effector at the pose shown; null before the module has loaded. */
  frames(): { links: Frame[]; effectors: Frame[] } | null;
  /** Page position (CSS pixels) of a world point, or of the named effector's target; null before the module has loaded. */
  screenOf(point: string | Iterable<number>): { x: number; y: number } | null;

  addEventListener<K extends keyof IkFigureEventMap>(
    type: K,
    listener: (this: IkFigure, event: IkFigureEventMap[K]) => unknown,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | AddEventListenerOptions,
  ): void;
  removeEventListener<K extends keyof IkFigureEventMap>(
    type: K,
    listener: (this: IkFigure, event: IkFigureEventMap[K]) => unknown,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | EventListenerOptions,
  ): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'ik-figure': IkFigure;
  }
}
