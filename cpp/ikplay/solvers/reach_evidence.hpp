// The evidence an `unreachable` status rests on. A solver that stops short of its goals says `unreachable` only
// when one of these holds, and `stalled` otherwise:
//  1. reach bound: a position goal lies farther from the first moving joint of its effector's chain than the sum of
//     the link reaches below it (each revolute link's joint-to-joint distance, plus the largest travel of a prismatic
//     or helical joint; no bound when such a joint has no limits), or inside a planar two-link arm's inner circle
//     |L1 - L2|;
//  2. plane: the chain moves in a plane (chain_analysis.hpp) and a position goal lies off the effector's plane;
//  3. stationary and stretched: at the closest approach the error's gradient J^T e vanishes (|J^T e| <= 1e-3 |J| |e|)
//     and, for every position goal still out of tolerance, the effector and every moving joint of its chain lie in
//     order on the line from the chain's first moving joint toward the target, beyond the effector (the arm points
//     at it, stretched). Where the chain has offsets that keep its joints off that line the rule says nothing, and
//     the stop is `stalled`: the words may under-claim, never over-claim.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ikplay/solvers/solver_context.hpp"

namespace ikplay {

class ReachEvidence {
 public:
  // Measures every effector's chain once; the bounds do not depend on the pose. Keeps a reference to `model`.
  explicit ReachEvidence(const Model& model);
  // The largest finite reach of an effector's chain (the chain's size; 1 when none is finite).
  double largestReach() const;
  // The normal of the plane the chain moves in (chain_analysis.hpp), or nullopt.
  std::optional<glm::dvec3> planeNormal() const { return planar_ ? std::optional<glm::dvec3>(normal_) : std::nullopt; }
  // Rules 1 and 2 for the goals as they are: the reason in words, or empty.
  std::string beyondReach(const std::vector<Goal>& goals, double tolerance) const;
  // Rule 3 at `point` (its kinematics, Jacobian and error current): the reason in words, or empty.
  std::string stationaryPointingAt(const std::vector<Goal>& goals, const SolverPoint& point,
                                   const std::vector<GoalError>& errors, double tolerance) const;

 private:
  struct Chain {
    int baseLink = -1;          // the first moving joint of the effector's chain (-1: nothing moves)
    glm::dvec3 base{0.0};       // its position (fixed: only joints above it could move it, and there are none)
    double reach = 0.0;         // upper bound on |effector - base|
    double innerRadius = -1.0;  // a planar two-link arm's |L1 - L2| (-1: no inner bound known)
  };
  const Model* model_;
  std::vector<Chain> chains_;  // per effector
  bool planar_ = false;
  glm::dvec3 normal_{0.0};
  std::vector<double> heights_;  // per effector: its height along the normal
};

}  // namespace ikplay
