// The scene's `targets` and `solver` sections: JSON text to Goals and SolverOptions, with field-path errors.
#pragma once

#include <string>
#include <vector>

#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/solvers/solver_types.hpp"

namespace ikplay {

// `[ { "effector": "hand", "position": [x, y, z], "quaternion": [x, y, z, w], "weight": 1, "enabled": true } ]`.
// `effector` defaults to the model's first; position or quaternion may be absent, not both. Throws InvalidInput:
// "targets[1].effector: unknown effector \"foo\"", "targets[0].quaternion: must have non-zero length".
std::vector<Goal> parseGoals(const Model& model, const std::string& json, const std::string& field = "targets");
std::string writeGoals(const Model& model, const std::vector<Goal>& goals);

// `{ "method": "dls", ...parameters }` with the parameter table's keys (solver_parameters.cpp: SolverOptions' member
// names); limits is "off" | "clamp" | "nullspace"; nullspaceGains a number or an array. Absent keys keep the method's
// defaults (defaultSolverOptions); an unknown key is an error. Throws InvalidInput:
// "solver.method: unknown solver \"x\" (allowed: analytic2, ...)". Ranges are checked by checkSolverOptions.
SolverOptions parseSolverOptions(const std::string& json, const std::string& field = "solver");
std::string writeSolverOptions(const SolverOptions& options);
// The method table as JSON: [{ name, label, summary, formulas, supports: {...}, parameters: [{ name, label, doc,
// kind, default, min, max, positive, slider: [min, max, step], choices? }] }], for the bindings and the CLI's help.
std::string solverMethodsJson();

}  // namespace ikplay
