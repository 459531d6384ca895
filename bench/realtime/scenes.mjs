// The real-time scenes measured (bench/robots/realtime.json): `hundred`, one 100-joint tree following 5 moving targets,
// each frame warm-started from the last; and `crowd`, many UR5 arms each tracking its own moving target. The same code
// runs under Node (bench/run.mjs) and in Chromium (the bench page and its workers). Only the solve is timed: a frame's
// targets are made before its clock starts, and every returned pose is checked afterwards by forward kinematics.
import { motionPose, packedTargets, targetObjects } from './motion.mjs';

/** Position and orientation distance of each effector of packed frames `at` from packed targets `goal`. */
function distances(at, goal, offset, count) {
  let position = 0;
  let orientation = 0;
  for (let j = 0; j < count; j++) {
    const a = 7 * j;
    const g = offset + 7 * j;
    position = Math.max(position, Math.hypot(at[a] - goal[g], at[a + 1] - goal[g + 1], at[a + 2] - goal[g + 2]));
    let dot = 0;
    for (let c = 3; c < 7; c++) dot += at[a + c] * goal[g + c];
    orientation = Math.max(orientation, 2 * Math.acos(Math.min(1, Math.abs(dot))));
  }
  return { position, orientation };
}

/** Whether packed effector frames `at` reach packed targets `goal` (from `offset`) within the scene's tolerances. */
export function onTarget(at, goal, offset, spec) {
  const d = distances(at, goal, offset, at.length / 7);
  return (
    d.position <= spec.solver.positionTolerance &&
    (!spec.orientation || d.orientation <= spec.solver.orientationTolerance)
  );
}

/** Whether a returned pose reaches its targets (forward kinematics; orientation only when the scene asks). */
const reaches = (scene, spec, pose, goal, offset) =>
  onTarget(scene.forwardKinematics(pose).effectors, goal, offset, spec);

/** `hundred`: per frame, setTargets (keeping the pose: the warm start) and solve. Times in milliseconds. */
export function runHundred(ik, spec, sceneJson, frames = spec.frames) {
  const scene = ik.loadScene(sceneJson);
  const solver = scene.createSolver({ ...spec.solver, pose: spec.motion.center });
  const goal = new Float64Array(7 * scene.effectors.length);
  const pose = new Float64Array(scene.dof);
  const times = [];
  const iterations = [];
  let reached = 0;
  try {
    for (let f = 0; f < frames; f++) {
      packedTargets(scene, motionPose(spec.motion, f / spec.fps, 0, pose), goal);
      const targets = targetObjects(scene.effectors, goal, 0, spec.orientation);
      const started = performance.now();
      solver.setTargets(targets);
      const result = solver.solve();
      times.push(performance.now() - started);
      iterations.push(result.iterations);
      if (reaches(scene, spec, result.pose, goal, 0)) reached++;
      // The next frame goes on from the returned pose (the closest approach, the last iterate when converged).
      if (result.status !== 'converged') solver.reset(result.pose);
    }
  } finally {
    solver.dispose();
    scene.dispose();
  }
  return { frames, times, iterations, reached };
}

/** solveMany's inputs from packed targets (7 per effector): positions, and quaternions when the scene asks. */
function splitTargets(packed, spec) {
  const goals = packed.length / 7;
  const positions = new Float64Array(3 * goals);
  const quaternions = spec.orientation ? new Float64Array(4 * goals) : undefined;
  for (let g = 0; g < goals; g++) {
    positions.set(packed.subarray(7 * g, 7 * g + 3), 3 * g);
    quaternions?.set(packed.subarray(7 * g + 3, 7 * g + 7), 4 * g);
  }
  return { positions, quaternions };
}

/**
 * Arms [begin, end) of a crowd: their poses (each arm warm-started from its last), one solver re-aimed per arm, or
 * `scene.solveMany` when the package has it. `solve(packed)` takes the arms' packed targets (7 per arm, arm-major,
 * from index 0 = arm `begin`) and returns how many reached theirs.
 */
export class CrowdSlice {
  constructor(ik, spec, sceneJson, begin, end) {
    Object.assign(this, { spec, begin, end });
    this.scene = ik.loadScene(sceneJson);
    const dof = this.scene.dof;
    this.poses = new Float64Array((end - begin) * dof);
    for (let k = 0; k < end - begin; k++) this.poses.set(spec.motion.center, k * dof);
    this.batch = typeof this.scene.solveMany === 'function';
    this.solver = this.batch ? null : this.scene.createSolver({ ...spec.solver, pose: spec.motion.center });
  }

  /** How the arms are solved, for the report. */
  get way() {
    return this.batch ? 'scene.solveMany' : 'a loop of setTargets + reset + solve';
  }

  /** Solves every arm of the slice; returns the milliseconds it took (checked afterwards by `reached`). */
  solve(packed) {
    const { scene, spec, poses } = this;
    const dof = scene.dof;
    const count = this.end - this.begin;
    const started = performance.now();
    if (this.batch) {
      poses.set(scene.solveMany({ ...splitTargets(packed, spec), starts: poses }, spec.solver).poses);
    } else {
      for (let k = 0; k < count; k++) {
        this.solver.setTargets(targetObjects(scene.effectors, packed, 7 * k, spec.orientation));
        this.solver.reset(poses.subarray(k * dof, (k + 1) * dof));
        poses.set(this.solver.solve().pose, k * dof);
      }
    }
    return performance.now() - started;
  }

  /** How many arms' poses reach their packed targets (forward kinematics, the scene's tolerances). */
  reached(packed) {
    const dof = this.scene.dof;
    let count = 0;
    for (let k = 0; k < this.end - this.begin; k++)
      if (reaches(this.scene, this.spec, this.poses.subarray(k * dof, (k + 1) * dof), packed, 7 * k)) count++;
    return count;
  }

  dispose() {
    this.solver?.dispose();
    this.scene.dispose();
  }
}

/** The packed targets of arms [begin, end) at frame `f`. */
export function crowdTargets(scene, spec, f, begin, end, out = new Float64Array(7 * (end - begin))) {
  const pose = new Float64Array(scene.dof);
  for (let k = begin; k < end; k++)
    packedTargets(scene, motionPose(spec.motion, f / spec.fps, k, pose), out, 7 * (k - begin));
  return out;
}

/** `crowd` on one thread: per frame, every arm solved in one slice. Times in milliseconds per frame. */
export function runCrowd(ik, spec, sceneJson, { arms = spec.arms, frames = spec.frames } = {}) {
  const slice = new CrowdSlice(ik, spec, sceneJson, 0, arms);
  const times = [];
  let reached = 0;
  try {
    for (let f = 0; f < frames; f++) {
      const packed = crowdTargets(slice.scene, spec, f, 0, arms);
      times.push(slice.solve(packed));
      reached += slice.reached(packed);
    }
    return { arms, frames, times, reached, solves: arms * frames, way: slice.way };
  } finally {
    slice.dispose();
  }
}

/**
 * `crowd` across the package's worker pool (`createSolvePool`): per frame, one `pool.solveMany` of every arm, timed
 * from the call to its result. The workers keep each arm's last pose (`fromLast`), so a frame sends only its targets;
 * one untimed batch first loads the workers' modules and scene, as the page's thread had its module loaded.
 */
export async function runCrowdInPool(ik, pool, spec, sceneJson, { arms = spec.arms, frames = spec.frames } = {}) {
  const slice = new CrowdSlice(ik, spec, sceneJson, 0, arms);
  const times = [];
  let reached = 0;
  try {
    await pool.solveMany(
      sceneJson,
      { ...splitTargets(crowdTargets(slice.scene, spec, 0, 0, arms), spec) },
      spec.solver,
    );
    for (let f = 0; f < frames; f++) {
      const packed = crowdTargets(slice.scene, spec, f, 0, arms);
      const started = performance.now();
      // The first frame starts every arm from the spec's pose; later ones from the poses the workers kept.
      const targets = { ...splitTargets(packed, spec), ...(f === 0 ? { starts: slice.poses } : {}) };
      const result = await pool.solveMany(sceneJson, targets, { ...spec.solver, fromLast: true });
      times.push(performance.now() - started);
      slice.poses.set(result.poses);
      reached += slice.reached(packed);
    }
    const way = `the package's worker pool (createSolvePool, pool.solveMany with fromLast)`;
    return { arms, frames, times, reached, solves: arms * frames, way, workers: pool.size };
  } finally {
    slice.dispose();
  }
}
