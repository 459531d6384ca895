// The overlay in the view's corner: mode, solver status, iteration, error and the solver's milliseconds per frame.
import { h, formatNumber } from './elements.js';

export class Hud {
  constructor(container) {
    this.container = container;
    this.fields = {};
    for (const key of ['mode', 'status', 'iteration', 'error', 'ms', 'solutions']) {
      this.fields[key] = h('b', {});
      container.append(
        h(
          'div',
          { class: `hud-${key}`, hidden: key === 'solutions' },
          h(
            'span',
            {},
            {
              mode: 'mode',
              status: 'status',
              iteration: 'iteration',
              error: 'error',
              ms: 'solver ms/frame',
              solutions: 'solutions',
            }[key],
          ),
          this.fields[key],
        ),
      );
    }
  }

  /** A line under the fields, as wide as they are: the view's drawing quality on a software renderer (qualityNote). */
  setNote(text) {
    this.note ??= this.container.appendChild(h('div', { class: 'hud-note' }));
    this.note.textContent = text;
  }

  /** `status`: the solver's status (it colours the field); `word`: what to show for it (the status itself if absent). */
  set({ mode, status, word, iteration, error, ms, solutions }) {
    const f = this.fields;
    if (solutions !== undefined) {
      f.solutions.parentElement.hidden = !solutions;
      f.solutions.textContent = solutions ?? '';
    }
    if (mode !== undefined) f.mode.textContent = mode;
    if (status !== undefined) {
      f.status.textContent = word ?? status;
      f.status.dataset.status = status;
    }
    if (iteration !== undefined) f.iteration.textContent = String(iteration);
    if (error !== undefined) f.error.textContent = error === null ? '\u2014' : formatNumber(error, 6);
    if (ms !== undefined) f.ms.textContent = ms.toFixed(2);
    if (mode !== undefined) this.container.classList.toggle('ik', mode === 'inverse kinematics');
  }
}
