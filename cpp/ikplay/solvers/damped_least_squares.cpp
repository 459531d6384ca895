// Damped least squares step, fixed or singularity-adaptive damping.
#include "ikplay/solvers/damped_least_squares.hpp"

#include <cmath>

#include "ikplay/jacobian.hpp"
#include "ikplay/jacobian_inverse.hpp"
#include "ikplay/solvers/velocity_step.hpp"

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
  // The smaller of the two systems, chosen by size: J^T (J J^T + lambda^2 I)^-1 e (rows x rows) when the chain has
  // more joints than goal rows, (J^T J + lambda^2 I)^-1 J^T e (joints x joints) otherwise; the same step, and for a
  // tall J without damping the second is the least-squares step where J J^T has no inverse.
  if (jacobian.rows() <= jacobian.cols()) {
    Eigen::MatrixXd normal = jacobian * jacobian.transpose();
    normal.diagonal().array() += lambda * lambda;
    // With lambda = 0 far from singularities the matrix is positive definite, so LDLT stays valid.
    step = jacobian.transpose() * normal.ldlt().solve(error);
  } else {
    Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    normal.diagonal().array() += lambda * lambda;
    step = normal.ldlt().solve(jacobian.transpose() * error);
  }
  if (!step.allFinite()) step.setZero();
  return lambda;
}

namespace {

class DampedStep final : public VelocityStep {
  bool velocity(const SolverContext& c, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error,
                Eigen::VectorXd& velocity) override {
    lambda_ = dampedLeastSquaresStep(jacobian, error, c.options.damping, c.options.adaptiveDamping,
                                     c.options.adaptiveThreshold, velocity);
    return true;
  }
  double damping() const override { return lambda_; }
  AppliedInverse inverse(const SolverContext& c, const Eigen::MatrixXd& jacobian) const override {
    Eigen::VectorXd unused;
    const double lambda = dampedLeastSquaresStep(jacobian, Eigen::VectorXd::Zero(jacobian.rows()), c.options.damping,
                                                 c.options.adaptiveDamping, c.options.adaptiveThreshold, unused);
    return {"J\u1d40(JJ\u1d40 + \u03bb\u00b2I)\u207b\u00b9, \u03bb = " + std::to_string(lambda),
            dampedPseudoInverse(jacobian, lambda)};
  }
  double lambda_ = 0.0;
};

}  // namespace

extern const SolverMethodInfo kDampedLeastSquaresMethod{
    "dls",
    "Damped least squares",
    "J\u1d40(JJ\u1d40 + \u03bb\u00b2I)\u207b\u00b9e: the pseudoinverse with a damping that keeps steps bounded "
    "near singularities (fixed, or adaptive to the smallest singular value).",
    {R"(\dot\theta = J^{\mathsf T}(J J^{\mathsf T} + \lambda^2 I)^{-1} e)"},
    {true, true, true, true, true, true},
    {"damping", "adaptiveDamping", "adaptiveThreshold", "stepSize", "maxJointStep", "maxTargetDistance",
     "nullspaceGains", "restPose", "settleTolerance", "limits", "svdCutoff"},
    {},
    [](const SolverContext&) -> std::unique_ptr<MethodStep> { return std::make_unique<DampedStep>(); }};

}  // namespace ikplay
