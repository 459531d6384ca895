// A drawn kinematic tree: bones between frames, joint glyphs (revolute: a disc across its axis; prismatic: a rail;
// helical: a threaded rod), effector markers, and the frames K0, K1, ... of the lecture. Built once per scene, updated
// from packed FK output.
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { screwGeometry } from './screw-glyph.js';

const Y = new THREE.Vector3(0, 1, 0);
const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 16, 1);
const unitSphere = new THREE.SphereGeometry(1, 16, 10);
const unitBox = new THREE.BoxGeometry(1, 1, 1);

/**
 * Scenes of at least this many links are drawn with coarse geometry (DETAIL.coarse). The full set costs about 420
 * triangles a link (a 64-triangle bone, a 288-triangle sphere and a 64-triangle disc): 4.2 M on a 10,000-link chain,
 * which the software WebGL of a machine without a GPU (SwiftShader in headless Chromium) pays per triangle, so the
 * first frame of such a chain took 10 to 13 s of the page's main thread at load 10. From this count on a bone is a
 * pixel or two across anyway, so hexagonal bones and discs and octahedral spheres (44 triangles a link) look the same.
 */
export const COARSE_FROM_LINKS = 1000;
/**
 * Scenes of at least this many links are drawn as lines and dots (detail 'lines'): the bones one THREE.LineSegments,
 * the joints one THREE.Points coloured by type (a glyph per joint would be a few pixels of 10,000), each a buffer of
 * a few floats a link, so the figure is a handful of draw calls and tiny buffers. Coarse meshes still cost software
 * WebGL 44 triangles a link: the first frame of a 10,000-link tree (440,000 triangles, their shading and the canvas
 * read back for the compositor) held the page for 1.7 s at load 2 to 5.
 */
export const LINES_FROM_LINKS = 2000;
/** The joints' dots of a 'lines' figure, in CSS pixels across, and the one of the joint the teaching emphasis is on. */
const DOT_PX = 5;
const CURRENT_DOT_PX = 11;
/** The geometry of a figure's bones, joint spheres and revolute discs, by detail. */
const DETAIL = {
  full: { bone: unitCylinder, sphere: unitSphere, disc: unitCylinder },
  // Open bones (their ends sit inside the joint spheres), 6 around.
  coarse: {
    bone: new THREE.CylinderGeometry(1, 1, 1, 6, 1, true),
    sphere: new THREE.SphereGeometry(1, 4, 2), // an octahedron
    disc: new THREE.CylinderGeometry(1, 1, 1, 6, 1),
  },
};
// Ghosts are thin and faint: coarser tubes and dots (software WebGL pays per triangle and per shaded pixel).
const ghostCylinder = new THREE.CylinderGeometry(1, 1, 1, 8, 1);
const ghostSphere = new THREE.SphereGeometry(1, 10, 6);
/**
 * The lighter shapes a 'full' figure's instanced parts take while the view moves on a software renderer
 * (ChainFigure.setMoving, scene-view.js: MOVING_PIXEL_RATIO): software WebGL pays per vertex and per triangle set up,
 * however few pixels it covers: a humanoid with its ghosts at half resolution took 33 ms a render with the figure's
 * 16 x 10 spheres and 16-sided tubes, 25 with these. At half resolution an 8-sided tube and a 10 x 6 sphere look the
 * same; the still image is drawn with the full shapes again. A ghost's thin faint tubes become lines: its bones,
 * faded figures blended over the figure, took 11 of a humanoid's 26 ms even as open hexagonal tubes.
 */
const MOVING_SHAPES = {
  bone: ghostCylinder,
  sphere: ghostSphere,
  disc: new THREE.CylinderGeometry(1, 1, 1, 10, 1),
  ghostMark: new THREE.SphereGeometry(1, 6, 4),
};
/**
 * From this many links a figure in motion takes the coarse shapes (DETAIL.coarse: hexagonal tubes and discs,
 * octahedra) instead: its bones are a few pixels across at half resolution, and the 100-joint figure's render in
 * motion was still 23 ms with the shapes above.
 */
const MOVING_COARSE_FROM_LINKS = 60;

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

/** A round dot for THREE.Points (made once, on the first 'lines' figure): a white disc on transparent black. */
let dotTexture = null;
function dot() {
  if (dotTexture) return dotTexture;
  const size = 32;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const g = canvas.getContext('2d');
  g.fillStyle = '#fff';
  g.beginPath();
  g.arc(size / 2, size / 2, size / 2 - 1, 0, 2 * Math.PI);
  g.fill();
  dotTexture = new THREE.CanvasTexture(canvas);
  return dotTexture;
}

/** A dynamic buffer geometry of `count` points with positions and colours (for the 'lines' figure). */
function pointBuffers(count) {
  const geometry = new THREE.BufferGeometry();
  for (const name of ['position', 'color']) {
    const attribute = new THREE.BufferAttribute(new Float32Array(Math.max(1, count) * 3), 3);
    attribute.setUsage(THREE.DynamicDrawUsage);
    geometry.setAttribute(name, attribute);
  }
  geometry.setDrawRange(0, count);
  return geometry;
}

const standard = (color, extra = {}) =>
  new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.1, ...extra });

function label(text, className) {
  const el = document.createElement('div');
  el.className = `label ${className}`;
  el.textContent = text;
  return new CSS2DObject(el);
}

/**
 * How each joint type is drawn along its axis (a fixed joint has no glyph): its geometry (an instanced type's from the
 * figure's DETAIL set; a helical joint's made for `r`, `reach` and `pitch`) with its scale (`r`: the bone radius,
 * `reach`: the scene's size, `pitch`: a helical joint's), and how far the joint's value carries its frame
 * along the axis. The glyph stays with the parent, centred where the value is zero: a revolute disc turns in place,
 * the frame slides along a prismatic rail and screws along a helical thread.
 */
const GLYPHS = {
  revolute: { geometry: (detail) => detail.disc, scale: (r) => [r * 2.3, r * 0.9, r * 2.3], travel: () => 0 },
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
function figureMaterials(ghost, color, opacity, coarse) {
  const transparent = opacity < 1;
  const extra = { transparent, opacity, depthWrite: !transparent };
  // A ghost's faint shading needs no specular term, nor does a big scene's coarse geometry (bones a few pixels
  // across): Lambert costs less per pixel, which software WebGL pays on every frame of 10,000 links.
  const lambert = ghost || coarse;
  const mat = (c) => (lambert ? new THREE.MeshLambertMaterial({ color: c, ...extra }) : standard(c, extra));
  return {
    // White: the instanced parts take their colours from their instances (COLORS, or the ghost's colour).
    instanced: mat(0xffffff),
    helical: mat(COLORS.helical),
    limit: mat(COLORS.limit),
  };
}

/**
 * `count` copies of `geometry` in one draw call, each picking its link (`links[instance]`) and coloured per instance.
 * Never frustum-culled: its bounds move with every pose (and a raycast recomputes them when they are reset to null).
 */
function instanced(geometry, material, links) {
  const mesh = new THREE.InstancedMesh(geometry, material, Math.max(1, links.length));
  mesh.count = links.length;
  mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
  mesh.frustumCulled = false;
  mesh.userData.links = links;
  return mesh;
}

/** The smallest of 1, 2, 5, 10, 20, 50, ... times a power of ten that is at least `x`. */
export function niceCeil(x) {
  const p = 10 ** Math.floor(Math.log10(x));
  return [1, 2, 5, 10].map((m) => m * p).find((v) => v >= x);
}

const HIDDEN = new THREE.Matrix4().makeScale(0, 0, 0);
const color = new THREE.Color();

/** The 6 points and colours of one frame's axes (three's AxesHelper: x red, y green, z blue), as line segments. */
const AXES = new THREE.AxesHelper(1);
const AXES_POINTS = AXES.geometry.getAttribute('position');
const AXES_COLORS = AXES.geometry.getAttribute('color').array;
const AXIS_POINT = new THREE.Vector3();

export class ChainFigure extends THREE.Group {
  /**
   * `ghost`: thin bones and effector dots only, in `color` at `opacity` (for ghost poses, race and solutions).
   *
   * Drawn in a few draw calls whatever the chain's length (software WebGL pays per call): the bones, the joint spheres,
   * the revolute discs, the prismatic rails and the effector marks are one InstancedMesh each, the frames' axes one
   * set of line segments; only helical glyphs (a geometry each) are meshes of their own. The frame and effector labels
   * hang on empty anchors moved with their frames.
   *
   * `labelCap`: the most frame labels made. Beyond it only every k-th frame's label exists (`labelStride` k = 1, 2,
   * 5, 10, 20, 50, ..., the smallest that fits), with the effector links' and, while it is selected, the selected
   * link's (showSpareLabel): a label and its anchor are a DOM element and an object the renderers walk, and making
   * 10,000 of them to drop all but 300 took the page a third of a second.
   */
  constructor(scene, size, { ghost = false, color: tint = COLORS.bone, opacity = 1, labelCap = Infinity } = {}) {
    super();
    this.scene = scene;
    this.ghost = ghost;
    this.tint = ghost ? tint : COLORS.bone;
    this.radius = ghost ? size.radius * 0.6 : size.radius;
    this.reach = size.reach;
    const n = scene.links.length;
    this.detail = n >= LINES_FROM_LINKS ? 'lines' : n >= COARSE_FROM_LINKS ? 'coarse' : 'full';
    this.materials = figureMaterials(ghost, tint, opacity, this.detail !== 'full');
    const detail = DETAIL[this.detail === 'lines' ? 'coarse' : this.detail];
    this.emphasis = { path: new Set(), current: -1 };
    this.atLimit = new Set();
    this.pitches = ghost ? new Map() : helicalPitches(scene);
    this.labels = [];
    this.selected = -1;
    this.frameAxes = new Map(); // link -> the anchor its K label hangs on (at the link's frame), for labels made
    this.effectorMarks = []; // per effector: the anchor its name label hangs on

    // Bones: from link `from` (-1: the root) to link `to` or effector `toEffector`; picking one selects `owner`.
    this.bones = [
      ...scene.links.map((link, i) => ({ from: link.parent, to: i, toEffector: -1, owner: link.parent })),
      ...scene.effectors.map((e, k) => ({ from: e.link, to: -1, toEffector: k, owner: e.link })),
    ];
    if (this.detail === 'lines') this.#addLines(opacity);
    else {
      this.boneMesh = instanced(
        ghost && this.detail === 'full' ? ghostCylinder : detail.bone,
        this.materials.instanced,
        this.bones.map((b) => b.owner),
      );
      this.add(this.boneMesh);
      this.pickables = [this.boneMesh];
    }

    // Joints: a sphere at each frame (not on ghosts: many of them play at once on long chains) and its type's glyph.
    this.joints = scene.links.map((link) => ({
      axis: new THREE.Vector3(...link.joint.axis).normalize(),
      type: link.joint.type,
      pitch: this.pitches.get(link.name) ?? 0,
      position: new THREE.Vector3(),
      quaternion: new THREE.Quaternion(), // the frame's, for a label made later
      glyph: null, // { mesh, instance } of an instanced glyph, or { mesh } of a helical one
    }));
    if (!ghost && this.detail !== 'lines') {
      this.sphereMesh = instanced(
        detail.sphere,
        this.materials.instanced,
        scene.links.map((_, i) => i),
      );
      this.add(this.sphereMesh);
      this.pickables.push(this.sphereMesh);
      this.glyphMeshes = {};
      for (const type of ['revolute', 'prismatic']) {
        const links = scene.links.flatMap((l, i) => (l.joint.type === type ? [i] : []));
        if (!links.length) continue;
        const mesh = instanced(GLYPHS[type].geometry(detail), this.materials.instanced, links);
        links.forEach((i, instance) => (this.joints[i].glyph = { mesh, instance }));
        this.glyphMeshes[type] = mesh;
        this.add(mesh);
        this.pickables.push(mesh);
      }
      this.joints.forEach((joint, i) => {
        if (joint.type !== 'helical') return;
        const mesh = new THREE.Mesh(
          GLYPHS.helical.geometry(this.radius, size.reach, joint.pitch),
          this.materials.helical,
        );
        mesh.userData.link = i;
        this.add(mesh);
        this.pickables.push(mesh);
        joint.glyph = { mesh };
      });
    }

    this.markMesh = instanced(
      ghost ? ghostSphere : unitSphere,
      this.materials.instanced,
      scene.effectors.map((e) => e.link),
    );
    this.add(this.markMesh);
    if (this.detail === 'lines') {
      // The effectors' marks, a bone radius or two, would be lost among 10,000 dots: a larger dot each as well.
      this.materials.effectorDots = new THREE.PointsMaterial({
        size: CURRENT_DOT_PX,
        sizeAttenuation: false,
        color: ghost ? tint : COLORS.effector,
        map: dot(),
        alphaTest: 0.5,
        transparent: opacity < 1,
        opacity,
      });
      this.effectorDots = new THREE.Points(pointBuffers(scene.effectors.length), this.materials.effectorDots);
      this.effectorDots.geometry.deleteAttribute('color');
      this.effectorDots.frustumCulled = false;
      this.add(this.effectorDots);
    }
    scene.effectors.forEach(() => {
      const anchor = new THREE.Object3D();
      this.add(anchor);
      this.effectorMarks.push(anchor);
    });
    if (!ghost) this.#addFrames(size.reach, labelCap);
    this.#paint();
    // What setMoving swaps: [mesh, its full shape, its shape in motion] ('full' detail only: the others are light).
    if (this.detail === 'full') {
      const pairs = ghost
        ? [[this.markMesh, MOVING_SHAPES.ghostMark]]
        : n >= MOVING_COARSE_FROM_LINKS
          ? [
              [this.boneMesh, DETAIL.coarse.bone],
              [this.sphereMesh, DETAIL.coarse.sphere],
              [this.glyphMeshes.revolute, DETAIL.coarse.disc],
              [this.markMesh, MOVING_SHAPES.sphere],
            ]
          : [
              [this.boneMesh, MOVING_SHAPES.bone],
              [this.sphereMesh, MOVING_SHAPES.sphere],
              [this.glyphMeshes.revolute, MOVING_SHAPES.disc],
              [this.markMesh, MOVING_SHAPES.sphere],
            ];
      this.#shapes = pairs.filter(([mesh]) => mesh).map(([mesh, light]) => [mesh, mesh.geometry, light]);
      if (ghost) {
        // A ghost in motion: its bones as lines (MOVING_SHAPES says why), a little less faint for being thinner.
        this.materials.motionLines = new THREE.LineBasicMaterial({
          color: tint,
          transparent: true,
          opacity: Math.min(1, opacity * 2),
          depthWrite: false,
        });
        this.motionLines = new THREE.LineSegments(pointBuffers(this.bones.length * 2), this.materials.motionLines);
        this.motionLines.geometry.deleteAttribute('color');
        this.motionLines.frustumCulled = false;
        this.motionLines.visible = false;
        this.add(this.motionLines);
      }
    }
  }

  #shapes = [];

  /**
   * Lighter shapes while the view moves on a software renderer (MOVING_SHAPES), the full ones for the still image.
   * The same draw calls either way.
   */
  setMoving(on) {
    for (const [mesh, full, light] of this.#shapes) mesh.geometry = on ? light : full;
    if (this.motionLines) ((this.motionLines.visible = on), (this.boneMesh.visible = !on));
  }

  /** The triangles the figure's meshes draw (instances included): what software WebGL pays for per frame. */
  get triangles() {
    let sum = 0;
    this.traverse((o) => {
      if (!o.isMesh) return;
      const g = o.geometry;
      sum += ((g.index ?? g.getAttribute('position')).count / 3) * (o.isInstancedMesh ? o.count : 1);
    });
    return sum;
  }

  /**
   * The link a raycast hit on one of `pickables` picks: a bone's segment (two vertices each) or a joint's dot on a
   * 'lines' figure, an instance of an instanced mesh, or a helical glyph's mesh.
   */
  linkOf(hit) {
    const { links } = hit.object.userData;
    if (hit.object.isLineSegments) return links[Math.floor(hit.index / 2)] ?? -1;
    if (hit.object.isPoints) return links[hit.index] ?? -1;
    return links ? (links[hit.instanceId] ?? -1) : (hit.object.userData.link ?? -1);
  }

  /** How near (world units) a ray must pass a bone line or a joint dot of a 'lines' figure to pick it. */
  get pickRadius() {
    return this.radius * 2.5;
  }

  /**
   * The 'lines' figure (LINES_FROM_LINKS): every bone a segment of one THREE.LineSegments (vertex colours: the
   * selection), every joint a dot of one THREE.Points coloured by its type (the colours of the glyphs it stands for),
   * and the joint the teaching emphasis is on a larger dot of its own. No object per link: positions and colours are
   * written into the buffers by update() and #paint().
   */
  #addLines(opacity) {
    const transparent = opacity < 1;
    const lineMaterial = new THREE.LineBasicMaterial({
      vertexColors: true,
      transparent,
      opacity,
      depthWrite: !transparent,
    });
    this.materials.lines = lineMaterial;
    this.boneLines = new THREE.LineSegments(pointBuffers(this.bones.length * 2), lineMaterial);
    this.boneLines.frustumCulled = false;
    this.boneLines.userData.links = this.bones.map((b) => b.owner);
    this.add(this.boneLines);
    this.pickables = [this.boneLines];
    if (this.ghost) return;
    const dots = (px) =>
      new THREE.PointsMaterial({ size: px, sizeAttenuation: false, vertexColors: true, map: dot(), alphaTest: 0.5 });
    this.materials.dots = dots(DOT_PX);
    this.materials.currentDot = dots(CURRENT_DOT_PX);
    this.jointDots = new THREE.Points(pointBuffers(this.scene.links.length), this.materials.dots);
    this.jointDots.frustumCulled = false;
    this.jointDots.userData.links = this.scene.links.map((_, i) => i);
    this.add(this.jointDots);
    this.pickables.push(this.jointDots);
    this.currentDot = new THREE.Points(pointBuffers(1), this.materials.currentDot);
    this.currentDot.frustumCulled = false;
    this.currentDot.visible = false;
    this.add(this.currentDot);
  }

  /** Writes the bone segments of a 'lines' figure from the packed FK frames. */
  #placeBoneLines(fk, root, lines = this.boneLines) {
    const attribute = lines.geometry.getAttribute('position');
    const out = attribute.array;
    const copy = (packed, i, o) => {
      out[o] = packed[i * 7];
      out[o + 1] = packed[i * 7 + 1];
      out[o + 2] = packed[i * 7 + 2];
    };
    this.bones.forEach(({ from, to, toEffector }, k) => {
      const o = k * 6;
      if (from < 0) ((out[o] = root.x), (out[o + 1] = root.y), (out[o + 2] = root.z));
      else copy(fk.links, from, o);
      if (toEffector >= 0) copy(fk.effectors, toEffector, o + 3);
      else copy(fk.links, to, o + 3);
    });
    attribute.needsUpdate = true;
    lines.geometry.boundingSphere = null; // recomputed by the next raycast
  }

  /** The frames K0 (root), K1, ... as axes with their labels, and the effectors' name labels. */
  #addFrames(reach, labelCap) {
    const { scene } = this;
    const axesSize = Math.max(reach * 0.07, this.radius * 4);
    this.axesSizes = [axesSize * 1.6, ...scene.links.map(() => axesSize)];
    const root = new THREE.Group();
    root.position.set(...scene.root.position);
    root.quaternion.set(...scene.root.quaternion);
    root.add(this.#label('K0', 'frame root', 0, undefined, { frame: 0, keep: true }));
    this.add(root);
    this.rootFrame = root;
    // Frames that always coincide with their parent's (no translation, a joint that never carries its frame along
    // its axis) share one label: per link, the link whose label names its frame, and per such owner its text.
    this.labelOwner = [];
    const names = new Map(); // owner -> { numbers, titles }
    scene.links.forEach((link, i) => {
      const travels = GLYPHS[link.joint.type]?.travel(1, this.joints[i].pitch);
      const coincident = link.parent >= 0 && !travels && Math.hypot(...link.origin.position) < 1e-9;
      this.labelOwner[i] = coincident ? this.labelOwner[link.parent] : i;
      const entry = coincident ? names.get(this.labelOwner[i]) : { numbers: [], titles: [] };
      entry.numbers.push(i + 1);
      entry.titles.push(link.name);
      if (!coincident) names.set(i, entry);
    });
    this.#labelText = names;
    this.frameLabelCount = names.size;
    this.labelStride = names.size > labelCap ? niceCeil(names.size / labelCap) : 1;
    this.#labelOffset = axesSize * 0.3;
    const keyLinks = this.keyLinks;
    for (const owner of names.keys())
      if ((owner + 1) % this.labelStride === 0 || keyLinks.has(owner)) this.#frameLabel(owner);
      else this.#spares.add(owner);
    scene.effectors.forEach((effector, e) => {
      this.effectorMarks[e].add(this.#label(effector.name, 'effector', 0, undefined, { keep: true }));
    });
    this.#addAxes();
    this.#placeAxes(0, root.position, root.quaternion);
  }

  /**
   * The frames' axes, one set of line segments. A 'lines' figure draws only the axes of the frames it labels (K0,
   * every labelStride-th, the effectors' links) and of the selected link's (a spare slot, showSpareLabel): 10,000
   * axes at every joint hid the one-pixel bones under them. `axesSlots[f]`: frame f's six vertices in the buffer, or
   * -1 for a frame without axes.
   */
  #addAxes() {
    const frames = this.axesSizes.length;
    if (this.detail === 'lines') {
      this.axesSlots = new Int32Array(frames).fill(-1);
      this.axesSlots[0] = 0;
      let slot = 1;
      for (const link of this.frameAxes.keys()) this.axesSlots[link + 1] = slot++;
      this.#spareSlot = slot;
    } else this.axesSlots = Int32Array.from({ length: frames }, (_, f) => f);
    const slots = this.detail === 'lines' ? this.#spareSlot + 1 : frames;
    const vertices = slots * 6;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(vertices * 3), 3));
    const colors = new Float32Array(vertices * 3);
    for (let f = 0; f < slots; f++) colors.set(AXES_COLORS, f * 18);
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    geometry.getAttribute('position').setUsage(THREE.DynamicDrawUsage);
    this.axesLines = new THREE.LineSegments(geometry, AXES.material);
    this.axesLines.frustumCulled = false;
    this.axesLines.visible = this.#framesVisible;
    this.add(this.axesLines);
  }

  #spareSlot = -1;

  /** Writes frame `f`'s axes (0: the root, i + 1: link i) at `position`, turned by `quaternion`. */
  #placeAxes(f, position, quaternion) {
    const slot = this.axesSlots[f];
    if (slot < 0) return;
    const attribute = this.axesLines.geometry.getAttribute('position');
    const out = attribute.array;
    const size = this.axesSizes[f];
    const v = AXIS_POINT;
    for (let k = 0; k < 6; k++) {
      v.fromBufferAttribute(AXES_POINTS, k).multiplyScalar(size).applyQuaternion(quaternion).add(position);
      v.toArray(out, (slot * 6 + k) * 3);
    }
    attribute.needsUpdate = true;
  }

  #labelText = new Map();
  #labelOffset = 0;
  #spares = new Set(); // owners whose label is not made (beyond labelCap)
  #spareShown = -1;

  /** The K label of owner link `i` on a new anchor at its frame; returns the anchor. */
  #frameLabel(i) {
    const { numbers, titles } = this.#labelText.get(i);
    const anchor = new THREE.Group();
    anchor.add(
      this.#label(`K${numbers.join('\u00b7')}`, 'frame', this.#labelOffset, titles.join(', '), {
        frame: i + 1,
        link: i,
      }),
    );
    const joint = this.joints[i];
    anchor.position.copy(joint.position);
    anchor.quaternion.copy(joint.quaternion);
    anchor.visible = this.#framesVisible;
    anchor.children[0].visible = this.#labelsVisible;
    this.add(anchor);
    this.frameAxes.set(i, anchor);
    return anchor;
  }

  /**
   * Shows the label of link `link` while it is selected when it is one that labelCap left out (any other link: none),
   * and drops the one shown before.
   */
  showSpareLabel(link) {
    if (link === this.#spareShown) return;
    if (this.#spareShown >= 0) {
      const anchor = this.frameAxes.get(this.#spareShown);
      const label = anchor.children[0];
      label.element.remove();
      this.labels.splice(this.labels.indexOf(label), 1);
      anchor.removeFromParent();
      this.frameAxes.delete(this.#spareShown);
      if (this.#spareSlot >= 0) {
        this.axesSlots[this.#spareShown + 1] = -1;
        this.axesLines.geometry.getAttribute('position').array.fill(0, this.#spareSlot * 18, this.#spareSlot * 18 + 18);
        this.axesLines.geometry.getAttribute('position').needsUpdate = true;
      }
      this.#spareShown = -1;
    }
    if (!this.#spares.has(link)) return;
    this.#frameLabel(link);
    this.#spareShown = link;
    if (this.#spareSlot >= 0) {
      this.axesSlots[link + 1] = this.#spareSlot;
      const { position, quaternion } = this.joints[link];
      this.#placeAxes(link + 1, position, quaternion);
    }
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
    const turn = new THREE.Quaternion();
    const at = new THREE.Vector3();
    const s = new THREE.Vector3();
    const m = new THREE.Matrix4();
    const root = new THREE.Vector3(...this.scene.root.position);
    if (this.boneLines) this.#placeBoneLines(fk, root);
    else {
      if (this.motionLines) this.#placeBoneLines(fk, root, this.motionLines);
      this.bones.forEach(({ from, to, toEffector }, k) => {
        if (from < 0) a.copy(root);
        else frameAt(fk.links, from, a);
        if (toEffector >= 0) frameAt(fk.effectors, toEffector, b);
        else frameAt(fk.links, to, b);
        const length = a.distanceTo(b);
        if (length <= 1e-9) return this.boneMesh.setMatrixAt(k, HIDDEN);
        q.setFromUnitVectors(Y, b.sub(a).divideScalar(length));
        a.addScaledVector(b, length / 2);
        this.boneMesh.setMatrixAt(k, m.compose(a, q, s.set(this.radius, length, this.radius)));
      });
    }
    this.joints.forEach((joint, i) => {
      frameAt(fk.links, i, a, q);
      joint.position.copy(a);
      joint.quaternion.copy(q);
      if (joint.glyph) {
        const axis = b.copy(joint.axis).applyQuaternion(q);
        turn.setFromUnitVectors(Y, axis);
        // A rail or a thread stays with the parent: centred where the joint value is zero.
        const value = pose ? pose[this.scene.links[i].joint.poseIndex] : 0;
        at.copy(a).addScaledVector(axis, -GLYPHS[joint.type].travel(value, joint.pitch));
        const { mesh, instance } = joint.glyph;
        if (instance === undefined) (mesh.position.copy(at), mesh.quaternion.copy(turn));
        else
          mesh.setMatrixAt(instance, m.compose(at, turn, s.set(...GLYPHS[joint.type].scale(this.radius, this.reach))));
      }
      const anchor = this.frameAxes.get(i);
      if (anchor) (anchor.position.copy(a), anchor.quaternion.copy(q));
      if (this.axesLines) this.#placeAxes(i + 1, a, q);
    });
    this.#placeSpheres();
    this.effectorMarks.forEach((anchor, e) => {
      frameAt(fk.effectors, e, anchor.position);
      const r = this.radius * (this.ghost ? 1.6 : 1.8);
      this.markMesh.setMatrixAt(e, m.makeScale(r, r, r).setPosition(anchor.position));
      if (this.effectorDots) anchor.position.toArray(this.effectorDots.geometry.getAttribute('position').array, e * 3);
    });
    if (this.effectorDots) this.effectorDots.geometry.getAttribute('position').needsUpdate = true;
    this.#changed();
  }

  /** The joint spheres at their frames, sized by the teaching emphasis. */
  #placeSpheres() {
    const { path, current } = this.emphasis;
    if (this.jointDots) {
      const attribute = this.jointDots.geometry.getAttribute('position');
      this.joints.forEach((joint, i) => joint.position.toArray(attribute.array, i * 3));
      attribute.needsUpdate = true;
      this.jointDots.geometry.boundingSphere = null;
      this.currentDot.visible = current >= 0 && current < this.joints.length;
      if (this.currentDot.visible) {
        const at = this.currentDot.geometry.getAttribute('position');
        this.joints[current].position.toArray(at.array, 0);
        at.needsUpdate = true;
      }
      return;
    }
    if (!this.sphereMesh) return;
    const m = new THREE.Matrix4();
    this.joints.forEach((joint, i) => {
      const r = this.radius * (i === current ? 1.9 : path.has(i) ? 1.45 : 1.15);
      this.sphereMesh.setMatrixAt(i, m.makeScale(r, r, r).setPosition(joint.position));
    });
  }

  #changed() {
    for (const mesh of [this.boneMesh, this.sphereMesh, this.markMesh, ...Object.values(this.glyphMeshes ?? {})]) {
      if (!mesh) continue;
      mesh.instanceMatrix.needsUpdate = true;
      mesh.boundingSphere = null; // recomputed by the next raycast
    }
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
    this.#placeSpheres();
    this.#changed();
  }

  /** Every instance's colour: selection, emphasis, joints at a limit. */
  #paint() {
    const { path, current } = this.emphasis;
    const index = this.selected;
    const paint = (mesh, i, hex) => mesh.setColorAt(i, color.setHex(hex));
    if (this.boneLines) return this.#paintLines();
    this.bones.forEach(({ owner }, k) =>
      paint(this.boneMesh, k, owner === index && index >= 0 ? COLORS.selected : this.tint),
    );
    this.scene.effectors.forEach((_, e) => paint(this.markMesh, e, this.ghost ? this.tint : COLORS.effector));
    if (this.sphereMesh)
      this.joints.forEach((_, i) => {
        let hex = COLORS.bone;
        if (i === current) hex = COLORS.current;
        else if (path.has(i)) hex = COLORS.path;
        else if (i === index) hex = COLORS.selected;
        paint(this.sphereMesh, i, hex);
      });
    this.joints.forEach((joint, i) => {
      if (!joint.glyph) return;
      const limit = this.atLimit.has(i);
      if (joint.glyph.instance === undefined)
        joint.glyph.mesh.material = limit ? this.materials.limit : this.materials.helical;
      else paint(joint.glyph.mesh, joint.glyph.instance, limit ? COLORS.limit : COLORS[joint.type]);
    });
    for (const mesh of [this.boneMesh, this.sphereMesh, this.markMesh, ...Object.values(this.glyphMeshes ?? {})])
      if (mesh?.instanceColor) mesh.instanceColor.needsUpdate = true;
  }

  /**
   * The colours of a 'lines' figure: the selected link's bones, and each joint's dot by the rule of the meshes'
   * spheres and glyphs (emphasis, then selection, then a limit, then the joint type's colour).
   */
  #paintLines() {
    const { path, current } = this.emphasis;
    const index = this.selected;
    const write = (attribute, i, hex) => color.setHex(hex).toArray(attribute.array, i * 3);
    const lines = this.boneLines.geometry.getAttribute('color');
    this.bones.forEach(({ owner }, k) => {
      const hex = owner === index && index >= 0 ? COLORS.selected : this.tint;
      write(lines, 2 * k, hex);
      write(lines, 2 * k + 1, hex);
    });
    lines.needsUpdate = true;
    this.scene.effectors.forEach((_, e) =>
      this.markMesh.setColorAt(e, color.setHex(this.ghost ? this.tint : COLORS.effector)),
    );
    if (this.markMesh.instanceColor) this.markMesh.instanceColor.needsUpdate = true;
    if (!this.jointDots) return;
    const dots = this.jointDots.geometry.getAttribute('color');
    this.joints.forEach((joint, i) => {
      let hex = COLORS[joint.type] ?? COLORS.fixed;
      if (i === current) hex = COLORS.current;
      else if (path.has(i)) hex = COLORS.path;
      else if (i === index) hex = COLORS.selected;
      else if (this.atLimit.has(i)) hex = COLORS.limit;
      write(dots, i, hex);
    });
    dots.needsUpdate = true;
    write(this.currentDot.geometry.getAttribute('color'), 0, COLORS.current);
    this.currentDot.geometry.getAttribute('color').needsUpdate = true;
  }

  /** Highlights the joints (link indices) that sit at a limit. */
  setAtLimit(links) {
    const set = new Set(links);
    if (set.size === this.atLimit.size && [...set].every((i) => this.atLimit.has(i))) return;
    this.atLimit = set;
    this.#paint();
  }

  /** Links whose frame label is always shown: the selected one and those carrying an effector. */
  get keyLinks() {
    const keys = new Set(this.scene.effectors.map((e) => e.link));
    if (this.selected >= 0) keys.add(this.selected);
    return keys;
  }

  showFrames(visible) {
    this.#framesVisible = visible;
    for (const anchor of this.frameAxes.values()) anchor.visible = visible;
    if (this.rootFrame) this.rootFrame.visible = visible;
    if (this.axesLines) this.axesLines.visible = visible;
  }

  showLabels(visible) {
    this.#labelsVisible = visible;
    for (const l of this.labels) l.visible = visible;
  }

  #framesVisible = true;
  #labelsVisible = true;

  dispose() {
    for (const l of this.labels) l.element.remove();
    for (const m of Object.values(this.materials)) m.dispose();
    for (const { glyph } of this.joints) if (glyph && glyph.instance === undefined) glyph.mesh.geometry.dispose();
    for (const mesh of [this.boneMesh, this.sphereMesh, this.markMesh, ...Object.values(this.glyphMeshes ?? {})])
      mesh?.dispose();
    this.axesLines?.geometry.dispose();
    for (const object of [this.boneLines, this.motionLines, this.jointDots, this.currentDot, this.effectorDots])
      object?.geometry.dispose();
    this.removeFromParent();
  }
}
