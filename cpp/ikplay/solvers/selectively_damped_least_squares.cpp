// Selectively damped least squares step (Buss and Kim 2005, "Selectively damped least squares for inverse
// kinematics", journal of graphics tools 10(3)).
#include "ikplay/solvers/selectively_damped_least_squares.hpp"

#include <algorithm>
#include <cmath>

#include "ikplay/solvers/velocity_step.hpp"
#include "ikplay/svd.hpp"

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

namespace {

// No single matrix describes the step: each singular direction is clamped by an amount that depends on the error.
class SelectivelyDampedStep final : public VelocityStep {
  bool overTaskRows() const override { return false; }
  bool velocity(const SolverContext& c, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error,
                Eigen::VectorXd& velocity) override {
    selectivelyDampedStep(jacobian, error, c.options.svdCutoff, velocity);
    return true;
  }
};

}  // namespace

extern const SolverMethodInfo kSelectivelyDampedMethod{
    "sdls",
    "Selectively damped LS",
    "Each singular direction damped by how far it would move the effectors per unit of joint motion (Buss and Kim).",
    {R"(\dot\theta = \textstyle\sum_i \operatorname{clamp}_{\gamma_i}\!\big(\sigma_i^{-1} v_i u_i^{\mathsf T} e\big))"},
    {true, true, true, true, true, true},
    {"stepSize", "maxJointStep", "nullspaceGains", "restPose", "settleTolerance", "limits", "svdCutoff"},
    {},
    [](const SolverContext&) -> std::unique_ptr<MethodStep> { return std::make_unique<SelectivelyDampedStep>(); }};

}  // namespace ikplay
