// The solver's vocabulary: options with their defaults, stop statuses, and what a step and a solve report.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ikplay/goals.hpp"

namespace ikplay {

enum class SolveStatus {
  Running,        // not stopped yet
  Converged,      // every enabled goal within tolerance
  Unreachable,    // no pose does better, with evidence (see the README's status rules): the closest approach is kept
  Stalled,        // stopped at a local minimum that is not the closest approach the evidence allows
  Diverged,       // the error grew over a whole window
  MaxIterations,  // iteration limit reached while still improving
  Singular,       // no step possible (singular J for pinv, zero step away from the goals)
  Timeout,        // time budget spent
};

constexpr std::pair<SolveStatus, const char*> kSolveStatusNames[] = {
    {SolveStatus::Running, "running"},         {SolveStatus::Converged, "converged"},
    {SolveStatus::Unreachable, "unreachable"}, {SolveStatus::Stalled, "stalled"},
    {SolveStatus::Diverged, "diverged"},       {SolveStatus::MaxIterations, "max-iterations"},
    {SolveStatus::Singular, "singular"},       {SolveStatus::Timeout, "timeout"},
};
const char* statusName(SolveStatus status);

enum class LimitsMode {
  Off,        // joint limits ignored
  Clamp,      // every step clamped into the limits
  Nullspace,  // overshooting joints pushed back through the null space, then clamped
};

constexpr std::pair<LimitsMode, const char*> kLimitsModeNames[] = {
    {LimitsMode::Off, "off"}, {LimitsMode::Clamp, "clamp"}, {LimitsMode::Nullspace, "nullspace"}};

// Every parameter with its default (solver_parameters.cpp documents each; a method's own defaults may differ, see
// defaultSolverOptions). Parameters a method does not use are ignored by it.
struct SolverOptions {
  std::string method = "dls";          // a name of the method table (solver_methods.cpp)
  double positionTolerance = 1e-5;     // scene units, per goal
  double orientationTolerance = 1e-5;  // radians, per goal
  int maxIterations = 200;
  double timeBudgetMs = 0.0;  // 0: no time limit
  double damping = 0.1;
  // lm: the initial damping of a warm start (a start pose given with the goals, believed close to their solution).
  double warmStartDamping = 1e-3;
  bool adaptiveDamping = false;
  double adaptiveThreshold = 0.1;
  double svdCutoff = 1e-6;
  double maxJointStep = 0.7853981633974483;  // pi / 4, Buss and Kim's gamma_max
  double maxTargetDistance = -1.0;           // -1: automatic, a quarter of the chain's reach; 0: off
  double stepSize = 1.0;
  std::vector<double> nullspaceGains;
  std::vector<double> restPose;
  LimitsMode limits = LimitsMode::Clamp;
  int maxRestarts = 100;
  std::uint64_t seed = 1;
  int stallIterations = 10;
  double stallTolerance = 1e-6;
  int restartIterations = 3;
  double restartTolerance = 0.03;
  double trustRadius = 0.5;
  double settleTolerance = 1e-6;  // with a null-space bias: converged once the goals hold and |dq| is this small
  bool recordTrace = false;
};

// What one iteration did.
struct StepReport {
  int iteration = 0;  // 1 for the first step
  SolveStatus status = SolveStatus::Running;
  std::vector<GoalError> errors;  // per goal, at the pose after the step
  double error = 0.0;             // norm of the stacked weighted error after the step
  std::vector<double> delta;      // the change of the pose this step made (after clamping)
  double stepNorm = 0.0;          // |delta|
  double damping = 0.0;           // lambda used (dls; lm: mu), 0 for undamped methods
  // Of the Jacobian over the task directions (task_space.hpp) where the step started; empty for methods without J.
  std::vector<double> singularValues;
  std::vector<int> jointsAtLimit;  // pose indices at a limit after the step
  bool restarted = false;          // lm: this step jumped to a random pose
  std::string reason;              // why the solver stopped, in words (empty while running)
  double closestError = 0.0;       // the smallest error seen so far (solve() returns that pose)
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
  std::string reason;             // why it stopped, in words
  std::vector<double> pose;       // the closest approach seen: the pose of the smallest error (the last when converged)
  std::vector<GoalError> errors;  // at `pose`
  double error = 0.0;
  std::vector<double> closestPose;  // the same as pose (kept for readers of the first release)
  double closestError = 0.0;
  std::vector<double> lastPose;                // the last iterate (solver.pose()), where stepping on would continue
  std::vector<std::vector<double>> solutions;  // analytic2: both elbows; pose is the first (or the nearest)
  std::vector<double> nearestReachable;        // analytic2 when unreachable: the nearest reachable point (x, y, z)
  std::vector<TraceEntry> trace;               // when options.recordTrace (also holds the steps taken by step())
};

}  // namespace ikplay
