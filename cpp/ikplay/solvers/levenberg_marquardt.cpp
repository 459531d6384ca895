// Levenberg-Marquardt with Nielsen's damping rule (K. Madsen, H. B. Nielsen, O. Tingleff, "Methods for non-linear
// least squares problems", 2004, algorithm 3.16), each trial projected onto the joint limits.
#include "ikplay/solvers/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>

#include "ikplay/jacobian.hpp"

namespace ikplay {
namespace {

// Solves a x = b for a symmetric positive definite `a` by Cholesky, overwriting the lower triangle of `a` with the
// factor and `b` with x; false when `a` is not numerically positive definite. Plain loops: at the 6 or 7 joints of an
// arm, Eigen's dynamic-size LDLT spent more time in its pivoting and block bookkeeping than in arithmetic.
bool choleskySolve(Eigen::MatrixXd& a, Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.rows());
  for (int j = 0; j < n; ++j) {
    double pivot = a(j, j);
    for (int k = 0; k < j; ++k) pivot -= a(j, k) * a(j, k);
    if (!(pivot > 0.0)) return false;
    pivot = std::sqrt(pivot);
    a(j, j) = pivot;
    for (int i = j + 1; i < n; ++i) {
      double sum = a(i, j);
      for (int k = 0; k < j; ++k) sum -= a(i, k) * a(j, k);
      a(i, j) = sum / pivot;
    }
  }
  for (int i = 0; i < n; ++i) {
    double sum = b[i];
    for (int k = 0; k < i; ++k) sum -= a(i, k) * b[k];
    b[i] = sum / a(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = b[i];
    for (int k = i + 1; k < n; ++k) sum -= a(k, i) * b[k];
    b[i] = sum / a(i, i);
  }
  return true;
}

}  // namespace

void LevenbergMarquardt::resize(int rows, int dof) {
  normal_.resize(dof, dof);
  system_.resize(dof, dof);
  gradient_.resize(dof);
  rhs_.resize(dof);
  step_.resize(dof);
  image_.resize(rows);
  held_.resize(dof);
  trial_.pose.resize(dof);
  trial_.jacobian.resize(rows, dof);
  trial_.error.resize(rows);
  reset();
}

LevenbergMarquardt::Outcome LevenbergMarquardt::iterate(const Model& model, const std::vector<Goal>& goals,
                                                        const JointBounds& bounds, double initialDamping,
                                                        LmPoint& point) {
  const int dof = model.dof();
  if (dof == 0 || point.error.size() == 0) return Outcome::Stalled;
  // A rejected trial leaves the point where it was, so its normal equations still hold.
  if (!normalCurrent_) {
    // Column dot products: a dynamic-size product of 7 or more columns went through Eigen's blocked GEMM.
    for (int j = 0; j < dof; ++j) {
      for (int i = j; i < dof; ++i) normal_(i, j) = normal_(j, i) = point.jacobian.col(i).dot(point.jacobian.col(j));
      gradient_[j] = point.jacobian.col(j).dot(point.error);
    }
    normalCurrent_ = true;
  }
  if (mu_ < 0.0) {
    mu_ = initialDamping * std::max(normal_.diagonal().maxCoeff(), 1e-12);
    nu_ = 2.0;
  }
  // (J^T J + mu I) h = J^T e with an active set: a joint whose step would leave its limits is held at the limit and
  // the others are solved again without it. Clamping the step alone would leave them moving as if the held joint
  // still moved, and the search crawled along the limit with ever larger damping.
  std::fill(held_.begin(), held_.end(), false);
  for (bool holding = true; holding;) {
    system_ = normal_;
    system_.diagonal().array() += mu_;
    rhs_ = gradient_;
    for (int i = 0; i < dof; ++i) {
      if (held_[i]) rhs_.noalias() -= system_.col(i) * step_[i];
    }
    for (int i = 0; i < dof; ++i) {
      if (!held_[i]) continue;
      system_.row(i).setZero();
      system_.col(i).setZero();
      system_(i, i) = 1.0;
      rhs_[i] = step_[i];
    }
    if (!choleskySolve(system_, rhs_)) {
      // Only a damping lost in rounding against J^T J does this: raise it as for a failed trial.
      mu_ *= nu_;
      nu_ *= 2.0;
      return mu_ < 1e20 ? Outcome::Rejected : Outcome::Stalled;
    }
    step_ = rhs_;
    holding = false;
    for (int i = 0; i < dof; ++i) {
      if (held_[i]) continue;
      const double wanted = point.pose[i] + step_[i];
      trial_.pose[i] = projectToBounds(bounds, i, wanted);
      if (trial_.pose[i] != wanted && trial_.pose[i] == clampToBounds(bounds, i, wanted)) {
        held_[i] = true;
        holding = true;
        step_[i] = trial_.pose[i] - point.pose[i];
      }
    }
  }
  // step_ keeps a wrapped joint's motion without the whole turns, which is what the linear model predicts for.
  double stepNorm2 = 0.0;
  double poseNorm2 = 0.0;
  for (int i = 0; i < dof; ++i) {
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
    const double t = 2.0 * rho - 1.0;
    mu_ *= std::max(1.0 / 3.0, 1.0 - t * t * t);
    nu_ = 2.0;
    stackedJacobian(model, trial_.data, goals, trial_.jacobian);
    std::swap(point, trial_);
    normalCurrent_ = false;
    return Outcome::Accepted;
  }
  mu_ *= nu_;
  nu_ *= 2.0;
  return Outcome::Rejected;
}

}  // namespace ikplay
