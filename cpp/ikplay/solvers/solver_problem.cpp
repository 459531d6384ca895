// The checks of a solver's inputs, before anything is built (see solver_problem.hpp).
#include "ikplay/solvers/solver_problem.hpp"

#include "ikplay/limits.hpp"

namespace ikplay {

void checkGoalsForMethod(const SolverMethodInfo& method, const Model& model, std::vector<Goal>& goals) {
  if (goals.size() > static_cast<size_t>(kMaxTargets)) {
    throw InvalidInput("targets: at most " + std::to_string(kMaxTargets) + " targets, got " +
                       std::to_string(goals.size()));
  }
  checkGoals(model, goals);
  if (method.maxDof > 0 && model.dof() > method.maxDof) {
    throw InvalidInput("solver.method: " + std::string(method.name) + " takes at most " +
                       std::to_string(method.maxDof) + " joint values (" + method.maxDofWhy + "), the scene has " +
                       std::to_string(model.dof()));
  }
  if (!method.supports.orientation) {
    for (size_t i = 0; i < goals.size(); ++i) {
      if (goals[i].enabled && goals[i].orientation) {
        throw InvalidInput("targets[" + std::to_string(i) + "].quaternion: " + method.name +
                           " solves position goals only");
      }
    }
  }
  if (method.check) method.check(model, goals);
}

const SolverMethodInfo& checkSolverProblem(const Model& model, std::vector<Goal>& goals, const SolverOptions& options,
                                           const std::vector<double>& start) {
  checkSolverOptions(options, model);
  const SolverMethodInfo& method = requireSolverMethod(options.method);
  model.checkPose(start);
  checkGoalsForMethod(method, model, goals);
  return method;
}

}  // namespace ikplay
