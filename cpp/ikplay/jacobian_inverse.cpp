// Damped and plain pseudoinverses through the SVD.
#include "ikplay/jacobian_inverse.hpp"

#include "ikplay/svd.hpp"

namespace ikplay {

Eigen::MatrixXd dampedPseudoInverse(const Eigen::MatrixXd& jacobian, double lambda, double cutoff) {
  if (jacobian.size() == 0) return Eigen::MatrixXd::Zero(jacobian.cols(), jacobian.rows());
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double floor = cutoff * s(0);
  Eigen::VectorXd inverted(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (lambda > 0.0) {
      inverted(i) = s(i) / (s(i) * s(i) + lambda * lambda);
    } else {
      inverted(i) = s(i) > floor && s(i) > 0.0 ? 1.0 / s(i) : 0.0;
    }
  }
  return svd.matrixV() * inverted.asDiagonal() * svd.matrixU().transpose();
}

}  // namespace ikplay
