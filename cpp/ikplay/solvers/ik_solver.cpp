// The solver driver shared by every method: the problem's state, the stop rules and their evidence, the closest
// approach, and the trace. Each method's iteration lives in its own file (solver_methods.cpp lists them).
#include "ikplay/solvers/ik_solver.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "ikplay/enum_names.hpp"
#include "ikplay/jacobian.hpp"
#include "ikplay/joints/joint_type.hpp"
#include "ikplay/limits.hpp"
#include "ikplay/number_text.hpp"
#include "ikplay/solvers/reach_evidence.hpp"
#include "ikplay/solvers/solver_problem.hpp"
#include "ikplay/task_space.hpp"

namespace ikplay {
namespace {

// A window that ends above this multiple of the error it began with has diverged; below it, a window that did not
// fall is a stall (small rises are the oscillation of a search that cannot improve, not a run-away).
constexpr double kDivergence = 1.1;

// The same effectors with the same parts, weights and switches, in the same order (the targets may differ).
bool sameGoalShape(const std::vector<Goal>& a, const std::vector<Goal>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].effector != b[i].effector || a[i].position.has_value() != b[i].position.has_value() ||
        a[i].orientation.has_value() != b[i].orientation.has_value() || a[i].weight != b[i].weight ||
        a[i].enabled != b[i].enabled) {
      return false;
    }
  }
  return true;
}

}  // namespace

const char* statusName(SolveStatus status) { return enumName(kSolveStatusNames, status); }

struct IkSolver::State {
  SolverContext c;
  SolverOptions options;  // as given (c.options has the automatic values resolved)
  const SolverMethodInfo* method = nullptr;
  std::unique_ptr<MethodStep> step;
  std::optional<ReachEvidence> evidence;
  // Rules 1 and 2 of the evidence for the current goals (empty: none), worked out when a search first ends short of
  // them: a loop of targets that converge never needs them.
  std::string beyondReach;
  bool beyondReachKnown = false;
  // The goals setGoals checks, before takeGoals swaps them in: the buffer of the goals before, so a loop of targets of
  // one shape copies into the same memory every call rather than allocating.
  std::vector<Goal> incoming;
  std::vector<double> start;
  std::string startMoved;  // the words every stop adds when the start pose had to be moved into the limits

  int iteration = 0;
  int restarts = 0;
  SolveStatus status = SolveStatus::Running;
  std::string reason;
  double windowError = 0.0;  // the error where the current progress window began
  int windowCount = 0;       // moves into the window
  int searchStart = 0;       // the iteration the current search began at (0, or the driver's last restart)
  std::vector<double> closestPose;
  std::vector<GoalError> closestErrors;
  double closestError = 0.0;
  std::vector<TraceEntry> trace;
  bool restarted = false;
  bool pending = false;  // a restart from pendingPose is owed (setGoals, see defer)
  std::vector<double> pendingPose;
  bool pendingWarm = false;  // and pendingPose came with the goals (a warm start)

  void prepare() {
    const int dof = c.model.dof();
    c.usesJacobian = method->supports.jacobian;
    c.bounds = jointBounds(c.model, c.options.limits != LimitsMode::Off);
    c.sampling = samplingBounds(c.model);
    c.continuous.assign(dof, false);
    for (int i = 0; i < dof; ++i) {
      const Joint& joint = c.model.links[c.model.poseLinks()[i]].joint;
      c.continuous[i] = c.bounds.periodic[i] && !joint.limits;  // periodic: not followed by a coupled joint
    }
    const std::vector<double> rest = c.options.restPose.empty() ? midLimitPose(c.model) : c.options.restPose;
    c.rest = Eigen::Map<const Eigen::VectorXd>(rest.data(), dof);
    c.gains = Eigen::VectorXd::Zero(dof);
    // A method without null-space control ignores the bias, as it ignores every parameter it does not read.
    const size_t gains = method->supports.nullspace ? c.options.nullspaceGains.size() : 0;
    if (gains == 1) {
      c.gains.setConstant(c.options.nullspaceGains[0]);
    } else if (gains == static_cast<size_t>(dof)) {
      c.gains = Eigen::Map<const Eigen::VectorXd>(c.options.nullspaceGains.data(), dof);
    }
    c.previous.resize(dof);
    evidence.emplace(c.model);
    if (c.options.maxTargetDistance < 0.0) c.options.maxTargetDistance = 0.25 * evidence->largestReach();
  }

  // Takes `incoming`, which checkGoalsForMethod passed, and makes the method's step for them. Goals of the same shape
  // as the current ones (a dragged target, the next target of a batch) keep the step and the workspace's sizes: a step
  // depends on which effectors have which parts, not on where the targets are.
  void takeGoals() {
    const bool sameShape = step && sameGoalShape(c.goals, incoming);
    c.goals.swap(incoming);
    if (!sameShape) {
      c.point.pose.assign(c.model.dof(), 0.0);
      c.refresh();  // sizes the Jacobian and error for the method's workspace
      step = method->create(c);
      // The task directions depend on which effectors have which parts, not on where the targets are.
      c.task = ikplay::taskSpace(c.model, c.goals, evidence->planeNormal());
    }
    beyondReachKnown = false;
  }

  // Rules 1 and 2 depend on the goals alone (the evidence and the tolerance are fixed when the solver is made).
  const std::string& goalsBeyondReach() {
    if (!beyondReachKnown) {
      beyondReach = evidence->beyondReach(c.goals, c.options.positionTolerance);
      beyondReachKnown = true;
    }
    return beyondReach;
  }

  // setGoals defers its restart to the first call that reads the state: setTargets followed by reset (what a user
  // writes per target) then restarts once, from reset's pose, rather than twice. Every reader calls settle() first,
  // so what any call returns is what an immediate restart would have given.
  // The pose is in pendingPose already (setGoals copies it there before takeGoals, which may overwrite the solver's
  // own pose: the one a caller continuing from where it stands passes).
  void defer(bool warm) {
    pendingWarm = warm;
    pending = true;
  }
  void settle() {
    if (!pending) return;
    pending = false;
    restart(pendingPose, pendingWarm);
  }

  // Singular values of the Jacobian over the task directions (a planar arm's zero rows left out).
  std::vector<double> taskSingularValues() const {
    if (!c.usesJacobian) return {};
    const Eigen::VectorXd sigma = singularValues(c.task.projection * c.point.jacobian);
    return std::vector<double>(sigma.data(), sigma.data() + sigma.size());
  }

  // `warm`: the pose came with the goals (setGoals(goals, pose)), which lm starts with its warm-start damping.
  void restart(const std::vector<double>& pose, bool warm = false) {
    c.point.pose = pose;
    c.warmStart = warm;
    moveStartIntoLimits();
    c.random = Random(c.options.seed);
    iteration = 0;
    searchStart = 0;
    restarts = 0;
    status = SolveStatus::Running;
    reason.clear();
    trace.clear();
    c.refresh();
    step->reset(c);
    windowError = c.point.error.norm();
    windowCount = 0;
    closestPose = c.point.pose;
    closestErrors = c.errors;
    closestError = windowError;
    // With a null-space bias the pose keeps moving toward the rest pose after the goals are reached.
    if (c.reached() && !c.hasBias()) stop(SolveStatus::Converged, "every goal is within tolerance");
  }

  void stop(SolveStatus why, std::string words) {
    status = why;
    reason = std::move(words) + startMoved;
  }

  // A start outside the limits the solver keeps is moved into them (a periodic joint by whole turns when that
  // suffices), and every stop says so: a solver started there would otherwise report on a pose its limits forbid
  // (converged at iteration 0, say).
  void moveStartIntoLimits() {
    std::string moved;
    int count = 0;
    for (int i = 0; i < c.model.dof(); ++i) {
      const double inside = projectToBounds(c.bounds, i, c.point.pose[i]);
      if (inside == c.point.pose[i]) continue;
      if (++count <= 5) moved += (moved.empty() ? "" : ", ") + std::to_string(i);
      c.point.pose[i] = inside;
    }
    if (count > 5) moved += " and " + std::to_string(count - 5) + " more";
    startMoved = moved.empty()
                     ? ""
                     : "; the start pose was outside the joint limits and was moved into them (pose[" + moved + "])";
  }

  // A search that ended without reaching the goals: unreachable when the evidence says so, else `otherwise`.
  void endSearch(SolveStatus otherwise, std::string words) {
    if (!goalsBeyondReach().empty()) return stop(SolveStatus::Unreachable, "unreachable: " + beyondReach);
    SolverPoint closest;
    closest.pose = closestPose;
    forwardKinematics(c.model, closest.pose, closest.data);
    stackedJacobian(c.model, closest.data, c.goals, closest.jacobian);
    stackedError(closest.data, c.goals, closest.error);
    const std::string pointing =
        evidence->stationaryPointingAt(c.goals, closest, closestErrors, c.options.positionTolerance);
    if (!pointing.empty()) return stop(SolveStatus::Unreachable, "unreachable: " + pointing);
    stop(otherwise, std::move(words));
  }

  // A search that cannot go on from here (stalled, diverged, singular, or at its iteration limit). With a time budget
  // a method that does not restart by itself starts again from a random pose within the sampling ranges, as lm does,
  // while the budget and maxRestarts last, each search with its own maxIterations (the closest approach is kept
  // across restarts); without a budget, or out of restarts, the search ends.
  void giveUp(SolveStatus otherwise, std::string words) {
    if (c.options.timeBudgetMs <= 0.0 || method->supports.restarts || restarts >= c.options.maxRestarts) {
      return endSearch(otherwise, std::move(words));
    }
    ++restarts;
    restarted = true;
    searchStart = iteration;  // each search has its own maxIterations
    for (int i = 0; i < c.model.dof(); ++i)
      c.point.pose[i] = c.random.uniform(c.sampling.lower[i], c.sampling.upper[i]);
    c.warmStart = false;  // a random pose is a cold start
    c.refresh();
    step->reset(c);
    windowCount = 0;
    windowError = c.point.error.norm();
    // This iteration ends at the new start: its trace entry records the jump, so replaying the trace still works.
    if (options.recordTrace) trace.back() = traceEntry();
  }

  double stepNorm() const {
    double sum = 0.0;
    for (int i = 0; i < c.model.dof(); ++i) {
      double d = c.point.pose[i] - c.previous[i];
      // A continuous joint wrapped by whole turns moved only by the remainder.
      if (c.continuous[i]) d = std::remainder(d, 6.283185307179586476925);
      sum += d * d;
    }
    return std::sqrt(sum);
  }

  // One iteration of the method, then the stop rules.
  void iterate() {
    c.previous = c.point.pose;
    ++iteration;
    const StepOutcome outcome = step->iterate(c);
    restarted = outcome == StepOutcome::Restarted;
    if (restarted) {
      ++restarts;
      c.warmStart = false;  // the method jumped to a random pose: its next search starts cold
    }
    c.wrapContinuousJoints();
    if (!withinRange(c.point.pose)) {
      // A step too large for its problem (a huge stepSize, a target 1e9 away) must not leave a pose no call accepts.
      c.point.pose = c.previous;
      c.refresh();
      return stop(SolveStatus::Diverged, "a step left the range of joint values (magnitude at most 1e9)");
    }
    const double error = c.point.error.norm();
    if (error < closestError) {
      closestError = error;
      closestPose = c.point.pose;
      closestErrors = c.errors;
    }
    if (options.recordTrace) {
      trace.push_back(traceEntry());
      if (trace.size() * traceEntryValues() >= kMaxTraceValues && !c.reached()) {
        return stop(SolveStatus::MaxIterations, "the trace is full: it holds at most " + std::to_string(trace.size()) +
                                                    " iterations of this problem");
      }
    }
    if (c.reached()) {
      windowCount = 0;
      windowError = error;
      if (!c.hasBias()) return stop(SolveStatus::Converged, "every goal is within tolerance");
      if (stepNorm() <= c.options.settleTolerance) {
        return stop(SolveStatus::Converged, "every goal is within tolerance and the null-space motion has settled");
      }
    }
    switch (outcome) {
      case StepOutcome::Unreachable:
        return stop(SolveStatus::Unreachable, "unreachable: the target lies outside the arm's annulus or plane");
      case StepOutcome::Singular:
        return giveUp(SolveStatus::Singular, "no step can be solved here: the Jacobian is singular");
      case StepOutcome::Stalled:
        return giveUp(SolveStatus::Stalled, restarts > 0 ? "the method can make no further progress after " +
                                                               std::to_string(restarts) + " restarts"
                                                         : "the method can make no further progress from here");
      case StepOutcome::Restarted:
        windowCount = 0;
        windowError = error;
        break;
      case StepOutcome::Moved:
        if (!c.reached() && ++windowCount >= c.options.stallIterations) {
          const double started = windowError;
          windowCount = 0;
          windowError = error;
          if (error > kDivergence * started) {
            return giveUp(SolveStatus::Diverged, "the error grew from " + numberText(started) + " to " +
                                                     numberText(error) + " over the last " +
                                                     std::to_string(c.options.stallIterations) + " iterations");
          }
          if (error > started * (1.0 - c.options.stallTolerance)) {
            return giveUp(SolveStatus::Stalled, "a local minimum: the error fell by less than " +
                                                    numberText(c.options.stallTolerance) + " of itself over " +
                                                    std::to_string(c.options.stallIterations) + " iterations");
          }
        }
        break;
      case StepOutcome::Rejected:
        break;
    }
    if (iteration - searchStart >= c.options.maxIterations) {
      giveUp(SolveStatus::MaxIterations, "iteration limit " + std::to_string(c.options.maxIterations) + " reached");
    }
  }

  static bool withinRange(const std::vector<double>& pose) {
    for (double q : pose) {
      if (!(std::abs(q) <= kMaxMagnitude)) return false;
    }
    return true;
  }

  // Numbers one trace entry holds: its pose and delta, two errors per goal, and three scalars.
  size_t traceEntryValues() const { return 2 * c.point.pose.size() + 2 * c.goals.size() + 3; }

  std::vector<double> delta() const {
    std::vector<double> d(c.model.dof());
    for (int i = 0; i < c.model.dof(); ++i) d[i] = c.point.pose[i] - c.previous[i];
    return d;
  }

  TraceEntry traceEntry() const {
    return {iteration, c.point.pose, delta(), c.errors, c.point.error.norm(), stepNorm()};
  }

  std::vector<int> jointsAtLimit() const {
    std::vector<int> joints;
    const JointBounds limits = jointBounds(c.model, true);
    for (int i = 0; i < c.model.dof(); ++i) {
      if (c.point.pose[i] <= limits.lower[i] || c.point.pose[i] >= limits.upper[i]) joints.push_back(i);
    }
    return joints;
  }

  StepReport report() const {
    StepReport r;
    r.iteration = iteration;
    r.status = status;
    r.reason = reason;
    r.errors = c.errors;
    r.error = c.point.error.norm();
    r.jointsAtLimit = jointsAtLimit();
    r.closestError = closestError;
    r.delta.assign(c.model.dof(), 0.0);
    r.singularValues = taskSingularValues();
    return r;
  }
};

IkSolver::IkSolver(Model model, std::vector<Goal> goals, SolverOptions options, std::vector<double> start) {
  // Checked before anything is allocated, so a refused problem costs nothing but its message.
  const SolverMethodInfo& method = checkSolverProblem(model, goals, options, start);
  state_ = std::make_unique<State>();
  State& s = *state_;
  s.method = &method;
  s.c.model = std::move(model);
  s.options = options;
  s.c.options = std::move(options);
  s.start = std::move(start);
  s.prepare();
  s.incoming = std::move(goals);
  s.takeGoals();
  s.restart(s.start);
}

IkSolver::~IkSolver() = default;
IkSolver::IkSolver(IkSolver&&) noexcept = default;
IkSolver& IkSolver::operator=(IkSolver&&) noexcept = default;

StepReport IkSolver::step() {
  State& s = *state_;
  s.settle();
  if (s.status != SolveStatus::Running) return s.report();
  std::vector<double> singular = s.taskSingularValues();
  s.iterate();
  StepReport report = s.report();
  report.singularValues = std::move(singular);  // where the step started
  report.delta = s.delta();
  report.stepNorm = s.stepNorm();
  report.damping = s.step->damping();
  report.restarted = s.restarted;
  return report;
}

SolveResult IkSolver::solve() {
  State& s = *state_;
  s.settle();
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const bool budgeted = s.c.options.timeBudgetMs > 0.0 && s.c.options.timeBudgetMs < kMaxSolveMs;
  const double limitMs = budgeted ? s.c.options.timeBudgetMs : kMaxSolveMs;
  const auto budget = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(limitMs));
  // The clock is read every few iterations: in WebAssembly each reading is a call out to JS, which cost about a
  // tenth of a short solve when it was read every iteration.
  // Without a budget the clock only enforces kMaxSolveMs, which a coarser reading serves as well.
  const int clockEvery = budgeted ? 4 : 64;
  while (s.status == SolveStatus::Running) {
    s.iterate();
    if (s.status == SolveStatus::Running && s.iteration % clockEvery == 0 && Clock::now() - started >= budget) {
      s.endSearch(SolveStatus::Timeout,
                  budgeted ? "time budget of " + numberText(limitMs) + " ms spent"
                           : "the limit of " + numberText(kMaxSolveMs / 1000.0) + " s on one solve reached");
    }
  }
  SolveResult result;
  result.status = s.status;
  result.reason = s.reason;
  result.iterations = s.iteration;
  result.restarts = s.restarts;
  const bool converged = s.status == SolveStatus::Converged;
  result.pose = converged ? s.c.point.pose : s.closestPose;
  result.errors = converged ? s.c.errors : s.closestErrors;
  result.error = converged ? s.c.point.error.norm() : s.closestError;
  result.closestPose = result.pose;
  result.closestError = result.error;
  result.lastPose = s.c.point.pose;
  s.step->describe(result);
  result.trace = s.trace;
  return result;
}

StepReport IkSolver::report() const {
  state_->settle();
  return state_->report();
}

void IkSolver::reset() {
  state_->pending = false;
  state_->restart(state_->start);
}

void IkSolver::reset(const std::vector<double>& start) {
  state_->c.model.checkPose(start);
  state_->start = start;
  state_->pending = false;
  state_->restart(start);
}

// The goals are checked in the solver's own buffer (a copy, whose quaternions checking normalises), so a refused set
// leaves the goals in force as they were.
void IkSolver::setGoals(const std::vector<Goal>& goals) {
  State& s = *state_;
  s.incoming = goals;
  checkGoalsForMethod(*s.method, s.c.model, s.incoming);
  s.pendingPose = s.start;
  s.takeGoals();
  s.defer(false);
}

void IkSolver::setGoals(const std::vector<Goal>& goals, const std::vector<double>& pose) {
  State& s = *state_;
  s.c.model.checkPose(pose);
  s.incoming = goals;
  checkGoalsForMethod(*s.method, s.c.model, s.incoming);
  s.pendingPose = pose;  // `pose` may be this solver's own pose(), which takeGoals and settle() would move
  s.takeGoals();
  s.defer(true);
}

// The readers of the state settle a deferred restart first (State is not const through the pointer).
const std::vector<double>& IkSolver::pose() const {
  state_->settle();
  return state_->c.point.pose;
}
SolveStatus IkSolver::status() const {
  state_->settle();
  return state_->status;
}
const std::string& IkSolver::reason() const {
  state_->settle();
  return state_->reason;
}
int IkSolver::iteration() const {
  state_->settle();
  return state_->iteration;
}
std::vector<GoalError> IkSolver::errors() const {
  state_->settle();
  return state_->c.errors;
}
const std::vector<TraceEntry>& IkSolver::trace() const {
  state_->settle();
  return state_->trace;
}
const Model& IkSolver::model() const { return state_->c.model; }
const std::vector<Goal>& IkSolver::goals() const { return state_->c.goals; }
const SolverOptions& IkSolver::options() const { return state_->options; }
const SolverMethodInfo& IkSolver::method() const { return *state_->method; }

const TaskSpace& IkSolver::taskSpace() const { return state_->c.task; }

AppliedInverse IkSolver::appliedInverse(const Eigen::MatrixXd& jacobian) const {
  state_->settle();
  return state_->step->inverse(state_->c, jacobian);
}

std::vector<double> replayTrace(const std::vector<double>& start, const std::vector<TraceEntry>& trace, int count) {
  std::vector<double> pose = start;
  const size_t steps = count < 0 ? trace.size() : std::min(trace.size(), static_cast<size_t>(count));
  for (size_t k = 0; k < steps; ++k) {
    for (size_t i = 0; i < pose.size(); ++i) pose[i] += trace[k].delta[i];
  }
  return pose;
}

}  // namespace ikplay
