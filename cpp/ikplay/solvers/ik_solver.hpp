// The IK solver with a step-by-step API: one object per problem (model, goals, options, start pose) that runs one
// iteration per step() or iterates to a stop with solve(), for every method, with a recorded trace.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

enum class SolverMethod {
  Analytic2,  // closed form for the planar two-link arm (lecture); both elbows
  Transpose,  // dq = alpha J^T e with Buss's alpha = <e, J J^T e> / |J J^T e|^2
  Pinv,       // J^-1 by LU when square; J^T (J J^T)^-1 by LU when redundant; (J^T J)^-1 J^T when over-determined
  PinvSvd,    // pseudoinverse by SVD, singular values below svdCutoff * sigma_max dropped
  Dls,        // damped least squares J^T (J J^T + lambda^2 I)^-1 e, fixed or adaptive lambda
  Sdls,       // selectively damped least squares (Buss and Kim 2005)
  Lm,         // Levenberg-Marquardt, Nielsen's damping rule, projected onto the limits, random restarts
  Ccd,        // cyclic coordinate descent: one sweep, leaf to root, per iteration
  Fabrik,     // FABRIK on joint positions, then joint values fitted root to leaf; position goals only
};

// The names the scene's solver.method, the command line and JS use: "analytic2", "transpose", "pinv", "pinv-svd",
// "dls", "sdls", "lm", "ccd", "fabrik".
const char* solverMethodName(SolverMethod method);
std::optional<SolverMethod> solverMethodFromName(const std::string& name);
// "analytic2, transpose, ..." for error messages.
std::string solverMethodNames();

enum class SolveStatus {
  Running,        // not stopped yet
  Converged,      // every enabled goal within tolerance
  Unreachable,    // stalled short of the goals: the closest approach is reported
  MaxIterations,  // iteration limit reached while still improving
  Singular,       // no step possible (singular J for pinv, zero step away from the goals)
  Timeout,        // time budget spent
};

// "running", "converged", "unreachable", "max-iterations", "singular", "timeout".
const char* statusName(SolveStatus status);

enum class LimitsMode {
  Off,        // joint limits ignored
  Clamp,      // every step clamped into the limits
  Nullspace,  // overshooting joints pushed back through the null space, then clamped
};

// Every parameter with its default. Parameters a method does not use are ignored by it.
struct SolverOptions {
  SolverMethod method = SolverMethod::Dls;
  double positionTolerance = 1e-5;     // scene units, per goal
  double orientationTolerance = 1e-5;  // radians, per goal
  int maxIterations = 200;
  double timeBudgetMs = 0.0;  // 0: no time limit
  // dls: lambda (the adaptive rule's largest lambda). lm: the initial damping relative to max diag(J^T J).
  double damping = 0.1;
  // dls: lambda^2 = damping^2 (1 - (sigma_min / adaptiveThreshold)^2) below the threshold, 0 above it
  // (Nakamura-Hanafusa / Chiaverini), so damping only acts near a singularity.
  bool adaptiveDamping = false;
  double adaptiveThreshold = 0.1;
  double svdCutoff = 1e-6;         // pinv-svd, sdls; pinv: below it J counts as singular (relative to sigma_max)
  double maxJointStep = 0.0;       // largest |dq_i| per iteration (the step is scaled down); 0: no clamp
  double maxTargetDistance = 0.0;  // position error per goal clamped to this length before solving; 0: no clamp
  double stepSize = 1.0;           // Euler step h: q <- q + h dq
  // Null-space bias z = gains * (restPose - q), added as (I - J+ J) z: empty or all 0 is off; one value applies to
  // every joint, otherwise one per joint. With a bias, converged also needs the motion to settle: |dq| at most
  // orientationTolerance.
  std::vector<double> nullspaceGains;
  std::vector<double> restPose;  // empty: the middle of each joint's limits (0 for joints without limits)
  LimitsMode limits = LimitsMode::Clamp;
  int maxRestarts = 100;   // lm: restarts from a random pose within the limits after a stall
  std::uint64_t seed = 1;  // the restarts' random generator (deterministic)
  // Progress is judged over windows of stallIterations: a window whose error falls by less than the fraction
  // stallTolerance has stalled (the search ends unreachable). lm restarts instead, already when a window of
  // restartIterations accepted trials falls by less than restartTolerance, since a fresh start is cheaper than
  // crawling: a search bound for a solution gains far more than that, one bound for a limit or a local minimum
  // does not. Its rejected trials only raise the damping, so they do not count. restartTolerance 0.03 rather than
  // 0.1: on PUMA 560 a window falling by 3-10 % was more often still bound for a solution than for a limit, and
  // restarting it cost more (mean iterations per target 25.7 -> 24.3, restarts 1.13 -> 0.93; UR5, iiwa unchanged).
  int stallIterations = 10;
  double stallTolerance = 1e-6;
  int restartIterations = 3;
  double restartTolerance = 0.03;
  bool recordTrace = false;  // solve() records a TraceEntry per iteration
};

// What one iteration did.
struct StepReport {
  int iteration = 0;  // 1 for the first step
  SolveStatus status = SolveStatus::Running;
  std::vector<GoalError> errors;       // per goal, at the pose after the step
  double error = 0.0;                  // norm of the stacked weighted error after the step
  std::vector<double> delta;           // the change of the pose this step made (after clamping)
  double stepNorm = 0.0;               // |delta|
  double damping = 0.0;                // lambda used (dls, sdls: 0, lm: mu), 0 for undamped methods
  std::vector<double> singularValues;  // of the stacked Jacobian where the step started (empty for ccd, fabrik)
  std::vector<int> jointsAtLimit;      // pose indices at a limit after the step
  bool restarted = false;              // lm: this step jumped to a random pose
};

struct TraceEntry {
  int iteration = 0;
  std::vector<double> pose;  // after the step
  std::vector<double> delta;
  std::vector<GoalError> errors;
  double error = 0.0;
  double stepNorm = 0.0;
};

struct SolveResult {
  SolveStatus status = SolveStatus::Running;
  int iterations = 0;
  int restarts = 0;
  std::vector<double> pose;       // where the solver stopped (pose())
  std::vector<GoalError> errors;  // at `pose`
  double error = 0.0;
  std::vector<double> closestPose;  // the closest approach seen (equal to pose when converged)
  double closestError = 0.0;
  std::vector<std::vector<double>> solutions;  // analytic2: both elbows; pose is the first (or the nearest)
  std::vector<double> nearestReachable;        // analytic2 when unreachable: the nearest reachable point (x, y, z)
  std::vector<TraceEntry> trace;               // when options.recordTrace (also holds the steps taken by step())
};

// One IK problem. Holds its own copy of the model, so it outlives whatever it was built from; all workspace is
// allocated at construction, so iterating does not allocate (except reports and the trace).
class IkSolver {
 public:
  // Throws InvalidInput for bad goals ("targets[i]..."), options ("solver.<name>") or start pose ("pose: ..."),
  // and for analytic2 on a model that is not a planar two-link arm.
  IkSolver(Model model, std::vector<Goal> goals, SolverOptions options, std::vector<double> start);
  ~IkSolver();
  IkSolver(IkSolver&&) noexcept;
  IkSolver& operator=(IkSolver&&) noexcept;

  // Exactly one iteration; once stopped, returns the stop status with a zero step.
  StepReport step();
  // Iterates from the current state until a stop; the time budget counts from this call.
  SolveResult solve();
  // Back to the start pose (or a new one): iteration 0, trace cleared, random generator reseeded.
  void reset();
  void reset(const std::vector<double>& start);
  // New goals for the same model (e.g. the next benchmark target); resets to the start pose.
  void setGoals(std::vector<Goal> goals);

  const std::vector<double>& pose() const;
  SolveStatus status() const;
  int iteration() const;
  std::vector<GoalError> errors() const;  // at the current pose
  const std::vector<TraceEntry>& trace() const;
  const Model& model() const;
  const std::vector<Goal>& goals() const;
  const SolverOptions& options() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The pose after the first `count` trace entries (all when count < 0), applying their deltas to `start`:
// replays a recording to the pose the solver had then (to rounding).
std::vector<double> replayTrace(const std::vector<double>& start, const std::vector<TraceEntry>& trace, int count = -1);

}  // namespace ikplay
