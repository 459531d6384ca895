// The 3-D view of a figure: the playground's SceneView drawn through the page's shared renderer, with the named
// views of a lesson figure. `iso` is the playground's perspective view; `top`, `front` and `side` look along -z, +y
// and -x with an orthographic camera (a drawing's views); a planar arm is shown by default square to its plane
// (the core's scene.planeNormal()), orthographic, so that its angles are seen true.
import * as THREE from 'three';
import { SceneView } from '../src/scene-view.js';
import { FigureSurface } from './shared-renderer.js';

export const VIEWS = ['iso', 'top', 'front', 'side'];

/** From the point looked at toward the camera. z is up in every view (OrbitControls keeps the up it started with). */
const DIRECTIONS = {
  iso: [1, -1.4, 0.75],
  top: [0, -1e-4, 1],
  front: [0, -1, 0],
  side: [1, 0, 0],
};

export class FigureView extends SceneView {
  constructor(container, colors) {
    super(container, { renderer: new FigureSurface(), colors });
    this.perspective = this.camera;
    this.orthographic = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 500);
    this.orthographic.up.set(0, 0, 1);
    this.halfHeight = 1;
    this.viewName = null; // null: the scene's default view
  }

  get canvas() {
    return this.renderer.domElement;
  }

  /** `name` one of VIEWS, or null for the default (square to a planar arm's plane, else iso). */
  setViewName(name) {
    this.viewName = name;
    if (this.scene) this.frameAll(this.scene.forwardKinematics(this.lastPose ?? this.scene.defaultPose()));
  }

  updatePose(fk, pose) {
    if (pose) this.lastPose = pose;
    super.updatePose(fk, pose);
  }

  /** The view in force: its direction and whether it is orthographic. */
  #view() {
    const normal = this.scene.planeNormal();
    if (!this.viewName && normal) {
      const n = new THREE.Vector3(...normal);
      if (n.dot(new THREE.Vector3(...DIRECTIONS.iso)) < 0) n.negate();
      if (Math.abs(n.z) > 0.999) n.set(0, -1e-4, Math.sign(n.z)).normalize();
      return { direction: n, orthographic: true, planar: true };
    }
    const name = this.viewName ?? 'iso';
    return { direction: new THREE.Vector3(...DIRECTIONS[name]).normalize(), orthographic: name !== 'iso' };
  }

  frameAll(fk) {
    const { direction, orthographic, planar } = this.#view();
    const box = new THREE.Box3();
    const p = new THREE.Vector3();
    for (const packed of [fk.links, fk.effectors])
      for (let i = 0; i < packed.length; i += 7) box.expandByPoint(p.set(packed[i], packed[i + 1], packed[i + 2]));
    box.expandByPoint(p.set(...this.scene.root.position));
    // A planar arm: its whole reach around the root (every pose it can take stays in view); else the chain as posed.
    const center = planar ? new THREE.Vector3(...this.scene.root.position) : box.getCenter(new THREE.Vector3());
    const radius = planar ? this.size.reach * 1.05 : Math.max(box.getSize(p).length() / 2, this.size.reach * 0.6);
    const camera = orthographic ? this.orthographic : this.perspective;
    this.halfHeight = radius * (planar ? 1.3 : 1.15); // a planar arm's reach clear of the state strip
    this.#use(camera);
    this.resize(); // the camera's aspect (and the orthographic frustum) from the view's size
    let distance = radius * 4;
    if (!orthographic) {
      const fov = Math.min(camera.fov, camera.fov * camera.aspect);
      distance = (radius / Math.sin(THREE.MathUtils.degToRad(fov / 2))) * 1.02;
    }
    camera.zoom = 1;
    camera.position.copy(center).addScaledVector(direction, distance);
    camera.near = distance / 200;
    camera.far = distance * 20;
    camera.updateProjectionMatrix();
    this.orbit.target.copy(center);
    this.orbit.update();
    this.requestRender();
  }

  #use(camera) {
    this.camera = camera;
    this.orbit.object = camera;
    this.gizmo.camera = camera;
  }

  resize() {
    super.resize();
    const camera = this.orthographic;
    const { clientWidth: w, clientHeight: h } = this.container;
    if (!camera || !w || !h) return; // during SceneView's constructor, or while hidden
    // The reach fits the shorter side.
    const half = w >= h ? this.halfHeight : (this.halfHeight * h) / w;
    camera.top = half;
    camera.bottom = -half;
    camera.left = (-half * w) / h;
    camera.right = (half * w) / h;
    camera.updateProjectionMatrix();
  }

  /** Moves the view's active target by (dx, dy) in screen directions, a fraction of the reach: arrow keys. */
  nudgeTarget(dx, dy) {
    const target = this.targets[this.activeTarget];
    if (!target?.group.visible) return null;
    const right = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 1);
    const step = this.size.reach * 0.02;
    target.group.position.addScaledVector(right, dx * step).addScaledVector(up, dy * step);
    this.requestRender();
    return { index: this.activeTarget, position: target.group.position.toArray() };
  }
}
