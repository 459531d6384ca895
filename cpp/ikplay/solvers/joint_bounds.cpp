// Joint limits in pose order.
#include "ikplay/solvers/joint_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {

JointBounds jointBounds(const Model& model, bool enforced) {
  const double inf = std::numeric_limits<double>::infinity();
  JointBounds bounds{std::vector<double>(model.dof(), -inf), std::vector<double>(model.dof(), inf),
                     Flags(model.dof(), false)};
  const Flags followed = model.mimicSources();
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = model.links[model.poseLinks()[i]].joint;
    bounds.periodic[i] = jointTypeInfo(joint.type).periodic && !followed[i];
    if (!enforced || !joint.limits) continue;
    bounds.lower[i] = joint.limits->min;
    bounds.upper[i] = joint.limits->max;
  }
  return bounds;
}

double clampToBounds(const JointBounds& bounds, int joint, double value) {
  return std::min(std::max(value, bounds.lower[joint]), bounds.upper[joint]);
}

double projectToBounds(const JointBounds& bounds, int joint, double value) {
  constexpr double kTurn = 6.283185307179586476925;
  const double lower = bounds.lower[joint];
  const double upper = bounds.upper[joint];
  if (bounds.periodic[joint] && value > upper) {
    const double wrapped = value - kTurn * std::ceil((value - upper) / kTurn);
    if (wrapped >= lower) return wrapped;
  } else if (bounds.periodic[joint] && value < lower) {
    const double wrapped = value + kTurn * std::ceil((lower - value) / kTurn);
    if (wrapped <= upper) return wrapped;
  }
  return std::min(std::max(value, lower), upper);
}

std::vector<double> midLimitPose(const Model& model) {
  std::vector<double> pose(model.dof(), 0.0);
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.links[model.poseLinks()[i]].joint.limits;
    if (limits) pose[i] = 0.5 * (limits->min + limits->max);
  }
  return pose;
}

JointBounds samplingBounds(const Model& model) {
  JointBounds bounds = jointBounds(model, true);
  for (int i = 0; i < model.dof(); ++i) {
    const JointLimits range = jointRange(model.links[model.poseLinks()[i]].joint);
    bounds.lower[i] = range.min;
    bounds.upper[i] = range.max;
  }
  return bounds;
}

}  // namespace ikplay
