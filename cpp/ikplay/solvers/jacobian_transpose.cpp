// Jacobian transpose step with Buss's step length.
#include "ikplay/solvers/jacobian_transpose.hpp"

#include "ikplay/solvers/velocity_step.hpp"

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

namespace {

class TransposeStep final : public VelocityStep {
  bool velocity(const SolverContext&, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error,
                Eigen::VectorXd& velocity) override {
    alpha_ = 0.0;
    if (!jacobianTransposeStep(jacobian, error, velocity)) return false;
    const Eigen::VectorXd direction = jacobian.transpose() * error;
    alpha_ = direction.squaredNorm() > 0.0 ? velocity.norm() / direction.norm() : 0.0;
    return true;
  }
  AppliedInverse inverse(const SolverContext&, const Eigen::MatrixXd& jacobian) const override {
    return {"\u03b1 J\u1d40 (Buss's \u03b1 of the last step)", alpha_ * jacobian.transpose()};
  }
  double alpha_ = 0.0;
};

}  // namespace

extern const SolverMethodInfo kJacobianTransposeMethod{
    "transpose",
    "Jacobian transpose",
    "The joint velocity J\u1d40e scaled by Buss's \u03b1, the best step along it for the linearised error.",
    {R"(\dot\theta = \alpha J^{\mathsf T} e)",
     R"(\alpha = \dfrac{\langle e,\, J J^{\mathsf T} e\rangle}{\lVert J J^{\mathsf T} e\rVert^2}\quad\text{(Buss)})"},
    {true, true, true, true, true, true},
    {"stepSize", "maxJointStep", "maxTargetDistance", "nullspaceGains", "restPose", "settleTolerance", "limits",
     "svdCutoff"},
    {},
    [](const SolverContext&) -> std::unique_ptr<MethodStep> { return std::make_unique<TransposeStep>(); }};

}  // namespace ikplay
