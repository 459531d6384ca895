// Loads a UR5 from its URDF, solves its tool link to a position and orientation, and prints the joint values by the
// URDF's joint names. Run: node robot.mjs [file.urdf]
import { readFileSync } from 'node:fs';
import { loadIkplay, sceneFromURDF } from 'ikplay';

const ik = await loadIkplay();
const file = process.argv[2] ?? new URL('./ur5.urdf', import.meta.url);
const urdf = sceneFromURDF(readFileSync(file, 'utf8'), { effectors: ['ee_link'] });
const robot = ik.loadScene(urdf.scene);

// Start from a bent arm (joints not named stay 0), the tool 0.4 m out, 0.2 m to the side, 0.3 m up, pointing down.
const start = urdf.poseFromJointValues({ shoulder_lift_joint: -1.2, elbow_joint: 1.5, wrist_2_joint: 1.0 });
const target = { effector: 'ee_link', position: [0.4, 0.2, 0.3], quaternion: [0, Math.SQRT1_2, 0, Math.SQRT1_2] };
const solver = robot.createSolver({ method: 'lm', pose: start, targets: [target] });
const result = solver.solve();

console.log(`${urdf.robotName}: ${result.status} after ${result.iterations} iterations`);
for (const [joint, value] of Object.entries(urdf.jointValuesFromPose(result.pose))) {
  console.log(`${joint} ${value.toFixed(6)}`);
}
const tool = robot.frames(result.pose).effectors[0];
console.log(`ee_link at ${Array.from(tool.position, (v) => v.toFixed(6)).join(', ')}`);
solver.dispose();
robot.dispose();
