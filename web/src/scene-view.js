// The 3-D view: renderer, orbit camera (z up, as in robotics), grid, the chain figure, targets with a
// TransformControls gizmo, and the overlays (ghost poses, race chain, elbow solutions, annulus, manipulability
// ellipsoid, workspace cloud). Renders on demand.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { CSS2DRenderer, CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { ChainFigure, measureScene, niceCeil, COARSE_FROM_LINKS } from './chain-figure.js';
import './view-labels.css';

export const OVERLAY_COLORS = {
  raceA: 0x4fa3ff,
  raceB: 0xff7ad9,
  ghost: 0x8fb8ff,
  solutionA: 0x4fa3ff,
  solutionB: 0xffd166,
};
const TARGET_COLOR = 0xff4f8b;
/** Frame labels closer than this on screen (CSS px) are thinned out. */
export const LABEL_SPACING = 30;
/** Label strides tried in turn: every frame, every 2nd, 5th, ... (K numbers that are multiples of the stride). */
const STRIDES = [1, 2, 5, 10, 20, 50];
/**
 * The most frame labels a figure keeps: a label is a DOM element the labels layer moves on every render, so a 10,000-
 * link chain's would cost seconds a frame. Beyond it only every k-th frame keeps its label (k = 1, 2, 5, 10, 20, ...,
 * the smallest that fits), and the view says so.
 */
export const FRAME_LABEL_CAP = 300;
const EDGE = 4; // px kept between a label and the view's edge

/**
 * The drawing buffer's scale, against the device's pixels, while the view moves (a solver plays or solves, the camera
 * or a target is dragged) on a software renderer. Software WebGL (SwiftShader in headless Chromium, llvmpipe on a Linux
 * machine without a GPU driver) shades every pixel on the CPU: a humanoid with its ghosts took 55 to 60 ms a render
 * without multisampling at 840 x 712 (115 with 4x) at a load of 7 to 10, so every solver step missed a 60 Hz frame. A common
 * real-time technique, as in CAD viewers and map renderers: draw the frames in motion cheaper (here a quarter of the
 * pixels and lighter shapes, ChainFigure.setMoving) and the still image in full once the motion stops. A hardware GPU
 * keeps full quality throughout.
 */
export const MOVING_PIXEL_RATIO = 0.5;
/** What UNMASKED_RENDERER (or RENDERER) says of a renderer that draws on the CPU. */
const SOFTWARE_RENDERER = /SwiftShader|llvmpipe|softpipe|Software/i;

/** The WebGL context's renderer string (unmasked where the browser tells it), or '' if it says none. */
export function rendererName(gl) {
  const plain = String(gl.getParameter(gl.RENDERER) ?? '');
  if (plain && plain !== 'WebKit WebGL') return plain; // unmasked already (Firefox, newer Chromium)
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL) ?? '') : plain;
}

/**
 * Label positions on screen in square cells of `spacing` px: whether one lies closer than `spacing` to a point looks
 * at the 3 x 3 cells around it, not at every label shown (300 labels tried against each other at six strides took a
 * big scene's frames tens of milliseconds).
 */
class LabelGrid {
  constructor(spacing, items = []) {
    this.spacing = spacing;
    this.cells = new Map();
    for (const item of items) this.add(item);
  }

  #key(cx, cy) {
    return `${cx},${cy}`;
  }

  add(item) {
    const key = this.#key(Math.floor(item.x / this.spacing), Math.floor(item.y / this.spacing));
    const cell = this.cells.get(key);
    if (cell) cell.push(item);
    else this.cells.set(key, [item]);
  }

  near(a) {
    const cx = Math.floor(a.x / this.spacing);
    const cy = Math.floor(a.y / this.spacing);
    for (let dx = -1; dx <= 1; dx++)
      for (let dy = -1; dy <= 1; dy++)
        for (const b of this.cells.get(this.#key(cx + dx, cy + dy)) ?? [])
          if (Math.hypot(a.x - b.x, a.y - b.y) < this.spacing) return true;
    return false;
  }
}

/** The view's background and grid (the playground's dark theme); a figure on a lesson page passes its own. */
export const VIEW_COLORS = { background: 0x12161c, gridCenter: 0x3a4656, grid: 0x252c36 };

export class SceneView extends EventTarget {
  /**
   * `renderer`: anything with WebGLRenderer's domElement, setPixelRatio, setSize, setClearColor and render (a page
   * of many figures shares one WebGL context this way); by default the view's own WebGLRenderer.
   */
  constructor(container, { renderer = null, colors = {} } = {}) {
    super();
    this.container = container;
    this.colors = { ...VIEW_COLORS, ...colors };
    this.#ownRenderer = !renderer;
    this.renderer = renderer ?? this.#makeRenderer(true);
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(this.colors.background);
    container.appendChild(this.renderer.domElement);
    // A software renderer (MOVING_PIXEL_RATIO says why): the view's own renderer draws without multisampling, and at
    // a reduced scale while it moves; qualityNote says so. A view given a renderer keeps it as it is.
    this.rendererName = this.renderer.getContext ? rendererName(this.renderer.getContext()) : '';
    this.software = this.#ownRenderer && SOFTWARE_RENDERER.test(this.rendererName);
    container.dataset.softwareRenderer = String(this.software);
    this.labels = new CSS2DRenderer();
    this.labels.domElement.className = 'labels-layer';
    container.appendChild(this.labels.domElement);
    // What the frame labels show when a long chain keeps only some (#capLabels).
    this.#labelNote = document.createElement('div');
    this.#labelNote.className = 'label-note';
    this.#labelNote.hidden = true;
    container.appendChild(this.#labelNote);
    // What the page says of it (main.js puts it in the view's status box).
    const kind = /SwiftShader|llvmpipe|softpipe/i.exec(this.rendererName)?.[0] ?? this.rendererName;
    this.qualityNote = this.software ? `Software WebGL (${kind}): no antialiasing; half resolution in motion` : null;

    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 500);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.5, -3.5, 2.2);
    this.world = new THREE.Scene();
    this.world.add(new THREE.HemisphereLight(0xdde8ff, 0x202630, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, -2, 6);
    this.world.add(sun);

    this.orbit = new OrbitControls(this.camera, this.renderer.domElement);
    this.orbit.enableDamping = false;
    // A drag of the camera moves the view from its first change on (a click that moves nothing does not); a wheel
    // turn starts and ends in one event, so it draws in full.
    let orbiting = false;
    this.orbit.addEventListener('start', () => (orbiting = true));
    this.orbit.addEventListener('end', () => ((orbiting = false), this.setMoving('camera', false)));
    this.orbit.addEventListener('change', () => {
      if (orbiting) this.setMoving('camera', true);
      this.requestRender();
    });

    this.gizmo = new TransformControls(this.camera, this.renderer.domElement);
    this.gizmo.setSize(0.8);
    this.gizmo.addEventListener('change', () => this.requestRender());
    this.gizmo.addEventListener('dragging-changed', (e) => {
      this.orbit.enabled = !e.value;
      this.setMoving('target', e.value);
      if (!e.value) this.dispatchEvent(new CustomEvent('target-commit', { detail: this.#activeTargetIndex() }));
    });
    this.gizmo.addEventListener('objectChange', () => {
      const index = this.#activeTargetIndex();
      if (index >= 0) this.dispatchEvent(new CustomEvent('target-move', { detail: this.#targetValue(index) }));
    });
    this.world.add(this.gizmo.getHelper());
    if (this.software) this.#useAntialias(false); // a hardware GPU keeps its multisampling

    this.figure = null;
    this.overlays = new THREE.Group();
    this.world.add(this.overlays);
    this.ghosts = [];
    this.targets = []; // { group, spec }
    this.extra = {}; // named overlay objects
    this.options = { frames: true, labels: true };
    this.#dirty = true;
    this.#pickHandlers();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  #dirty;

  requestRender() {
    this.#dirty = true;
  }

  /**
   * Whether the view is in motion for `reason` ('solver': playing or solving, 'camera', 'target': dragged). On a
   * software renderer the frames in motion draw at MOVING_PIXEL_RATIO with lighter shapes, and the first frame after
   * the last motion stops draws the still image in full. Changes nothing elsewhere (and draws nothing by itself until
   * the quality it asks for differs from the last render's).
   */
  setMoving(reason, on) {
    if (!this.software || this.#motion.has(reason) === on) return;
    if (on) this.#motion.add(reason);
    else this.#motion.delete(reason);
    if (this.#moving !== this.#motion.size > 0) this.requestRender();
  }

  /** Whether the view draws its frames in motion (a software renderer, and something moves it). */
  get moving() {
    return this.#motion.size > 0;
  }

  #motion = new Set();
  #moving = false; // the quality the figures and the drawing buffer are set to

  /** The device pixel ratio the view draws at (capped at 2), or MOVING_PIXEL_RATIO of it while it moves. */
  #pixelRatio() {
    return Math.min(window.devicePixelRatio, 2) * (this.#moving ? MOVING_PIXEL_RATIO : 1);
  }

  /** The drawing buffer and the figures at the quality asked for: a resize clears the canvas, so the caller renders. */
  #applyMotion() {
    const moving = this.moving;
    if (moving === this.#moving) return;
    this.#moving = moving;
    if (this.#ownRenderer) this.renderer.setPixelRatio(this.#pixelRatio());
    this.container.dataset.drawnMoving = String(moving);
    this.figure?.setMoving(moving);
    for (const figure of this.#chainFigures()) figure.setMoving(moving);
    for (const { shapes } of this.targets)
      for (const [mesh, full, light] of shapes) mesh.geometry = moving ? light : full;
  }

  /** A figure of the view's scene, at the quality the view draws at now (setMoving). */
  #newFigure(options) {
    const figure = new ChainFigure(this.scene, this.size, options);
    figure.setMoving(this.#moving);
    return figure;
  }

  /** The overlays' chain figures (ghosts, race competitor, elbow solutions). */
  #chainFigures() {
    return this.overlays.children.filter((o) => o instanceof ChainFigure);
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.container;
    if (!w || !h) return;
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /** Draws if anything changed since the last frame; called from the page's animation loop. */
  renderIfNeeded() {
    if (!this.#dirty) return false;
    this.#dirty = false;
    this.#applyMotion();
    this.renderer.render(this.world, this.camera);
    this.#noteDraws();
    this.labels.render(this.world, this.camera);
    this.#declutter();
    return true;
  }

  /**
   * The median time (ms) of `samples` renders of the view as it stands, each waited for by a one-pixel read-back, at
   * the quality of a view in motion or at rest (`moving`; the same on a hardware GPU): what drawing costs apart from
   * the rest of the page's frame, for bench/page-frames.mjs. Null for a view given a renderer.
   */
  measureRender({ moving = false, samples = 7 } = {}) {
    if (!this.#ownRenderer) return null;
    const was = this.#motion.has('measure');
    this.setMoving('measure', moving);
    this.#applyMotion();
    const gl = this.renderer.getContext();
    const pixel = new Uint8Array(4);
    const times = [];
    for (let i = 0; i <= samples; i++) {
      const t0 = performance.now();
      this.renderer.render(this.world, this.camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      if (i) times.push(performance.now() - t0); // the first one warms up (a new drawing buffer, new shapes)
    }
    this.setMoving('measure', was);
    this.requestRender();
    return times.sort((a, b) => a - b)[samples >> 1];
  }

  /**
   * What the last render asked of WebGL (three's renderer.info: draw calls, triangles, points, line segments) on the
   * container's data-draw-* attributes, for the tests and bench/page-load.mjs: a big scene's cost is structural.
   */
  #noteDraws() {
    const info = this.renderer.info?.render;
    if (!info) return;
    const draws = `${info.calls} ${info.triangles} ${info.points} ${info.lines}`;
    if (draws === this.#draws) return;
    this.#draws = draws;
    const { dataset } = this.container;
    dataset.drawCalls = String(info.calls);
    dataset.drawTriangles = String(info.triangles);
    dataset.drawPoints = String(info.points);
    dataset.drawLines = String(info.lines);
  }

  #draws = '';

  /**
   * Keeps the labels readable: on long chains only every k-th frame label is shown (the smallest k of STRIDES
   * that keeps them LABEL_SPACING apart on screen), plus K0, the selected link and the effector links; labels that
   * would still overlap are hidden. Effector, target and tag labels near the view's edge are moved inside it.
   */
  #declutter() {
    const { clientWidth: w, clientHeight: h } = this.container;
    this.#reattachSelectedLabel();
    const keyLinks = this.figure?.keyLinks ?? new Set();
    const kept = [];
    const frames = [];
    const v = new THREE.Vector3();
    this.world.traverseVisible((o) => {
      if (!o.isCSS2DObject || o.element.style.display === 'none') return;
      v.setFromMatrixPosition(o.matrixWorld).project(this.camera);
      const item = { o, x: ((v.x + 1) / 2) * w, y: ((1 - v.y) / 2) * h };
      const { frame, link, keep } = o.userData;
      if (frame === undefined || keep || keyLinks.has(link)) kept.push(item);
      else frames.push(item);
    });
    const onScreen = (a) => a.x >= 0 && a.x <= w && a.y >= 0 && a.y <= h;
    let chosen = new Set();
    for (const stride of STRIDES) {
      const shown = new LabelGrid(LABEL_SPACING, kept);
      const candidates = frames.filter((f) => f.o.userData.frame % stride === 0 && onScreen(f));
      let dropped = 0;
      chosen = new Set();
      for (const f of candidates) {
        if (shown.near(f)) dropped++;
        else (shown.add(f), chosen.add(f.o));
      }
      // A few collisions (a chain curling back on itself) are hidden one by one rather than thinning everything.
      if (dropped <= Math.max(1, candidates.length * 0.15)) break;
    }
    for (const f of frames) f.o.element.classList.toggle('thinned', !chosen.has(f.o));
    for (const { o } of kept) o.element.classList.remove('thinned');
    this.#keepInside(
      kept.filter(({ o }) => o.userData.frame === undefined).map(({ o }) => o.element),
      w,
    );
  }

  /**
   * Shifts labels that stick out of the view back inside (CSS2DRenderer rewrites the transform each render). All are
   * measured first, then all moved: measuring after each move would lay the page out once per label.
   */
  #keepInside(elements, width) {
    if (!elements.length) return;
    const box = this.container.getBoundingClientRect();
    const shifts = elements.map((el) => {
      const r = el.getBoundingClientRect();
      let dx = 0;
      if (r.right > box.left + width - EDGE) {
        // Mirror a label that sits to the right of its point (an effector name) to its left, then clamp.
        const margin = parseFloat(getComputedStyle(el).marginLeft) || 0;
        dx = margin > 0 ? -2 * margin : 0;
        dx = Math.min(dx, box.left + width - EDGE - r.right);
      }
      if (r.left + dx < box.left + EDGE) dx = box.left + EDGE - r.left;
      return dx;
    });
    elements.forEach((el, i) => {
      if (shifts[i]) el.style.transform += ` translateX(${shifts[i].toFixed(1)}px)`;
    });
  }

  /**
   * Says in the view's note which frames are labelled when the figure keeps only some of its frame labels (at most
   * FRAME_LABEL_CAP, made by the figure: K0 and the effectors' names always).
   */
  #noteLabels(figure) {
    const stride = figure.labelStride;
    this.labelStride = stride;
    this.#labelNote.hidden = stride === 1 || !this.options.labels;
    this.#labelNote.textContent =
      stride === 1
        ? ''
        : `Frame labels: every ${stride === 2 ? '2nd' : `${stride}th`} of ${figure.frameLabelCount.toLocaleString('en')} frames (K${stride}, K${2 * stride}, \u2026), K0, the selected link\u2019s and the effectors\u2019`;
  }

  /** The selected link's label, when the figure left it out (see ChainFigure's labelCap), shows while it is selected. */
  #reattachSelectedLabel() {
    this.figure?.showSpareLabel(this.figure.selected);
  }

  #labelNote;
  #ownRenderer;

  #makeRenderer(antialias) {
    const renderer = new THREE.WebGLRenderer({ antialias, preserveDrawingBuffer: true });
    renderer.setPixelRatio(this.#pixelRatio());
    renderer.setClearColor(this.colors.background);
    return renderer;
  }

  /**
   * Multisampling on or off: a new WebGL context (the canvas is swapped, the controls follow it). A big scene's figure
   * (chain-figure.js: COARSE_FROM_LINKS, coarse meshes, then lines and dots) is drawn without it: software WebGL
   * (SwiftShader) rasterizes every sample, and with 4x multisampling 10,000 dots and segments took it 80 to 250 ms a
   * frame (2 ms without), a 1,000-link chain's coarse meshes 0.9 s for the first frame; its small bones gain little
   * from it. A view given a renderer keeps it as it is.
   */
  #useAntialias(on) {
    if (this.software) on = false;
    if (!this.#ownRenderer || this.renderer.getContextAttributes()?.antialias === on) return;
    const old = this.renderer;
    this.renderer = this.#makeRenderer(on);
    old.domElement.replaceWith(this.renderer.domElement);
    this.orbit.connect(this.renderer.domElement);
    this.gizmo.connect(this.renderer.domElement);
    old.dispose();
    old.forceContextLoss();
    this.#draws = '';
    this.resize();
  }

  /** Rebuilds the figure for a newly loaded scene; `frame` points the camera at it. */
  setScene(scene, fk, { frame = false } = {}) {
    this.#useAntialias(scene.links.length < COARSE_FROM_LINKS);
    this.figure?.dispose();
    this.clearGhosts();
    for (const key of Object.keys(this.extra)) this.setOverlay(key, null);
    this.size = measureScene(scene, fk);
    this.scene = scene;
    this.figure = this.#newFigure({ labelCap: FRAME_LABEL_CAP });
    this.world.add(this.figure);
    this.figure.showFrames(this.options.frames);
    this.figure.showLabels(this.options.labels);
    this.#noteLabels(this.figure);
    // What it costs software WebGL (chain-figure.js: COARSE_FROM_LINKS, LINES_FROM_LINKS), for the tests and
    // bench/page-load.mjs.
    this.container.dataset.figureDetail = this.figure.detail;
    this.container.dataset.figureTriangles = String(this.figure.triangles);
    this.#grid();
    if (frame) this.frameAll(fk);
    this.requestRender();
  }

  /** New background and grid colours (a figure's theme). */
  setColors(colors) {
    Object.assign(this.colors, colors);
    this.renderer.setClearColor(this.colors.background);
    if (this.scene) this.#grid();
    this.requestRender();
  }

  #grid() {
    this.grid?.removeFromParent();
    this.grid?.dispose();
    const span = niceCeil(this.size.reach * 2.6);
    this.grid = new THREE.GridHelper(span, 20, this.colors.gridCenter, this.colors.grid);
    this.grid.rotateX(Math.PI / 2);
    this.grid.position.set(this.scene.root.position[0], this.scene.root.position[1], 0);
    this.world.add(this.grid);
  }

  frameAll(fk) {
    const box = new THREE.Box3();
    const p = new THREE.Vector3();
    for (const packed of [fk.links, fk.effectors]) {
      for (let i = 0; i < packed.length; i += 7) box.expandByPoint(p.set(packed[i], packed[i + 1], packed[i + 2]));
    }
    box.expandByPoint(p.set(...this.scene.root.position));
    // Planar in the xy plane as posed and by the core's rule (every joint keeps the chain in that plane).
    const planar = box.max.z - box.min.z < 1e-6 && Math.abs(this.scene.planeNormal()?.[2] ?? 0) > 0.99;
    // A planar arm: its whole reach (the annulus) around the root; otherwise the chain as posed.
    const center = planar ? new THREE.Vector3(...this.scene.root.position) : box.getCenter(new THREE.Vector3());
    const radius = planar ? this.size.reach * 1.02 : Math.max(box.getSize(p).length() / 2, this.size.reach * 0.6);
    const fov = Math.min(this.camera.fov, this.camera.fov * this.camera.aspect);
    const distance = (radius / Math.sin(THREE.MathUtils.degToRad(fov / 2))) * 1.02;
    const dir = planar ? new THREE.Vector3(0.15, -0.55, 1).normalize() : new THREE.Vector3(1, -1.4, 0.75).normalize();
    this.orbit.target.copy(center);
    this.camera.position.copy(center).addScaledVector(dir, distance);
    this.camera.near = distance / 200;
    this.camera.far = distance * 20;
    this.camera.updateProjectionMatrix();
    this.orbit.update();
    this.requestRender();
  }

  updatePose(fk, pose) {
    this.figure?.update(fk, pose);
    this.requestRender();
  }

  setOptions(options) {
    Object.assign(this.options, options);
    this.figure?.showFrames(this.options.frames);
    this.figure?.showLabels(this.options.labels);
    this.#labelNote.hidden = (this.labelStride ?? 1) === 1 || !this.options.labels;
    this.requestRender();
  }

  // ---- ghosts and secondary figures

  /**
   * Faded figures at earlier poses: `fks` is a list of packed FK results, oldest first. A ghost handed the same FK
   * object as before is left as it is.
   */
  setGhosts(fks) {
    while (this.ghosts.length > fks.length) this.ghosts.pop().dispose();
    while (this.ghosts.length < fks.length) {
      const ghost = this.#newFigure({ ghost: true, color: OVERLAY_COLORS.ghost, opacity: 0.22 });
      this.overlays.add(ghost);
      this.ghosts.push(ghost);
    }
    fks.forEach((fk, i) => {
      if (this.ghosts[i].shows === fk) return;
      this.ghosts[i].update(fk);
      this.ghosts[i].shows = fk;
    });
    this.requestRender();
  }

  clearGhosts() {
    this.setGhosts([]);
  }

  /** A named secondary chain (race competitor, elbow solution) in `color`; `fk` null removes it. */
  setFigure(key, fk, color, text) {
    if (!fk) return this.setOverlay(key, null);
    let figure = this.extra[key];
    if (!(figure instanceof ChainFigure) || figure.scene !== this.scene) {
      figure = this.#newFigure({ ghost: true, color, opacity: 0.55 });
      if (text) {
        const el = document.createElement('div');
        el.className = 'label tag';
        el.textContent = text;
        el.style.borderColor = `#${color.toString(16).padStart(6, '0')}`;
        figure.tag = new CSS2DObject(el);
        figure.add(figure.tag);
      }
      this.setOverlay(key, figure);
    }
    figure.update(fk);
    if (figure.tag) {
      // At the last joint (the elbow of a two-link arm), pushed outward from the root–effector line so that the
      // tags of two mirrored solutions part, and clear of the frame labels of the arm itself.
      const at = (packed, i) => new THREE.Vector3(packed[i * 7], packed[i * 7 + 1], packed[i * 7 + 2]);
      const joint = at(fk.links, Math.max(0, this.scene.links.length - 1));
      const root = at(fk.links, 0);
      const mid = fk.effectors.length ? root.add(at(fk.effectors, 0)).multiplyScalar(0.5) : root;
      const out = joint.clone().sub(mid);
      if (out.lengthSq() < 1e-12) out.set(0, 0, 1);
      figure.tag.position.copy(joint).addScaledVector(out.normalize(), this.size.reach * 0.12);
    }
    this.requestRender();
    return figure;
  }

  /** Puts `object` into the overlay slot `key` (disposing what was there). */
  setOverlay(key, object) {
    const old = this.extra[key];
    if (old && old !== object) {
      old.removeFromParent();
      old.dispose?.();
      old.traverse?.((o) => {
        o.geometry?.dispose();
        if (o.element) o.element.remove();
      });
    }
    if (object) {
      this.extra[key] = object;
      this.overlays.add(object);
    } else delete this.extra[key];
    this.requestRender();
  }

  // ---- targets

  /** Shows `targets` (scene JSON targets); the gizmo sits on `active`. */
  setTargets(targets, active = 0, visible = true) {
    for (const t of this.targets) {
      t.group.removeFromParent();
      t.group.traverse((o) => o.element?.remove());
      for (const [, full, light] of t.shapes) (full.dispose(), light.dispose());
    }
    const r = this.size.radius;
    this.targets = targets.map((spec, i) => {
      const group = new THREE.Group();
      const ball = new THREE.Mesh(
        new THREE.SphereGeometry(r * 2.6, 24, 16),
        new THREE.MeshStandardMaterial({ color: TARGET_COLOR, transparent: true, opacity: 0.45, depthWrite: false }),
      );
      ball.userData.target = i;
      group.add(ball);
      const ring = new THREE.Mesh(
        new THREE.TorusGeometry(r * 3.6, r * 0.35, 8, 40),
        new THREE.MeshBasicMaterial({ color: TARGET_COLOR }),
      );
      ring.userData.target = i;
      group.add(ring);
      if (spec.quaternion) group.add(new THREE.AxesHelper(this.size.reach * 0.12));
      group.position.set(...(spec.position ?? [0, 0, 0]));
      if (spec.quaternion) group.quaternion.set(...spec.quaternion);
      const l = document.createElement('div');
      l.className = 'label target';
      l.textContent = `target ${spec.effector}`;
      const tag = new CSS2DObject(l);
      tag.position.set(0, 0, r * 5);
      group.add(tag);
      group.visible = visible && spec.enabled !== false;
      this.world.add(group);
      // In motion on a software renderer, lighter shapes (as the figures', ChainFigure.setMoving): the ball and ring
      // of a few targets were as many triangles as a small arm.
      const shapes = [
        [ball, ball.geometry, new THREE.SphereGeometry(r * 2.6, 12, 8)],
        [ring, ring.geometry, new THREE.TorusGeometry(r * 3.6, r * 0.35, 6, 24)],
      ];
      for (const [mesh, full, light] of shapes) mesh.geometry = this.#moving ? light : full;
      return { group, ball, ring, spec, shapes };
    });
    this.activeTarget = Math.min(active, targets.length - 1);
    this.#attachGizmo(visible);
    this.requestRender();
  }

  /** Moves target `index` without rebuilding (while a solver plays or automation sets it). */
  moveTarget(index, { position, quaternion }) {
    const t = this.targets[index];
    if (!t) return;
    if (position) t.group.position.set(...position);
    if (quaternion) t.group.quaternion.set(...quaternion);
    this.requestRender();
  }

  setGizmoMode(mode) {
    this.gizmo.setMode(mode);
    this.requestRender();
  }

  #attachGizmo(visible) {
    const t = this.targets[this.activeTarget];
    if (t && visible && t.group.visible) {
      this.gizmo.attach(t.group);
      this.gizmo.setMode(t.spec.quaternion ? this.gizmo.mode : 'translate');
    } else this.gizmo.detach();
  }

  #activeTargetIndex() {
    return this.targets.findIndex((t) => t.group === this.gizmo.object);
  }

  #targetValue(index) {
    const { group, spec } = this.targets[index];
    const value = { index, position: group.position.toArray() };
    if (spec.quaternion) value.quaternion = group.quaternion.toArray();
    return value;
  }

  // ---- picking

  #pickHandlers() {
    const ray = new THREE.Raycaster();
    let down = null;
    // On the view's canvas of the moment (#useAntialias swaps it): the listeners look it up when called.
    this.container.addEventListener('pointerdown', (e) => {
      if (e.target === this.renderer.domElement) down = { x: e.clientX, y: e.clientY };
    });
    this.container.addEventListener('pointerup', (e) => {
      const el = this.renderer.domElement;
      if (e.target !== el) return;
      if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4 || this.gizmo.dragging) return;
      const rect = el.getBoundingClientRect();
      const ndc = new THREE.Vector2(
        ((e.clientX - rect.left) / rect.width) * 2 - 1,
        -((e.clientY - rect.top) / rect.height) * 2 + 1,
      );
      ray.setFromCamera(ndc, this.camera);
      // A 'lines' figure's bones and dots are picked within a few bone radii (three's default is one world unit).
      ray.params.Line.threshold = ray.params.Points.threshold = this.figure?.pickRadius ?? 1;
      const targetHit = ray.intersectObjects(
        this.targets.filter((t) => t.group.visible).flatMap((t) => [t.ball, t.ring]),
      )[0];
      if (targetHit) {
        this.activeTarget = targetHit.object.userData.target;
        this.#attachGizmo(true);
        this.requestRender();
        return;
      }
      // The nearest part that belongs to a link (the bones from the root belong to none).
      const hits = this.figure ? ray.intersectObjects(this.figure.pickables) : [];
      const link = hits.map((hit) => this.figure.linkOf(hit)).find((i) => i >= 0) ?? -1;
      this.dispatchEvent(new CustomEvent('pick', { detail: link }));
    });
  }

  /** Screen position (CSS pixels, relative to the page) of a world point: for tests and tooltips. */
  screenOf(position) {
    const v = new THREE.Vector3(...position).project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((v.x + 1) / 2) * rect.width, y: rect.top + ((1 - v.y) / 2) * rect.height };
  }
}
