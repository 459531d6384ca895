// Cyclic coordinate descent: one joint at a time, leaf to root, each set to its best value for the goals it moves.
#pragma once

#include "ikplay/transform.hpp"

namespace ikplay {

// The objective of turning vectors `from` toward `to` about a unit axis by phi is c cos(phi) + s sin(phi) + const,
// so the best angle of several weighted pairs together is atan2(s, c). A screw (helical joint, `pitch` per radian)
// also advances the points by pitch * phi along the axis, which adds W (a - pitch phi)^2 / 2 for the along-axis gaps a
// (`addAxial`); that minimum is found by Newton's method from the pure rotation's angle.
struct AxisAlignment {
  double cosine = 0.0;
  double sine = 0.0;
  double axialWeight = 0.0;  // W
  double axialGap = 0.0;     // sum of weight * a
  void add(const glm::dvec3& axis, const glm::dvec3& from, const glm::dvec3& to, double weight);
  void addAxial(double gap, double weight);
  double angle(double pitch = 0.0) const;
};

// The method (kCyclicCoordinateDescentMethod) sweeps every joint that moves an enabled goal, leaf to root, once per
// iteration. A joint that turns (revolute, helical) turns to best align the effectors' positions (relative to the
// joint) and frame axes with their goals; one that slides (prismatic) slides by the weighted mean along-axis position
// error; each change at most maxJointStep, and clamped to the limits. Each change is carried to the effector frames it
// moves (jointDisplacement), so a sweep costs O(links + joints x goals below them), not a forward kinematics per joint.

}  // namespace ikplay
