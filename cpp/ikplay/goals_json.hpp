// The scene's `targets` and `solver` sections: JSON text to Goals and SolverOptions, with field-path errors.
#pragma once

#include <nlohmann/json_fwd.hpp>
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
// The same from a document already parsed by json_reader (a scene's or a benchmark set's section at `path`).
std::vector<Goal> readGoals(const Model& model, const nlohmann::ordered_json& value, const std::string& path);
// One target object, checked (checkGoal) and its quaternion normalised.
Goal readGoal(const Model& model, const nlohmann::ordered_json& value, const std::string& path);
std::string writeGoals(const Model& model, const std::vector<Goal>& goals);

// `{ "method": "dls", ...parameters }` with the parameter table's keys (solver_parameters.cpp: SolverOptions' member
// names); limits is "off" | "clamp" | "nullspace"; nullspaceGains a number or an array. Absent keys keep the method's
// defaults (defaultSolverOptions); an unknown key is an error. Everything the section says on its own is checked
// here, each parameter's range included; what needs the model (per-joint lists) is checked by checkSolverOptions.
// Throws InvalidInput: "solver.method: unknown solver \"x\" (allowed: analytic2, ...)",
// "solver.maxIterations: must be a finite number >= 1 and <= 1000000000".
SolverOptions parseSolverOptions(const std::string& json, const std::string& field = "solver");
SolverOptions readSolverOptions(const nlohmann::ordered_json& value, const std::string& path);
std::string writeSolverOptions(const SolverOptions& options);
// The method table as JSON: [{ name, label, summary, formulas, supports: {...}, parameters: [{ name, label, doc,
// kind, default, min, max, positive, slider: [min, max, step], choices? }] }], for the bindings and the CLI's help.
std::string solverMethodsJson();

}  // namespace ikplay
