// Where the playground puts the target of an effector that has none: where the effector goes when every joint moves a
// little from the pose shown. Forward kinematics of a pose is reachable by construction and, for a planar chain, lies
// in the plane the chain moves in (scene.planeNormal), so the first Solve on a new chain can converge.
import { jointType } from './joint-types.js';

// How far each joint moves: an angle for a joint whose values are angles (the core's registry says which), a share of
// the travel for a slide.
const ANGLE_STEP = 0.5;
const SLIDE_SHARE = 0.15;
const SLIDE_STEP = 0.1; // a slide without limits
// Target coordinates are written with 6 decimals: the rounding (under 1e-6 per axis) stays far inside the default
// tolerance (1e-5), also off-axis for a tilted plane.
const DIGITS = 6;

/** `pose` with each joint moved by a small step, away from a limit it would cross. */
export function nearbyPose(ik, scene, pose) {
  return scene.joints.map((joint, i) => {
    const [lo, hi] = joint.limits ?? [-Infinity, Infinity];
    const slide = joint.limits ? SLIDE_SHARE * (hi - lo) : SLIDE_STEP;
    const step = jointType(ik, joint.type).angular ? ANGLE_STEP : slide;
    const value = pose[i] + step <= hi ? pose[i] + step : pose[i] - step;
    return Math.min(hi, Math.max(lo, value));
  });
}

/** Position targets for the effectors named in `names`, reached together at a pose near `pose`. */
export function automaticTargets(ik, scene, pose, names) {
  const { effectors } = scene.frames(nearbyPose(ik, scene, pose));
  return names.map((name) => ({
    effector: name,
    position: effectors.find((e) => e.name === name).position.map((v) => +v.toFixed(DIGITS)),
  }));
}
