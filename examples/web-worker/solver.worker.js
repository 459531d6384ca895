// A module worker: loads ikplay once, then answers each batch of targets with solveMany's results.
import { loadIkplay } from 'ikplay';

const hinge = { type: 'revolute', axis: [0, 0, 1] };
// The message handler is set at once (messages that arrive while the module loads would otherwise be lost).
const loading = loadIkplay().then((ik) =>
  ik.loadScene({
    format: 'ikplay-scene',
    version: 1,
    links: [
      { name: 'shoulder', parent: null, joint: { ...hinge, value: 0.3 } },
      { name: 'elbow', parent: 'shoulder', origin: { xyz: [1, 0, 0] }, joint: { ...hinge, value: 0.3 } },
      { name: 'wrist', parent: 'elbow', origin: { xyz: [0.8, 0, 0] }, joint: { ...hinge, value: 0.3 } },
    ],
    effectors: [{ name: 'hand', link: 'wrist', offset: [0.5, 0, 0] }],
  }),
);

self.onmessage = async ({ data }) => {
  try {
    const arm = await loading;
    const r = arm.solveMany({ positions: data.positions }, { method: 'lm', warmStart: true });
    const converged = Array.from(r.statuses).filter((s) => r.statusNames[s] === 'converged').length;
    self.postMessage({ count: r.count, converged, poses: r.poses, positionErrors: r.positionErrors }, [
      r.poses.buffer,
      r.positionErrors.buffer,
    ]);
  } catch (error) {
    self.postMessage({ error: error.message });
  }
};
