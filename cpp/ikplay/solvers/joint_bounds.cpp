// Joint limits in pose order.
#include "ikplay/solvers/joint_bounds.hpp"

#include <algorithm>
#include <limits>

namespace ikplay {

JointBounds jointBounds(const Model& model, bool enforced) {
  const double inf = std::numeric_limits<double>::infinity();
  JointBounds bounds{std::vector<double>(model.dof(), -inf), std::vector<double>(model.dof(), inf)};
  if (!enforced) return bounds;
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.links[model.poseLinks()[i]].joint.limits;
    if (!limits) continue;
    bounds.lower[i] = limits->min;
    bounds.upper[i] = limits->max;
  }
  return bounds;
}

double clampToBounds(const JointBounds& bounds, int joint, double value) {
  return std::min(std::max(value, bounds.lower[joint]), bounds.upper[joint]);
}

std::vector<double> midLimitPose(const Model& model) {
  std::vector<double> pose(model.dof(), 0.0);
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.links[model.poseLinks()[i]].joint.limits;
    if (limits) pose[i] = 0.5 * (limits->min + limits->max);
  }
  return pose;
}

}  // namespace ikplay
