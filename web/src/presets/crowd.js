// The `crowd` preset: the benchmark's 1,000 UR5 arms (bench/robots/realtime.json), each tracking its own moving
// full-pose target; playing it solves the arms in two workers and draws them as instanced meshes.
import ur5 from '../../../bench/robots/ur5.json';
import realtime from '../../../bench/robots/realtime.json';
import { motionPose } from '../../../bench/realtime/motion.mjs';

const spec = realtime.crowd;

export const crowd = {
  label: '1,000 UR5 arms (crowd)',
  about: 'Press Play motion: a thousand arms, each tracking its own moving target, solved in two workers every frame.',
  doc: () => ({ ...structuredClone(ur5), name: 'UR5 crowd' }),
  goal: () => Array.from(motionPose(spec.motion, 0, 0)),
  orientation: true,
  solver: { ...spec.solver },
  realtime: { kind: 'crowd', spec },
};
