// FABRIK iteration with joint-value fitting.
#include "ikplay/solvers/fabrik.hpp"

#include <algorithm>

#include "ikplay/joints/joint_type.hpp"
#include "ikplay/solvers/cyclic_coordinate_descent.hpp"
#include "ikplay/solvers/sweep_step.hpp"

namespace ikplay {
namespace {

// Moves `point` to distance `length` from `anchor`, along the line between them.
glm::dvec3 placeAt(const glm::dvec3& anchor, const glm::dvec3& point, double length) {
  const glm::dvec3 direction = point - anchor;
  const double distance = glm::length(direction);
  return distance > 0.0 ? anchor + direction * (length / distance) : anchor;
}

// Current position of chain point m: a joint's origin, or the effector after the last joint.
glm::dvec3 chainPoint(const std::vector<int>& chain, int m, const KinematicsData& data, int effector) {
  return m < static_cast<int>(chain.size()) ? data.links[chain[m]].translation : data.effectors[effector].translation;
}

void solveGoal(const Model& model, const Goal& goal, const JointBounds& bounds, std::vector<double>& pose,
               KinematicsData& data) {
  std::vector<int> chain;  // moving joints from the root to the effector
  for (int link = model.effectors[goal.effector].link; link >= 0; link = model.links[link].parent) {
    if (model.links[link].poseIndex >= 0) chain.push_back(link);
  }
  std::reverse(chain.begin(), chain.end());
  const int k = static_cast<int>(chain.size());
  if (k == 0) return;
  std::vector<glm::dvec3> points(k + 1);
  std::vector<double> lengths(k);
  for (int m = 0; m <= k; ++m) points[m] = chainPoint(chain, m, data, goal.effector);
  for (int m = 0; m < k; ++m) lengths[m] = glm::length(points[m + 1] - points[m]);

  const glm::dvec3 base = points[0];
  points[k] = *goal.position;
  for (int m = k - 1; m >= 0; --m) points[m] = placeAt(points[m + 1], points[m], lengths[m]);
  points[0] = base;
  for (int m = 0; m < k; ++m) points[m + 1] = placeAt(points[m], points[m + 1], lengths[m]);

  for (int j = 0; j < k; ++j) {
    const Link& arc = model.links[chain[j]];
    const glm::dvec3 origin = data.links[chain[j]].translation;
    const glm::dvec3 axis = data.links[chain[j]].rotation * arc.joint.axis;
    double& q = pose[arc.poseIndex];
    if (jointTypeInfo(arc.joint.type).angular) {
      AxisAlignment alignment;
      for (int m = j + 1; m <= k; ++m) {
        const glm::dvec3 current = chainPoint(chain, m, data, goal.effector);
        alignment.add(axis, current - origin, points[m] - origin, 1.0);
        alignment.addAxial(glm::dot(points[m] - current, axis), 1.0);
      }
      q = clampToBounds(bounds, arc.poseIndex, q + alignment.angle(arc.joint.pitch));
    } else {
      double slide = 0.0;
      for (int m = j + 1; m <= k; ++m) slide += glm::dot(points[m] - chainPoint(chain, m, data, goal.effector), axis);
      q = clampToBounds(bounds, arc.poseIndex, q + slide / (k - j));
    }
    forwardKinematics(model, pose, data);
  }
}

}  // namespace

void fabrikIteration(const Model& model, const std::vector<Goal>& goals, const JointBounds& bounds,
                     std::vector<double>& pose, KinematicsData& data) {
  for (const Goal& goal : goals) {
    if (goal.enabled && goal.position) solveGoal(model, goal, bounds, pose, data);
  }
}

extern const SolverMethodInfo kFabrikMethod{
    "fabrik",
    "FABRIK",
    "Forward and backward reaching passes over the joint positions, then the joint values fitted to them; "
    "position goals.",
    {},
    {false, false, true, true, false, false},
    {"limits"},
    {},
    [](const SolverContext&) -> std::unique_ptr<MethodStep> { return std::make_unique<SweepStep<fabrikIteration>>(); }};

}  // namespace ikplay
