// Everything a solver's inputs must satisfy, checked in one place before a solver is built or changed: the options
// against the model, the start pose, the goals against the method (what it solves, how many, how many joints it
// takes). A solver that passed these does not throw while it is made or runs,
// so in WebAssembly, where the numeric code is compiled without exception support (CMakeLists.txt), no exception
// ever crosses a frame that could not free what it holds.
#pragma once

#include <string>
#include <vector>

#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/solvers/solver_method.hpp"
#include "ikplay/solvers/solver_types.hpp"

namespace ikplay {

// Throws InvalidInput naming the field: "solver.<name>: ...", "pose[2]: ...", "targets[0].quaternion: ...". Returns
// the method. Normalises the goals' quaternions.
const SolverMethodInfo& checkSolverProblem(const Model& model, std::vector<Goal>& goals, const SolverOptions& options,
                                           const std::vector<double>& start);
// The goals for `method` on `model` ("targets: at most 100 targets", "targets[1].quaternion: ccd solves position
// goals only", the method's own needs).
void checkGoalsForMethod(const SolverMethodInfo& method, const Model& model, std::vector<Goal>& goals);
}  // namespace ikplay
