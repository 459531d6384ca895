// Many targets in one call (the package's scene.solveMany): one solver, every target solved from its start pose (the
// solver's, the target's own, or the previous target's result), the results packed target-major.
#pragma once

#include <vector>

#include "ikplay/solvers/ik_solver.hpp"

namespace ikplay {

struct BatchTargets {
  // The goals of every target, one per entry: an index into Model::effectors.
  std::vector<int> effectors;
  // 3 per effector per target, target-major: target t's goal g at 3 * (t * k + g), with k = effectors.size().
  std::vector<double> positions;
  // 4 (x, y, z, w) per effector per target in the same order, or empty: position goals only.
  std::vector<double> quaternions;
  // model.dof() per target, or empty: every target starts where `warmStart` says.
  std::vector<double> starts;
  // Without starts: each target starts from the previous target's result (the first from the solver's start pose),
  // as a trajectory is followed; otherwise every target starts from the solver's start pose.
  bool warmStart = false;
};

struct BatchResults {
  int count = 0;
  std::vector<double> poses;  // dof per target: the solve's result pose (its closest approach)
  std::vector<SolveStatus> statuses;
  std::vector<double> errors;  // the stacked weighted error norm at each pose
  std::vector<int> iterations;
  // Per target and goal (target-major): distance in scene units and angle in radians at the pose.
  std::vector<double> positionErrors;
  std::vector<double> orientationErrors;
};

// The number of targets; throws InvalidInput naming the field ("positions: 7 numbers is not 3 per effector for 2
// effectors", "quaternions[9]: must be a finite number", "starts: expected 12 numbers", "effectors[0]: ...") before
// anything is solved.
int checkBatch(const Model& model, const BatchTargets& targets);

// Checks the batch (checkBatch), then solves every target with `solver`'s method and options. The solver ends with the
// last target's goals, at its last iterate; its start pose is unchanged.
BatchResults solveBatch(IkSolver& solver, const BatchTargets& targets);

}  // namespace ikplay
