// Solves a batch of targets for a three-link planar arm in one call and prints each target's outcome.
// Run: node batch.mjs
import { loadIkplay } from 'ikplay';

const ik = await loadIkplay();
const arm = ik.loadScene({
  format: 'ikplay-scene',
  version: 1,
  name: 'three-link arm',
  links: [
    { name: 'shoulder', parent: null, joint: { type: 'revolute', axis: [0, 0, 1] } },
    { name: 'elbow', parent: 'shoulder', origin: { xyz: [1, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
    { name: 'wrist', parent: 'elbow', origin: { xyz: [0.8, 0, 0] }, joint: { type: 'revolute', axis: [0, 0, 1] } },
  ],
  effectors: [{ name: 'hand', link: 'wrist', offset: [0.5, 0, 0] }],
});

// Eight points on a circle the hand can reach (radius 1.5), then one beyond its reach of 2.3.
const points = Array.from({ length: 8 }, (_, i) => [1.5 * Math.cos(i / 4), 1.5 * Math.sin(i / 4), 0]);
points.push([3, 0, 0]);
const r = arm.solveMany({ positions: points.flat() }, { method: 'lm', pose: [0.3, 0.3, 0.3], warmStart: true });

for (let i = 0; i < r.count; i++) {
  const pose = Array.from(r.poses.subarray(i * r.dof, (i + 1) * r.dof), (v) => v.toFixed(6));
  const status = r.statusNames[r.statuses[i]];
  console.log(
    `target ${i} [${points[i].map((v) => v.toFixed(3))}]: ${status}, distance ${r.positionErrors[i].toExponential(2)}, pose ${pose}`,
  );
}

// Bad input is an Error that names the field; the module stays usable.
try {
  arm.solveMany({ positions: [1, 1, 0], effectors: ['claw'] });
} catch (error) {
  console.log(String(error)); // Error: effectors[0]: must name an effector of the scene, got "claw"
}
arm.dispose();
