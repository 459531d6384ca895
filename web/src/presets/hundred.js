// The `hundred` preset: the benchmark's 100-joint figure (bench/robots/hundred.json) whose five targets move on the
// benchmark's smooth paths (bench/robots/realtime.json); playing it solves every frame, warm-started from the last.
import figure from '../../../bench/robots/hundred.json';
import realtime from '../../../bench/robots/realtime.json';
import { motionPose } from '../../../bench/realtime/motion.mjs';

const spec = realtime.hundred;

export const hundred = {
  label: '100-joint figure, moving targets',
  about:
    'A spine and four limbs, 100 joints; press Play motion: five targets move and every frame is solved from the last.',
  doc: () => structuredClone(figure),
  goal: () => Array.from(motionPose(spec.motion, 0)),
  solver: { ...spec.solver },
  realtime: { kind: 'hundred', spec },
};
