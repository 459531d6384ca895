// Forward kinematics: the pose vector as one slider per joint, and the world frames it gives.
import { h, formatNumber } from './elements.js';
import { complexJoints } from './kinematics.js';
import { jointRange, jointType, valueUnit } from './joint-types.js';
import { VirtualList } from './virtual-list.js';
import './pose-sliders.css';

/** Above this many joints the sliders are a virtual list (only the rows in view exist). */
export const VIRTUAL_FROM = 200;
/** A slider row's height in a virtual list (CSS px; pose-sliders.css gives the rows this height). */
const ROW_HEIGHT = 28;
/** The pose vector lists this many values of a long pose, then says how many there are. */
const VECTOR_SHOWN = 60;

/** "[0.1, 0.2, …]": the pose vector (`digits` decimals), a long one cut after VECTOR_SHOWN values with its length said. */
export function poseText(pose, digits = 3) {
  const shown = Array.from(pose.subarray(0, VECTOR_SHOWN), (v) => formatNumber(v, digits)).join(', ');
  if (pose.length <= VECTOR_SHOWN) return `[${shown}]`;
  return `[${shown}, \u2026] (${pose.length.toLocaleString('en')} values; the first ${VECTOR_SHOWN} shown)`;
}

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
    this.groupOf = complexJoints(scene).groupOf;
    this.rows = [];
    this.virtual = null;
    let list;
    if (scene.dof > VIRTUAL_FROM) {
      // A long chain: only the rows in view exist (virtual-list.js), made as they scroll in.
      this.virtual = new VirtualList({
        count: scene.dof,
        rowHeight: ROW_HEIGHT,
        className: 'sliders',
        label: `${scene.dof} joint sliders`,
        render: (i) => {
          const entry = this.#row(scene.joints[i], i);
          entry.row.entry = entry; // what refresh() updates while the row exists
          this.#show(entry, i);
          return entry.row;
        },
      });
      list = h(
        'div',
        {},
        h(
          'p',
          { class: 'hint', dataset: { sliders: 'virtual' } },
          `${scene.dof.toLocaleString('en')} joints: scroll the list for any joint's slider.`,
        ),
        this.virtual.element,
      );
    } else {
      list = h('div', { class: 'sliders' });
      this.rows = scene.joints.map((joint, i) => {
        const entry = this.#row(joint, i);
        list.append(entry.row);
        return entry;
      });
    }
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

  /** Joint `i`'s row: its name, its slider and its value. */
  #row(joint, i) {
    const groupOf = this.groupOf;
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
    return { row, slider, value, joint, unit: valueUnit(this.app.ik, joint.type) };
  }

  /** Brings row entry `entry` (joint `i`) up to the pose shown. */
  #show({ row, slider, value, joint, unit }, i) {
    const pose = this.app.pose;
    if (i >= pose.length) return;
    if (document.activeElement !== slider) slider.value = String(pose[i]);
    value.textContent = `${formatNumber(pose[i], 3)}${unit}`;
    const lim = joint.limits;
    row.classList.toggle(
      'at-limit',
      this.atLimit.has(i) || (lim && (pose[i] <= lim[0] + 1e-9 || pose[i] >= lim[1] - 1e-9)),
    );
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
    if (!this.rows.length && !this.virtual && this.app.scene?.dof) this.build();
    this.rows.forEach((entry, i) => this.#show(entry, i));
    // A long chain's list refreshes the rows that exist: the work per pose is a screenful, whatever the length.
    this.virtual?.forEach((i, row) => this.#show(row.entry, i));
    if (this.vector) this.vector.textContent = poseText(pose);
  }
}
