// Selectively damped least squares (Buss and Kim 2005): each singular direction's step is damped by how far it would
// move the effectors per unit of joint motion.
#pragma once

#include <Eigen/Dense>

namespace ikplay {

// The rows come in blocks of 3 (one position or orientation part of a goal), the "effectors" of Buss and Kim.
// Singular values below cutoff * sigma_max are skipped. gamma_max = pi / 4 bounds every joint's step.
void selectivelyDampedStep(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double cutoff,
                           Eigen::VectorXd& step);

}  // namespace ikplay
