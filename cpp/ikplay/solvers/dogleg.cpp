// Powell's dog leg (K. Madsen, H. B. Nielsen, O. Tingleff, "Methods for non-linear least squares problems", 2004,
// section 3.3, algorithm 3.21): a trust-region method that moves along the steepest-descent direction while the
// Gauss-Newton step lies outside the region, and along the leg between the two inside it. Trials are projected onto
// the joint limits.
#include <algorithm>
#include <cmath>

#include "ikplay/jacobian.hpp"
#include "ikplay/jacobian_inverse.hpp"
#include "ikplay/solvers/pseudoinverse.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {
namespace {

class DoglegStep final : public MethodStep {
 public:
  explicit DoglegStep(const SolverContext& c) : radius_(c.options.trustRadius) {
    const int dof = c.model.dof();
    gradient_.resize(dof);
    newton_.resize(dof);
    step_.resize(dof);
    trial_.pose.resize(dof);
  }

  StepOutcome iterate(SolverContext& c) override {
    const Eigen::MatrixXd& jacobian = c.point.jacobian;
    const Eigen::VectorXd& error = c.point.error;
    const int dof = c.model.dof();
    if (dof == 0 || error.size() == 0) return StepOutcome::Stalled;
    // The error e = target - current falls by J h to first order: the steepest descent of |e|^2 / 2 is g = J^T e,
    // and alpha g is its minimiser along g (the Cauchy point).
    gradient_.noalias() = jacobian.transpose() * error;
    const double gradientNorm2 = gradient_.squaredNorm();
    const double curvature = (jacobian * gradient_).squaredNorm();
    if (!(gradientNorm2 > 0.0) || !(curvature > 0.0)) return StepOutcome::Stalled;
    const double alpha = gradientNorm2 / curvature;
    pseudoinverseStepSvd(jacobian, error, c.options.svdCutoff, newton_);
    const double newtonNorm = newton_.norm();
    const double cauchyNorm = alpha * std::sqrt(gradientNorm2);
    if (newtonNorm <= radius_) {
      step_ = newton_;
    } else if (cauchyNorm >= radius_) {
      step_ = (radius_ / std::sqrt(gradientNorm2)) * gradient_;
    } else {
      // a + beta (b - a) with |.| = radius, a the Cauchy point and b the Gauss-Newton step (MNT eq. 3.22).
      const Eigen::VectorXd a = alpha * gradient_;
      const Eigen::VectorXd d = newton_ - a;
      const double c2 = a.dot(d);
      const double dd = d.squaredNorm();
      const double rest = radius_ * radius_ - a.squaredNorm();
      const double beta =
          c2 <= 0.0 ? (-c2 + std::sqrt(c2 * c2 + dd * rest)) / dd : rest / (c2 + std::sqrt(c2 * c2 + dd * rest));
      step_ = a + beta * d;
    }
    for (int i = 0; i < dof; ++i) {
      trial_.pose[i] = clampToBounds(c.bounds, i, c.point.pose[i] + step_[i]);
      step_[i] = trial_.pose[i] - c.point.pose[i];
    }
    const double stepNorm = step_.norm();
    double poseNorm = 0.0;
    for (double q : c.point.pose) poseNorm += q * q;
    if (!(stepNorm > 1e-14 * (std::sqrt(poseNorm) + 1e-14))) return StepOutcome::Stalled;

    forwardKinematics(c.model, trial_.pose, trial_.data);
    stackedError(trial_.data, c.goals, trial_.error);
    const double actual = 0.5 * (error.squaredNorm() - trial_.error.squaredNorm());
    const double predicted = 0.5 * (error.squaredNorm() - (error - jacobian * step_).squaredNorm());
    const double rho = predicted > 0.0 ? actual / predicted : (actual > 0.0 ? 1.0 : -1.0);
    if (rho > 0.75) {
      radius_ = std::max(radius_, 3.0 * stepNorm);
    } else if (rho < 0.25) {
      radius_ = 0.5 * radius_;
    }
    if (actual <= 0.0) {
      return radius_ > 1e-14 * (std::sqrt(poseNorm) + 1e-14) ? StepOutcome::Rejected : StepOutcome::Stalled;
    }
    stackedJacobian(c.model, trial_.data, c.goals, trial_.jacobian);
    std::swap(c.point, trial_);
    c.updateErrors();
    return StepOutcome::Moved;
  }

  void reset(SolverContext& c) override { radius_ = c.options.trustRadius; }
  double damping() const override { return 0.0; }
  AppliedInverse inverse(const SolverContext& c, const Eigen::MatrixXd& jacobian) const override {
    return {"J\u207a (the Gauss\u2013Newton leg; \u0394 = " + std::to_string(radius_) + ")",
            dampedPseudoInverse(jacobian, 0.0, c.options.svdCutoff)};
  }

 private:
  double radius_;
  Eigen::VectorXd gradient_;
  Eigen::VectorXd newton_;
  Eigen::VectorXd step_;
  SolverPoint trial_;
};

}  // namespace

extern const SolverMethodInfo kDoglegMethod{
    "dogleg",
    "Powell's dog leg",
    "A trust region \u0394: the Gauss\u2013Newton step when it fits, else the steepest-descent leg toward it, cut at "
    "\u0394; \u0394 grows or shrinks with how well the linear model predicted the gain (Madsen, Nielsen and "
    "Tingleff \u00a73.3).",
    {R"(h = \begin{cases} h_{gn} & \lVert h_{gn}\rVert \le \Delta \\ \tfrac{\Delta}{\lVert g\rVert}\, g & \alpha\lVert g\rVert \ge \Delta \\ \alpha g + \beta (h_{gn} - \alpha g) & \text{otherwise} \end{cases})",
     R"(g = J^{\mathsf T} e,\quad \alpha = \dfrac{\lVert g\rVert^2}{\lVert J g\rVert^2},\quad h_{gn} = J^{+} e)"},
    {true, true, true, true, false, false},
    {"trustRadius", "limits", "svdCutoff"},
    {},
    [](const SolverContext& c) -> std::unique_ptr<MethodStep> { return std::make_unique<DoglegStep>(c); }};

}  // namespace ikplay
