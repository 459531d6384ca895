// The IK solver with a step-by-step API: one object per problem (model, goals, options, start pose) that runs one
// iteration per step() or iterates to a stop with solve(), for every method of the table (solver_method.hpp), with
// the stop rules, the closest approach and a recorded trace.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/solvers/solver_method.hpp"
#include "ikplay/solvers/solver_types.hpp"
#include "ikplay/task_space.hpp"

namespace ikplay {

// The stop rules, after every iteration (README, "Statuses"):
//  - converged: every enabled goal within tolerance; with a null-space bias also the self-motion settled (a step of
//    at most settleTolerance);
//  - unreachable: the method proved it (analytic2), or the search stopped (stalled, diverged, out of restarts, at the
//    iteration or time limit) and the evidence of reach_evidence.hpp holds;
//  - stalled: a window of stallIterations iterations lowered the error by less than stallTolerance, or the method
//    can make no further progress, without that evidence;
//  - diverged: a window ended with an error more than 10 % larger than it began with;
//  - singular: no step can be solved at this pose (pinv's LU on a singular J, a vanishing step);
//  - max-iterations, timeout: the limits, while still improving.
// With a time budget, every method that does not restart by itself (all but lm) starts again from a random pose
// when a search ends stalled, diverged, singular or at its iteration limit, while maxRestarts lasts; the solve then
// ends at the budget (unreachable with the evidence, else timeout) or out of restarts.
class IkSolver {
 public:
  // Throws InvalidInput for bad goals ("targets[i]..."), options ("solver.<name>"), start pose ("pose: ..."), and
  // for a problem the method cannot take (analytic2 on a model that is not a planar two-link arm).
  IkSolver(Model model, std::vector<Goal> goals, SolverOptions options, std::vector<double> start);
  ~IkSolver();
  IkSolver(IkSolver&&) noexcept;
  IkSolver& operator=(IkSolver&&) noexcept;

  // Exactly one iteration; once stopped, returns the stop status with a zero step.
  StepReport step();
  // Iterates from the current state until a stop; the time budget counts from this call. The result's pose is the
  // closest approach seen; pose() stays at the last iterate.
  SolveResult solve();
  // Where the solver stands without iterating (iteration 0 after a reset): errors, error, singular values.
  StepReport report() const;
  // Back to the start pose (or a new one): iteration 0, trace cleared, random generator reseeded.
  void reset();
  void reset(const std::vector<double>& start);
  // New goals for the same model (e.g. the next benchmark target); resets to the start pose. Checked first: a
  // refused set leaves the solver as it was. Goals of the shape in force (the same effectors, parts, weights and
  // switches) are copied into the solver's buffers without allocating.
  void setGoals(const std::vector<Goal>& goals);
  // New goals, continuing from `pose` (e.g. a target dragged while playing); checked first.
  void setGoals(const std::vector<Goal>& goals, const std::vector<double>& pose);

  const std::vector<double>& pose() const;
  SolveStatus status() const;
  const std::string& reason() const;
  int iteration() const;
  std::vector<GoalError> errors() const;  // at the current pose
  const std::vector<TraceEntry>& trace() const;
  const Model& model() const;
  const std::vector<Goal>& goals() const;
  const SolverOptions& options() const;
  const SolverMethodInfo& method() const;
  // The directions the goals can move in (a planar chain's plane), over which the figures are computed: the step
  // reports' singular values are those of taskSpace().projection * J.
  const TaskSpace& taskSpace() const;
  // The matrix the method applies to the error at `jacobian` in its current state (for display).
  AppliedInverse appliedInverse(const Eigen::MatrixXd& jacobian) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The pose after the first `count` trace entries (all when count < 0), applying their deltas to `start`:
// replays a recording to the pose the solver had then (to rounding).
std::vector<double> replayTrace(const std::vector<double>& start, const std::vector<TraceEntry>& trace, int count = -1);

}  // namespace ikplay
