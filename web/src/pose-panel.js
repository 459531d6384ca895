// Forward kinematics: the pose vector as one slider per joint, and the world frames it gives.
import { h, formatNumber } from './elements.js';
import { complexJoints } from './kinematics.js';
import { jointRange, jointType, valueUnit } from './joint-types.js';
import './pose-sliders.css';

export class PosePanel {
  constructor(container, app) {
    this.app = app;
    this.container = container;
    this.rows = [];
    this.atLimit = new Set();
    app.addEventListener('scene', (e) => e.detail.structural && this.build());
    app.addEventListener('scene', () => this.refresh());
    app.addEventListener('pose', () => this.refresh());
  }

  build() {
    const { scene } = this.app;
    this.vector = h('code', { class: 'pose-vector' });
    const list = h('div', { class: 'sliders' });
    const { groupOf } = complexJoints(scene);
    this.rows = scene.joints.map((joint, i) => {
      const [lo, hi] = jointRange(this.app.ik, joint);
      const slider = h('input', {
        type: 'range',
        min: String(lo),
        max: String(hi),
        step: String((hi - lo) / 1000),
        'aria-label': `joint ${i + 1} ${joint.name}`,
        dataset: { joint: String(i) },
        oninput: (e) => {
          const pose = Float64Array.from(this.app.pose);
          pose[i] = Number(e.target.value);
          this.app.setPose(pose, 'slider');
        },
      });
      const value = h('span', { class: 'value' });
      const row = h(
        'label',
        {
          class: 'slider-row',
          title: `${joint.name}: ${joint.type}${joint.limits ? `, limits [${joint.limits.map((v) => formatNumber(v, 3)).join(', ')}]` : jointType(this.app.ik, joint.type).periodic ? ', continuous' : ', unlimited'}`,
        },
        h(
          'span',
          { class: 'joint-name' },
          groupOf[joint.link]
            ? h(
                'span',
                { class: 'badge complex', title: `${groupOf[joint.link].name} joint: ${groupOf[joint.link].dof} DOF` },
                groupOf[joint.link].kind,
              )
            : '',
          h('b', {}, `\u03b8${i + 1}`),
          ` ${joint.name}`,
        ),
        slider,
        value,
      );
      list.append(row);
      return { row, slider, value, joint, unit: valueUnit(this.app.ik, joint.type) };
    });
    const buttons = h(
      'div',
      { class: 'button-row' },
      h('button', { onclick: () => this.#set(() => 0) }, 'Zero'),
      h('button', { onclick: () => this.#set((j) => (j.limits ? (j.limits[0] + j.limits[1]) / 2 : 0)) }, 'Mid-limits'),
      h(
        'button',
        {
          onclick: () =>
            this.#set((j) => {
              const [lo, hi] = jointRange(this.app.ik, j);
              return lo + Math.random() * (hi - lo);
            }),
        },
        'Random',
      ),
    );
    this.container.replaceChildren(
      h(
        'p',
        { class: 'hint' },
        'The pose is the vector of all joint values, in scene order. Each slider moves one arc\u2019s articulation; FK multiplies the transforms from the root K0 down to every frame.',
      ),
      scene.dof ? list : h('p', { class: 'hint' }, 'This scene has no movable joints.'),
      h('div', { class: 'k' }, 'pose vector \u03b8'),
      this.vector,
      buttons,
    );
    this.refresh();
  }

  #set(valueOf) {
    this.app.setPose(Float64Array.from(this.app.scene.joints.map(valueOf)), 'slider');
  }

  /** Joints (pose indices) at a limit, highlighted in the list. */
  setAtLimit(indices) {
    this.atLimit = new Set(indices);
    this.refresh();
  }

  refresh() {
    const pose = this.app.pose;
    if (!this.rows.length && this.app.scene?.dof) this.build();
    this.rows.forEach(({ row, slider, value, joint, unit }, i) => {
      if (document.activeElement !== slider) slider.value = String(pose[i]);
      value.textContent = `${formatNumber(pose[i], 3)}${unit}`;
      const lim = joint.limits;
      row.classList.toggle(
        'at-limit',
        this.atLimit.has(i) || (lim && (pose[i] <= lim[0] + 1e-9 || pose[i] >= lim[1] - 1e-9)),
      );
    });
    if (this.vector) this.vector.textContent = `[${Array.from(pose, (v) => formatNumber(v, 3)).join(', ')}]`;
  }
}
