// A URDF opened in the playground: its scene comes from the package (sceneFromURDF) and is drawn as bones like any
// scene; when the mesh files it names were opened with it, urdf-loader draws the robot's meshes at the shown pose.
import { Box3, LoadingManager } from 'three';
import URDFLoader from 'urdf-loader';
import { applyToURDFRobot, sceneFromURDF } from 'ikplay';

const fileName = (path) => path.split(/[\\/]/).pop();

/** The mesh file names (without folders) a URDF's <mesh filename="..."> elements name. */
function meshNames(text) {
  const document = new DOMParser().parseFromString(text, 'text/xml');
  return [
    ...new Set(Array.from(document.getElementsByTagName('mesh'), (m) => fileName(m.getAttribute('filename') ?? ''))),
  ];
}

export class URDFRobotView {
  #robot = null;
  #urls = [];
  #ownScene = false;

  constructor(app, view) {
    this.app = app;
    this.view = view;
    app.addEventListener('pose', () => this.#pose());
    // Any other scene (a preset, a file, an edit of the chain) leaves the meshes behind.
    app.addEventListener('scene', (e) => {
      if (e.detail.structural && !this.#ownScene) this.clear();
    });
  }

  /** Whether a robot's meshes are drawn now. */
  get drawsMeshes() {
    return this.#robot !== null;
  }

  /**
   * Loads the URDF `file` as the scene; `others` are the files opened with it (meshes by file name). Returns what
   * is drawn: { meshes: true } or { meshes: false, missing: [names] }.
   */
  async open(file, others) {
    const text = await file.text();
    const urdf = sceneFromURDF(text);
    this.clear();
    this.#ownScene = true;
    try {
      this.app.loadDocument(urdf.scene, { frame: true });
    } finally {
      this.#ownScene = false;
    }
    const needed = meshNames(text);
    const byName = new Map(others.map((f) => [f.name, f]));
    const missing = needed.filter((name) => !byName.has(name));
    if (needed.length === 0 || missing.length) return { meshes: false, missing };

    const urls = new Map(needed.map((name) => [name, URL.createObjectURL(byName.get(name))]));
    this.#urls = [...urls.values()];
    const manager = new LoadingManager();
    manager.setURLModifier((url) => urls.get(fileName(url)) ?? url);
    const loader = new URDFLoader(manager);
    const robot = loader.parse(text);
    this.#robot = robot;
    this.view.world.add(robot);
    this.view.figure.visible = false;
    this.#pose();
    await new Promise((resolve) => {
      manager.onLoad = resolve;
      manager.onError = resolve;
    });
    // Framed to the meshes, which reach past the links' frames the scene was framed to (two corners as frames).
    const box = new Box3().setFromObject(robot);
    if (!box.isEmpty()) {
      const corners = Float64Array.from([...box.min.toArray(), 0, 0, 0, 1, ...box.max.toArray(), 0, 0, 0, 1]);
      this.view.frameAll({ links: corners, effectors: new Float64Array(0) });
    }
    this.view.requestRender();
    return { meshes: true };
  }

  #pose() {
    if (!this.#robot || this.app.pose.length !== this.app.scene.dof) return;
    applyToURDFRobot(this.#robot, this.app.pose);
    this.view.requestRender();
  }

  clear() {
    if (!this.#robot) return;
    this.#robot.removeFromParent();
    this.#robot.traverse((o) => {
      o.geometry?.dispose();
      for (const m of [o.material].flat()) m?.dispose?.();
    });
    this.#urls.forEach((u) => URL.revokeObjectURL(u));
    this.#robot = null;
    this.#urls = [];
    this.view.figure.visible = true;
  }
}
