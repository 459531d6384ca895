// The operations every method shares: refreshing the point, errors, the target clamp, the null-space bias.
#include "ikplay/solvers/solver_context.hpp"

#include <cmath>

#include "ikplay/jacobian.hpp"
#include "ikplay/solvers/pseudoinverse.hpp"

namespace ikplay {

double Random::uniform(double low, double high) {
  state_ += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return low + (high - low) * (static_cast<double>(z >> 11) * 0x1.0p-53);
}

void SolverContext::refresh() {
  forwardKinematics(model, point.pose, point.data);
  if (usesJacobian) stackedJacobian(model, point.data, goals, point.jacobian);
  stackedError(point.data, goals, point.error);
  updateErrors();
}

// Read off the stacked error where it holds them (a goal of weight 0 has zero rows there), rather than computing
// every orientation error twice per trial; filled in place, so iterating does not allocate.
void SolverContext::updateErrors() {
  errors.resize(goals.size());
  int row = 0;
  for (size_t i = 0; i < goals.size(); ++i) {
    const Goal& goal = goals[i];
    if (!goal.enabled || goal.weight == 0.0) {
      errors[i] = goalError(point.data, goal);
      row += goalRows(goal);
      continue;
    }
    const double scale = 1.0 / std::sqrt(goal.weight);
    errors[i] = GoalError{};
    if (goal.position) {
      errors[i].position = scale * point.error.segment<3>(row).norm();
      row += 3;
    }
    if (goal.orientation) {
      errors[i].orientation = scale * point.error.segment<3>(row).norm();
      row += 3;
    }
  }
}

bool SolverContext::reached() const {
  return goalsReached(errors, goals, options.positionTolerance, options.orientationTolerance);
}

Eigen::VectorXd SolverContext::clampedError() const {
  Eigen::VectorXd error = point.error;
  if (options.maxTargetDistance <= 0.0) return error;
  int row = 0;
  for (const Goal& goal : goals) {
    if (!goal.enabled) continue;
    if (goal.position) {
      const double bound = options.maxTargetDistance * std::sqrt(goal.weight);
      const double norm = error.segment<3>(row).norm();
      if (norm > bound) error.segment<3>(row) *= bound / norm;
    }
    row += goalRows(goal);
  }
  return error;
}

Eigen::VectorXd SolverContext::restBias() const {
  const Eigen::Map<const Eigen::VectorXd> q(point.pose.data(), model.dof());
  return nullspaceProjection(point.jacobian, gains.cwiseProduct(rest - q), options.svdCutoff);
}

void SolverContext::moveBy(const Eigen::VectorXd& step) {
  for (int i = 0; i < model.dof(); ++i) point.pose[i] = clampToBounds(bounds, i, point.pose[i] + step[i]);
  refresh();
}

void SolverContext::wrapContinuousJoints() {
  constexpr double kPi = 3.14159265358979323846;
  for (int i = 0; i < model.dof(); ++i) {
    if (!continuous[i]) continue;
    double& q = point.pose[i];
    if (q > kPi || q <= -kPi) {
      q = std::remainder(q, 2.0 * kPi);
      if (q <= -kPi) q += 2.0 * kPi;
    }
  }
}

}  // namespace ikplay
