// Levenberg-Marquardt with Nielsen's damping rule (K. Madsen, H. B. Nielsen, O. Tingleff, "Methods for non-linear
// least squares problems", 2004, algorithm 3.16), each trial projected onto the joint limits.
#include "ikplay/solvers/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>

#include "ikplay/jacobian.hpp"
#include "ikplay/solvers/pseudoinverse.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {
namespace {

// GCC 12 at -O3 vectorizes the few-element loops of ldltSolve (order-keeping reductions, loop copies behind aliasing
// checks), and they ran slower than the same loops in scalar code at an arm's sizes: 45 ns rather than 33 for a 3 x 3
// system, 141 rather than 97 for 6 x 6, 162 rather than 122 for 7 x 7; about the same for the 4-effector tree's
// 12 x 12 (360 and 375; one run, load 4). Clang (the WebAssembly build) has no such attribute.
#if defined(__GNUC__) && !defined(__clang__)
#define IKPLAY_SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define IKPLAY_SCALAR_LOOPS
#endif

// Solves a x = b for a symmetric positive definite `a` by a = U^T D U (U unit upper triangular, D diagonal),
// overwriting the upper triangle of `a` with U and its diagonal with D's reciprocals, and `b` with x; false when `a` is
// not numerically positive definite. `scratch` holds a column (a's size). Plain loops: at the 6 or 7 joints of an arm,
// Eigen's dynamic-size LDLT spent more time in its pivoting and block bookkeeping than in arithmetic. The upper factor
// keeps every inner loop on one column, contiguous in Eigen's column-major storage (the lower factor's loops strode
// across columns, and were a fifth of a 4-effector tree's solve). Without Cholesky's square roots the chain from one
// pivot to the next holds one division, not a root and a division: 33 ns rather than 46 for 3 x 3, 97 rather than 145
// for 6 x 6, 122 rather than 166 for 7 x 7, 375 rather than 393 for 12 x 12 (the same run).
IKPLAY_SCALAR_LOOPS bool ldltSolve(Eigen::MatrixXd& a, Eigen::VectorXd& b, Eigen::VectorXd& scratch) {
  const int n = static_cast<int>(a.rows());
  double* const data = a.data();
  double* const x = b.data();
  double* const u = scratch.data();
  for (int j = 0; j < n; ++j) {
    // Column j holds d_k U(k, j) for k < j (row k's step left it so); scaled here, the pivot d_j follows.
    double* uj = data + static_cast<Eigen::Index>(j) * n;
    double pivot = uj[j];
    for (int k = 0; k < j; ++k) {
      const double scaled = uj[k] * data[static_cast<Eigen::Index>(k) * n + k];
      pivot -= scaled * uj[k];
      u[k] = scaled;
      uj[k] = scaled;
    }
    if (!(pivot > 0.0)) return false;
    uj[j] = 1.0 / pivot;
    // Row j: d_j U(j, i) = a(j, i) - sum over k < j of U(k, j) d_k U(k, i), column i still holding d_k U(k, i).
    for (int i = j + 1; i < n; ++i) {
      double* ui = data + static_cast<Eigen::Index>(i) * n;
      double sum = ui[j];
      for (int k = 0; k < j; ++k) sum -= u[k] * ui[k];
      ui[j] = sum;
    }
  }
  // U^T y = b, D z = y, U x = z (by columns of U).
  for (int i = 0; i < n; ++i) {
    const double* ui = data + static_cast<Eigen::Index>(i) * n;
    double sum = x[i];
    for (int k = 0; k < i; ++k) sum -= ui[k] * x[k];
    x[i] = sum;
  }
  for (int i = 0; i < n; ++i) x[i] *= data[static_cast<Eigen::Index>(i) * n + i];
  for (int i = n - 1; i >= 0; --i) {
    const double* ui = data + static_cast<Eigen::Index>(i) * n;
    for (int k = 0; k < i; ++k) x[k] -= ui[k] * x[i];
  }
  return true;
}

// square += scale * column column^T, over the rows [first, end) where the column is non-zero: a stacked Jacobian of
// several effectors has a joint's column non-zero only in the rows of the effectors below it (a tree's branch joint
// moves one hand), so its product touches a 3 x 3 block of J J^T rather than the whole square.
void addOuterProduct(double scale, const double* __restrict column, int first, int end, Eigen::MatrixXd& square) {
  const int rows = static_cast<int>(square.rows());
  double* __restrict target = square.data() + static_cast<Eigen::Index>(first) * rows;
  for (int c = first; c < end; ++c, target += rows) {
    const double factor = scale * column[c];
    for (int r = first; r < end; ++r) target[r] += column[r] * factor;
  }
}

}  // namespace

void LevenbergMarquardt::resize(int rows, int dof) {
  // Only the space the step is solved in is allocated: a 10,000-joint chain with one position goal needs a 3 x 3
  // system, not two 10,000 x 10,000 matrices.
  taskSpace_ = rows < dof;
  const int size = taskSpace_ ? rows : dof;
  normal_.resize(size, size);
  system_.resize(size, size);
  gradient_.resize(dof);
  rhs_.resize(size);
  scratch_.resize(size);
  step_.resize(dof);
  image_.resize(rows);
  held_.resize(dof);
  first_.assign(dof, 0);
  end_.assign(dof, 0);
  trial_.pose.resize(dof);
  trial_.jacobian.resize(rows, dof);
  trial_.error.resize(rows);
  reset();
}

bool LevenbergMarquardt::solveJointSpace() {
  const int dof = static_cast<int>(gradient_.size());
  system_ = normal_;
  system_.diagonal().array() += mu_;
  rhs_ = gradient_;
  for (int i = 0; i < dof; ++i) {
    if (held_[i]) rhs_.noalias() -= system_.col(i) * step_[i];
  }
  for (int i = 0; i < dof; ++i) {
    if (!held_[i]) continue;
    system_.row(i).setZero();
    system_.col(i).setZero();
    system_(i, i) = 1.0;
    rhs_[i] = step_[i];
  }
  if (!ldltSolve(system_, rhs_, scratch_)) return false;
  step_ = rhs_;
  return true;
}

// With J_F the Jacobian of the free joints and J_H h_H the held joints' motion, the free joints' rows of
// (J^T J + mu I) h = J^T e read (J_F^T J_F + mu I) h_F = J_F^T (e - J_H h_H), whose solution is
// h_F = J_F^T (J_F J_F^T + mu I)^-1 (e - J_H h_H) (push-through identity). J_F J_F^T is J J^T (kept for the point,
// so rejected trials reuse it) less the held columns' outer products, or the free columns' summed when most are held.
bool LevenbergMarquardt::solveTaskSpace(const SolverPoint& point) {
  const int dof = static_cast<int>(gradient_.size());
  const int held = static_cast<int>(std::count(held_.begin(), held_.end(), true));
  // Whichever is fewer: the held columns' outer products taken off J J^T, or the free ones summed afresh.
  const bool fromFree = 2 * held > dof;
  if (fromFree) {
    system_.setZero();
  } else {
    system_ = normal_;
  }
  rhs_ = point.error;
  // Plain loops over each column's non-zero rows (3 of them for one position goal): Eigen's dynamic-size segments
  // cost more in their bookkeeping than in the few products.
  const int rows = static_cast<int>(point.jacobian.rows());
  const double* const jacobian = point.jacobian.data();
  double* const rhs = rhs_.data();
  for (int i = 0; i < dof; ++i) {
    const double* column = jacobian + static_cast<Eigen::Index>(i) * rows;
    if (held_[i]) {
      for (int r = first_[i]; r < end_[i]; ++r) rhs[r] -= column[r] * step_[i];
      if (!fromFree) addOuterProduct(-1.0, column, first_[i], end_[i], system_);
    } else if (fromFree) {
      addOuterProduct(1.0, column, first_[i], end_[i], system_);
    }
  }
  system_.diagonal().array() += mu_;
  if (!ldltSolve(system_, rhs_, scratch_)) return false;
  for (int i = 0; i < dof; ++i) {
    if (held_[i]) continue;
    const double* column = jacobian + static_cast<Eigen::Index>(i) * rows;
    double sum = 0.0;
    for (int r = first_[i]; r < end_[i]; ++r) sum += column[r] * rhs[r];
    step_[i] = sum;
  }
  return true;
}

LevenbergMarquardt::Outcome LevenbergMarquardt::iterate(const Model& model, const std::vector<Goal>& goals,
                                                        const JointBounds& bounds, double initialDamping,
                                                        SolverPoint& point) {
  const int dof = model.dof();
  if (dof == 0 || point.error.size() == 0) return Outcome::Stalled;
  // A rejected trial leaves the point where it was, so its gradient (and normal equations) still hold.
  if (!gradientCurrent_) {
    // One pass over J's columns with plain loops: a dynamic-size product of 7 or more columns went through Eigen's
    // blocked GEMM, and its dynamic-size dot products of 3 or 6 rows cost more in dispatch than in arithmetic.
    const int rows = static_cast<int>(point.jacobian.rows());
    const double* const jacobian = point.jacobian.data();
    const double* const error = point.error.data();
    largestDiagonal_ = 0.0;
    if (taskSpace_) normal_.setZero();
    for (int j = 0; j < dof; ++j) {
      const double* column = jacobian + static_cast<Eigen::Index>(j) * rows;
      double gradient = 0.0;
      double diagonal = 0.0;
      for (int r = 0; r < rows; ++r) {
        gradient += column[r] * error[r];
        diagonal += column[r] * column[r];
      }
      gradient_[j] = gradient;
      largestDiagonal_ = std::max(largestDiagonal_, diagonal);
      if (taskSpace_) {
        int first = 0;
        int end = rows;
        while (first < end && column[first] == 0.0) ++first;
        while (end > first && column[end - 1] == 0.0) --end;
        first_[j] = first;
        end_[j] = end;
        addOuterProduct(1.0, column, first, end, normal_);
        continue;
      }
      normal_(j, j) = diagonal;
      for (int i = j + 1; i < dof; ++i) {
        const double* other = jacobian + static_cast<Eigen::Index>(i) * rows;
        double sum = 0.0;
        for (int r = 0; r < rows; ++r) sum += column[r] * other[r];
        normal_(i, j) = normal_(j, i) = sum;
      }
    }
    gradientCurrent_ = true;
  }
  if (mu_ < 0.0) {
    mu_ = initialDamping * std::max(largestDiagonal_, 1e-12);
    nu_ = 2.0;
  }
  // An active set: a joint whose step would leave its limits is held at the limit and the others are solved again
  // without it. Clamping the step alone would leave them moving as if the held joint still moved, and the search
  // crawled along the limit with ever larger damping.
  std::fill(held_.begin(), held_.end(), false);
  for (bool holding = true; holding;) {
    if (!(taskSpace_ ? solveTaskSpace(point) : solveJointSpace())) {
      // Only a damping lost in rounding against J^T J does this: raise it as for a failed trial.
      mu_ *= nu_;
      nu_ *= 2.0;
      return mu_ < 1e20 ? Outcome::Rejected : Outcome::Stalled;
    }
    holding = false;
    for (int i = 0; i < dof; ++i) {
      if (held_[i]) continue;
      const double wanted = point.pose[i] + step_[i];
      // Within the limits (most joints in most trials) there is nothing to project.
      if (wanted >= bounds.lower[i] && wanted <= bounds.upper[i]) {
        trial_.pose[i] = wanted;
        continue;
      }
      trial_.pose[i] = projectToBounds(bounds, i, wanted);
      if (trial_.pose[i] != wanted && trial_.pose[i] == clampToBounds(bounds, i, wanted)) {
        held_[i] = true;
        holding = true;
        step_[i] = trial_.pose[i] - point.pose[i];
      }
    }
  }
  // step_ keeps a wrapped joint's motion without the whole turns, which is what the linear model predicts for.
  double stepNorm2 = 0.0;
  double poseNorm2 = 0.0;
  for (int i = 0; i < dof; ++i) {
    stepNorm2 += step_[i] * step_[i];
    poseNorm2 += point.pose[i] * point.pose[i];
  }
  if (!(stepNorm2 > 1e-28 * (poseNorm2 + 1e-12)) || !(mu_ < 1e20)) return Outcome::Stalled;

  forwardKinematics(model, trial_.pose, trial_.data);
  stackedError(trial_.data, goals, trial_.error);
  const double actual = 0.5 * (point.error.squaredNorm() - trial_.error.squaredNorm());
  // Reduction the linear model J h predicts for the projected step: g.h - 1/2 |J h|^2.
  image_.setZero();
  double predicted = 0.0;
  const int rows = static_cast<int>(point.jacobian.rows());
  for (int j = 0; j < dof; ++j) {
    const double* column = point.jacobian.data() + static_cast<Eigen::Index>(j) * rows;
    const double h = step_[j];
    predicted += gradient_[j] * h;
    for (int r = 0; r < rows; ++r) image_[r] += column[r] * h;
  }
  predicted -= 0.5 * image_.squaredNorm();
  if (actual > 0.0) {
    // A projection can make the prediction useless; the damping then stays as it is (rho = 1/2).
    const double rho = predicted > 0.0 ? actual / predicted : 0.5;
    const double t = 2.0 * rho - 1.0;
    mu_ *= std::max(1.0 / 3.0, 1.0 - t * t * t);
    nu_ = 2.0;
    stackedJacobian(model, trial_.data, goals, trial_.jacobian);
    std::swap(point, trial_);
    gradientCurrent_ = false;
    return Outcome::Accepted;
  }
  mu_ *= nu_;
  nu_ *= 2.0;
  return Outcome::Rejected;
}

namespace {

// How many random poses a restart draws; it starts from the one whose goals are nearest. On the 4-effector tree
// (bench/robots/tree4.json), of the targets the mid-limit start missed, a search from one uniform pose reached the
// goals 17 % of the time and one from the best of 16 30 %, in fewer iterations (11.5 rather than 13.6): a tree's
// search must find a basin for every effector at once, and a start already near them is more often in one. The 16
// forward kinematics cost about three iterations' instructions; 32 or 64 saved fewer iterations than they cost.
constexpr int kRestartCandidates = 16;

// lm as a method: trials with Nielsen's rule; a stall restarts from the best of kRestartCandidates random poses
// within the sampling ranges while restarts remain. Progress is judged over windows of restartIterations accepted
// trials (rejected ones only raise the damping): a window that removes less than restartTolerance of the error
// restarts, since a fresh start is cheaper than crawling toward a limit or a local minimum.
class LmStep final : public MethodStep {
 public:
  explicit LmStep(const SolverContext& c) {
    lm_.resize(static_cast<int>(c.point.error.size()), c.model.dof());
    candidate_.resize(c.model.dof());
    candidateError_.resize(c.point.error.size());
  }

  StepOutcome iterate(SolverContext& c) override {
    if (c.hasBias() && c.reached()) return restBiasStep(c);
    const auto outcome = lm_.iterate(c.model, c.goals, c.bounds, initialDamping(c), c.point);
    bool stalled = outcome == LevenbergMarquardt::Outcome::Stalled;
    if (outcome == LevenbergMarquardt::Outcome::Accepted) {
      c.updateErrors();
      const double error = c.point.error.norm();
      if (c.reached()) {
        trials_ = 0;
        windowError_ = error;
      } else if (++trials_ >= c.options.restartIterations) {
        stalled = error > windowError_ * (1.0 - c.options.restartTolerance);
        trials_ = 0;
        windowError_ = error;
      }
    }
    if (!stalled) return outcome == LevenbergMarquardt::Outcome::Rejected ? StepOutcome::Rejected : StepOutcome::Moved;
    if (restarts_ >= c.options.maxRestarts) return StepOutcome::Stalled;
    ++restarts_;
    drawRestartPose(c);
    c.refresh();
    start(c);
    return StepOutcome::Restarted;
  }

  void reset(SolverContext& c) override {
    restarts_ = 0;
    start(c);
  }
  double damping() const override { return lm_.damping(); }
  int restarts() const { return restarts_; }

  // (J^T J + mu I)^-1 J^T with the mu in force (the initial one before the first trial).
  AppliedInverse inverse(const SolverContext& c, const Eigen::MatrixXd& jacobian) const override {
    Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const double mu =
        lm_.damping() > 0.0 ? lm_.damping() : initialDamping(c) * std::max(normal.diagonal().maxCoeff(), 1e-12);
    normal.diagonal().array() += mu;
    return {"(J\u1d40J + \u03bcI)\u207b\u00b9J\u1d40, \u03bc = " + std::to_string(mu),
            normal.ldlt().solve(jacobian.transpose())};
  }

 private:
  // A start given with the goals (the last answer of a target followed) is believed close: Madsen, Nielsen and
  // Tingleff's tau = 1e-3 for that case (warmStartDamping) rather than the cold start's damping.
  static double initialDamping(const SolverContext& c) {
    return c.warmStart ? c.options.warmStartDamping : c.options.damping;
  }

  // c.point.pose <- the candidate of smallest stacked error (forward kinematics only: no Jacobian, no allocation).
  void drawRestartPose(SolverContext& c) {
    const int dof = c.model.dof();
    double best = 0.0;
    for (int k = 0; k < kRestartCandidates; ++k) {
      for (int i = 0; i < dof; ++i) candidate_[i] = c.random.uniform(c.sampling.lower[i], c.sampling.upper[i]);
      forwardKinematics(c.model, candidate_, candidateData_);
      stackedError(candidateData_, c.goals, candidateError_);
      const double error = candidateError_.squaredNorm();
      // The first is taken whatever its error, so a restart always moves.
      if (k == 0 || error < best) {
        best = error;
        std::copy(candidate_.begin(), candidate_.end(), c.point.pose.begin());
      }
    }
  }

  void start(SolverContext& c) {
    lm_.reset();
    trials_ = 0;
    windowError_ = c.point.error.norm();
  }

  // At the goals with a null-space bias, lm hands over to the lecture's control expression J+ e + (I - J+ J) z as
  // an Euler step (an lm trial would reject the bias, which cannot lower an error already at its minimum), halved
  // until the goals stay within tolerance; none found leaves the pose where it is.
  StepOutcome restBiasStep(SolverContext& c) {
    pseudoinverseStepSvd(c.point.jacobian, c.point.error, c.options.svdCutoff, step_);
    step_ = c.options.stepSize * (step_ + c.restBias());
    for (int attempt = 0; attempt < 10; ++attempt, step_ *= 0.5) {
      for (int i = 0; i < c.model.dof(); ++i) c.point.pose[i] = clampToBounds(c.bounds, i, c.previous[i] + step_[i]);
      c.refresh();
      if (c.reached()) break;
    }
    if (!c.reached()) {
      c.point.pose = c.previous;
      c.refresh();
    }
    lm_.reset();
    return StepOutcome::Moved;
  }

  LevenbergMarquardt lm_;
  std::vector<double> candidate_;  // drawRestartPose's scratch
  KinematicsData candidateData_;
  Eigen::VectorXd candidateError_;
  Eigen::VectorXd step_;
  int restarts_ = 0;
  int trials_ = 0;
  double windowError_ = 0.0;
};

}  // namespace

extern const SolverMethodInfo kLevenbergMarquardtMethod{
    "lm",
    "Levenberg\u2013Marquardt",
    "Damped Gauss\u2013Newton trials with Nielsen's damping update, projected onto the limits; random restarts "
    "within the time budget when it stalls.",
    {R"(\Delta\theta = (J^{\mathsf T}J + \mu I)^{-1} J^{\mathsf T} e)"},
    {true, true, true, true, true, false, true},
    {"damping", "warmStartDamping", "maxRestarts", "seed", "restartIterations", "restartTolerance", "nullspaceGains",
     "restPose", "settleTolerance", "limits", "stepSize", "svdCutoff"},
    {{"timeBudgetMs", 5.0}, {"maxIterations", 100000}, {"maxRestarts", 100000}},
    [](const SolverContext& c) -> std::unique_ptr<MethodStep> { return std::make_unique<LmStep>(c); },
    nullptr,
    2000,
    "solved in joint space, its normal equations hold 2 dof\u00b2 numbers: 64 MB at 2,000"};

}  // namespace ikplay
