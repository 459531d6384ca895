// The scene document: the JSON the user edits, reloaded through ik.loadScene on every edit. The last valid load is
// what the page shows; an invalid draft keeps its error (with the field path the core named) until it is fixed.
// This class is the document's only owner: every change goes through one of its methods, user edits become undo
// steps, and what it hands out is frozen, so an edit that bypasses it throws (ES modules are strict code).
import { History } from './history.js';

const clone = (value) => structuredClone(value);

/** Freezes `value` and everything in it. Typed arrays cannot be frozen and are left as they are (JSON has none). */
function deepFreeze(value) {
  if (value === null || typeof value !== 'object' || ArrayBuffer.isView(value) || Object.isFrozen(value)) return value;
  for (const child of Object.values(value)) deepFreeze(child);
  return Object.freeze(value);
}

/** A frozen copy of `value`: the caller keeps its object, the document keeps one nobody can change. */
const frozenCopy = (value) => deepFreeze(clone(value));

/** Consecutive edits with one key within this time are one undo step (typing in a field). */
const COALESCE_MS = 1000;

/** "dh.joints[2].a: must be a number" → { path: "dh.joints[2].a", message: "must be a number" }. */
export function splitError(error) {
  const text = String(error?.message ?? error);
  const colon = text.indexOf(': ');
  if (colon > 0 && /^[\w.[\]]+$/.test(text.slice(0, colon))) {
    return { path: text.slice(0, colon), message: text.slice(colon + 2), text };
  }
  return { path: '', message: text, text };
}

/** Whether an input bound to `inputPath` should show an error the core reported at `errorPath`. */
export function pathMatches(inputPath, errorPath) {
  if (!errorPath || !inputPath) return false;
  const isPrefix = (a, b) => b === a || b.startsWith(`${a}.`) || b.startsWith(`${a}[`);
  return isPrefix(errorPath, inputPath) || isPrefix(inputPath, errorPath);
}

const effectorNames = (doc) => new Set([...(doc.dh ? ['tool'] : []), ...(doc.effectors ?? []).map((e) => e.name)]);
// Which joints there are: the links' names and joint types (or the DH rows' types), in order.
const jointsOf = (doc) =>
  JSON.stringify(doc.dh ? doc.dh.joints.map((j) => j.type) : (doc.links ?? []).map((l) => [l.name, l.joint?.type]));

/**
 * An edit of the chain carries the sections that hang on it along: targets of effectors it removed go with them, and
 * per-joint solver lists (a custom rest pose, one gain per joint) set for other joints are dropped, so the scene
 * still loads (the core checks both sections against the chain).
 */
function keepSectionsConsistent(before, draft) {
  if (Array.isArray(draft.targets)) {
    const names = effectorNames(draft);
    draft.targets = draft.targets.filter((t) => t.effector === undefined || names.has(t.effector));
  }
  const solver = draft.solver;
  if (solver && jointsOf(before) !== jointsOf(draft)) {
    delete solver.restPose;
    if (Array.isArray(solver.nullspaceGains) && solver.nullspaceGains.length > 1) delete solver.nullspaceGains;
  }
}

/**
 * Events: 'change' (a new valid document, or a reverted draft; detail.structural tells that the dof may change,
 * other detail fields are the caller's), 'error' (the draft did not load; detail { path, message, text }) and
 * 'history' (canUndo or canRedo may have changed).
 */
export class SceneDocument extends EventTarget {
  #ik;
  #coreKeys;
  #history = new History();
  #doc = null; // last valid document (frozen)
  #draft = null; // what the user typed, possibly invalid (frozen)
  #scene = null; // ik Scene of `doc`
  #error = null; // { path, message, text } of `draft`, or null
  #recordKey = null;
  #recordTime = 0;

  /** `coreKeys`: the top-level keys the core accepts; others (such as a playground-only section) are held back. */
  constructor(ik, coreKeys) {
    super();
    this.#ik = ik;
    this.#coreKeys = coreKeys;
    this.#history.addEventListener('change', () => this.dispatchEvent(new Event('history')));
  }

  /** The last valid document, frozen (copy it with structuredClone to build a new one). */
  get doc() {
    return this.#doc;
  }

  /** What the user typed, possibly invalid, frozen; the valid document when there is no pending error. */
  get draft() {
    return this.#draft;
  }

  get scene() {
    return this.#scene;
  }

  get error() {
    return this.#error;
  }

  get canUndo() {
    return this.#history.canUndo;
  }

  get canRedo() {
    return this.#history.canRedo;
  }

  /**
   * Replaces the whole document (a preset, a file, a URL, automation) and makes it an undo step; `detail` goes to
   * the listeners with `replace: true`. When it does not load, the last valid document stays and its error is
   * thrown (message with the field path first).
   */
  replace(doc, { record = true, read = null, ...detail } = {}) {
    if (!this.#set(doc, { ...detail, replace: true }, read)) {
      const message = this.#error.text;
      if (this.#doc) this.revert();
      throw new Error(message);
    }
    if (record) this.#record();
    return this.#scene;
  }

  /**
   * The core's half of replace() for a big document: reads `doc` into the core (one long call) and returns it read,
   * for replace(doc, { read }) in a later task, so that the page can paint in between (page-start.js). Throws the
   * core's error when it does not load, and then changes nothing.
   */
  read(doc) {
    const draft = frozenCopy(doc);
    return { doc, draft, scene: this.#load(draft) };
  }

  /**
   * read() in slices, for a big document that came from JSON text (a link, a scene URL, a file), with `pause(step)`
   * between them (it resolves in a later task, so the page paints and answers input in between): the document's
   * text, the frozen draft parsed back from it (the copy: no structuredClone, JSON holds nothing else), then the
   * core's read of the text (one call into the core, its own task; no walk for non-finite numbers, which JSON text
   * cannot hold). Returns what read() does; throws the core's error when it does not load, and changes nothing.
   */
  async readInSlices(doc, pause) {
    const text = JSON.stringify(doc);
    await pause('copy');
    const draft = deepFreeze(JSON.parse(text));
    await pause('core');
    const coreOnly = Object.keys(draft).every((k) => this.#coreKeys.has(k));
    this.loads++;
    return { doc, draft, scene: this.#ik.loadScene(coreOnly ? text : JSON.stringify(this.#forCore(draft))) };
  }

  /**
   * Applies `mutate(draft)` to a copy of the draft and loads it; a loaded user edit is an undo step, and edits with
   * the same `key` within a second are one (typing in a field). `record: false` for an edit that completes the
   * change being made (the enclosing step records the result). Returns whether it loaded.
   */
  edit(mutate, { key = null, record = true, ...detail } = {}) {
    const draft = clone(this.#draft ?? this.#doc);
    mutate(draft);
    keepSectionsConsistent(this.#draft ?? this.#doc, draft);
    const ok = this.#set(draft, { edit: true, ...detail });
    if (ok && record) this.#record(key);
    return ok;
  }

  /**
   * Sets the targets section without reloading the scene (the solvers take targets directly): a target drag calls
   * this per move with `record: false` and `commit()` at its end.
   */
  setTargets(targets, { record = false } = {}) {
    this.#setSection('targets', targets, record);
  }

  /** Sets the solver section without reloading the scene (the solvers are configured from it directly). */
  setSolver(section, { record = true } = {}) {
    this.#setSection('solver', section, record);
  }

  /** Records the current document as an undo step (the end of a drag whose moves were not recorded). */
  commit() {
    this.#record();
  }

  undo() {
    this.#restore(this.#history.undo());
  }

  redo() {
    this.#restore(this.#history.redo());
  }

  /** Drops an invalid draft, back to the last valid document. */
  revert() {
    this.#draft = this.#doc;
    this.#error = null;
    this.dispatchEvent(new CustomEvent('change', { detail: { structural: false, reverted: true } }));
  }

  /** How many drafts this document has handed to the core's loadScene (valid or not). */
  loads = 0;

  #forCore(doc) {
    return Object.fromEntries(Object.entries(doc).filter(([k]) => this.#coreKeys.has(k)));
  }

  #load(doc) {
    this.loads++;
    return this.#ik.loadScene(this.#forCore(doc));
  }

  /** Loads `doc` as the document; returns true when it loaded. Listeners may set the document again meanwhile. */
  #set(doc, detail, read = null) {
    const done = read?.doc === doc ? read : null; // read() already loaded it
    const draft = done ? done.draft : frozenCopy(doc);
    let scene;
    try {
      scene = done ? done.scene : this.#load(draft);
    } catch (error) {
      this.#draft = draft;
      this.#error = splitError(error);
      this.dispatchEvent(new CustomEvent('error', { detail: this.#error }));
      return false;
    }
    const previous = this.#scene;
    this.#scene = scene;
    this.#doc = draft;
    this.#draft = draft;
    this.#error = null;
    const structural = !previous || previous.dof !== scene.dof || previous.links.length !== scene.links.length;
    this.dispatchEvent(new CustomEvent('change', { detail: { structural, ...detail } }));
    previous?.dispose();
    return true;
  }

  /** A section the core reads only when a solver is made: the valid document and the draft both take it. */
  #setSection(name, value, record) {
    const section = frozenCopy(value);
    const withSection = (doc) => deepFreeze({ ...doc, [name]: section });
    const pending = this.#draft !== this.#doc;
    this.#doc = withSection(this.#doc);
    this.#draft = pending ? withSection(this.#draft) : this.#doc;
    if (record) this.#record();
  }

  #record(key = null) {
    const now = performance.now();
    if (key && key === this.#recordKey && now - this.#recordTime < COALESCE_MS) this.#history.replaceTop(this.#doc);
    else this.#history.record(this.#doc);
    this.#recordKey = key;
    this.#recordTime = now;
  }

  #restore(doc) {
    if (!doc) return;
    this.#recordKey = null; // the next keystroke starts a new step instead of overwriting the restored one
    this.#set(doc, { history: true });
  }
}
