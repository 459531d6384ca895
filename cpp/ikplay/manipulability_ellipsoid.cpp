// The ellipsoid from the SVD of J_v: U's columns are its axes, the singular values its radii.
#include "ikplay/manipulability_ellipsoid.hpp"

#include <stdexcept>

#include "ikplay/svd.hpp"

namespace ikplay {

ManipulabilityEllipsoid manipulabilityEllipsoid(const Eigen::MatrixXd& linearJacobian) {
  if (linearJacobian.rows() != 3) throw std::invalid_argument("manipulabilityEllipsoid: J_v must have 3 rows");
  ManipulabilityEllipsoid ellipsoid;
  if (linearJacobian.cols() == 0) return ellipsoid;
  // The full U even when J_v has fewer than 3 columns: the missing axes are the directions it cannot move in.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(linearJacobian, Eigen::ComputeFullU);
  const Eigen::VectorXd& sigma = svd.singularValues();
  Eigen::Matrix3d u = svd.matrixU();
  // The ellipsoid is symmetric, so an axis may be flipped: flip the last to make the basis a rotation for drawing.
  if (u.determinant() < 0.0) u.col(2) = -u.col(2);
  for (int k = 0; k < 3; ++k) {
    ellipsoid.radii[k] = k < sigma.size() ? sigma[k] : 0.0;
    for (int r = 0; r < 3; ++r) ellipsoid.axes[k][r] = u(r, k);
  }
  return ellipsoid;
}

}  // namespace ikplay
