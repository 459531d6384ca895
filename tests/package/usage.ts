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
  const start: number = solver.report().error;
  const result = solver.solve();
  const status: string = result.status + result.reason + result.lastPose.length;
  const dls = ik.solverMethods.find((m) => m.name === 'dls');
  const damping = dls?.parameters.find((p) => p.name === 'damping');
  const slider: number = damping && damping.kind === 'number' ? damping.default + damping.slider[2] : start;
  const choices = dls?.parameters.flatMap((p) => (p.kind === 'choice' ? p.choices : [])) ?? [];
  solver.setOptions({ method: 'dogleg', trustRadius: 0.2, limits: choices[0] ?? 'clamp' });
  const j = solver.jacobian();
  const entries: number = j.rows * j.cols + j.data.length + j.singularValues.length + j.rowLabels.length;
  const radius: number = j.ellipsoid ? j.ellipsoid.radii[0] + j.ellipsoid.axes[8] : 0;
  const arcs = model.arcs();
  const steps: number = arcs.frames.length + model.traversalEvents().filter((e) => e.kind === 'push').length;
  const arm = model.twoLinkArm('hand');
  const cases = model.twoLinkSolutions([0, 1, 0]);
  const count: number = (arm ? arm.outer : 0) + (cases ? cases.count + cases.poses[1].length : 0);
  const samples = model.sampleWorkspace(100, 7);
  const normal = model.planeNormal();
  const joints: string = model.complexJoints.map((c) => c.kind + c.links.length).join();
  solver.dispose();
  model.dispose();
  const extra = radius + steps + count + samples.dextrous[0] + (normal ? normal[2] : 0) + joints.length + slider;
  return x + total + entries + name.length + status.length + extra;
}
