// Forward kinematics as the lecture writes it: the selected frame K_n in world coordinates is the product
// T0 · (A1 J1(θ)) · … · (An Jn(θ)) of the transforms on the arcs from the root; each factor shows its attachment A_i
// and articulation J_i, the world matrix follows the pose live, and an optional step-through walks the tree depth
// first with its stack of transforms (push on the way down, pop on the way up).
import { h } from './elements.js';
import { tex } from './math.js';
import { chainProduct, complexJoints, traversal, axisName, isIdentity, rotates, childrenOf } from './kinematics.js';
import { valueUnit } from './joint-types.js';

const MAX_FACTORS = 7; // longer chains show their first and last factors around an expander
const STEP_MS = 900;

const fixed = (v, digits) => {
  const s = v.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
};

/** A 4×4 matrix as a bracketed table; every cell carries its full-precision value in data-value. */
function matrixTable(m, digits, attrs = {}) {
  return h(
    'table',
    { class: 'mat4', ...attrs },
    ...[0, 1, 2, 3].map((r) =>
      h(
        'tr',
        {},
        ...[0, 1, 2, 3].map((c) =>
          h(
            'td',
            { class: c === 3 && r < 3 ? 'pos' : '', dataset: { value: String(m[r * 4 + c]) } },
            fixed(m[r * 4 + c], digits),
          ),
        ),
      ),
    ),
  );
}

function updateTable(table, m, digits) {
  table.querySelectorAll('td').forEach((td, i) => {
    td.dataset.value = String(m[i]);
    td.textContent = fixed(m[i], digits);
  });
}

/** What the articulation J of each joint type is, in words. */
const JOINT_NOTES = {
  revolute: (axis, theta) => `rotation about ${axis} by ${theta}`,
  prismatic: (axis, theta) => `translation along ${axis} by ${theta}`,
  helical: (axis, theta) => `screw motion: rotation about ${axis} by ${theta}, with the translation its pitch gives`,
  fixed: () => 'fixed joint: identity',
};

const K = (i) => `K_{${i + 1}}`;
const T = (i) => `T_{${i + 1}}`;
/** Chains with more links pick the frame shown by its K number instead of a menu of every frame. */
const PICKER_MENU_MOST = 300;

export class FkPanel {
  constructor(container, app, view) {
    this.container = container;
    this.app = app;
    this.view = view;
    this.pinned = null; // factor shown in the detail: 'root' or a link index; null: the selected link's own arc
    this.preview = null; // the factor under the pointer
    this.expanded = false;
    this.walk = null; // { events, at, timer }
    // While a big scene loads (App.loadInSlices) the rebuild and the refresh are tasks of their own.
    app.addEventListener('scene', (e) => {
      if (e.detail.structural) (this.stopWalk(), (this.expanded = false), (this.pinned = null));
      app.defer('fk-panel', () => this.render());
    });
    app.addEventListener('select', () => ((this.pinned = null), app.defer('fk-panel', () => this.render())));
    app.addEventListener('pose', () => app.defer('fk-panel pose', () => this.refresh()));
  }

  /** The frame shown: the selected link, else the first effector's link (the free end), else the last link. */
  get index() {
    const { scene, selected } = this.app;
    if (!scene?.links.length) return -1;
    if (selected >= 0 && selected < scene.links.length) return selected;
    return scene.effectors[0]?.link ?? scene.links.length - 1;
  }

  /** A coupled (mimic) joint's source pose index, multiplier and offset (from the document), or null. */
  #mimicOf(link) {
    const mimic = this.app.doc?.links?.find((l) => l.name === link.name)?.joint?.mimic;
    const source = mimic && this.app.scene.links.find((l) => l.name === mimic.link);
    return source
      ? { index: source.joint.poseIndex, multiplier: mimic.multiplier ?? 1, offset: mimic.offset ?? 0 }
      : null;
  }

  #thetaTex(link) {
    const mimic = this.#mimicOf(link);
    if (mimic) {
      const { index, multiplier: m, offset: o } = mimic;
      const gain = m === 1 ? '' : m === -1 ? '-' : `${fixed(m, 3)}\\,`;
      return `${gain}\\theta_{${index + 1}}${o === 0 ? '' : `${o > 0 ? '+' : '-'}${fixed(Math.abs(o), 3)}`}`;
    }
    const j = link.joint.poseIndex;
    return j >= 0 ? String.raw`\theta_{${j + 1}}` : '';
  }

  /** TeX of the factor `f` on the arc to its link: A_i J_i(θ_j), without A when it is the identity, J when fixed. */
  #factorTex(f) {
    const link = this.app.scene.links[f.link];
    const A = `A_{${f.link + 1}}`;
    const J = `J_{${f.link + 1}}(${this.#thetaTex(link)})`;
    if (link.joint.poseIndex < 0 && !this.#mimicOf(link)) return A; // a fixed joint has no articulation
    return isIdentity(f.A) ? J : String.raw`\left(${A}\,${J}\right)`;
  }

  render() {
    const { scene } = this.app;
    const index = this.index;
    if (!scene || index < 0) return this.container.replaceChildren(h('p', { class: 'hint' }, 'No links yet.'));
    this.product = chainProduct(scene, this.app.pose, index);
    this.worldTable = matrixTable(this.product.world, 4, { dataset: { fk: 'world' }, 'aria-label': 'world matrix' });
    this.detail = h('div', { class: 'fk-detail' });
    this.container.replaceChildren(
      this.#heading(index),
      h(
        'div',
        { class: 'fk-product', dataset: { fk: 'product' } },
        tex(String.raw`{}^{W}T_{${K(index)}} =`),
        ...this.#productParts(),
      ),
      h(
        'p',
        { class: 'hint' },
        'One factor per arc from the root node K0: ',
        tex(String.raw`T_i = A_i\,J_i(\theta)`),
        ', the attachment to the parent, then the joint articulation. Hover or click a factor.',
      ),
      h('div', { class: 'fk-mats' }, this.#worldBox(index), this.detail),
      this.#walkBox(),
    );
    this.#renderDetail();
  }

  /** The card's title: whether the frame is a leaf, and the picker of the frame shown. */
  #heading(index) {
    const { scene } = this.app;
    // A menu of every frame, or on a long chain (whose menu would be thousands of options, rebuilt on every
    // selection) the frame's K number to type.
    const picker =
      scene.links.length > PICKER_MENU_MOST
        ? h(
            'label',
            { class: 'inline', title: `K1 to K${scene.links.length}: the frame shown` },
            'K',
            h('input', {
              class: 'num inline',
              type: 'number',
              min: '1',
              max: String(scene.links.length),
              step: '1',
              value: String(index + 1),
              'aria-label': 'frame shown',
              dataset: { fk: 'frame' },
              onchange: (e) => {
                const k = Math.round(Number(e.target.value));
                if (k >= 1 && k <= scene.links.length) this.app.select(k - 1);
                else e.target.value = String(this.index + 1);
              },
            }),
            ` \u00b7 ${scene.links[index].name}`,
          )
        : h(
            'select',
            {
              class: 'inline',
              'aria-label': 'frame shown',
              dataset: { fk: 'frame' },
              onchange: (e) => this.app.select(Number(e.target.value)),
            },
            ...scene.links.map((l, i) =>
              h('option', { value: String(i), selected: i === index }, `K${i + 1} \u00b7 ${l.name}`),
            ),
          );
    const children = childrenOf(scene).children[index].length;
    return h('h3', {}, 'Forward kinematics', h('small', {}, children ? `${children} child arcs` : 'leaf node'), picker);
  }

  /** A button per factor (hover or click for its A and J); a long chain folds its middle behind an expander. */
  #productParts() {
    const factors = this.product.factors;
    const { groupOf } = complexJoints(this.app.scene);
    const parts = [this.#factorButton('root', 'T_0', 'T0: the root node\u2019s position and orientation in the world')];
    const shown =
      this.expanded || factors.length <= MAX_FACTORS ? factors : [...factors.slice(0, 2), null, ...factors.slice(-3)];
    for (const f of shown) {
      parts.push(h('span', { class: 'dot' }, '\u00b7'));
      parts.push(f ? this.#arcButton(f, groupOf[f.link]) : this.#expander(factors.length - 5));
    }
    return parts;
  }

  #factorButton(key, source, title) {
    return h(
      'button',
      {
        class: `factor${this.#active() === key ? ' active' : ''}`,
        title,
        dataset: { factor: String(key) },
        onmouseenter: () => this.#setPreview(key),
        onmouseleave: () => this.#setPreview(null),
        onfocus: () => this.#setPreview(key),
        onblur: () => this.#setPreview(null),
        onclick: () => this.#pin(key),
      },
      tex(source),
    );
  }

  /** The factor of one arc, marked when its link is part of a complex joint (`group`). */
  #arcButton(f, group) {
    const { scene } = this.app;
    const button = this.#factorButton(
      f.link,
      this.#factorTex(f),
      `${T(f.link).replace(/[{}_]/g, '')}: the arc to K${f.link + 1} \u00b7 ${scene.links[f.link].name}`,
    );
    if (group) {
      button.classList.add('in-group');
      if (group.head === f.link) button.classList.add('group-start');
      if (group.tail === f.link) button.classList.add('group-end');
      button.title += ` (part of the ${group.name} joint ${group.joint}, ${group.dof} DOF)`;
    }
    return button;
  }

  #expander(hidden) {
    return h(
      'button',
      { class: 'factor more', title: 'show every factor', onclick: () => ((this.expanded = true), this.render()) },
      `\u22ef ${hidden} more`,
    );
  }

  #worldBox(index) {
    return h(
      'div',
      { class: 'mat-box' },
      h('div', { class: 'k' }, tex(String.raw`${K(index)}`), ' in world \u00b7 live'),
      h(
        'div',
        { class: 'mat-row' },
        this.worldTable,
        h(
          'div',
          { class: 'mat-note' },
          `Columns 1\u20133: the axes of K${index + 1} in world coordinates; column 4 (amber): its origin. The core\u2019s forward kinematics.`,
        ),
      ),
    );
  }

  /**
   * Live numbers: the world matrix and the factor detail follow the pose; while the panel's tab is hidden (a solver
   * playing in IK mode) they are brought up to date when it is shown instead (main.js calls refresh then).
   */
  refresh() {
    if (!this.worldTable || this.index < 0 || this.container.closest('[hidden]')) return;
    this.product = chainProduct(this.app.scene, this.app.pose, this.index);
    updateTable(this.worldTable, this.product.world, 4);
    this.#renderDetail();
  }

  #active() {
    return this.preview ?? this.pinned ?? this.index;
  }

  #setPreview(key) {
    this.preview = key;
    this.#renderDetail();
    this.#emphasize();
  }

  #pin(key) {
    this.pinned = this.pinned === key ? null : key;
    this.container
      .querySelectorAll('.factor')
      .forEach((b) => b.classList.toggle('active', b.dataset.factor === String(this.#active())));
    this.#renderDetail();
  }

  #renderDetail() {
    if (!this.detail || !this.product) return;
    const { scene } = this.app;
    const key = this.#active();
    for (const b of this.container.querySelectorAll('.fk-product .factor'))
      b.classList.toggle('active', b.dataset.factor === String(key));
    // Every shown factor's matrix on its button, for checking the product (full precision). By button, not by factor:
    // a long chain shows a few of its factors (looking up a button for each of 10,000 took a tenth of a second).
    const byLink = new Map(this.product.factors.map((f) => [String(f.link), f]));
    for (const b of this.container.querySelectorAll('.fk-product .factor[data-factor]')) {
      const matrix = b.dataset.factor === 'root' ? this.product.root : byLink.get(b.dataset.factor)?.T;
      if (matrix) b.dataset.matrix = JSON.stringify(matrix);
    }
    if (key === 'root') {
      const p = scene.root.position.map((v) => fixed(v, 3)).join(', ');
      this.detail.replaceChildren(
        h(
          'div',
          { class: 'mat-box' },
          h('div', { class: 'k' }, tex('T_0'), ' root node'),
          matrixTable(this.product.root, 3),
          h('div', { class: 'mat-note' }, `placed at (${p}) in the world`),
        ),
      );
      return;
    }
    const f = this.product.factors.find((x) => x.link === key) ?? this.product.factors.at(-1);
    const link = scene.links[f.link];
    const { type, axis, poseIndex } = link.joint;
    const [x, y, z] = link.origin.position.map((v) => fixed(v, 3));
    const attachNote = isIdentity(f.A)
      ? 'identity: a zero-length link'
      : `origin: move (${x}, ${y}, ${z})${rotates(f.A) ? ', then rotate' : ''}`;
    const mimic = this.#mimicOf(link);
    const unit = valueUnit(this.app.ik, type);
    const theta = mimic
      ? `${fixed(mimic.multiplier, 3)}\u00b7\u03b8${mimic.index + 1} + ${fixed(mimic.offset, 3)} = ` +
        `${fixed(mimic.multiplier * this.app.pose[mimic.index] + mimic.offset, 3)}${unit} (mimic)`
      : poseIndex >= 0
        ? `\u03b8${poseIndex + 1} = ${fixed(f.value, 3)}${unit}`
        : '';
    const jointNote = JOINT_NOTES[type]?.(axisName(axis), theta) ?? `${type} joint`;
    this.detail.replaceChildren(
      h(
        'div',
        { class: 'mat-box' },
        h('div', { class: 'k' }, tex(`A_{${f.link + 1}}`), ' attachment'),
        matrixTable(f.A, 3, { dataset: { fk: 'attachment' } }),
        h('div', { class: 'mat-note' }, attachNote),
      ),
      h(
        'div',
        { class: 'mat-box' },
        h(
          'div',
          { class: 'k' },
          tex(poseIndex < 0 && !mimic ? `J_{${f.link + 1}} = I` : `J_{${f.link + 1}}(${this.#thetaTex(link)})`),
          ' articulation',
        ),
        matrixTable(f.J, 3, { dataset: { fk: 'articulation' } }),
        h('div', { class: 'mat-note' }, jointNote),
      ),
    );
  }

  // ---- the depth-first traversal, step by step

  #walkBox() {
    this.walkEl = h('div', { class: 'walk', dataset: { fk: 'walk' } });
    this.walkButton = h(
      'button',
      {
        dataset: { action: 'traverse' },
        title: 'walk the tree depth first, pushing a transform on the way down and popping it on the way up',
        onclick: () => (this.walk ? this.stopWalk() : this.startWalk()),
      },
      this.walk ? 'Close traversal' : 'Traverse the tree (depth first)',
    );
    const box = h('div', {}, h('div', { class: 'button-row' }, this.walkButton), this.walkEl);
    if (this.walk) this.#renderWalk();
    return box;
  }

  startWalk() {
    this.walk = { events: traversal(this.app.scene), at: 0, timer: null };
    this.walkButton.textContent = 'Close traversal';
    this.#renderWalk();
  }

  stopWalk() {
    if (!this.walk) return;
    clearInterval(this.walk.timer);
    this.walk = null;
    if (this.walkEl) this.walkEl.replaceChildren();
    if (this.walkButton) this.walkButton.textContent = 'Traverse the tree (depth first)';
    this.#emphasize();
  }

  #stepWalk(delta) {
    const w = this.walk;
    if (!w) return;
    w.at = Math.max(0, Math.min(w.events.length - 1, w.at + delta));
    if (w.at === w.events.length - 1 && w.timer) this.#togglePlay();
    this.#renderWalk();
  }

  #togglePlay() {
    const w = this.walk;
    if (w.timer) {
      clearInterval(w.timer);
      w.timer = null;
    } else {
      if (w.at === w.events.length - 1) w.at = 0;
      w.timer = setInterval(() => this.#stepWalk(1), STEP_MS);
    }
    this.#renderWalk();
  }

  #renderWalk() {
    const w = this.walk;
    const { scene } = this.app;
    const e = w.events[w.at];
    const name = (i) => (i < 0 ? 'the root node K0' : `K${i + 1} \u00b7 ${scene.links[i].name}`);
    const productTex = (stack) => {
      const ts = stack.map(T);
      const shown = ts.length > 6 ? [...ts.slice(0, 2), String.raw`\cdots`, ...ts.slice(-2)] : ts;
      return ['T_0', ...shown].join(String.raw`\,`);
    };
    let caption;
    if (e.op === 'start')
      caption = ['Start at the root node K0: the stack holds ', tex('T_0'), ', its place in the world.'];
    else if (e.op === 'end') caption = ['Every node visited; the stack is back to ', tex('T_0'), '.'];
    else if (e.op === 'push')
      caption = [
        `Down the arc to ${name(e.node)}: push `,
        tex(T(e.node)),
        '; ',
        tex(`${K(e.node)} = ${productTex(e.stack)}`),
        e.leaf ? '. A leaf node: back up next.' : '.',
      ];
    else caption = [`Back up from ${name(e.node)}: pop `, tex(T(e.node)), `; continue at ${name(e.back)}.`];
    const top = e.stack.length ? e.stack[e.stack.length - 1] : -1;
    const rows = [...e.stack].reverse();
    const visible = rows.length > 6 ? [...rows.slice(0, 5), null, rows.at(-1)] : rows;
    const stackList = h(
      'ol',
      { class: 'fk-stack', 'aria-label': 'transform stack', dataset: { depth: String(e.stack.length) } },
      ...visible.map((i) =>
        i === null
          ? h('li', { class: 'muted' }, `\u22ef ${rows.length - 6} more`)
          : h('li', { class: i === top ? 'top' : '' }, tex(T(i)), ` ${scene.links[i].name}`),
      ),
      h('li', { class: `root${top < 0 ? ' top' : ''}` }, tex('T_0'), ' root'),
    );
    this.walkEl.replaceChildren(
      h(
        'div',
        { class: 'walk-body' },
        h(
          'div',
          { class: 'walk-stack' },
          h('div', { class: 'k' }, `stack \u00b7 depth ${e.stack.length + 1}`),
          stackList,
        ),
        h(
          'div',
          { class: 'walk-text' },
          h(
            'div',
            { class: 'k' },
            `step ${w.at} / ${w.events.length - 1} \u00b7 ${e.op === 'start' || e.op === 'end' ? e.op : e.op}`,
          ),
          h('p', { class: 'walk-caption', dataset: { op: e.op } }, ...caption),
          h(
            'div',
            { class: 'button-row' },
            h(
              'button',
              { 'aria-label': 'previous step', disabled: w.at === 0, onclick: () => this.#stepWalk(-1) },
              '\u2039',
            ),
            h(
              'button',
              {
                class: 'primary',
                dataset: { action: 'walk-step' },
                disabled: w.at === w.events.length - 1,
                onclick: () => this.#stepWalk(1),
              },
              'Step \u203a',
            ),
            h(
              'button',
              { dataset: { action: 'walk-play' }, onclick: () => this.#togglePlay() },
              w.timer ? '\u275a\u275a Pause' : '\u25b6 Play',
            ),
          ),
        ),
      ),
    );
    this.#emphasize();
  }

  /** The view's emphasis: the traversal's stack (current node brightest), else the factor under the pointer. */
  #emphasize() {
    const figure = this.view.figure;
    if (!figure) return;
    if (this.walk) {
      const e = this.walk.events[this.walk.at];
      figure.setEmphasis(e.stack, e.op === 'push' ? e.node : -1);
    } else if (typeof this.preview === 'number') figure.setEmphasis([], this.preview);
    else figure.setEmphasis([], -1);
    this.view.requestRender();
  }
}
