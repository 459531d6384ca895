// The step of a method whose iteration is one sweep over the joints that moves the pose in place (ccd, fabrik). A
// sweep is O(n): it carries the frames it needs along as it changes joints (jointDisplacement), rather than redoing
// forward kinematics per joint; one forward kinematics after the sweep makes every frame current again.
#pragma once

#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {

class SweepStep : public MethodStep {
 public:
  // The sweep, then the kinematics, the error and the per-goal errors at the new pose.
  StepOutcome iterate(SolverContext& c) final;

 protected:
  // Moves c.point.pose by one sweep. On entry c.point.data holds the kinematics of the pose; on return it may be
  // stale (iterate() refreshes it).
  virtual void sweep(SolverContext& c) = 0;
};

// The rigid motion of the world that moving the joint of `link` from value `before` to `after` applies to every
// frame the link carries: D = F(after) F(before)^-1, where `frame` = F(before) is the link's world frame after its
// joint's motion. Descendants' frames become D * frame, in O(1) each, exactly as forward kinematics would place them.
Transform jointDisplacement(const Link& link, const Transform& frame, double before, double after);

}  // namespace ikplay
