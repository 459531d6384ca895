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
  // The joint's best value within [lower, upper] from its value q: for a hinge (pitch 0) the exact
  // maximum of the objective over the interval rather than the unconstrained optimum clamped. The objective is
  // A cos(phi - phi*), so past the interval it is best at whichever end is nearer phi* around the circle, which need
  // not be the end a clamp picks (limits of +-2 rad leave a 2.3 rad gap: an optimum 2 rad past +2 is 0.3 from -2), and
  // the clamp's end can raise the error. (On the 4-effector tree it changed no figure: its stalls are not made of
  // this.) A screw's objective is not periodic: its optimum, clamped.
  // With `optimum`, whether the value is q turned by the unconstrained optimum (or a whole turn from it): the cosine
  // and sine of that turn are then optimumTurn's, without trigonometry.
  double bestWithin(double q, double lower, double upper, double pitch = 0.0, bool* optimum = nullptr) const;
  // The cosine and sine of the unconstrained optimum atan2(s, c): c / A and s / A.
  void optimumTurn(double& cosineOut, double& sineOut) const;
};

// In ccd, a joint that several goals' effectors hang from (a spine below a tree's branches) turns past its best angle
// by this factor: successive over-relaxation (Young 1950; for nonlinear equations, Ortega and Rheinboldt 1970,
// section 7.4). Leaf to root, each branch's joints take up their own effector's error first, so a shared joint sees
// only what the branches left and moves by a fraction of what it must, the branches then undo part of that on the next
// sweep: the zigzag of Gauss-Seidel (which coordinate descent is) on coupled unknowns. The objective of one hinge, A
// cos(phi - phi*), is symmetric about its best angle phi*, so any factor in (0, 2) still lowers the error, and the
// limits still clamp. Measured on the 4-effector tree (300 targets, 5 ms each, native, load 2-3): 87 -> 93 % (1.8: 94);
// the same factor on every joint cost the 40-joint snake 3 % of its targets. A joint with one effector below, so
// every joint of a chain, is unchanged. (FABRIK does not use it: see fabrik.hpp.)
constexpr double kSharedOverRelaxation = 1.6;
// `best` (the joint's best value from `before`, within [lower, upper]) over-relaxed by kSharedOverRelaxation, clamped
// into [lower, upper].
double overRelaxed(double before, double best, double lower, double upper);

// The method (kCyclicCoordinateDescentMethod) sweeps every joint that moves an enabled goal, leaf to root, once per
// iteration. A joint that turns (revolute, helical) turns to best align the effectors' positions (relative to the
// joint) and frame axes with their goals; one that slides (prismatic) slides by the weighted mean along-axis position
// error; each change at most maxJointStep, and clamped to the limits. Each change is carried to the effector frames it
// moves (jointDisplacement), so a sweep costs O(links + joints x goals below them), not a forward kinematics per joint.

}  // namespace ikplay
