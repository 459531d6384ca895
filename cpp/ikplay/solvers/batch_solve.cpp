#include "ikplay/solvers/batch_solve.hpp"

#include <cmath>
#include <string>

namespace ikplay {
namespace {

// Index of the first value that is not finite or exceeds the core's magnitude bound (as goals are checked), or -1.
long firstOutOfBounds(const std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (!(std::abs(values[i]) <= kMaxMagnitude)) return static_cast<long>(i);
  }
  return -1;
}

[[noreturn]] void refuse(const std::string& message) { throw InvalidInput(message); }

}  // namespace

int checkBatch(const Model& model, const BatchTargets& targets) {
  const size_t k = targets.effectors.size();
  if (k == 0) refuse("effectors: must name at least one effector");
  for (size_t g = 0; g < k; ++g) {
    const int e = targets.effectors[g];
    if (e < 0 || e >= static_cast<int>(model.effectors.size())) {
      refuse("effectors[" + std::to_string(g) + "]: must be an effector of the scene, got " + std::to_string(e));
    }
  }
  if (targets.positions.size() % (3 * k) != 0) {
    refuse("positions: " + std::to_string(targets.positions.size()) + " numbers is not 3 per effector for " +
           std::to_string(k) + " effector(s)");
  }
  const size_t count = targets.positions.size() / (3 * k);
  if (const long bad = firstOutOfBounds(targets.positions); bad >= 0) {
    refuse("positions[" + std::to_string(bad) + "]: must be a finite number of magnitude at most 1e9");
  }
  if (!targets.quaternions.empty()) {
    if (targets.quaternions.size() != 4 * k * count) {
      refuse("quaternions: expected " + std::to_string(4 * k * count) + " numbers (4 per effector per target), got " +
             std::to_string(targets.quaternions.size()));
    }
    if (const long bad = firstOutOfBounds(targets.quaternions); bad >= 0) {
      refuse("quaternions[" + std::to_string(bad) + "]: must be a finite number of magnitude at most 1e9");
    }
    for (size_t q = 0; q < targets.quaternions.size(); q += 4) {
      const double* v = &targets.quaternions[q];
      if (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3] < 1e-24) {
        refuse("quaternions[" + std::to_string(q) + ".." + std::to_string(q + 3) + "]: must have non-zero length");
      }
    }
  }
  if (!targets.starts.empty()) {
    const size_t dof = static_cast<size_t>(model.dof());
    if (targets.starts.size() != dof * count) {
      refuse("starts: expected " + std::to_string(dof * count) + " numbers (" + std::to_string(dof) +
             " per target), got " + std::to_string(targets.starts.size()));
    }
    if (const long bad = firstOutOfBounds(targets.starts); bad >= 0) {
      refuse("starts[" + std::to_string(bad) + "]: must be a finite number of magnitude at most 1e9");
    }
    if (targets.warmStart) refuse("warmStart: cannot be combined with starts (each target has its own start)");
  }
  return static_cast<int>(count);
}

BatchResults solveBatch(IkSolver& solver, const BatchTargets& targets) {
  const Model& model = solver.model();
  const int count = checkBatch(model, targets);
  const size_t k = targets.effectors.size();
  const size_t dof = static_cast<size_t>(model.dof());
  BatchResults out;
  out.count = count;
  out.poses.reserve(dof * count);
  out.statuses.reserve(count);
  out.errors.reserve(count);
  out.iterations.reserve(count);
  out.positionErrors.reserve(k * count);
  out.orientationErrors.reserve(k * count);
  std::vector<Goal> goals(k);
  std::vector<double> start;
  for (int t = 0; t < count; ++t) {
    for (size_t g = 0; g < k; ++g) {
      Goal& goal = goals[g];
      goal.effector = targets.effectors[g];
      const double* p = &targets.positions[3 * (t * k + g)];
      goal.position = glm::dvec3(p[0], p[1], p[2]);
      if (!targets.quaternions.empty()) {
        const double* q = &targets.quaternions[4 * (t * k + g)];
        goal.orientation = glm::dquat(q[3], q[0], q[1], q[2]);  // normalised by setGoals
      }
    }
    if (!targets.starts.empty()) {
      start.assign(targets.starts.begin() + dof * t, targets.starts.begin() + dof * (t + 1));
      solver.setGoals(goals, start);
    } else if (targets.warmStart && t > 0) {
      start.assign(out.poses.end() - dof, out.poses.end());
      solver.setGoals(goals, start);
    } else {
      solver.setGoals(goals);
    }
    const SolveResult r = solver.solve();
    out.poses.insert(out.poses.end(), r.pose.begin(), r.pose.end());
    out.statuses.push_back(r.status);
    out.errors.push_back(r.error);
    out.iterations.push_back(r.iterations);
    for (const GoalError& e : r.errors) {
      out.positionErrors.push_back(e.position);
      out.orientationErrors.push_back(e.orientation);
    }
  }
  return out;
}

}  // namespace ikplay
