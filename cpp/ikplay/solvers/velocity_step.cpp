// Euler integration of a joint velocity with the null-space bias, the joint-step clamp and the limits.
#include "ikplay/solvers/velocity_step.hpp"

#include "ikplay/solvers/pseudoinverse.hpp"

namespace ikplay {

StepOutcome VelocityStep::iterate(SolverContext& c) {
  const int dof = c.model.dof();
  step_.resize(dof);
  // No enabled goal rows (only a null-space bias can move the pose): the primary step is zero.
  if (c.point.error.size() == 0) {
    step_.setZero();
  } else if (!solveWithinLimits(c)) {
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
    Eigen::VectorXd overshoot(dof);
    for (int i = 0; i < dof; ++i) {
      const double next = c.point.pose[i] + step_[i];
      overshoot[i] = clampToBounds(c.bounds, i, next) - next;
    }
    if (overshoot.any()) step_ += nullspaceProjection(c.point.jacobian, overshoot, c.options.svdCutoff);
  }
  if (!step_.allFinite() || step_.squaredNorm() == 0.0) return StepOutcome::Singular;
  c.moveBy(step_);
  return StepOutcome::Moved;
}

// With limits clamped, a joint whose step would leave its limits is held at the limit and the velocity solved again
// for the others, with the held joints' share of the motion taken off the error (an active set, as lm does).
// Clamping the step alone would leave the others moving as if the held joint still moved: the arm pinned at a limit
// chattered around a pose that was no closer.
bool VelocityStep::solveWithinLimits(SolverContext& c) {
  const int dof = c.model.dof();
  // A planar chain solves over its plane's rows (task_space.hpp): the rows it can never move are zero, and would make
  // the lecture's LU route J^T (J J^T)^-1 singular at every pose; the other routes give the same step either way.
  const bool planar = c.task.planar && overTaskRows();
  if (planar) jacobian_.noalias() = c.task.projection * c.point.jacobian;
  const Eigen::MatrixXd& jacobian = planar ? jacobian_ : c.point.jacobian;
  const Eigen::VectorXd error = planar ? Eigen::VectorXd(c.task.projection * c.clampedError()) : c.clampedError();
  if (!velocity(c, jacobian, error, step_)) return false;
  if (c.options.limits != LimitsMode::Clamp || c.hasBias()) return true;
  held_.assign(dof, false);
  for (int round = 0; round < dof; ++round) {
    bool holding = false;
    for (int i = 0; i < dof; ++i) {
      if (held_[i]) continue;
      const double wanted = c.point.pose[i] + c.options.stepSize * step_[i];
      if (wanted != clampToBounds(c.bounds, i, wanted)) {
        held_[i] = true;
        holding = true;
      }
    }
    if (!holding) return true;
    masked_ = jacobian;
    remaining_ = error;
    heldStep_.setZero(dof);
    for (int i = 0; i < dof; ++i) {
      if (!held_[i]) continue;
      heldStep_[i] = (clampToBounds(c.bounds, i, c.point.pose[i] + c.options.stepSize * step_[i]) - c.point.pose[i]) /
                     c.options.stepSize;
      remaining_.noalias() -= masked_.col(i) * heldStep_[i];
      masked_.col(i).setZero();
    }
    // Without the held joints the rest may not solve (the LU route on a square J): then the step is only clamped.
    free_ = step_;
    if (!velocity(c, masked_, remaining_, step_)) {
      step_ = free_;
      return true;
    }
    for (int i = 0; i < dof; ++i) {
      if (held_[i]) step_[i] = heldStep_[i];
    }
  }
  return true;
}

}  // namespace ikplay
