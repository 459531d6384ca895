// Compiles against the package's declarations (tsc --noEmit): the README's examples as a user would write them.
import loadIkplay, { type SceneJson, sphericalJointLinks } from 'ikplay';

const scene: SceneJson = {
  format: 'ikplay-scene',
  version: 1,
  links: [
    ...sphericalJointLinks('shoulder', null),
    { name: 'arm', parent: 'shoulder', origin: { xyz: [1, 0, 0] }, joint: { type: 'fixed' } },
  ],
  effectors: [{ name: 'hand', link: 'arm' }],
  targets: [{ effector: 'hand', position: [0, 1, 0] }],
  solver: { method: 'dls', damping: 0.1 },
};

export async function run(): Promise<number> {
  const ik = await loadIkplay();
  const model = ik.loadScene(scene);
  const fk = model.forwardKinematics(model.defaultPose());
  const x: number = fk.effectors[0];
  const frames = model.frames([0, 0, 0]);
  const name: string = frames.effectors[0].name;
  const solver = model.createSolver({ method: 'lm', maxIterations: 50 });
  const report = solver.step();
  const total: number = report.error + report.iteration;
  const result = solver.solve();
  const status: string = result.status;
  const j = solver.jacobian();
  const entries: number = j.rows * j.cols + j.data.length + j.singularValues.length;
  solver.dispose();
  model.dispose();
  return x + total + entries + name.length + status.length;
}
