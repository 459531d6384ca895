// Undo and redo of document edits: a list of snapshots (JSON text) with a cursor.
export class History extends EventTarget {
  #states = [];
  #index = -1;
  #limit;

  constructor(limit = 200) {
    super();
    this.#limit = limit;
  }

  /** Records `state` after an edit; drops the redo branch. Equal consecutive states are recorded once. */
  record(state) {
    const text = JSON.stringify(state);
    if (this.#states[this.#index] === text) return;
    this.#states.splice(this.#index + 1);
    this.#states.push(text);
    if (this.#states.length > this.#limit) this.#states.shift();
    this.#index = this.#states.length - 1;
    this.#changed();
  }

  /** Replaces the latest state (consecutive keystrokes in one field are one step). */
  replaceTop(state) {
    if (this.#index < 0) return this.record(state);
    this.#states.splice(this.#index + 1);
    this.#states[this.#index] = JSON.stringify(state);
    this.#changed();
  }

  get canUndo() {
    return this.#index > 0;
  }

  get canRedo() {
    return this.#index < this.#states.length - 1;
  }

  undo() {
    if (!this.canUndo) return null;
    this.#index--;
    this.#changed();
    return JSON.parse(this.#states[this.#index]);
  }

  redo() {
    if (!this.canRedo) return null;
    this.#index++;
    this.#changed();
    return JSON.parse(this.#states[this.#index]);
  }

  #changed() {
    this.dispatchEvent(new Event('change'));
  }
}
