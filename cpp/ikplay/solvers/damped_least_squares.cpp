// Damped least squares step, fixed or singularity-adaptive damping.
#include "ikplay/solvers/damped_least_squares.hpp"

#include <cmath>

#include "ikplay/jacobian.hpp"

namespace ikplay {

double dampedLeastSquaresStep(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double damping,
                              bool adaptive, double threshold, Eigen::VectorXd& step) {
  double lambda = damping;
  if (adaptive) {
    const Eigen::VectorXd sigma = singularValues(jacobian);
    // A wide J has rows - cols zero singular values that the thin SVD does not list.
    const double smallest = jacobian.rows() > jacobian.cols() || sigma.size() == 0 ? 0.0 : sigma[sigma.size() - 1];
    const double ratio = smallest / threshold;
    lambda = ratio < 1.0 ? damping * std::sqrt(1.0 - ratio * ratio) : 0.0;
  }
  Eigen::MatrixXd normal = jacobian * jacobian.transpose();
  normal.diagonal().array() += lambda * lambda;
  // With lambda = 0 far from singularities the matrix is positive definite, so LDLT stays valid.
  step = jacobian.transpose() * normal.ldlt().solve(error);
  if (!step.allFinite()) step.setZero();
  return lambda;
}

}  // namespace ikplay
