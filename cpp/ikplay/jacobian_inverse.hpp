// The inverses a Jacobian step uses, as whole matrices: for showing J+ or the damped inverse beside J.
#pragma once

#include <Eigen/Dense>

namespace ikplay {

// Damped inverse J^T (J J^T + lambda^2 I)^-1 = V diag(s / (s^2 + lambda^2)) U^T through the SVD; with lambda = 0 the
// Moore-Penrose pseudoinverse J+, singular values below cutoff * sigma_max treated as zero (so it stays finite).
Eigen::MatrixXd dampedPseudoInverse(const Eigen::MatrixXd& jacobian, double lambda, double cutoff = 1e-9);

}  // namespace ikplay
