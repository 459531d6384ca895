// Pose interpolation mode: a start and an end pose (captured from the current one) and a scrubber over t between
// them, linear in joint space (continuous joints the short way round, as the core's interpolatePose does).
import { h } from './elements.js';
import { poseText } from './pose-panel.js';

export class Interpolation {
  constructor(container, app, scrubber) {
    Object.assign(this, { container, app, scrubber });
    this.t = 0;
    this.playing = false;
    this.direction = 1;
    this.start = null;
    this.end = null;
    app.addEventListener('scene', (e) => {
      if (e.detail.structural || this.start?.length !== app.scene.dof) this.#defaults();
      this.render();
    });
    app.addEventListener('mode', () => this.#modeChanged());
  }

  #defaults() {
    const { scene } = this.app;
    this.start = Float64Array.from(this.app.pose);
    // The end pose: the preset's goal (where its targets come from), else three quarters of each joint's range.
    const goal = this.app.goalPose?.length === scene.dof ? this.app.goalPose : null;
    this.end = Float64Array.from(
      goal ?? scene.joints.map((j) => (j.limits ? j.limits[0] + 0.75 * (j.limits[1] - j.limits[0]) : 0.8)),
    );
    this.t = 0;
  }

  #vector(pose) {
    return poseText(pose ?? new Float64Array(0), 2);
  }

  render() {
    this.container.replaceChildren(
      h(
        'p',
        { class: 'hint' },
        'Given a start and an end pose vector, a motion is the interpolation between them: \u03b8(t) = (1\u2212t)\u00b7\u03b8start + t\u00b7\u03b8end.',
      ),
      h('div', { class: 'k' }, 'start pose'),
      h('code', { class: 'pose-vector' }, this.#vector(this.start)),
      h('div', { class: 'k' }, 'end pose'),
      h('code', { class: 'pose-vector' }, this.#vector(this.end)),
      h(
        'div',
        { class: 'button-row' },
        h(
          'button',
          { dataset: { action: 'set-start' }, onclick: () => this.#capture('start') },
          'Start = current pose',
        ),
        h('button', { dataset: { action: 'set-end' }, onclick: () => this.#capture('end') }, 'End = current pose'),
      ),
    );
  }

  #capture(which) {
    this[which] = Float64Array.from(this.app.pose);
    this.render();
    if (this.app.mode === 'interp') this.#show();
  }

  #modeChanged() {
    if (this.app.mode === 'interp') {
      this.#show();
      this.apply(this.t);
    } else {
      this.playing = false;
    }
  }

  #show() {
    this.scrubber.show({
      caption: 't',
      min: 0,
      max: 1,
      step: 0.001,
      value: this.t,
      label: this.t.toFixed(3),
      onInput: (t) => this.apply(t),
      onPlay: () => {
        this.playing = !this.playing;
        this.scrubber.setPlaying(this.playing);
        this.last = performance.now();
      },
    });
    this.scrubber.setPlaying(this.playing);
  }

  apply(t) {
    this.t = t;
    this.app.setPose(this.app.scene.interpolatePose(this.start, this.end, t), 'interpolation');
    this.scrubber.update(t, undefined, t.toFixed(3));
  }

  /** Per frame while playing: t runs back and forth over two seconds. */
  tick(now) {
    if (!this.playing || this.app.mode !== 'interp') return;
    const dt = (now - (this.last ?? now)) / 2000;
    this.last = now;
    let t = this.t + this.direction * dt;
    if (t > 1 || t < 0) {
      this.direction *= -1;
      t = Math.min(1, Math.max(0, t));
    }
    this.apply(t);
  }
}
