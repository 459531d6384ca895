// The scene document: the JSON the user edits, reloaded through ik.loadScene on every edit. The last valid load is
// what the page shows; an invalid draft keeps its error (with the field path the core named) until it is fixed.

const clone = (value) => structuredClone(value);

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

export class SceneDocument extends EventTarget {
  #ik;
  #coreKeys;

  /** `coreKeys`: the top-level keys the core accepts; others (such as a playground-only section) are held back. */
  constructor(ik, coreKeys) {
    super();
    this.#ik = ik;
    this.#coreKeys = coreKeys;
    this.doc = null; // last valid document
    this.draft = null; // what the user typed, possibly invalid
    this.scene = null; // ik Scene of `doc`
    this.error = null; // { path, message, text } of `draft`, or null
  }

  #load(doc) {
    const forCore = Object.fromEntries(Object.entries(doc).filter(([k]) => this.#coreKeys.has(k)));
    return this.#ik.loadScene(forCore);
  }

  /** Replaces the document; returns true when it loaded. `detail.structural` tells listeners the dof may change. */
  set(doc, detail = {}) {
    const draft = clone(doc);
    let scene;
    try {
      scene = this.#load(draft);
    } catch (error) {
      this.draft = draft;
      this.error = splitError(error);
      this.dispatchEvent(new CustomEvent('error', { detail: this.error }));
      return false;
    }
    const previous = this.scene;
    this.scene = scene;
    this.doc = draft;
    this.draft = clone(draft);
    this.error = null;
    const structural = !previous || previous.dof !== scene.dof || previous.links.length !== scene.links.length;
    this.dispatchEvent(new CustomEvent('change', { detail: { structural, ...detail } }));
    previous?.dispose();
    return true;
  }

  /** Applies `mutate(draft)` to a copy of the draft and loads it. */
  edit(mutate, detail = {}) {
    const draft = clone(this.draft ?? this.doc);
    mutate(draft);
    return this.set(draft, { edit: true, ...detail });
  }

  /** Drops an invalid draft, back to the last valid document. */
  revert() {
    this.draft = clone(this.doc);
    this.error = null;
    this.dispatchEvent(new CustomEvent('change', { detail: { structural: false, reverted: true } }));
  }
}
