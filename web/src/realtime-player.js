// The real-time presets (`hundred`, `crowd`; bench/robots/realtime.json): a Play motion control over the view that
// moves the preset's targets on their paths and solves every frame, warm-started from the last, with the solve time
// and how many targets were reached. `hundred` solves on the page (one scene, one solver); `crowd` solves its arms in
// two workers and draws them with instanced meshes, so the page's own work per frame stays small.
import * as THREE from 'three';
import './realtime-player.css';
import { presets } from './presets/index.js';
import { crowdBase, motionPose, targetObjects } from '../../bench/realtime/motion.mjs';
import { CrowdFigure } from './crowd-figure.js';
import { h } from './elements.js';

const WINDOW = 60; // frames the readout's median covers
const WORKERS = 2;

const medianOf = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[sorted.length >> 1] ?? 0;
};

/** `hundred`: the page's scene, its own solver, the targets drawn as spheres. */
class HundredDriver {
  constructor(app, view, spec) {
    Object.assign(this, { app, view, spec });
    this.scene = app.scene;
    this.solver = this.scene.createSolver({ ...spec.solver, pose: app.pose });
    this.hidden = new Float64Array(this.scene.dof);
    const radius = 0.03;
    this.markers = new THREE.Group();
    for (let i = 0; i < this.scene.effectors.length; i++)
      this.markers.add(
        new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 12), new THREE.MeshBasicMaterial({ color: 0xff4f8b })),
      );
    view.setOverlay('realtime', this.markers);
  }

  /** Solves the frame at time `t` (s); returns the readout's words and the times it keeps. */
  frame(t) {
    const { scene, solver, spec } = this;
    const goal = scene.forwardKinematics(motionPose(spec.motion, t, 0, this.hidden)).effectors;
    const targets = targetObjects(scene.effectors, goal, 0, spec.orientation);
    const started = performance.now();
    solver.setTargets(targets);
    const result = solver.solve();
    const ms = performance.now() - started;
    if (result.status !== 'converged') solver.reset(result.pose);
    this.pose = result.pose;
    this.view.updatePose(scene.forwardKinematics(result.pose), result.pose);
    targets.forEach((target, i) => this.markers.children[i].position.set(...target.position));
    const reached = result.errors.filter((e) => e.position <= spec.solver.positionTolerance).length;
    return { ms, t, reached, text: `${reached} of ${targets.length} targets within ${spec.solver.positionTolerance}` };
  }

  /** The pose the page keeps when the motion stops. */
  stop() {
    if (this.pose) this.app.setPose(this.pose);
  }

  dispose() {
    this.solver.dispose();
    this.view.setOverlay('realtime', null);
  }
}

/** `crowd`: the arms in WORKERS workers; the page only writes the instances' matrices from their replies. */
class CrowdDriver {
  constructor(app, view, spec) {
    Object.assign(this, { app, view, spec });
    const { arms, spacing } = spec;
    const bases = Array.from({ length: arms }, (_, k) => crowdBase(k, arms, spacing));
    this.figure = new CrowdFigure(arms, app.scene.links.length, bases);
    view.setOverlay('realtime', this.figure);
    view.figure.visible = false;
    const share = Math.ceil(arms / WORKERS);
    const sceneJson = JSON.stringify(app.scene.toJSON());
    this.workers = Array.from({ length: WORKERS }, (_, w) => {
      const worker = new Worker(new URL('./presets/crowd-worker.js', import.meta.url), { type: 'module' });
      const slot = { worker, begin: w * share, end: Math.min(arms, (w + 1) * share), reply: null, ready: false };
      worker.onmessage = ({ data }) => (data.ready ? (slot.ready = true) : (slot.reply = data));
      worker.postMessage({ init: true, spec, scene: sceneJson, begin: slot.begin, end: slot.end });
      return slot;
    });
    this.busy = false;
    this.#frameView();
  }

  #frameView() {
    const { arms, spacing } = this.spec;
    const half = (Math.ceil(Math.sqrt(arms)) * spacing) / 2;
    const { camera, orbit } = this.view;
    orbit.target.set(0, 0, 0.3);
    camera.position.set(half * 0.9, -half * 1.9, half * 1.1);
    camera.near = 0.1;
    camera.far = half * 20;
    camera.updateProjectionMatrix();
    orbit.update();
    this.view.requestRender();
  }

  /** Posts frame `t` when the workers are free, draws their replies once both are in. */
  frame(t) {
    if (!this.workers.every((w) => w.ready)) return { text: 'loading the workers\u2026' };
    let shown = null;
    if (this.busy && this.workers.every((w) => w.reply)) {
      let reached = 0;
      for (const w of this.workers) {
        this.figure.update(w.begin, w.end - w.begin, w.reply.points, w.reply.targets);
        reached += w.reply.reached;
      }
      const ms = performance.now() - this.posted;
      const text = `${reached.toLocaleString('en')} of ${this.spec.arms.toLocaleString('en')} arms on target`;
      shown = { ms, t: this.postedAt, reached, text };
      this.view.requestRender();
      this.busy = false;
    }
    if (!this.busy) {
      for (const w of this.workers) {
        w.reply = null;
        w.worker.postMessage({ t });
      }
      this.posted = performance.now();
      this.postedAt = t;
      this.busy = true;
    }
    return shown;
  }

  stop() {}

  dispose() {
    for (const w of this.workers) w.worker.terminate();
    this.view.setOverlay('realtime', null);
    if (this.view.figure) this.view.figure.visible = true;
  }
}

const DRIVERS = { hundred: HundredDriver, crowd: CrowdDriver };

export class RealtimePlayer {
  /** `onPlay`: called when the motion starts (the page pauses its solver run). */
  constructor({ app, view, container, onPlay = () => {} }) {
    Object.assign(this, { app, view, onPlay });
    this.button = h('button', { class: 'primary', onclick: () => (this.playing ? this.pause() : this.play()) });
    this.readout = h('span', { class: 'realtime-readout' });
    this.bar = h('div', { class: 'realtime-bar', hidden: true, dataset: { realtime: '' } }, this.button, this.readout);
    container.append(this.bar);
    this.playing = false;
    this.driver = null;
    this.times = [];
    app.addEventListener('scene', () => this.#sceneChanged());
  }

  /** The preset's real-time section while the scene still has that preset's joints, else null. */
  #realtime() {
    const realtime = presets[this.app.presetId]?.realtime;
    return realtime && this.app.scene.dof === realtime.spec.motion.center.length ? realtime : null;
  }

  #sceneChanged() {
    this.pause();
    this.driver?.dispose();
    this.driver = null;
    this.spec = this.#realtime();
    this.times = [];
    for (const key of ['ms', 'clock', 'reached']) delete this.bar.dataset[key];
    this.clock = 0;
    this.bar.hidden = !this.spec;
    if (this.spec) this.#idle();
  }

  #idle() {
    this.button.textContent = '\u25b6 Play motion';
    this.bar.dataset.kind = this.spec.kind;
    this.readout.textContent =
      this.spec.kind === 'crowd'
        ? `${this.spec.spec.arms.toLocaleString('en')} arms, solved in ${WORKERS} workers every frame`
        : `${this.app.scene.dof} joints, ${this.app.scene.effectors.length} moving targets, solved every frame`;
  }

  play() {
    if (!this.spec || this.playing) return;
    this.onPlay();
    this.driver ??= new DRIVERS[this.spec.kind](this.app, this.view, this.spec.spec);
    this.playing = true;
    this.started = performance.now() - (this.clock ?? 0) * 1000;
    this.button.textContent = 'Pause motion';
    this.bar.dataset.playing = 'true';
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    this.driver?.stop();
    this.button.textContent = '\u25b6 Play motion';
    this.bar.dataset.playing = 'false';
  }

  /** Per animation frame: the next frame of the motion while playing. */
  tick(now) {
    if (!this.playing) return;
    this.clock = (now - this.started) / 1000;
    const shown = this.driver.frame(this.clock);
    if (!shown) return;
    if (shown.ms !== undefined) {
      this.times.push(shown.ms);
      if (this.times.length > WINDOW) this.times.shift();
      const what = this.spec.kind === 'crowd' ? 'per frame, posted to drawn' : 'solve per frame';
      this.readout.textContent = `${medianOf(this.times).toFixed(2)} ms ${what} (median of ${this.times.length}) \u00b7 ${shown.text}`;
      // For tests and automation: the motion time of the frame shown, and how many targets (arms) it reached.
      Object.assign(this.bar.dataset, { ms: medianOf(this.times), clock: shown.t, reached: shown.reached });
    } else this.readout.textContent = shown.text;
  }
}
