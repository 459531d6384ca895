// One WebGL context for every figure on the page. Browsers keep about 16 live WebGL contexts and drop the oldest
// beyond that, so a page of 20 figures cannot give each its own: every figure draws into its own 2-D canvas, and its
// surface renders through the shared WebGLRenderer into the corner of one offscreen canvas, then copies that corner.
import * as THREE from 'three';

let shared = null;

function sharedRenderer() {
  if (!shared) {
    shared = new THREE.WebGLRenderer({ antialias: true });
    // Lost anyway (other WebGL on the page, a GPU reset): the next frame makes a new one.
    shared.domElement.addEventListener('webglcontextlost', () => (shared = null));
  }
  return shared;
}

/** What a SceneView draws with (WebGLRenderer's face): a 2-D canvas filled from the shared renderer. */
export class FigureSurface {
  constructor() {
    this.domElement = document.createElement('canvas');
    this.context = this.domElement.getContext('2d');
    this.pixelRatio = 1;
    this.width = 0;
    this.height = 0;
    this.clearColor = new THREE.Color(0xffffff);
  }

  setPixelRatio(ratio) {
    this.pixelRatio = ratio;
    this.setSize(this.width, this.height);
  }

  setSize(width, height) {
    this.width = width;
    this.height = height;
    this.domElement.width = Math.max(1, Math.round(width * this.pixelRatio));
    this.domElement.height = Math.max(1, Math.round(height * this.pixelRatio));
    this.domElement.style.width = `${width}px`;
    this.domElement.style.height = `${height}px`;
  }

  setClearColor(color) {
    this.clearColor.set(color);
  }

  render(scene, camera) {
    if (!this.width || !this.height) return;
    const renderer = sharedRenderer();
    const { width: w, height: h } = this.domElement;
    // The shared canvas only grows (to the largest figure), so that figures of different sizes do not resize it
    // back and forth; each draws into its bottom-left corner.
    renderer.setPixelRatio(1);
    const size = renderer.getSize(new THREE.Vector2());
    if (size.x < w || size.y < h) renderer.setSize(Math.max(size.x, w), Math.max(size.y, h), false);
    renderer.setViewport(0, 0, w, h);
    renderer.setScissor(0, 0, w, h);
    renderer.setScissorTest(true);
    renderer.setClearColor(this.clearColor);
    renderer.render(scene, camera);
    const source = renderer.domElement;
    this.context.clearRect(0, 0, w, h);
    this.context.drawImage(source, 0, source.height - h, w, h, 0, 0, w, h);
  }
}
