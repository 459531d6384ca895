// Jacobian transpose step with Buss's step length.
#pragma once

#include <Eigen/Dense>

namespace ikplay {

// dq = alpha J^T e, alpha = <e, J J^T e> / |J J^T e|^2 (the best step along J^T e for the linearised error).
// Returns false when J J^T e vanishes: no step is possible.
bool jacobianTransposeStep(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, Eigen::VectorXd& step);

}  // namespace ikplay
