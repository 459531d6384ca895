// The Denavit–Hartenberg table (standard/distal or modified/proximal): four parameters per row, the joint type and
// limits, an optional tool transform. The chain updates as you type; an invalid value is marked at its field.
import { h, numberField, setPath, markErrors, parseNumber } from './elements.js';
import { defaultJointRange } from './default-joint-range.js';

const PARAMS = [
  ['a', 'a', 'link length: distance along x'],
  ['alpha', '\u03b1', 'link twist: angle about x (rad)'],
  ['d', 'd', 'link offset: distance along z (the variable of a prismatic joint)'],
  ['theta', '\u03b8', 'joint angle offset about z (rad; a revolute joint adds its value)'],
];

export function newDhScene() {
  return {
    format: 'ikplay-scene',
    version: 1,
    name: 'DH chain',
    dh: {
      convention: 'standard',
      joints: [
        { type: 'revolute', a: 0.5, alpha: 0, d: 0, theta: 0 },
        { type: 'revolute', a: 0.4, alpha: 0, d: 0, theta: 0 },
      ],
    },
  };
}

export class DhTable {
  constructor(container, app) {
    this.app = app;
    this.container = container;
    app.addEventListener('scene', (e) => {
      if (e.detail.structural || !this.container.contains(document.activeElement)) this.render();
      else markErrors(this.container, null);
    });
    app.addEventListener('error', (e) => markErrors(this.container, e.detail));
  }

  render() {
    const doc = this.app.document.draft;
    if (!doc) return;
    if (!doc.dh) {
      this.container.replaceChildren(this.#startCard());
      return;
    }
    const { dh } = doc;
    this.container.replaceChildren(
      h(
        'section',
        { class: 'card' },
        this.#heading(dh),
        h('p', { class: 'hint' }, 'Angles in radians; type pi/2 or 90deg. Leave limits empty for a continuous joint.'),
        this.#table(dh),
        this.#toolRow(dh),
        this.#addRowButton(),
      ),
    );
    markErrors(this.container, this.app.document.error);
  }

  /** For a link-tree scene: a button that starts a DH chain instead. */
  #startCard() {
    return h(
      'section',
      { class: 'card' },
      h('h3', {}, 'Denavit\u2013Hartenberg table'),
      h('p', { class: 'hint' }, 'This scene is a hand-built link tree. Start a chain from a DH table instead:'),
      h(
        'button',
        { dataset: { action: 'new-dh' }, onclick: () => this.app.loadDocument(newDhScene()) },
        'New DH chain',
      ),
    );
  }

  /** Sets the value at document `path` (each keystroke of one field is one undo step). */
  #setField = (value, path) => this.app.edit((d) => setPath(d, path, value), { key: path });

  /** Sets a limit at `path` ("dh.joints[i].limits[c]"); an empty value removes the row's limits. */
  #setLimit(value, path) {
    this.app.edit(
      (d) => {
        const row = Number(/joints\[(\d+)\]/.exec(path)[1]);
        const joint = d.dh.joints[row];
        if (value === '') delete joint.limits;
        else {
          joint.limits ??= defaultJointRange(this.app.ik, joint.type === 'prismatic' ? 'prismatic' : 'revolute');
          setPath(d, path, value);
        }
      },
      { key: path },
    );
  }

  /** The title with the convention (standard or modified) chooser. */
  #heading(dh) {
    return h(
      'h3',
      {},
      'Denavit\u2013Hartenberg table',
      h(
        'select',
        {
          class: 'inline',
          dataset: { path: 'dh.convention' },
          'aria-label': 'DH convention',
          onchange: (e) => this.#setField(e.target.value, 'dh.convention'),
        },
        h('option', { value: 'standard', selected: dh.convention === 'standard' }, 'standard (distal)'),
        h('option', { value: 'modified', selected: dh.convention === 'modified' }, 'modified (proximal, Craig)'),
      ),
    );
  }

  #table(dh) {
    return h(
      'div',
      { class: 'table-scroll', dataset: { errorAnchor: '' } },
      h(
        'table',
        { class: 'dh' },
        h(
          'thead',
          {},
          h(
            'tr',
            {},
            h('th', {}, 'i'),
            h('th', { title: 'revolute or prismatic' }, 'type'),
            ...PARAMS.map(([, label, title]) => h('th', { title }, label)),
            h('th', {}, 'min'),
            h('th', {}, 'max'),
            h('th', {}),
          ),
        ),
        h(
          'tbody',
          {},
          dh.joints.map((joint, i) => this.#row(joint, i)),
        ),
      ),
    );
  }

  /** Row `i`: the joint type, the four parameters, the limits and a remove button. */
  #row(joint, i) {
    const base = `dh.joints[${i}]`;
    return h(
      'tr',
      {},
      h('th', { title: `joint ${i + 1}: frame K${i} to K${i + 1}` }, String(i + 1)),
      h(
        'td',
        {},
        h(
          'select',
          {
            dataset: { path: `${base}.type` },
            'aria-label': `row ${i + 1} type`,
            onchange: (e) => this.#setField(e.target.value, `${base}.type`),
          },
          h('option', { value: 'revolute', selected: joint.type !== 'prismatic' }, 'R'),
          h('option', { value: 'prismatic', selected: joint.type === 'prismatic' }, 'P'),
        ),
      ),
      ...PARAMS.map(([key]) =>
        h('td', {}, numberField(`${base}.${key}`, joint[key] ?? 0, this.#setField, { label: `row ${i + 1} ${key}` })),
      ),
      ...[0, 1].map((c) => h('td', {}, this.#limitInput(joint, i, c))),
      h(
        'td',
        {},
        h(
          'button',
          {
            class: 'icon',
            title: `remove row ${i + 1}`,
            'aria-label': `remove row ${i + 1}`,
            onclick: () => this.app.edit((d) => d.dh.joints.splice(i, 1)),
          },
          '\u00d7',
        ),
      ),
    );
  }

  /** Row `i`'s limit `c` (0: min, 1: max); empty when the joint is continuous. */
  #limitInput(joint, i, c) {
    const path = `dh.joints[${i}].limits[${c}]`;
    return h('input', {
      class: 'num',
      type: 'text',
      value: joint.limits ? String(+joint.limits[c].toFixed(4)) : '',
      placeholder: '\u2013',
      dataset: { path },
      'aria-label': `row ${i + 1} limit ${c ? 'max' : 'min'}`,
      oninput: (e) => this.#setLimit(e.target.value.trim() === '' ? '' : parseNumber(e.target.value), path),
    });
  }

  /** The fixed tool transform after the last joint: xyz, then rpy. */
  #toolRow(dh) {
    const tool = dh.tool ?? { xyz: [0, 0, 0], rpy: [0, 0, 0] };
    const field = (key, c) =>
      numberField(`dh.tool.${key}[${c}]`, tool[key]?.[c] ?? 0, (value, path) =>
        this.app.edit(
          (d) => {
            d.dh.tool ??= { xyz: [0, 0, 0], rpy: [0, 0, 0] };
            setPath(d, path, value);
          },
          { key: path },
        ),
      );
    return h(
      'div',
      { class: 'field tool', dataset: { errorAnchor: '' } },
      h('span', { class: 'field-label', title: 'fixed transform after the last joint' }, 'tool'),
      h(
        'div',
        { class: 'vec six' },
        ...['x', 'y', 'z'].map((l, c) => h('label', {}, h('span', {}, l), field('xyz', c))),
        ...['r', 'p', 'y'].map((l, c) => h('label', {}, h('span', {}, l), field('rpy', c))),
      ),
    );
  }

  #addRowButton() {
    return h(
      'div',
      { class: 'button-row' },
      h(
        'button',
        {
          dataset: { action: 'add-dh-row' },
          onclick: () => this.app.edit((d) => d.dh.joints.push({ type: 'revolute', a: 0.3, alpha: 0, d: 0, theta: 0 })),
        },
        '+ Row',
      ),
    );
  }
}
