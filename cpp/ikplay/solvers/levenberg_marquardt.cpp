// Levenberg-Marquardt with Nielsen's damping rule (K. Madsen, H. B. Nielsen, O. Tingleff, "Methods for non-linear
// least squares problems", 2004, algorithm 3.16), each trial projected onto the joint limits.
#include "ikplay/solvers/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>

#include "ikplay/jacobian.hpp"

namespace ikplay {

void LevenbergMarquardt::resize(int rows, int dof) {
  normal_.resize(dof, dof);
  gradient_.resize(dof);
  step_.resize(dof);
  image_.resize(rows);
  ldlt_ = Eigen::LDLT<Eigen::MatrixXd>(dof);
  trial_.pose.resize(dof);
  trial_.jacobian.resize(rows, dof);
  trial_.error.resize(rows);
  mu_ = -1.0;
}

LevenbergMarquardt::Outcome LevenbergMarquardt::iterate(const Model& model, const std::vector<Goal>& goals,
                                                        const JointBounds& bounds, double initialDamping,
                                                        LmPoint& point) {
  const int dof = model.dof();
  if (dof == 0 || point.error.size() == 0) return Outcome::Stalled;
  normal_.noalias() = point.jacobian.transpose() * point.jacobian;
  gradient_.noalias() = point.jacobian.transpose() * point.error;
  if (mu_ < 0.0) {
    mu_ = initialDamping * std::max(normal_.diagonal().maxCoeff(), 1e-12);
    nu_ = 2.0;
  }
  normal_.diagonal().array() += mu_;
  ldlt_.compute(normal_);
  step_ = ldlt_.solve(gradient_);
  for (int i = 0; i < dof; ++i) trial_.pose[i] = clampToBounds(bounds, i, point.pose[i] + step_[i]);
  // The projected step, the one actually tried.
  double stepNorm2 = 0.0;
  double poseNorm2 = 0.0;
  for (int i = 0; i < dof; ++i) {
    step_[i] = trial_.pose[i] - point.pose[i];
    stepNorm2 += step_[i] * step_[i];
    poseNorm2 += point.pose[i] * point.pose[i];
  }
  if (!(stepNorm2 > 1e-28 * (poseNorm2 + 1e-12)) || !(mu_ < 1e20)) return Outcome::Stalled;

  forwardKinematics(model, trial_.pose, trial_.data);
  stackedError(trial_.data, goals, trial_.error);
  const double actual = 0.5 * (point.error.squaredNorm() - trial_.error.squaredNorm());
  // Reduction the linear model J h predicts for the projected step: g.h - 1/2 |J h|^2.
  image_.noalias() = point.jacobian * step_;
  const double predicted = gradient_.dot(step_) - 0.5 * image_.squaredNorm();
  if (actual > 0.0) {
    // A projection can make the prediction useless; the damping then stays as it is (rho = 1/2).
    const double rho = predicted > 0.0 ? actual / predicted : 0.5;
    mu_ *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
    nu_ = 2.0;
    stackedJacobian(model, trial_.data, goals, trial_.jacobian);
    std::swap(point, trial_);
    return Outcome::Accepted;
  }
  mu_ *= nu_;
  nu_ *= 2.0;
  return Outcome::Rejected;
}

}  // namespace ikplay
