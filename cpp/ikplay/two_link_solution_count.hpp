// The lecture's case analysis for the planar two-link arm and a target point: how many poses reach it (none outside
// the annulus |L1 - L2| <= r <= L1 + L2 or off the arm's plane, one on either edge, two inside, infinitely many at the
// shoulder when L1 = L2), with the closed-form poses of solveTwoLinkArm.
#pragma once

#include "ikplay/solvers/analytic_two_link.hpp"

namespace ikplay {

// The relative slack of the case boundaries, times L1 + L2: the one solveTwoLinkArm uses for reachability, so that a
// target counts as reachable here exactly when the solver reaches it.
constexpr double kTwoLinkSlack = 1e-12;

enum class TwoLinkCase {
  OffPlane,       // 0 solutions: the arm reaches only points in its plane
  Outside,        // 0: r > L1 + L2
  InHole,         // 0: r < |L1 - L2|
  OuterBoundary,  // 1: r = L1 + L2, the arm stretched (elbow angle 0)
  InnerBoundary,  // 1: r = |L1 - L2| > 0, the arm folded back (elbow angle pi)
  Inside,         // 2: elbow one way and the other, mirror images about the line to the target
  AtShoulder,     // infinitely many: L1 = L2 and the target on the first axis, the first angle is free
};

// "off-plane", "outside", "in-hole", "outer-boundary", "inner-boundary", "inside", "at-shoulder".
const char* twoLinkCaseName(TwoLinkCase where);

struct TwoLinkSolutionCount {
  TwoLinkCase where = TwoLinkCase::Outside;
  int count = 0;             // 0, 1 or 2; -1 for infinitely many
  double radius = 0.0;       // r: the target's distance from the first axis, within the plane
  double height = 0.0;       // the target's signed distance from the plane, along the first axis
  double inner = 0.0;        // |L1 - L2|
  double outer = 0.0;        // L1 + L2
  TwoLinkSolution solution;  // both elbow poses (equal on an edge) and the point they reach
};

TwoLinkSolutionCount countTwoLinkSolutions(const TwoLinkArm& arm, const glm::dvec3& target);

}  // namespace ikplay
