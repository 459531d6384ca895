// Damped least squares (Wampler; Nakamura and Hanafusa): J^T (J J^T + lambda^2 I)^-1 e.
#pragma once

#include <Eigen/Dense>

namespace ikplay {

// Fixed: lambda = damping. Adaptive: lambda^2 = damping^2 (1 - (sigma_min / threshold)^2) when the smallest
// singular value is below `threshold`, else 0. Returns the lambda used.
double dampedLeastSquaresStep(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double damping,
                              bool adaptive, double threshold, Eigen::VectorXd& step);

}  // namespace ikplay
