// The shared sweep step and the joint displacement its methods carry frames along with.
#include "ikplay/solvers/sweep_step.hpp"

#include "ikplay/jacobian.hpp"
#include "ikplay/joints/joint_type.hpp"

namespace ikplay {

StepOutcome SweepStep::iterate(SolverContext& c) {
  sweep(c);
  forwardKinematics(c.model, c.point.pose, c.point.data);
  stackedError(c.point.data, c.goals, c.point.error);
  c.updateErrors();
  return StepOutcome::Moved;
}

// F(q) = F_pre M(q) with F_pre the frame before the joint's motion, so F(after) F(before)^-1 =
// F(before) M(before)^-1 M(after) F(before)^-1.
Transform jointDisplacement(const Link& link, const Transform& frame, double before, double after) {
  const Transform relative = inverse(jointMotion(link.joint, &before)) * jointMotion(link.joint, &after);
  return frame * relative * inverse(frame);
}

}  // namespace ikplay
