// Jacobian transpose step with Buss's step length.
#include "ikplay/solvers/jacobian_transpose.hpp"

namespace ikplay {

bool jacobianTransposeStep(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, Eigen::VectorXd& step) {
  step = jacobian.transpose() * error;
  const Eigen::VectorXd image = jacobian * step;
  const double norm2 = image.squaredNorm();
  if (!(norm2 > 1e-300)) {
    step.setZero();
    return false;
  }
  step *= error.dot(image) / norm2;
  return true;
}

}  // namespace ikplay
