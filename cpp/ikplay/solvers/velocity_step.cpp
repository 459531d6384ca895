// Euler integration of a joint velocity with the null-space bias, the joint-step clamp and the limits.
#include "ikplay/solvers/velocity_step.hpp"

#include "ikplay/solvers/pseudoinverse.hpp"

namespace ikplay {

StepOutcome VelocityStep::iterate(SolverContext& c) {
  step_.resize(c.model.dof());
  // No enabled goal rows (only a null-space bias can move the pose): the primary step is zero.
  if (c.point.error.size() == 0) {
    step_.setZero();
  } else if (!velocity(c, c.point.jacobian, c.clampedError(), step_)) {
    return StepOutcome::Singular;
  }
  if (c.hasBias()) step_ += c.restBias();
  step_ *= c.options.stepSize;
  if (c.options.maxJointStep > 0.0 && step_.size() > 0) {
    const double largest = step_.cwiseAbs().maxCoeff();
    if (largest > c.options.maxJointStep) step_ *= c.options.maxJointStep / largest;
  }
  if (c.options.limits == LimitsMode::Nullspace) {
    // Push joints that would leave their limits back, in directions that leave the goals alone.
    Eigen::VectorXd overshoot(c.model.dof());
    for (int i = 0; i < c.model.dof(); ++i) {
      const double next = c.point.pose[i] + step_[i];
      overshoot[i] = clampToBounds(c.bounds, i, next) - next;
    }
    if (overshoot.any()) step_ += nullspaceProjection(c.point.jacobian, overshoot, c.options.svdCutoff);
  }
  if (!step_.allFinite() || step_.squaredNorm() == 0.0) return StepOutcome::Singular;
  c.moveBy(step_);
  return StepOutcome::Moved;
}

}  // namespace ikplay
