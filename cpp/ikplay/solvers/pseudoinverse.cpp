// Pseudoinverse steps by LU and by SVD, and the null-space projection.
#include "ikplay/solvers/pseudoinverse.hpp"

#include "ikplay/jacobian_inverse.hpp"
#include "ikplay/solvers/velocity_step.hpp"
#include "ikplay/svd.hpp"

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
  // No joints or no goal rows: nothing to solve (Eigen's LU must not see an empty matrix), as in the SVD route.
  if (jacobian.size() == 0) {
    step = Eigen::VectorXd::Zero(cols);
    return true;
  }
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

namespace {

class LuStep final : public VelocityStep {
  bool velocity(const SolverContext& c, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error,
                Eigen::VectorXd& velocity) override {
    return pseudoinverseStepLu(jacobian, error, c.options.svdCutoff, velocity);
  }
  AppliedInverse inverse(const SolverContext& c, const Eigen::MatrixXd& jacobian) const override {
    return {jacobian.rows() == jacobian.cols() ? "J\u207b\u00b9" : "J\u207a",
            dampedPseudoInverse(jacobian, 0.0, c.options.svdCutoff)};
  }
};

class SvdStep final : public VelocityStep {
  bool velocity(const SolverContext& c, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error,
                Eigen::VectorXd& velocity) override {
    pseudoinverseStepSvd(jacobian, error, c.options.svdCutoff, velocity);
    return true;
  }
  AppliedInverse inverse(const SolverContext& c, const Eigen::MatrixXd& jacobian) const override {
    return {"J\u207a (SVD)", dampedPseudoInverse(jacobian, 0.0, c.options.svdCutoff)};
  }
};

const std::vector<const char*> kVelocityParameters = {"stepSize",       "maxJointStep", "maxTargetDistance",
                                                      "nullspaceGains", "restPose",     "settleTolerance",
                                                      "limits",         "svdCutoff"};

}  // namespace

extern const SolverMethodInfo kPseudoinverseLuMethod{
    "pinv",
    "Pseudoinverse J\u207a (LU)",
    "The lecture's route: J\u207b\u00b9 for a square J, else J\u207a = J\u1d40(JJ\u1d40)\u207b\u00b9 by solving "
    "(JJ\u1d40)\u03b2 = e with LU; a singular J stops it.",
    {R"(\dot\theta = J^{+} e)", R"(J^{+} = J^{\mathsf T}(J J^{\mathsf T})^{-1})"},
    {true, true, true, true, true, true},
    kVelocityParameters,
    {},
    [](const SolverContext&) -> std::unique_ptr<MethodStep> { return std::make_unique<LuStep>(); }};

extern const SolverMethodInfo kPseudoinverseSvdMethod{
    "pinv-svd",
    "Pseudoinverse J\u207a (SVD)",
    "J\u207a from the singular value decomposition, singular values below the cutoff dropped: always defined.",
    {R"(\dot\theta = J^{+} e)", R"(J^{+} = V\Sigma^{+}U^{\mathsf T})"},
    {true, true, true, true, true, true},
    kVelocityParameters,
    {},
    [](const SolverContext&) -> std::unique_ptr<MethodStep> { return std::make_unique<SvdStep>(); }};

}  // namespace ikplay
