// The bar under the view: a scrubber over recorded iterations (IK) or over t between two poses (interpolation).
import { h } from './elements.js';

export class Scrubber {
  constructor(container) {
    this.container = container;
    this.label = h('span', { class: 'scrub-label' });
    this.playButton = h('button', { class: 'icon', 'aria-label': 'play', onclick: () => this.onPlay?.() }, '\u25b6');
    this.range = h('input', {
      type: 'range',
      min: '0',
      max: '1',
      step: '1',
      value: '0',
      'aria-label': 'scrubber',
      oninput: () => this.onInput?.(Number(this.range.value)),
    });
    this.caption = h('span', { class: 'scrub-caption' });
    container.append(this.caption, this.playButton, this.range, this.label);
    this.hide();
  }

  /** { caption, min, max, step, value, label, onInput, onPlay (absent: no play button) } */
  show({ caption, min, max, step, value, label, onInput, onPlay }) {
    this.container.hidden = false;
    this.caption.textContent = caption;
    Object.assign(this.range, { min: String(min), max: String(max), step: String(step) });
    this.range.value = String(value);
    this.label.textContent = label;
    this.onInput = onInput;
    this.onPlay = onPlay;
    this.playButton.hidden = !onPlay;
  }

  update(value, max, label) {
    if (max !== undefined) this.range.max = String(max);
    this.range.value = String(value);
    this.label.textContent = label;
  }

  setPlaying(playing) {
    this.playButton.textContent = playing ? '\u275a\u275a' : '\u25b6';
  }

  hide() {
    this.container.hidden = true;
  }
}
