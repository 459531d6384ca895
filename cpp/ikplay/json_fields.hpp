// Reading typed JSON fields with errors that name the field path, for the sections the solvers add (targets,
// solver, benchmark sets).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

using Json = nlohmann::ordered_json;

// Throws InvalidInput "<path>: invalid JSON ..." for text that does not parse.
Json parseJsonText(const std::string& text, const std::string& path);
[[noreturn]] void failField(const std::string& path, const std::string& problem);
std::string fieldMember(const std::string& path, const std::string& key);
std::string fieldElement(const std::string& path, size_t index);

const Json& requireObject(const Json& value, const std::string& path);
const Json& requireArray(const Json& value, const std::string& path);
// Finite and at most kMaxMagnitude in magnitude.
double readNumber(const Json& value, const std::string& path);
std::vector<double> readNumbers(const Json& value, const std::string& path);  // any length
glm::dvec3 readVec3(const Json& value, const std::string& path);
int readInteger(const Json& value, const std::string& path);
bool readBool(const Json& value, const std::string& path);
std::string readString(const Json& value, const std::string& path);
// Throws for the first key of `object` not in `allowed`.
void rejectUnknownKeys(const Json& object, const std::string& path, const std::vector<std::string>& allowed);
// One target: `{ "effector", "position", "quaternion", "weight", "enabled" }` (defined in goals_json.cpp).
Goal readGoal(const Model& model, const Json& value, const std::string& path);

}  // namespace ikplay
