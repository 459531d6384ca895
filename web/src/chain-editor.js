// Building chains: the tree of links (click to select, as in the view), the selected link's arc (attachment
// transform and joint articulation), adding children and effectors, removing and renaming.
import * as THREE from 'three';
import { sphericalJointLinks, universalJointLinks } from 'ikplay';
import { h, numberField, setPath, markErrors, formatNumber } from './elements.js';
import { complexJoints, childrenOf, axisName } from './kinematics.js';
import { defaultJointRange } from './default-joint-range.js';
import { VirtualList } from './virtual-list.js';
import { declarableJointType, declarableJointTypes, jointType } from './joint-types.js';

const AXES = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] };
/** Above this many rows the link tree is a virtual list (virtual-list.js); rows are TREE_ROW_HEIGHT CSS px. */
const VIRTUAL_TREE_FROM = 300;
const TREE_ROW_HEIGHT = 28;
/** A universal joint's second axis after the first (x → y → z → x). */
const NEXT_AXIS = { x: 'y', y: 'z', z: 'x' };
/** What a new joint's parameter starts at (helical: a 0.05 rise per radian, about a third of a unit per turn). */
const NEW_PARAMETER = { pitch: 0.05 };
const PARAMETER_TITLES = { pitch: 'translation along the axis per radian of turn (scene units / rad)' };
const jointLabel = (t) => `${t.name} \u00b7 ${t.values} DOF`;

/** The coordinate axis least aligned with `axis` (a universal joint's second axis must not repeat the first). */
function leastAlignedAxis(axis) {
  const k = [0, 1, 2].reduce((best, c) => (Math.abs(axis[c]) < Math.abs(axis[best]) ? c : best), 0);
  return AXES['xyz'[k]];
}

function uniqueName(taken, stem) {
  for (let i = 1; ; i++) if (!taken.has(`${stem}${i}`)) return `${stem}${i}`;
}

/** The scene's tree as hand-built links (for editing a DH chain as a tree): same frames, same FK. */
export function linksFromScene(scene) {
  const euler = new THREE.Euler();
  const links = scene.links.map((link, i) => {
    euler.setFromQuaternion(new THREE.Quaternion(...link.origin.quaternion), 'ZYX');
    const joint = { type: link.joint.type };
    if (link.joint.poseIndex >= 0) joint.axis = link.joint.axis;
    const limits = link.joint.poseIndex >= 0 ? scene.joints[link.joint.poseIndex].limits : null;
    if (limits) joint.limits = limits;
    return {
      name: link.name,
      parent: link.parent < 0 ? null : scene.links[link.parent].name,
      origin: { xyz: link.origin.position, rpy: [euler.x, euler.y, euler.z] },
      joint,
    };
  });
  const effectors = scene.effectors.map((e) => ({ name: e.name, link: scene.links[e.link].name, offset: e.offset }));
  return { links, effectors };
}

export class ChainEditor {
  constructor(container, app) {
    this.app = app;
    this.container = container;
    this.addOptions = { type: 'revolute', axis: 'z', direction: 'x', length: 0.5 };
    app.addEventListener('scene', (e) => {
      const typing = this.container.contains(document.activeElement) && document.activeElement.matches('input.num');
      if (typing && !e.detail.structural) markErrors(this.container, null);
      else {
        if (e.detail.structural) this.#treeScroll = 0; // another tree: from its top
        app.defer('chain-editor', () => this.render()); // a task of its own while a big scene loads
      }
    });
    app.addEventListener('select', () => app.defer('chain-editor', () => this.render()));
    app.addEventListener('error', (e) => this.#revealLink(e.detail) || this.showError(e.detail));
  }

  /**
   * An error on a link that is not the selected one (say, a rename that clashes with another link's name): selects
   * that link so the message appears at its field, not only in the banner. True when it did.
   */
  #revealLink(error) {
    const m = /^links\[(\d+)\]/.exec(error?.path ?? '');
    const valid = this.app.document.doc?.links ?? [];
    if (!m || this.app.document.draft?.dh || valid.length !== this.#docLinks.length) return false;
    const name = valid[Number(m[1])]?.name;
    const index = this.app.scene?.links.findIndex((l) => l.name === name) ?? -1;
    if (index < 0 || index === this.app.selected) return false;
    this.app.select(index); // renders the link's form, with the error at its field
    this.container.querySelector('.field-error')?.scrollIntoView({ block: 'nearest' });
    return true;
  }

  get #docLinks() {
    return this.app.document.draft?.links ?? [];
  }

  /**
   * The draft's index of the link named `name` in the valid document. While links are only edited (not added or
   * removed) the draft keeps the valid document's order, so a draft that renamed the link, or gave two links one
   * name, still maps to the right entry.
   */
  #docIndex(name) {
    const valid = this.app.document.doc?.links ?? [];
    const j = valid.findIndex((l) => l.name === name);
    if (j >= 0 && valid.length === this.#docLinks.length) return j;
    return this.#docLinks.findIndex((l) => l.name === name);
  }

  render() {
    const { scene } = this.app;
    if (!scene) return;
    const isDh = Boolean(this.app.document.draft?.dh);
    this.#tree = null;
    this.container.replaceChildren(
      this.#outline(scene),
      isDh ? this.#dhNote() : this.#linkForm(scene),
      isDh ? '' : this.#effectorList(),
    );
    if (this.#tree) {
      this.#tree.element.scrollTop = this.#treeScroll;
      this.#tree.update();
    }
    this.showError(this.app.document.error);
  }

  showError(error) {
    markErrors(this.container, error);
  }

  /** The tree of links: the root node, one row per arc (a complex joint is one row), a summary and a legend. */
  #outline(scene) {
    const { groupOf, groups } = complexJoints(scene);
    const { children } = childrenOf(scene);
    const leaves = scene.links.filter((_, i) => children[i].length === 0).length;
    const complexCount = groups.length ? ` \u00b7 ${groups.length} complex` : '';
    return h(
      'section',
      { class: 'card' },
      h(
        'h3',
        {},
        'Links',
        h(
          'small',
          { dataset: { summary: '' } },
          `${scene.links.length} arcs \u00b7 ${leaves} leaves${complexCount} \u00b7 ${scene.dof} DOF \u00b7 ${scene.effectors.length} effectors`,
        ),
      ),
      h(
        'p',
        { class: 'hint' },
        'A tree of nodes joined by arcs; each link hangs from its parent by an arc: the attachment transform, then the joint articulation. Click a link here or in the view.',
      ),
      this.#treeList(scene, groupOf, children),
      this.#legend(),
    );
  }

  /**
   * The tree as a list: the root node's row, then a button per link indented by its depth (a complex joint's links
   * count once). A long tree is a virtual list (only the rows in view exist) that keeps its scroll position across
   * renders (a click re-renders the editor).
   */
  #treeList(scene, groupOf, children) {
    const depth = [];
    const selectedGroup = groupOf[this.app.selected];
    const effectorsOf = new Map();
    for (const e of scene.effectors) effectorsOf.set(e.link, [...(effectorsOf.get(e.link) ?? []), e]);
    const root = () =>
      h(
        'li',
        { class: 'tree-root', title: 'the root node: the only node placed in world coordinates' },
        h('span', { class: 'badge root' }, 'W'),
        h('span', { class: 'frame-name' }, 'K0'),
        h('span', { class: 'link-name' }, 'root node'),
        h('span', { class: 'node-tag' }, 'world'),
      );
    const rows = []; // link indices, one per row
    scene.links.forEach((link, i) => {
      depth[i] =
        link.parent < 0
          ? 1
          : depth[link.parent] + (groupOf[link.parent] && groupOf[link.parent] === groupOf[i] ? 0 : 1);
      const group = groupOf[i];
      if (group && group.tail !== i) return; // a complex joint is one row, at its last link (which carries the body)
      rows.push(i);
    });
    const item = (i) => {
      const group = groupOf[i];
      const selected = group ? group === selectedGroup : i === this.app.selected;
      const leaf = children[i].length === 0;
      return h('li', {}, this.#treeItem(scene, i, group, depth[i], selected, leaf, effectorsOf.get(i) ?? []));
    };
    if (rows.length <= VIRTUAL_TREE_FROM) return h('ul', { class: 'tree' }, root(), rows.map(item));
    const list = new VirtualList({
      count: rows.length + 1,
      rowHeight: TREE_ROW_HEIGHT,
      className: 'tree',
      label: `the tree's ${rows.length} links`,
      render: (k) => (k === 0 ? root() : item(rows[k - 1])),
    });
    list.element.addEventListener('scroll', () => (this.#treeScroll = list.element.scrollTop));
    this.#tree = list; // render() restores its scroll position once it is in the page
    return list.element;
  }

  #treeScroll = 0;
  #tree = null;

  /** The row of link `i` (or of the complex joint `group` ending there): badge, frame, name, tags, effectors, DOF. */
  #treeItem(scene, i, group, depth, selected, leaf, linkEffectors) {
    const link = scene.links[i];
    const type = group ? 'complex' : link.joint.type;
    const kind = group ? null : declarableJointType(this.app.ik, link.joint.type);
    const badge = group ? group.kind : kind.badge;
    const dof = group ? group.dof : kind.values;
    const effectors = linkEffectors.map((e) =>
      h('span', { class: 'eff-badge', title: 'effector: the free end of the chain' }, `\u25ce ${e.name}`),
    );
    return h(
      'button',
      {
        class: `tree-item${selected ? ' selected' : ''}`,
        style: `padding-left:${0.5 + Math.min(depth, 12) * 0.9}rem`,
        'aria-pressed': String(selected),
        dataset: { link: String(i), ...(group ? { group: group.kind, dof: String(dof) } : {}) },
        onclick: () => this.app.select(i),
      },
      h(
        'span',
        {
          class: `badge ${type}`,
          title: group ? `${group.name} joint: ${group.dof} revolute joints on zero-length links` : link.joint.type,
        },
        badge,
      ),
      h('span', { class: 'frame-name' }, group ? `K${group.head + 1}\u2013${i + 1}` : `K${i + 1}`),
      h('span', { class: 'link-name' }, link.name),
      leaf ? h('span', { class: 'node-tag', title: 'a leaf node: no child' }, 'leaf') : '',
      ...effectors,
      h('span', { class: 'dof', title: 'degrees of freedom of this joint' }, `${dof} DOF`),
    );
  }

  #legend() {
    return h(
      'p',
      { class: 'legend' },
      ...declarableJointTypes(this.app.ik).map((t) =>
        h('span', {}, h('span', { class: `badge ${t.complex ? 'complex' : t.name}` }, t.badge), ` ${t.name}`),
      ),
      h('span', { class: 'eff-badge' }, '\u25ce effector: the free end'),
    );
  }

  #dhNote() {
    return h(
      'section',
      { class: 'card' },
      h(
        'p',
        { class: 'hint' },
        'This chain is defined by its Denavit\u2013Hartenberg table (below). Convert it to a link tree to add branches, effectors or prismatic joints by hand.',
      ),
      h('button', { onclick: () => this.#convertToTree() }, 'Convert to link tree'),
    );
  }

  #convertToTree() {
    const { links, effectors } = linksFromScene(this.app.scene);
    this.app.edit((doc) => {
      delete doc.dh;
      doc.links = links;
      doc.effectors = effectors;
    });
  }

  /** The selected link's form: its arc (attachment, then articulation), adding below it, removing it. */
  #linkForm(scene) {
    const index = this.app.selected;
    if (index < 0) {
      return h(
        'section',
        { class: 'card' },
        h('p', { class: 'hint' }, 'Select a link to edit its arc, add a child or an effector.'),
        this.#addRow(null),
      );
    }
    const name = complexJoints(scene).groupOf[index]?.joint ?? scene.links[index].name; // a complex joint's document link
    const k = this.#docIndex(name);
    const link = this.#docLinks[k];
    if (!link)
      return h('section', { class: 'card' }, h('p', { class: 'hint' }, `Link ${name} is not in the document.`));
    const base = `links[${k}]`;
    const group = complexJoints(scene).groupOf[index];
    return h(
      'section',
      { class: 'card link-form' },
      h(
        'h3',
        {},
        `K${index + 1} \u00b7 ${name}`,
        h('small', {}, link.parent ? `child of ${link.parent}` : 'on the root K0'),
      ),
      group ? this.#groupNote(scene, group) : '',
      ...this.#attachmentFields(base, name, link),
      ...this.#articulationFields(
        k,
        base,
        link.joint ?? { type: 'fixed' },
        scene.links[group?.head ?? index].joint.type,
      ),
      this.#addRow(name),
      this.#removeButton(scene, name, group),
    );
  }

  /** Sets the value at document `path` (each keystroke of one field is one undo step). */
  #setField = (value, path) => this.app.edit((doc) => setPath(doc, path, value), { key: path });

  /** Number fields for the vector at `path`, one per label. */
  #vector(path, values, labels) {
    return h(
      'div',
      { class: 'vec', dataset: { errorAnchor: '' } },
      ...labels.map((l, i) =>
        h('label', {}, h('span', {}, l), numberField(`${path}[${i}]`, values?.[i] ?? 0, this.#setField)),
      ),
    );
  }

  /** For a link of a spherical or universal joint: which complex joint it is part of and how it is built. */
  #groupNote(scene, group) {
    return h(
      'p',
      { class: 'hint group-note' },
      h('span', { class: 'badge complex' }, group.kind),
      ` Part of the ${group.name} joint ${scene.links[group.tail].name} (${group.dof} DOF): revolute joints about ${group.links
        .map((m) => axisName(scene.links[m].joint.axis))
        .join(', then ')}, with zero-length links between them (K${group.head + 1}\u2013K${group.tail + 1}).`,
    );
  }

  /** The link's name and its attachment transform to the parent (translate, then roll-pitch-yaw). */
  #attachmentFields(base, name, link) {
    return [
      h(
        'div',
        { class: 'field' },
        h('span', { class: 'field-label' }, 'name'),
        h('input', {
          type: 'text',
          value: link.name,
          dataset: { path: `${base}.name` },
          'aria-label': 'link name',
          onchange: (e) => this.#rename(name, e.target.value.trim()),
        }),
      ),
      h(
        'div',
        { class: 'field' },
        h('span', { class: 'field-label', title: 'attachment to the parent: translate xyz' }, 'origin xyz'),
        this.#vector(`${base}.origin.xyz`, link.origin?.xyz, ['x', 'y', 'z']),
      ),
      h(
        'div',
        { class: 'field' },
        h(
          'span',
          { class: 'field-label', title: 'then rotate roll-pitch-yaw about fixed x, y, z (rad)' },
          'origin rpy',
        ),
        this.#vector(`${base}.origin.rpy`, link.origin?.rpy, ['r', 'p', 'y']),
      ),
    ];
  }

  /**
   * The joint articulation of document link `k`: its type, then the keys that type declares (its axes, none for a
   * spherical joint; its parameters, such as helical's pitch) and, unless it takes no values, its limits. `valueType`
   * is the registry type of its values (for a complex joint, that of the joints the core built from it).
   */
  #articulationFields(k, base, joint, valueType) {
    const kind = declarableJointType(this.app.ik, joint.type);
    const typeField = h(
      'div',
      { class: 'field' },
      h('span', { class: 'field-label' }, 'joint'),
      h(
        'select',
        {
          dataset: { path: `${base}.joint.type` },
          'aria-label': 'joint type',
          onchange: (e) => this.#setJointType(k, e.target.value),
        },
        ...declarableJointTypes(this.app.ik).map((t) =>
          h('option', { value: t.name, selected: t.name === joint.type }, t.name),
        ),
      ),
    );
    if (!kind?.values) return [typeField];
    const axisTitles = {
      axis:
        kind.axes.length > 1
          ? 'the first axis, in the link frame after the origin'
          : 'in the link frame after the origin',
      axis2: 'the second axis, as the turn about the first carries it',
    };
    return [
      typeField,
      ...kind.axes.map((key) =>
        h(
          'div',
          { class: 'field' },
          h('span', { class: 'field-label', title: axisTitles[key] }, key),
          this.#vector(`${base}.joint.${key}`, joint[key], ['x', 'y', 'z']),
        ),
      ),
      ...kind.parameters.map((key) =>
        h(
          'div',
          { class: 'field' },
          h('span', { class: 'field-label', title: PARAMETER_TITLES[key] }, key),
          h(
            'div',
            { class: 'vec', dataset: { errorAnchor: '' } },
            numberField(`${base}.joint.${key}`, joint[key], this.#setField, {
              label: `joint ${key}`,
              title: PARAMETER_TITLES[key],
            }),
          ),
        ),
      ),
      this.#limitsField(k, base, joint, valueType),
    ];
  }

  /**
   * A checkbox that limits the joint (or leaves it continuous when its values wrap, else unlimited), then min and max
   * when limited; a newly limited joint gets the default range of its values' type `valueType`.
   */
  #limitsField(k, base, joint, valueType) {
    const limited = Array.isArray(joint.limits);
    return h(
      'div',
      { class: 'field' },
      h('span', { class: 'field-label' }, 'limits'),
      h(
        'div',
        { class: 'vec', dataset: { errorAnchor: '' } },
        h(
          'label',
          { class: 'check' },
          h('input', {
            type: 'checkbox',
            checked: limited,
            onchange: (e) => this.#toggleLimits(k, e.target.checked, valueType),
          }),
          limited ? '' : jointType(this.app.ik, valueType).periodic ? 'continuous' : 'unlimited',
        ),
        ...(limited
          ? ['min', 'max'].map((end, c) =>
              h(
                'label',
                {},
                h('span', {}, end),
                numberField(`${base}.joint.limits[${c}]`, joint.limits[c], this.#setField),
              ),
            )
          : []),
      ),
    );
  }

  /** Removes the link (for a complex joint: the whole joint, from its first link) with its subtree. */
  #removeButton(scene, name, group) {
    return h(
      'div',
      { class: 'button-row' },
      h(
        'button',
        { class: 'danger', onclick: () => this.#remove(group ? group.joint : name) },
        group ? `Remove the ${group.name} joint ${name} and its subtree` : `Remove ${name} and its subtree`,
      ),
    );
  }

  #addRow(parentName) {
    const o = this.addOptions;
    const select = (key, values, label, labels = {}, attrs = {}) =>
      h(
        'select',
        {
          'aria-label': label,
          dataset: { add: key },
          ...attrs,
          onchange: (e) => {
            o[key] = e.target.value;
            if (key === 'type') this.render(); // the axis choice depends on the kind of joint
          },
        },
        ...values.map((v) => h('option', { value: v, selected: v === o[key] }, labels[v] ?? v)),
      );
    const axisLabels =
      o.type === 'universal'
        ? Object.fromEntries(Object.entries(NEXT_AXIS).map(([a, b]) => [a, `${a} then ${b}`]))
        : o.type === 'spherical'
          ? { x: 'x, y, z', y: 'x, y, z', z: 'x, y, z' }
          : {};
    const types = declarableJointTypes(this.app.ik);
    const kind = types.find((t) => t.name === o.type);
    return h(
      'div',
      { class: 'add-row' },
      h('div', { class: 'k' }, parentName ? `Add to ${parentName}` : 'Add a link on the root'),
      h(
        'div',
        { class: 'add-grid' },
        h(
          'label',
          {},
          h('span', {}, 'joint'),
          select(
            'type',
            types.map((t) => t.name),
            'new joint type',
            Object.fromEntries(types.map((t) => [t.name, jointLabel(t)])),
          ),
        ),
        h(
          'label',
          {},
          h('span', {}, o.type === 'universal' ? 'axes' : 'axis'),
          select('axis', ['x', 'y', 'z'], 'new joint axis', axisLabels, { disabled: !kind.axes.length }),
        ),
        h('label', {}, h('span', {}, 'along'), select('direction', ['x', 'y', 'z'], 'offset direction')),
        h(
          'label',
          {},
          h('span', {}, 'length'),
          h('input', {
            class: 'num',
            type: 'text',
            value: String(o.length),
            'aria-label': 'new link length',
            dataset: { add: 'length' },
            oninput: (e) => (o.length = Number(e.target.value)),
          }),
        ),
      ),
      kind.complex
        ? h(
            'p',
            { class: 'hint' },
            `A complex joint: ${kind.values} one-DOF revolute joints with zero-length links between them, as the lecture models an n-DOF joint.`,
          )
        : '',
      ...kind.parameters.map((key) =>
        h(
          'p',
          { class: 'hint', title: PARAMETER_TITLES[key] },
          `A ${kind.name} joint's ${key} starts at ${formatNumber(NEW_PARAMETER[key])}; set it in the new link's form.`,
        ),
      ),
      h(
        'div',
        { class: 'button-row' },
        h(
          'button',
          { class: 'primary', dataset: { action: 'add-child' }, onclick: () => this.#addChild(parentName) },
          parentName ? '+ Child link' : '+ Root link',
        ),
        parentName
          ? h(
              'button',
              { dataset: { action: 'add-effector' }, onclick: () => this.#addEffector(parentName) },
              '+ Effector here',
            )
          : '',
      ),
    );
  }

  #offset() {
    const length = Number.isFinite(this.addOptions.length) ? this.addOptions.length : 0.5;
    return AXES[this.addOptions.direction].map((v) => v * length);
  }

  #addChild(parentName) {
    const taken = new Set(this.#docLinks.map((l) => l.name));
    const name = uniqueName(taken, 'link');
    const { type, axis } = this.addOptions;
    const kind = declarableJointType(this.app.ik, type);
    // The new link sits at the end of the parent's body: its effector offset when it has one, else `length` along.
    const xyz = parentName ? this.#offset() : [0, 0, 0];
    const origin = { xyz, rpy: [0, 0, 0] };
    let added;
    if (type === 'spherical') added = sphericalJointLinks(name, parentName, origin);
    else if (type === 'universal')
      added = universalJointLinks(name, parentName, origin, AXES[axis], AXES[NEXT_AXIS[axis]]);
    else {
      const joint = { type, ...(kind.values ? { axis: AXES[axis] } : {}) };
      for (const key of kind.parameters) joint[key] = NEW_PARAMETER[key];
      added = [{ name, parent: parentName, origin, joint }];
    }
    const ok = this.app.edit((doc) => {
      doc.links ??= [];
      doc.links.push(...added);
    });
    if (ok) this.app.select(this.app.scene.links.findIndex((l) => l.name === name));
  }

  #addEffector(linkName) {
    const doc = this.app.document.draft;
    const name = uniqueName(new Set((doc.effectors ?? []).map((e) => e.name)), 'effector');
    this.app.edit((d) => {
      d.effectors ??= [];
      d.effectors.push({ name, link: linkName, offset: this.#offset() });
    });
  }

  #rename(from, to) {
    if (!to || to === from) return this.render();
    this.app.edit((doc) => {
      for (const l of doc.links) {
        if (l.name === from) l.name = to;
        if (l.parent === from) l.parent = to;
      }
      for (const e of doc.effectors ?? []) if (e.link === from) e.link = to;
    });
  }

  #remove(name) {
    const doc = this.app.document.draft;
    const gone = new Set([name]);
    for (let grew = true; grew;) {
      grew = false;
      for (const l of doc.links) if (gone.has(l.parent) && !gone.has(l.name)) (gone.add(l.name), (grew = true));
    }
    this.app.select(-1);
    this.app.edit((d) => {
      d.links = d.links.filter((l) => !gone.has(l.name));
      d.effectors = (d.effectors ?? []).filter((e) => !gone.has(e.link));
    });
  }

  /**
   * Gives document link `k` a joint of `type` with the keys that type declares: its axes and limits kept where it
   * has them, a new parameter at its starting value. The link stays selected (a complex joint changes its links).
   */
  #setJointType(k, type) {
    const kind = declarableJointType(this.app.ik, type);
    const { name } = this.#docLinks[k];
    const ok = this.app.edit((doc) => {
      const old = doc.links[k].joint ?? {};
      const joint = { type };
      if (kind.axes.includes('axis')) joint.axis = old.axis ?? AXES.z;
      if (kind.axes.includes('axis2')) joint.axis2 = old.axis2 ?? leastAlignedAxis(joint.axis);
      for (const key of kind.parameters) joint[key] = old[key] ?? NEW_PARAMETER[key];
      if (kind.values && old.limits) joint.limits = old.limits;
      doc.links[k].joint = joint;
    });
    if (ok) this.app.select(this.app.scene.links.findIndex((l) => l.name === name));
  }

  #toggleLimits(k, on, valueType) {
    this.app.edit((doc) => {
      const joint = doc.links[k].joint;
      if (on) joint.limits = defaultJointRange(this.app.ik, valueType);
      else delete joint.limits;
    });
  }

  #effectorList() {
    const doc = this.app.document.draft;
    const effectors = doc.effectors ?? [];
    const edit = (value, path) => this.app.edit((d) => setPath(d, path, value), { key: path });
    return h(
      'section',
      { class: 'card' },
      h('h3', {}, 'Effectors', h('small', {}, 'named points: a link plus an offset')),
      effectors.length
        ? h(
            'div',
            { class: 'effectors' },
            ...effectors.map((e, i) =>
              h(
                'div',
                { class: 'effector-row', dataset: { errorAnchor: '' } },
                h('span', { class: 'eff-name' }, `\u25ce ${e.name}`),
                h('span', { class: 'muted' }, `on ${e.link}`),
                ...[0, 1, 2].map((c) =>
                  numberField(`effectors[${i}].offset[${c}]`, e.offset?.[c] ?? 0, edit, {
                    label: `${e.name} offset ${'xyz'[c]}`,
                  }),
                ),
                h(
                  'button',
                  {
                    class: 'icon',
                    title: `remove ${e.name}`,
                    'aria-label': `remove ${e.name}`,
                    onclick: () => this.app.edit((d) => d.effectors.splice(i, 1)),
                  },
                  '\u00d7',
                ),
              ),
            ),
          )
        : h('p', { class: 'hint' }, 'No effector yet: select a link and press \u201c+ Effector here\u201d.'),
      h('p', { class: 'hint' }, `Offsets in the link frame; e.g. ${formatNumber(0.5)} along x.`),
    );
  }
}
