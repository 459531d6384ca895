// A worker of the playground's crowd: per message { t }, makes its arms' targets at time t, solves them (warm-started
// from their last poses), and replies with the solve time, how many arms reached their targets, and per arm the
// points to draw (its frames' origins and its effector) and its target, in float32 (transferred).
import { loadIkplay } from 'ikplay';
import { CrowdSlice, crowdTargets, onTarget } from '../../../bench/realtime/scenes.mjs';

let slice;
self.onmessage = async ({ data }) => {
  if (data.init) {
    slice = new CrowdSlice(await loadIkplay(), data.spec, data.scene, data.begin, data.end);
    self.postMessage({ ready: true, way: slice.way });
    return;
  }
  const { scene, spec, poses } = slice;
  const arms = slice.end - slice.begin;
  const packed = crowdTargets(scene, spec, data.t * spec.fps, slice.begin, slice.end);
  const ms = slice.solve(packed);
  // One forward kinematics per arm, for the drawing and for the count of arms on target.
  const stride = scene.links.length + 1;
  const points = new Float32Array(arms * stride * 3);
  const targets = new Float32Array(arms * 3);
  let reached = 0;
  for (let k = 0; k < arms; k++) {
    const fk = scene.forwardKinematics(poses.subarray(k * scene.dof, (k + 1) * scene.dof));
    for (let p = 0; p < stride; p++) {
      const [source, at] = p < stride - 1 ? [fk.links, 7 * p] : [fk.effectors, 0];
      points.set(source.subarray(at, at + 3), 3 * (k * stride + p));
    }
    targets.set(packed.subarray(7 * k, 7 * k + 3), 3 * k);
    if (onTarget(fk.effectors, packed, 7 * k, spec)) reached++;
  }
  self.postMessage({ ms, reached, points, targets }, [points.buffer, targets.buffer]);
};
