// window.ikplay: the page's interface for automation and lesson pages. After loadScene the page is paused: iterations
// run only through step(), solve() or play().
/** A step or solve report with plain arrays instead of typed ones (what the interface and the events hand out). */
export const plainReport = (report) =>
  report && {
    ...report,
    pose: report.pose && Array.from(report.pose),
    delta: report.delta && Array.from(report.delta),
    singularValues: report.singularValues && Array.from(report.singularValues),
    solutions: report.solutions?.map((s) => Array.from(s)),
    closestPose: report.closestPose && Array.from(report.closestPose),
    nearestReachable: report.nearestReachable && Array.from(report.nearestReachable),
  };

/** The interface of one playground (or one `<ik-figure>`): see installAutomation. */
export function automationApi({ app, session, panel, plot, presets }) {
  const toIk = () => app.setMode('ik');
  const api = {
    /** Replaces the scene (JSON text or object); rejects with the core's message (field path first). */
    async loadScene(json) {
      const doc = typeof json === 'string' ? JSON.parse(json) : json;
      session.pause();
      app.loadDocument(doc, { frame: true });
      return api.scene();
    },
    /** The current scene JSON (the document, with its targets and solver sections). */
    scene() {
      return structuredClone(app.doc);
    },
    async setTarget(effector, { position, quaternion } = {}) {
      let index = app.targets.findIndex((t) => t.effector === effector);
      if (index < 0) {
        if (!app.scene.effectors.some((e) => e.name === effector)) throw new Error(`effector: unknown "${effector}"`);
        index = app.targets.length;
        app.document.setTargets([...app.targets, { effector }]); // its value comes next, as one undo step
      }
      app.setTargetValue(index, { position, quaternion }, { record: true });
      return structuredClone(app.targets[index]);
    },
    async setSolver(name, params = {}) {
      if (!app.ik.solverMethods.some((m) => m.name === name)) throw new Error(`solver: unknown method "${name}"`);
      panel.setSection({ ...(app.doc.solver?.method === name ? app.doc.solver : {}), ...params, method: name });
      app.setSolver(panel.section());
      session.configure({ keepSection: true });
      if (session.runner.error) throw session.runner.error;
      return structuredClone(app.doc.solver);
    },
    async step() {
      toIk();
      const report = session.step();
      session.display();
      return plainReport(report ?? session.runner.primary?.last);
    },
    async solve() {
      toIk();
      await session.solve();
      session.display();
      const run = session.runner.primary;
      return plainReport({
        ...run.last,
        status: run.status,
        iterations: run.solver.iteration,
        error: run.trace.at(-1).error,
        pose: run.pose,
        solutions: run.solutions,
      });
    },
    async play() {
      toIk();
      session.play();
    },
    async pause() {
      session.pause();
    },
    async reset() {
      session.reset();
      session.display();
    },
    state() {
      return session.state();
    },
    // Beyond the required interface: modes, presets and the plotted numbers.
    setMode(mode) {
      app.setMode(mode);
    },
    presets: () => Object.keys(presets),
    async loadPreset(id) {
      session.pause();
      app.loadPreset(id);
      return api.scene();
    },
    plotData: () => plot.plotted(),
    /** How many scene documents the page has handed to the core's loadScene (each change of the scene once). */
    sceneLoads: () => app.document.loads,
    /** World frames of every link and effector at the pose shown (the core's forward kinematics). */
    frames: () => app.scene.frames(app.pose),
    /** Page position (CSS px) of a world point, or of an effector's target when given its name: for tests. */
    screenOf(point) {
      const target = typeof point === 'string' ? app.targets.find((t) => t.effector === point) : null;
      if (typeof point === 'string' && !target?.position) throw new Error(`target: none for "${point}"`);
      return session.view.screenOf(target ? target.position : point);
    },
    /**
     * Median ms of a render of the view as it stands, waited for (`moving`: at the quality of a view in motion, which
     * differs on a software renderer only): for bench/page-frames.mjs. Null when the view shares a renderer.
     */
    renderTime: ({ moving = false, samples = 7 } = {}) => session.view.measureRender({ moving, samples }),
  };
  return api;
}

export function installAutomation(parts) {
  window.ikplay = automationApi(parts);
  return window.ikplay;
}
