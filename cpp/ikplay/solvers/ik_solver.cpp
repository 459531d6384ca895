// The solver driver shared by every method: state, stop rules, null-space bias, step clamping, limits, restarts
// and the trace. Each method's step lives in its own file.
#include "ikplay/solvers/ik_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/jacobian.hpp"
#include "ikplay/solvers/analytic_two_link.hpp"
#include "ikplay/solvers/cyclic_coordinate_descent.hpp"
#include "ikplay/solvers/damped_least_squares.hpp"
#include "ikplay/solvers/fabrik.hpp"
#include "ikplay/solvers/jacobian_transpose.hpp"
#include "ikplay/solvers/joint_bounds.hpp"
#include "ikplay/solvers/levenberg_marquardt.hpp"
#include "ikplay/solvers/pseudoinverse.hpp"
#include "ikplay/solvers/selectively_damped_least_squares.hpp"

namespace ikplay {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct MethodName {
  SolverMethod method;
  const char* name;
};
constexpr MethodName kMethodNames[] = {
    {SolverMethod::Analytic2, "analytic2"},
    {SolverMethod::Transpose, "transpose"},
    {SolverMethod::Pinv, "pinv"},
    {SolverMethod::PinvSvd, "pinv-svd"},
    {SolverMethod::Dls, "dls"},
    {SolverMethod::Sdls, "sdls"},
    {SolverMethod::Lm, "lm"},
    {SolverMethod::Ccd, "ccd"},
    {SolverMethod::Fabrik, "fabrik"},
};

bool usesJacobian(SolverMethod method) {
  return method != SolverMethod::Analytic2 && method != SolverMethod::Ccd && method != SolverMethod::Fabrik;
}

// SplitMix64: tiny, and the same sequence on every platform (std distributions are not specified bit for bit).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform(double low, double high) {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return low + (high - low) * (static_cast<double>(z >> 11) * 0x1.0p-53);
  }

 private:
  std::uint64_t state_;
};

void requireFinite(double value, const char* name, bool positive) {
  if (!std::isfinite(value) || value < 0.0 || (positive && value == 0.0) || value > kMaxMagnitude) {
    throw InvalidInput(std::string("solver.") + name +
                       (positive ? ": must be a finite number > 0" : ": must be a finite number >= 0"));
  }
}

void checkOptions(const SolverOptions& options, const Model& model) {
  requireFinite(options.positionTolerance, "positionTolerance", true);
  requireFinite(options.orientationTolerance, "orientationTolerance", true);
  requireFinite(options.timeBudgetMs, "timeBudgetMs", false);
  requireFinite(options.damping, "damping", false);
  requireFinite(options.adaptiveThreshold, "adaptiveThreshold", true);
  requireFinite(options.svdCutoff, "svdCutoff", false);
  requireFinite(options.maxJointStep, "maxJointStep", false);
  requireFinite(options.maxTargetDistance, "maxTargetDistance", false);
  requireFinite(options.stepSize, "stepSize", true);
  requireFinite(options.stallTolerance, "stallTolerance", false);
  requireFinite(options.restartTolerance, "restartTolerance", false);
  if (options.maxIterations < 1) throw InvalidInput("solver.maxIterations: must be at least 1");
  if (options.maxRestarts < 0) throw InvalidInput("solver.maxRestarts: must be at least 0");
  if (options.stallIterations < 1) throw InvalidInput("solver.stallIterations: must be at least 1");
  if (options.restartIterations < 1) throw InvalidInput("solver.restartIterations: must be at least 1");
  const size_t dof = static_cast<size_t>(model.dof());
  if (options.nullspaceGains.size() > 1 && options.nullspaceGains.size() != dof) {
    throw InvalidInput("solver.nullspaceGains: must be one number or one per joint (" + std::to_string(dof) + ")");
  }
  for (double gain : options.nullspaceGains) requireFinite(gain, "nullspaceGains", false);
  if (!options.restPose.empty()) model.checkPose(options.restPose, "solver.restPose");
}

}  // namespace

const char* solverMethodName(SolverMethod method) {
  for (const MethodName& entry : kMethodNames) {
    if (entry.method == method) return entry.name;
  }
  return "unknown";
}

std::optional<SolverMethod> solverMethodFromName(const std::string& name) {
  for (const MethodName& entry : kMethodNames) {
    if (name == entry.name) return entry.method;
  }
  return std::nullopt;
}

std::string solverMethodNames() {
  std::string names;
  for (const MethodName& entry : kMethodNames) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

const char* statusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::Running:
      return "running";
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::Unreachable:
      return "unreachable";
    case SolveStatus::MaxIterations:
      return "max-iterations";
    case SolveStatus::Singular:
      return "singular";
    case SolveStatus::Timeout:
      return "timeout";
  }
  return "unknown";
}

struct IkSolver::State {
  Model model;
  std::vector<Goal> goals;
  SolverOptions options;
  std::vector<double> start;
  JointBounds bounds;         // enforced limits (infinite when limits are off)
  JointBounds restartBounds;  // where restarts sample: the limits, or one turn for joints without them
  Eigen::VectorXd rest;
  Eigen::VectorXd gains;
  std::optional<TwoLinkArm> arm;

  LmPoint point;  // pose, kinematics, Jacobian and error, always current
  LevenbergMarquardt lm;
  Random random{1};
  int iteration = 0;
  int restarts = 0;
  SolveStatus status = SolveStatus::Running;
  std::vector<GoalError> errors;
  double windowError = 0.0;  // the error where the current stall window began
  int stalledFor = 0;        // iterations into the window (lm: accepted trials)
  bool stalled = false;
  bool accepted = false;  // lm: the last trial was taken
  std::vector<double> closestPose;
  double closestError = 0.0;
  std::vector<TraceEntry> trace;
  std::vector<std::vector<double>> solutions;
  std::vector<double> nearestReachable;

  // What the last iteration did, for the report.
  Eigen::VectorXd step;
  std::vector<double> previous;
  double damping = 0.0;
  bool restarted = false;

  void prepare() {
    const int dof = model.dof();
    bounds = jointBounds(model, options.limits != LimitsMode::Off);
    restartBounds = jointBounds(model, true);
    for (int i = 0; i < dof; ++i) {
      if (!std::isfinite(restartBounds.lower[i])) restartBounds.lower[i] = -kPi;
      if (!std::isfinite(restartBounds.upper[i])) restartBounds.upper[i] = kPi;
    }
    const std::vector<double> restPose = options.restPose.empty() ? midLimitPose(model) : options.restPose;
    rest = Eigen::Map<const Eigen::VectorXd>(restPose.data(), dof);
    gains = Eigen::VectorXd::Zero(dof);
    if (options.nullspaceGains.size() == 1) gains.setConstant(options.nullspaceGains[0]);
    if (options.nullspaceGains.size() == static_cast<size_t>(dof)) {
      gains = Eigen::Map<const Eigen::VectorXd>(options.nullspaceGains.data(), dof);
    }
    step.resize(dof);
    previous.resize(dof);
  }

  void prepareGoals() {
    checkGoals(model, goals);
    arm.reset();
    for (size_t i = 0; i < goals.size(); ++i) {
      const std::string field = "targets[" + std::to_string(i) + "]";
      const bool positionOnlyMethod =
          options.method == SolverMethod::Analytic2 || options.method == SolverMethod::Fabrik;
      if (positionOnlyMethod && goals[i].enabled && goals[i].orientation) {
        throw InvalidInput(field + ".quaternion: " + solverMethodName(options.method) + " solves position goals only");
      }
    }
    if (options.method == SolverMethod::Analytic2) {
      int enabled = 0;
      for (const Goal& goal : goals) enabled += goal.enabled ? 1 : 0;
      if (enabled != 1) throw InvalidInput("targets: analytic2 needs exactly one enabled target");
      const Goal& goal = *std::find_if(goals.begin(), goals.end(), [](const Goal& g) { return g.enabled; });
      arm = detectTwoLinkArm(model, goal.effector);
      if (!arm) {
        throw InvalidInput(
            "solver.method: analytic2 needs a planar two-link arm (two revolute joints with parallel axes)");
      }
    }
    lm.resize(stackedRows(goals), model.dof());
  }

  // Recomputes kinematics, Jacobian, error and per-goal errors at point.pose.
  void refresh() {
    forwardKinematics(model, point.pose, point.data);
    if (usesJacobian(options.method)) stackedJacobian(model, point.data, goals, point.jacobian);
    stackedError(point.data, goals, point.error);
    updateErrors();
  }

  // The per-goal errors, read off the stacked error where it holds them (a goal of weight 0 has zero rows there),
  // rather than computing every orientation error twice per trial; filled in place, so iterating does not allocate.
  void updateErrors() {
    errors.resize(goals.size());
    int row = 0;
    for (size_t i = 0; i < goals.size(); ++i) {
      const Goal& goal = goals[i];
      if (!goal.enabled || goal.weight == 0.0) {
        errors[i] = goalError(point.data, goal);
        row += goalRows(goal);
        continue;
      }
      const double scale = 1.0 / std::sqrt(goal.weight);
      errors[i] = GoalError{};
      if (goal.position) {
        errors[i].position = scale * point.error.segment<3>(row).norm();
        row += 3;
      }
      if (goal.orientation) {
        errors[i].orientation = scale * point.error.segment<3>(row).norm();
        row += 3;
      }
    }
  }

  void restart(const std::vector<double>& pose) {
    point.pose = pose;
    iteration = 0;
    restarts = 0;
    status = SolveStatus::Running;
    random = Random(options.seed);
    trace.clear();
    solutions.clear();
    nearestReachable.clear();
    lm.reset();
    refresh();
    windowError = point.error.norm();
    stalledFor = 0;
    stalled = false;
    closestPose = point.pose;
    closestError = windowError;
    // With a null-space bias the pose keeps moving toward the rest pose after the goals are reached.
    if (reached() && !gains.any()) status = SolveStatus::Converged;
  }

  bool reached() const { return goalsReached(errors, goals, options.positionTolerance, options.orientationTolerance); }

  // lm restarts after every stall, so a search that ends by its iteration or time limit having stalled before has
  // found nothing better than the closest approach: the goals count as unreachable.
  SolveStatus endOfSearch(SolveStatus limit) const {
    return options.method == SolverMethod::Lm && restarts > 0 ? SolveStatus::Unreachable : limit;
  }

  // The lecture's control expression: (I - J+ J) z with z = gains * (rest - q).
  Eigen::VectorXd restBias() const {
    const Eigen::Map<const Eigen::VectorXd> q(point.pose.data(), model.dof());
    return nullspaceProjection(point.jacobian, gains.cwiseProduct(rest - q), options.svdCutoff);
  }

  // Clamps each goal's position error to maxTargetDistance (Buss's clamping), weighted rows included.
  Eigen::VectorXd clampedError() const {
    Eigen::VectorXd error = point.error;
    if (options.maxTargetDistance <= 0.0) return error;
    int row = 0;
    for (const Goal& goal : goals) {
      if (!goal.enabled) continue;
      if (goal.position) {
        const double bound = options.maxTargetDistance * std::sqrt(goal.weight);
        const double norm = error.segment<3>(row).norm();
        if (norm > bound) error.segment<3>(row) *= bound / norm;
      }
      row += goalRows(goal);
    }
    return error;
  }

  // One step of a Jacobian method (not lm); false when no step is possible.
  bool jacobianStep() {
    const Eigen::VectorXd error = clampedError();
    damping = 0.0;
    bool possible = true;
    // No enabled goal rows (only a null-space bias can move the pose): the primary step is zero.
    const SolverMethod method = point.error.size() == 0 ? SolverMethod::PinvSvd : options.method;
    switch (method) {
      case SolverMethod::Transpose:
        possible = jacobianTransposeStep(point.jacobian, error, step);
        break;
      case SolverMethod::Pinv:
        possible = pseudoinverseStepLu(point.jacobian, error, options.svdCutoff, step);
        break;
      case SolverMethod::PinvSvd:
        pseudoinverseStepSvd(point.jacobian, error, options.svdCutoff, step);
        break;
      case SolverMethod::Dls:
        damping = dampedLeastSquaresStep(point.jacobian, error, options.damping, options.adaptiveDamping,
                                         options.adaptiveThreshold, step);
        break;
      default:
        selectivelyDampedStep(point.jacobian, error, options.svdCutoff, step);
        break;
    }
    if (!possible) return false;
    if (gains.any()) step += restBias();
    step *= options.stepSize;
    if (options.maxJointStep > 0.0 && step.size() > 0) {
      const double largest = step.cwiseAbs().maxCoeff();
      if (largest > options.maxJointStep) step *= options.maxJointStep / largest;
    }
    if (options.limits == LimitsMode::Nullspace) {
      // Push joints that would leave their limits back, in directions that leave the goals alone.
      const Eigen::Map<const Eigen::VectorXd> q(point.pose.data(), model.dof());
      Eigen::VectorXd overshoot(model.dof());
      for (int i = 0; i < model.dof(); ++i) overshoot[i] = clampToBounds(bounds, i, q[i] + step[i]) - (q[i] + step[i]);
      if (overshoot.any()) step += nullspaceProjection(point.jacobian, overshoot, options.svdCutoff);
    }
    for (int i = 0; i < model.dof(); ++i) point.pose[i] = clampToBounds(bounds, i, point.pose[i] + step[i]);
    refresh();
    return step.allFinite() && step.squaredNorm() > 0.0;
  }

  // At the goals with a null-space bias, lm hands over to the lecture's control expression J+ e + (I - J+ J) z as
  // an Euler step (an lm trial would reject the bias, which cannot lower an error already at its minimum), halved
  // until the goals stay within tolerance; none found leaves the pose where it is.
  void restBiasStep() {
    pseudoinverseStepSvd(point.jacobian, point.error, options.svdCutoff, step);
    step = options.stepSize * (step + restBias());
    for (int attempt = 0; attempt < 10; ++attempt, step *= 0.5) {
      for (int i = 0; i < model.dof(); ++i) point.pose[i] = clampToBounds(bounds, i, previous[i] + step[i]);
      refresh();
      if (reached()) break;
    }
    if (!reached()) {
      point.pose = previous;
      refresh();
    }
    lm.reset();
  }

  // One lm trial; a stall restarts from a random pose while restarts remain.
  SolveStatus lmStep() {
    if (gains.any() && reached()) {
      restBiasStep();
      return SolveStatus::Running;
    }
    const auto outcome = lm.iterate(model, goals, bounds, options.damping, point);
    damping = lm.damping();
    accepted = outcome == LevenbergMarquardt::Outcome::Accepted;
    if (accepted) updateErrors();
    if (outcome != LevenbergMarquardt::Outcome::Stalled && !stalled) {
      return SolveStatus::Running;
    }
    if (restarts >= options.maxRestarts) return SolveStatus::Unreachable;
    ++restarts;
    restarted = true;
    accepted = false;
    for (int i = 0; i < model.dof(); ++i) {
      point.pose[i] = random.uniform(restartBounds.lower[i], restartBounds.upper[i]);
    }
    lm.reset();
    refresh();
    windowError = point.error.norm();
    stalledFor = 0;
    stalled = false;
    return SolveStatus::Running;
  }

  SolveStatus analyticStep() {
    const Goal& goal = *std::find_if(goals.begin(), goals.end(), [](const Goal& g) { return g.enabled; });
    const TwoLinkSolution solution = solveTwoLinkArm(*arm, *goal.position);
    solutions.assign(solution.poses.begin(), solution.poses.end());
    if (!solution.reachable) nearestReachable = {solution.reached.x, solution.reached.y, solution.reached.z};
    point.pose = solution.poses[0];
    refresh();
    return solution.reachable ? SolveStatus::Running : SolveStatus::Unreachable;
  }

  // One iteration of the method, then the stop rules.
  void iterate() {
    previous = point.pose;
    restarted = false;
    damping = 0.0;
    ++iteration;
    SolveStatus stop = SolveStatus::Running;
    switch (options.method) {
      case SolverMethod::Analytic2:
        stop = analyticStep();
        break;
      case SolverMethod::Lm:
        stop = lmStep();
        break;
      case SolverMethod::Ccd:
        cyclicCoordinateDescentSweep(model, goals, bounds, point.pose, point.data);
        stackedError(point.data, goals, point.error);
        updateErrors();
        break;
      case SolverMethod::Fabrik:
        fabrikIteration(model, goals, bounds, point.pose, point.data);
        stackedError(point.data, goals, point.error);
        updateErrors();
        break;
      default:
        if (!jacobianStep()) stop = SolveStatus::Singular;
        break;
    }
    const double error = point.error.norm();
    if (error < closestError) {
      closestError = error;
      closestPose = point.pose;
    }
    // Progress is judged over windows of stallIterations (lm: restartIterations accepted trials): a window that ends
    // above (1 - stallTolerance) (lm: restartTolerance) times the error it started with has stalled.
    // Within tolerance the error no longer has to fall: only the null-space motion is still settling.
    const bool countsTrials = options.method == SolverMethod::Lm;
    if (reached()) {
      stalledFor = 0;
      windowError = error;
    } else if ((!countsTrials || accepted) &&
               ++stalledFor >= (countsTrials ? options.restartIterations : options.stallIterations)) {
      const double tolerance = countsTrials ? options.restartTolerance : options.stallTolerance;
      stalled = error > windowError * (1.0 - tolerance);
      windowError = error;
      stalledFor = 0;
    }
    if (reached() && (!gains.any() || stepNorm() <= options.orientationTolerance)) {
      status = SolveStatus::Converged;
    } else if (stop != SolveStatus::Running) {
      status = stop;
    } else if (options.method == SolverMethod::Analytic2) {
      status = SolveStatus::Unreachable;  // reachable in theory, but not within tolerance
    } else if (options.method != SolverMethod::Lm && stalled) {
      status = SolveStatus::Unreachable;
    } else if (iteration >= options.maxIterations) {
      status = endOfSearch(SolveStatus::MaxIterations);
    }
    if (options.recordTrace) trace.push_back(traceEntry());
  }

  double stepNorm() const {
    double sum = 0.0;
    for (int i = 0; i < model.dof(); ++i) sum += (point.pose[i] - previous[i]) * (point.pose[i] - previous[i]);
    return std::sqrt(sum);
  }

  std::vector<double> delta() const {
    std::vector<double> d(model.dof());
    for (int i = 0; i < model.dof(); ++i) d[i] = point.pose[i] - previous[i];
    return d;
  }

  TraceEntry traceEntry() const { return {iteration, point.pose, delta(), errors, point.error.norm(), stepNorm()}; }

  std::vector<int> jointsAtLimit() const {
    std::vector<int> joints;
    const JointBounds limits = jointBounds(model, true);
    for (int i = 0; i < model.dof(); ++i) {
      if (point.pose[i] <= limits.lower[i] || point.pose[i] >= limits.upper[i]) joints.push_back(i);
    }
    return joints;
  }
};

IkSolver::IkSolver(Model model, std::vector<Goal> goals, SolverOptions options, std::vector<double> start)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.model = std::move(model);
  checkOptions(options, s.model);
  s.model.checkPose(start);
  s.goals = std::move(goals);
  s.options = std::move(options);
  s.start = std::move(start);
  s.prepare();
  s.prepareGoals();
  s.restart(s.start);
}

IkSolver::~IkSolver() = default;
IkSolver::IkSolver(IkSolver&&) noexcept = default;
IkSolver& IkSolver::operator=(IkSolver&&) noexcept = default;

StepReport IkSolver::step() {
  State& s = *state_;
  StepReport report;
  if (s.status == SolveStatus::Running) {
    if (usesJacobian(s.options.method)) {
      const Eigen::VectorXd sigma = singularValues(s.point.jacobian);
      report.singularValues.assign(sigma.data(), sigma.data() + sigma.size());
    }
    s.iterate();
    report.delta = s.delta();
    report.stepNorm = s.stepNorm();
    report.damping = s.damping;
    report.restarted = s.restarted;
  } else {
    report.delta.assign(s.model.dof(), 0.0);
  }
  report.iteration = s.iteration;
  report.status = s.status;
  report.errors = s.errors;
  report.error = s.point.error.norm();
  report.jointsAtLimit = s.jointsAtLimit();
  return report;
}

SolveResult IkSolver::solve() {
  State& s = *state_;
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const bool timed = s.options.timeBudgetMs > 0.0;
  const auto budget =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(s.options.timeBudgetMs));
  // The clock is read every few iterations: in WebAssembly each reading is a call out to JS, which cost about a
  // tenth of a short solve when it was read every iteration.
  constexpr int kClockEvery = 4;
  while (s.status == SolveStatus::Running) {
    s.iterate();
    if (timed && s.status == SolveStatus::Running && s.iteration % kClockEvery == 0 &&
        Clock::now() - started >= budget) {
      s.status = s.endOfSearch(SolveStatus::Timeout);
    }
  }
  SolveResult result;
  result.status = s.status;
  result.iterations = s.iteration;
  result.restarts = s.restarts;
  result.pose = s.point.pose;
  result.errors = s.errors;
  result.error = s.point.error.norm();
  result.closestPose = s.status == SolveStatus::Converged ? s.point.pose : s.closestPose;
  result.closestError = s.status == SolveStatus::Converged ? result.error : s.closestError;
  result.solutions = s.solutions;
  result.nearestReachable = s.nearestReachable;
  result.trace = s.trace;
  return result;
}

void IkSolver::reset() { state_->restart(state_->start); }

void IkSolver::reset(const std::vector<double>& start) {
  state_->model.checkPose(start);
  state_->start = start;
  state_->restart(start);
}

void IkSolver::setGoals(std::vector<Goal> goals) {
  state_->goals = std::move(goals);
  state_->prepareGoals();
  state_->restart(state_->start);
}

const std::vector<double>& IkSolver::pose() const { return state_->point.pose; }
SolveStatus IkSolver::status() const { return state_->status; }
int IkSolver::iteration() const { return state_->iteration; }
std::vector<GoalError> IkSolver::errors() const { return state_->errors; }
const std::vector<TraceEntry>& IkSolver::trace() const { return state_->trace; }
const Model& IkSolver::model() const { return state_->model; }
const std::vector<Goal>& IkSolver::goals() const { return state_->goals; }
const SolverOptions& IkSolver::options() const { return state_->options; }

std::vector<double> replayTrace(const std::vector<double>& start, const std::vector<TraceEntry>& trace, int count) {
  std::vector<double> pose = start;
  const size_t steps = count < 0 ? trace.size() : std::min(trace.size(), static_cast<size_t>(count));
  for (size_t k = 0; k < steps; ++k) {
    for (size_t i = 0; i < pose.size(); ++i) pose[i] += trace[k].delta[i];
  }
  return pose;
}

}  // namespace ikplay
