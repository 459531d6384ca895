// Pseudoinverse steps by LU and by SVD, and the null-space projection.
#include "ikplay/solvers/pseudoinverse.hpp"

namespace ikplay {
namespace {

Eigen::JacobiSVD<Eigen::MatrixXd> decompose(const Eigen::MatrixXd& jacobian, double cutoff) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(cutoff);
  return svd;
}

}  // namespace

bool pseudoinverseStepLu(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double cutoff,
                         Eigen::VectorXd& step) {
  const Eigen::Index rows = jacobian.rows();
  const Eigen::Index cols = jacobian.cols();
  Eigen::FullPivLU<Eigen::MatrixXd> lu;
  if (rows == cols) {
    lu.setThreshold(cutoff);
    lu.compute(jacobian);
    if (!lu.isInvertible()) return false;
    step = lu.solve(error);
  } else if (rows < cols) {
    lu.setThreshold(cutoff * cutoff);
    lu.compute(jacobian * jacobian.transpose());
    if (!lu.isInvertible()) return false;
    step = jacobian.transpose() * lu.solve(error);
  } else {
    lu.setThreshold(cutoff * cutoff);
    lu.compute(jacobian.transpose() * jacobian);
    if (!lu.isInvertible()) return false;
    step = lu.solve(jacobian.transpose() * error);
  }
  return step.allFinite();
}

void pseudoinverseStepSvd(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error, double cutoff,
                          Eigen::VectorXd& step) {
  if (jacobian.size() == 0) {
    step = Eigen::VectorXd::Zero(jacobian.cols());
    return;
  }
  step = decompose(jacobian, cutoff).solve(error);
}

Eigen::VectorXd nullspaceProjection(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& z, double cutoff) {
  if (jacobian.size() == 0) return z;  // no goal rows: every direction is free
  return z - decompose(jacobian, cutoff).solve(jacobian * z);
}

}  // namespace ikplay
