// Cyclic coordinate descent: one joint at a time, leaf to root, each set to its best value for the goals it moves.
#pragma once

#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/solvers/joint_bounds.hpp"

namespace ikplay {

// The objective of turning vectors `from` toward `to` about a unit axis by phi is c cos(phi) + s sin(phi) + const,
// so the best angle of several weighted pairs together is atan2(s, c).
struct AxisAlignment {
  double cosine = 0.0;
  double sine = 0.0;
  void add(const glm::dvec3& axis, const glm::dvec3& from, const glm::dvec3& to, double weight);
  double angle() const;
};

// One sweep over every joint that moves an enabled goal, leaf to root. A revolute joint turns to best align the
// effector's position (relative to the joint) and frame axes with their goals, a prismatic one slides by the mean
// along-axis position error; both clamped to `bounds`. `data` holds the kinematics of `pose` before and after.
void cyclicCoordinateDescentSweep(const Model& model, const std::vector<Goal>& goals, const JointBounds& bounds,
                                  std::vector<double>& pose, KinematicsData& data);

}  // namespace ikplay
