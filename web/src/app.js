// The playground's state: the scene document (with undo history and the URL), the pose shown, the mode, the
// selected link and target. Panels listen to its events: 'scene', 'pose', 'mode', 'select', 'error'.
import { SceneDocument } from './scene-document.js';
import { writeUrlState, MODES } from './url-state.js';
import { presets, targetsAt, goalPose, startPose } from './presets/index.js';
import { automaticTargets } from './automatic-target.js';

const CORE_KEYS = new Set(['format', 'version', 'name', 'root', 'links', 'dh', 'effectors', 'targets', 'solver']);

export class App extends EventTarget {
  constructor(ik, view) {
    super();
    this.ik = ik;
    this.view = view;
    this.document = new SceneDocument(ik, CORE_KEYS);
    this.mode = 'fk';
    this.selected = -1;
    this.pose = new Float64Array(0);
    this.presetId = null;
    this.goalPose = null; // the pose a preset's targets come from
    this.document.addEventListener('change', (e) => this.#sceneChanged(e.detail));
    this.document.addEventListener('error', (e) => this.#emit('error', e.detail));
  }

  get scene() {
    return this.document.scene;
  }

  get doc() {
    return this.document.doc;
  }

  get targets() {
    return this.document.doc?.targets ?? [];
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }

  /** Loads a preset by id: its scene, targets from its goal pose, and its solver. */
  loadPreset(id) {
    const preset = presets[id];
    if (!preset) throw new Error(`preset: unknown "${id}"`);
    const doc = preset.doc();
    const probe = this.ik.loadScene(doc);
    this.goalPose = goalPose(preset, probe);
    doc.targets = targetsAt(probe, this.goalPose, preset.orientation);
    doc.solver = { ...preset.solver };
    const pose = startPose(preset, probe);
    probe.dispose();
    return this.loadDocument(doc, { frame: true, pose, presetId: id });
  }

  /**
   * Replaces the whole document (a preset, a file, a URL, automation). Throws when it does not load. `presetId`
   * names the preset it came from; any other document is a custom scene, so the preset menu and caption stop
   * describing the previous preset. `read`: what `document.read(doc)` returned, when the core has read it already.
   */
  loadDocument(doc, { frame = true, pose = null, record = true, presetId = null, read = null } = {}) {
    const previous = this.presetId;
    this.presetId = presetId; // read by the scene listeners, which run inside replace()
    try {
      return this.document.replace(doc, { frame, pose, record, read });
    } catch (error) {
      this.presetId = previous;
      throw error;
    }
  }

  /**
   * loadDocument() for a big document read by `document.readInSlices` (`read`), with the panels' rebuilds each in a
   * task of its own: while it runs, defer() queues them, and they run one by one with `pause()` (it resolves in a
   * later task) before each, so no one task holds the page for the whole build (a job may return a promise: it is
   * awaited). Resolves once all have run.
   */
  async loadInSlices(doc, { read, pause, ...options }) {
    this.#deferred = new Map();
    let failure = null;
    try {
      this.loadDocument(doc, { ...options, read });
      // The view is drawn first, in a slice of its own: the first frame's task is then only its commit, where
      // software WebGL draws it (a new context making its pipelines), not also the render and the labels' placing.
      this.#deferred = new Map([['view', () => this.view.renderIfNeeded()], ...this.#deferred]);
      while (this.#deferred.size) {
        await pause();
        const [key, job] = this.#deferred.entries().next().value;
        this.#deferred.delete(key);
        try {
          await job();
        } catch (error) {
          failure ??= error; // the other panels are still built
        }
      }
    } finally {
      this.#deferred = null;
    }
    if (failure) throw failure;
  }

  /**
   * Runs `job` now, or, while loadInSlices builds a big scene, in a task of its own after the jobs queued before it
   * (a job queued again under the same `key` replaces the earlier one and runs in its place at the end).
   */
  defer(key, job) {
    if (!this.#deferred) return job();
    this.#deferred.delete(key);
    this.#deferred.set(key, job);
  }

  #deferred = null; // key -> job, while loadInSlices runs

  /**
   * Edits the document through `mutate(draft)`. Consecutive edits with the same `key` within a second are one
   * undo step (typing in a field). Returns whether the edit loaded.
   */
  edit(mutate, { key = null } = {}) {
    return this.document.edit(mutate, { key });
  }

  undo() {
    this.document.undo();
  }

  redo() {
    this.document.redo();
  }

  /** `frame`: fit the view to the new scene; `pose`: the pose to show when the pose vector is new. */
  #sceneChanged(detail) {
    const { structural, replace, frame = false, pose = null } = detail;
    const scene = this.scene;
    this.#syncTargets();
    if (structural || replace || this.pose.length !== scene.dof) {
      this.pose = pose ? Float64Array.from(pose) : scene.defaultPose();
      if (this.selected >= scene.links.length) this.selected = -1;
    }
    const fk = scene.forwardKinematics(this.pose);
    this.view.setScene(scene, fk, { frame });
    this.view.updatePose(fk, this.pose);
    this.view.figure.setSelected(this.selected);
    this.#emit('scene', { structural: structural || replace });
    this.#emit('pose', { source: 'scene' });
    this.saveUrl();
  }

  /**
   * Adds a target for each effector without one and drops targets of removed effectors. Part of the change being
   * made, so not an undo step of its own; and only the targets section changes, which the solvers read directly, so
   * the scene is not loaded into the core a second time (on a 10,000-link scene that doubled the wait).
   */
  #syncTargets() {
    const current = this.targets;
    const names = new Set(this.scene.effectors.map((e) => e.name));
    const targets = structuredClone(current.filter((t) => names.has(t.effector)));
    const missing = this.scene.effectors.filter((e) => !targets.some((t) => t.effector === e.name));
    if (!missing.length && targets.length === current.length) return false;
    const pose = this.pose.length === this.scene.dof ? this.pose : this.scene.defaultPose();
    const added = missing.map((e) => e.name);
    targets.push(...automaticTargets(this.ik, this.scene, pose, added));
    this.document.setTargets(targets, { record: false });
  }

  /** Shows `pose` (a Float64Array of scene.dof values). */
  setPose(pose, source = 'user') {
    this.pose = Float64Array.from(pose);
    const fk = this.scene.forwardKinematics(this.pose);
    this.view.updatePose(fk, this.pose);
    this.#emit('pose', { source, fk });
    return fk;
  }

  setMode(mode) {
    if (!MODES.includes(mode)) throw new Error(`mode: unknown ${JSON.stringify(mode)}; one of ${MODES.join(', ')}`);
    if (mode === this.mode) return;
    this.mode = mode;
    this.#emit('mode', { mode });
    this.saveUrl();
  }

  select(index) {
    this.selected = index;
    this.view.figure?.setSelected(index);
    this.view.requestRender();
    this.#emit('select', { index });
  }

  /** Changes a target in the document without an undo step per drag event (the drag end records one). */
  setTargetValue(index, value, { record = false } = {}) {
    const targets = structuredClone(this.targets);
    const target = targets[index];
    if (!target) return;
    if (value.position) target.position = Array.from(value.position, (v) => +v.toFixed(6));
    if (value.quaternion) target.quaternion = Array.from(value.quaternion, (v) => +v.toFixed(8));
    if (value.enabled !== undefined) target.enabled = value.enabled;
    this.document.setTargets(targets, { record });
    this.#emit('targets', { index });
    this.saveUrl();
  }

  /** Sets the solver section (method and parameters) as an undo step. */
  setSolver(section) {
    this.document.setSolver(section);
    this.saveUrl();
  }

  /** The state a shared link carries. */
  shareState() {
    return { scene: this.doc, pose: Array.from(this.pose), mode: this.mode };
  }

  saveUrl() {
    if (this.doc) writeUrlState(this.shareState());
  }
}
