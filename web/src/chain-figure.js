// A drawn kinematic tree: bones between frames, joint glyphs (revolute: a disc across its axis; prismatic: a rail;
// helical: a threaded rod), effector markers, and the frames K0, K1, ... of the lecture. Built once per scene, updated
// from packed FK output.
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { screwGeometry } from './screw-glyph.js';

const Y = new THREE.Vector3(0, 1, 0);
const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 16, 1);
const unitSphere = new THREE.SphereGeometry(1, 20, 12);
const unitBox = new THREE.BoxGeometry(1, 1, 1);

export const COLORS = {
  bone: 0x9aa9bb,
  selected: 0x4fa3ff,
  revolute: 0x2bb39a,
  prismatic: 0xb48ead,
  helical: 0xa6d13b,
  fixed: 0x6b7786,
  limit: 0xff5a5a,
  effector: 0xffa53a,
  path: 0xc98a2e,
  current: 0xffd166,
};

const standard = (color, extra = {}) =>
  new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.1, ...extra });

function label(text, className) {
  const el = document.createElement('div');
  el.className = `label ${className}`;
  el.textContent = text;
  return new CSS2DObject(el);
}

/**
 * How each joint type is drawn along its axis (a fixed joint has no glyph): its geometry with its scale (`r`: the bone
 * radius, `reach`: the scene's size, `pitch`: a helical joint's), and how far the joint's value carries its frame
 * along the axis. The glyph stays with the parent, centred where the value is zero: a revolute disc turns in place,
 * the frame slides along a prismatic rail and screws along a helical thread.
 */
const GLYPHS = {
  revolute: { geometry: () => unitCylinder, scale: (r) => [r * 2.3, r * 0.9, r * 2.3], travel: () => 0 },
  prismatic: { geometry: () => unitBox, scale: (r, reach) => [r * 1.1, reach * 0.16, r * 1.1], travel: (v) => v },
  helical: {
    geometry: (r, reach, pitch) =>
      screwGeometry({ radius: r * 1.05, length: reach * 0.22, turns: 6, tube: r * 0.24, hand: pitch < 0 ? -1 : 1 }),
    scale: () => [1, 1, 1],
    travel: (v, pitch) => pitch * v,
    own: true, // a geometry per joint, disposed with the figure
  },
};

/** The pitch of each helical link by name (the scene's joint sections carry it; its links do not). */
function helicalPitches(scene) {
  if (!scene.links.some((l) => l.joint.type === 'helical')) return new Map();
  const links = scene.toJSON().links ?? [];
  return new Map(links.filter((l) => l.joint?.type === 'helical').map((l) => [l.name, l.joint.pitch]));
}

const frameAt = (packed, i, position, quaternion) => {
  const o = i * 7;
  position?.set(packed[o], packed[o + 1], packed[o + 2]);
  quaternion?.set(packed[o + 3], packed[o + 4], packed[o + 5], packed[o + 6]);
};

/**
 * Sizes for drawing a scene: `reach` (largest distance of a frame from the root) and the bone `radius`.
 */
export function measureScene(scene, fk) {
  const root = new THREE.Vector3(...scene.root.position);
  const p = new THREE.Vector3();
  const q = new THREE.Vector3();
  let reach = 0;
  const bones = [];
  const all = [...scene.links.map((_, i) => [fk.links, i]), ...scene.effectors.map((_, i) => [fk.effectors, i])];
  for (const [packed, i] of all) {
    frameAt(packed, i, p);
    reach = Math.max(reach, p.distanceTo(root));
  }
  scene.links.forEach((link, i) => {
    if (link.parent < 0) return;
    frameAt(fk.links, i, p);
    frameAt(fk.links, link.parent, q);
    const d = p.distanceTo(q);
    if (d > 1e-9) bones.push(d);
  });
  bones.sort((a, b) => a - b);
  reach = Math.max(reach, 0.5);
  const typical = bones.length ? bones[bones.length >> 1] : reach / 2;
  return { reach, radius: Math.max(reach * 0.004, Math.min(reach * 0.02, typical * 0.16)) };
}

/** One material per role; a ghost draws its bones and effectors in `color`, everything at `opacity`. */
function figureMaterials(ghost, color, opacity) {
  const transparent = opacity < 1;
  const mat = (c) => standard(c, { transparent, opacity, depthWrite: !transparent });
  return {
    bone: mat(ghost ? color : COLORS.bone),
    selected: mat(COLORS.selected),
    revolute: mat(COLORS.revolute),
    prismatic: mat(COLORS.prismatic),
    helical: mat(COLORS.helical),
    fixed: mat(COLORS.fixed),
    limit: mat(COLORS.limit),
    effector: mat(ghost ? color : COLORS.effector),
    path: mat(COLORS.path),
    current: mat(COLORS.current),
  };
}

export class ChainFigure extends THREE.Group {
  /**
   * `ghost`: thin bones and effector dots only, in `color` at `opacity` (for ghost poses, race and solutions).
   */
  constructor(scene, size, { ghost = false, color = COLORS.bone, opacity = 1 } = {}) {
    super();
    this.scene = scene;
    this.ghost = ghost;
    this.radius = ghost ? size.radius * 0.6 : size.radius;
    this.materials = figureMaterials(ghost, color, opacity);
    this.emphasis = { path: new Set(), current: -1 };
    this.bones = []; // { mesh, from: link index or -1 (root), to: link index, toEffector: effector index, owner }
    this.joints = []; // per link: { sphere, glyph, axis, type, pitch }
    this.pitches = ghost ? new Map() : helicalPitches(scene);
    this.effectorMarks = [];
    this.frameAxes = [];
    this.labels = [];
    this.pickables = [];
    this.selected = -1;

    scene.links.forEach((link, i) => {
      this.#addBone(link.parent, i, -1, link.parent);
      this.#addJoint(link, i, size.reach);
    });
    scene.effectors.forEach((effector, e) => {
      this.#addBone(effector.link, -1, e, effector.link);
      this.#addEffectorMark(effector);
    });
    if (!ghost) this.#addFrames(size.reach);
  }

  /** A bone from link `from` (-1: the root) to link `to` or effector `toEffector`; picking it selects `owner`. */
  #addBone(from, to, toEffector, owner) {
    const mesh = new THREE.Mesh(unitCylinder, this.materials.bone);
    mesh.userData.link = owner;
    this.add(mesh);
    this.bones.push({ mesh, from, to, toEffector, owner });
    if (owner >= 0) this.pickables.push(mesh);
  }

  /** Link `i`'s joint: a sphere at its frame and, unless fixed, its type's glyph (GLYPHS). */
  #addJoint(link, i, reach) {
    const r = this.radius;
    // Ghosts draw bones only: many of them play at once on long chains.
    const sphere = new THREE.Mesh(unitSphere, this.materials.bone);
    sphere.scale.setScalar(r * 1.15);
    sphere.userData.link = i;
    sphere.visible = !this.ghost;
    this.add(sphere);
    if (!this.ghost) this.pickables.push(sphere);
    const joint = {
      sphere,
      glyph: null,
      axis: new THREE.Vector3(...link.joint.axis).normalize(),
      type: link.joint.type,
      pitch: this.pitches.get(link.name) ?? 0,
    };
    const style = GLYPHS[link.joint.type];
    if (!this.ghost && style) {
      const glyph = new THREE.Mesh(style.geometry(r, reach, joint.pitch), this.materials[link.joint.type]);
      glyph.scale.set(...style.scale(r, reach));
      glyph.userData.link = i;
      glyph.userData.ownGeometry = Boolean(style.own);
      this.add(glyph);
      this.pickables.push(glyph);
      joint.glyph = glyph;
    }
    this.joints.push(joint);
  }

  #addEffectorMark(effector) {
    const mark = new THREE.Mesh(unitSphere, this.materials.effector);
    mark.scale.setScalar(this.radius * (this.ghost ? 1.6 : 1.8));
    mark.userData.link = effector.link;
    this.add(mark);
    this.effectorMarks.push(mark);
  }

  /** The frames K0 (root), K1, ... as axes with their labels, and the effectors' name labels. */
  #addFrames(reach) {
    const { scene } = this;
    const axesSize = Math.max(reach * 0.07, this.radius * 4);
    const root = new THREE.Group();
    root.position.set(...scene.root.position);
    root.quaternion.set(...scene.root.quaternion);
    root.add(new THREE.AxesHelper(axesSize * 1.6));
    root.add(this.#label('K0', 'frame root', 0, undefined, { frame: 0, keep: true }));
    this.add(root);
    this.rootFrame = root;
    // Frames that always coincide with their parent's (no translation, a joint that never carries its frame along
    // its axis) share one label.
    const labelOf = [];
    scene.links.forEach((link, i) => {
      const axes = new THREE.AxesHelper(axesSize);
      const travels = GLYPHS[link.joint.type]?.travel(1, this.joints[i].pitch);
      const coincident = link.parent >= 0 && !travels && Math.hypot(...link.origin.position) < 1e-9;
      if (coincident) {
        labelOf[i] = labelOf[link.parent];
        labelOf[i].element.textContent += `\u00b7${i + 1}`;
        labelOf[i].element.title += `, ${link.name}`;
      } else {
        labelOf[i] = this.#label(`K${i + 1}`, 'frame', axesSize * 0.3, link.name, { frame: i + 1, link: i });
        axes.add(labelOf[i]);
      }
      this.add(axes);
      this.frameAxes.push(axes);
    });
    scene.effectors.forEach((effector, e) => {
      this.effectorMarks[e].add(this.#label(effector.name, 'effector', 0, undefined, { keep: true }));
    });
  }

  /** `data.frame`: the K number; `data.link`: the link it names; `data.keep`: never thinned out. */
  #label(text, kind, offset, title, data = {}) {
    const l = label(text, kind);
    if (title) l.element.title = title;
    Object.assign(l.userData, data);
    l.position.set(offset, offset, offset);
    this.labels.push(l);
    return l;
  }

  /** Moves everything to the world frames `fk` ({ links, effectors } packed); `pose` places rails and threads. */
  update(fk, pose) {
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    const q = new THREE.Quaternion();
    const root = new THREE.Vector3(...this.scene.root.position);
    for (const { mesh, from, to, toEffector } of this.bones) {
      if (from < 0) a.copy(root);
      else frameAt(fk.links, from, a);
      if (toEffector >= 0) frameAt(fk.effectors, toEffector, b);
      else frameAt(fk.links, to, b);
      const length = a.distanceTo(b);
      mesh.visible = length > 1e-9;
      if (!mesh.visible) continue;
      mesh.position.addVectors(a, b).multiplyScalar(0.5);
      mesh.quaternion.setFromUnitVectors(Y, b.sub(a).divideScalar(length));
      mesh.scale.set(this.radius, length, this.radius);
    }
    this.joints.forEach((joint, i) => {
      frameAt(fk.links, i, a, q);
      joint.sphere.position.copy(a);
      const axis = b.copy(joint.axis).applyQuaternion(q);
      if (joint.glyph) {
        joint.glyph.quaternion.setFromUnitVectors(Y, axis);
        joint.glyph.position.copy(a);
        // A rail or a thread stays with the parent: centred where the joint value is zero.
        const value = pose ? pose[this.scene.links[i].joint.poseIndex] : 0;
        joint.glyph.position.addScaledVector(axis, -GLYPHS[joint.type].travel(value, joint.pitch));
      }
      if (this.frameAxes[i]) {
        this.frameAxes[i].position.copy(a);
        this.frameAxes[i].quaternion.copy(q);
      }
    });
    this.effectorMarks.forEach((mark, e) => frameAt(fk.effectors, e, mark.position));
  }

  /** Colours the bones of link `index` (its body: the bones to its children and effectors) as selected. */
  setSelected(index) {
    this.selected = index;
    this.#paint();
  }

  /**
   * Emphasis for teaching (the depth-first traversal, a factor of the FK product): the joints of `path` (link
   * indices on the transform stack) in amber, `current` brighter and larger.
   */
  setEmphasis(path, current = -1) {
    this.emphasis = { path: new Set(path), current };
    this.#paint();
  }

  #paint() {
    const { path, current } = this.emphasis;
    const index = this.selected;
    for (const { mesh, owner } of this.bones)
      mesh.material = owner === index && index >= 0 ? this.materials.selected : this.materials.bone;
    this.joints.forEach((joint, i) => {
      let m = this.materials.bone;
      if (i === current) m = this.materials.current;
      else if (path.has(i)) m = this.materials.path;
      else if (i === index) m = this.materials.selected;
      joint.sphere.material = m;
      joint.sphere.scale.setScalar(this.radius * (i === current ? 1.9 : path.has(i) ? 1.45 : 1.15));
    });
  }

  /** Highlights the joints (link indices) that sit at a limit. */
  setAtLimit(links) {
    const set = new Set(links);
    this.joints.forEach((joint, i) => {
      if (joint.glyph) joint.glyph.material = set.has(i) ? this.materials.limit : this.materials[joint.type];
    });
  }

  /** Links whose frame label is always shown: the selected one and those carrying an effector. */
  get keyLinks() {
    const keys = new Set(this.scene.effectors.map((e) => e.link));
    if (this.selected >= 0) keys.add(this.selected);
    return keys;
  }

  showFrames(visible) {
    for (const axes of this.frameAxes) axes.visible = visible;
    if (this.rootFrame) this.rootFrame.visible = visible;
  }

  showLabels(visible) {
    for (const l of this.labels) l.visible = visible;
  }

  dispose() {
    for (const l of this.labels) l.element.remove();
    for (const m of Object.values(this.materials)) m.dispose();
    for (const { glyph } of this.joints) if (glyph?.userData.ownGeometry) glyph.geometry.dispose();
    this.removeFromParent();
  }
}
