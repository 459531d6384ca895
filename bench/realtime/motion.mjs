// Smooth, reachable target paths for the real-time scenes of bench/robots/realtime.json, shared by the benchmark
// (Node and the Chromium bench page) and the playground's `hundred` and `crowd` presets. A target is the forward
// kinematics of a pose that moves as q_i(t) = c_i + a·sin(2π f_i t + φ_i + k·δ_i) (k: the arm of a crowd), which
// stays inside the joint limits (a is below every limit), so every target is reachable and moves smoothly.

/** The hidden pose of arm `k` at time `t` (seconds) that the targets come from. */
export function motionPose(motion, t, k = 0, out = new Float64Array(motion.frequency.length)) {
  for (let i = 0; i < out.length; i++) {
    const phase = motion.phase[i] + k * (motion.phaseStep?.[i] ?? 0);
    out[i] = motion.center[i] + motion.amplitude * Math.sin(2 * Math.PI * motion.frequency[i] * t + phase);
  }
  return out;
}

/**
 * Packed targets of every effector at the forward kinematics of `pose`: 7 numbers per effector (x, y, z, qx, qy, qz,
 * qw), written into `out` at `offset` (the layout of `scene.forwardKinematics(pose).effectors`).
 */
export function packedTargets(scene, pose, out, offset = 0) {
  out.set(scene.forwardKinematics(pose).effectors, offset);
  return out;
}

/** Target objects (the JS API's `setTargets` form) from packed targets, with the quaternion when `orientation`. */
export function targetObjects(effectors, packed, offset, orientation) {
  return effectors.map((e, j) => {
    const k = offset + 7 * j;
    const position = [packed[k], packed[k + 1], packed[k + 2]];
    return orientation
      ? { effector: e.name, position, quaternion: [packed[k + 3], packed[k + 4], packed[k + 5], packed[k + 6]] }
      : { effector: e.name, position };
  });
}

/** Where arm `k` of a crowd of `arms` stands: a square grid in the xy plane, `spacing` apart, centred on the origin. */
export function crowdBase(k, arms, spacing) {
  const columns = Math.ceil(Math.sqrt(arms));
  const rows = Math.ceil(arms / columns);
  return [
    (k % columns) * spacing - ((columns - 1) * spacing) / 2,
    Math.floor(k / columns) * spacing - ((rows - 1) * spacing) / 2,
    0,
  ];
}
