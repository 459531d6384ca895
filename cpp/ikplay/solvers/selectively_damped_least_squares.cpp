// Selectively damped least squares step (Buss and Kim 2005, "Selectively damped least squares for inverse
// kinematics", journal of graphics tools 10(3)).
#include "ikplay/solvers/selectively_damped_least_squares.hpp"

#include <algorithm>
#include <cmath>

namespace ikplay {
namespace {

constexpr double kGammaMax = 0.78539816339744831;  // pi / 4

// Scales w down so that no component exceeds `bound` in magnitude.
void clampMaxAbs(Eigen::VectorXd& w, double bound) {
  const double largest = w.size() == 0 ? 0.0 : w.cwiseAbs().maxCoeff();
  if (largest > bound) w *= bound / largest;
}

}  // namespace

void selectivelyDampedStep(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double cutoff,
                           Eigen::VectorXd& step) {
  const Eigen::Index blocks = jacobian.rows() / 3;
  const Eigen::Index dof = jacobian.cols();
  step = Eigen::VectorXd::Zero(dof);
  if (jacobian.size() == 0) return;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const Eigen::MatrixXd& u = svd.matrixU();
  const Eigen::MatrixXd& v = svd.matrixV();
  // rho_j: how far joint j moves all effectors together, per unit of its motion.
  Eigen::VectorXd rho = Eigen::VectorXd::Zero(dof);
  for (Eigen::Index j = 0; j < dof; ++j) {
    for (Eigen::Index l = 0; l < blocks; ++l) rho[j] += jacobian.block(3 * l, j, 3, 1).norm();
  }
  Eigen::VectorXd phi(dof);
  for (Eigen::Index i = 0; i < sigma.size(); ++i) {
    if (sigma[i] <= cutoff * sigma[0]) break;
    const double alpha = u.col(i).dot(error);
    double n = 0.0;  // how far this direction moves the effectors
    for (Eigen::Index l = 0; l < blocks; ++l) n += u.block(3 * l, i, 3, 1).norm();
    const double m = v.col(i).cwiseAbs().dot(rho) / sigma[i];  // and per unit of joint motion
    const double gamma = std::min(1.0, n / m) * kGammaMax;
    phi = v.col(i) * (alpha / sigma[i]);
    clampMaxAbs(phi, gamma);
    step += phi;
  }
  clampMaxAbs(step, kGammaMax);
}

}  // namespace ikplay
