// The `targets` and `solver` sections of a scene, read and written.
#include "ikplay/goals_json.hpp"

#include <climits>
#include <type_traits>
#include <utility>
#include <variant>

#include "ikplay/enum_names.hpp"
#include "ikplay/json_reader.hpp"
#include "ikplay/limits.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {

using namespace json;

namespace {

Json vec3(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

// Reads a parameter's value by the type of its SolverOptions member. Ranges are the table's (checkSolverOptions);
// here only what the member could not hold is refused.
struct ReadMember {
  const Json& value;
  const std::string& path;
  SolverOptions& options;
  void operator()(double SolverOptions::*m) const { options.*m = readNumber(value, path); }
  void operator()(int SolverOptions::*m) const {
    const double number = readWholeNumber(value, path);
    if (number < INT_MIN || number > INT_MAX)
      fail(path, "must be an integer from -2147483648 to 2147483647, got " + describe(value));
    options.*m = static_cast<int>(number);
  }
  void operator()(bool SolverOptions::*m) const { options.*m = readBool(value, path); }
  void operator()(std::uint64_t SolverOptions::*m) const {
    const double number = readWholeNumber(value, path);
    // An unsigned member would wrap a negative number round silently.
    if (number < 0) fail(path, "must be at least 0, got " + describe(value));
    options.*m = static_cast<std::uint64_t>(number);
  }
  void operator()(LimitsMode SolverOptions::*m) const {
    options.*m = readEnum(value, path, "limits mode", kLimitsModeNames);
  }
  // One number stands for every joint (nullspaceGains).
  void operator()(std::vector<double> SolverOptions::*m) const {
    if (!value.is_number() && !value.is_array())
      fail(path, "must be a number or an array of numbers, got " + describe(value));
    options.*m = value.is_number() ? std::vector<double>{readNumber(value, path)} : readNumbers(value, path);
  }
};

// The solver section's keys: the method and every parameter of the table.
const std::vector<const char*>& solverKeys() {
  static const std::vector<const char*> keys = [] {
    std::vector<const char*> list = {"method"};
    for (const SolverParameter& p : solverParameters()) list.push_back(p.name);
    return list;
  }();
  return keys;
}

struct WriteMember {
  const SolverOptions& options;
  Json operator()(LimitsMode SolverOptions::*m) const { return enumName(kLimitsModeNames, options.*m); }
  template <typename T>
  Json operator()(T SolverOptions::*m) const {
    return Json(options.*m);
  }
};

Json parameterJson(const SolverParameter& p, const SolverOptions& defaults) {
  Json out = {{"name", p.name},         {"label", p.label},
              {"doc", p.doc},           {"default", std::visit(WriteMember{defaults}, p.member)},
              {"min", p.min},           {"max", p.max},
              {"positive", p.positive}, {"slider", Json::array({p.sliderMin, p.sliderMax, p.sliderStep})}};
  std::visit(
      [&](auto member) {
        using T = std::decay_t<decltype(defaults.*member)>;  // defaults is const: the member type without const
        if constexpr (std::is_same_v<T, bool>) {
          out["kind"] = "boolean";
        } else if constexpr (std::is_same_v<T, LimitsMode>) {
          out["kind"] = "choice";
          Json choices = Json::array();
          for (const auto& entry : kLimitsModeNames) choices.push_back(entry.second);
          out["choices"] = choices;
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          out["kind"] = "numbers";
        } else if constexpr (std::is_same_v<T, double>) {
          out["kind"] = "number";
        } else {
          out["kind"] = "integer";
        }
      },
      p.member);
  return out;
}

}  // namespace

Goal readGoal(const Model& model, const Json& value, const std::string& path) {
  const JsonObject object(value, path, {"effector", "position", "quaternion", "weight", "enabled"});
  if (model.effectors.empty()) fail(path, "the scene has no effectors");
  Goal goal;
  if (const Json* effector = object.find("effector")) {
    const std::string name = readString(*effector, object.path("effector"));
    goal.effector = model.findEffector(name);
    if (goal.effector < 0) fail(object.path("effector"), "unknown effector " + describe(name));
  }
  if (const Json* position = object.find("position")) goal.position = readVec3(*position, object.path("position"));
  if (const Json* quaternion = object.find("quaternion")) {
    const std::vector<double> q = readNumbers(*quaternion, object.path("quaternion"), 4);
    goal.orientation = glm::dquat(q[3], q[0], q[1], q[2]);
  }
  if (!goal.position && !goal.orientation) fail(path, "needs a position or a quaternion");
  if (const Json* weight = object.find("weight")) goal.weight = readNumber(*weight, object.path("weight"));
  if (const Json* enabled = object.find("enabled")) goal.enabled = readBool(*enabled, object.path("enabled"));
  checkGoal(model, goal, path);
  return goal;
}

std::vector<Goal> readGoals(const Model& model, const Json& value, const std::string& path) {
  readArray(value, path, kMaxTargets, "targets");
  std::vector<Goal> goals;
  for (size_t i = 0; i < value.size(); ++i) goals.push_back(readGoal(model, value[i], element(path, i)));
  return goals;
}

std::vector<Goal> parseGoals(const Model& model, const std::string& json, const std::string& field) {
  return readGoals(model, *Document(parseJson(json, field, field)), field);
}

std::string writeGoals(const Model& model, const std::vector<Goal>& goals) {
  Json document = Json::array();
  for (const Goal& goal : goals) {
    Json entry = {{"effector", model.effectors[goal.effector].name}};
    if (goal.position) entry["position"] = vec3(*goal.position);
    if (goal.orientation) {
      const glm::dquat& q = *goal.orientation;
      entry["quaternion"] = Json::array({q.x, q.y, q.z, q.w});
    }
    entry["weight"] = goal.weight;
    entry["enabled"] = goal.enabled;
    document.push_back(entry);
  }
  return document.dump();
}

SolverOptions readSolverOptions(const Json& value, const std::string& path) {
  const JsonObject object(value, path, solverKeys());
  // The method first: its own defaults apply to every key not given.
  std::string method = SolverOptions{}.method;
  if (const Json* name = object.find("method")) method = readChoice(*name, object.path("method"), solverMethodNames());
  requireSolverMethod(method, object.path("method"));
  SolverOptions options = defaultSolverOptions(method);
  for (const auto& item : value.items()) {
    if (item.key() == "method") continue;
    std::visit(ReadMember{item.value(), object.path(item.key()), options}, findSolverParameter(item.key())->member);
  }
  checkSolverOptions(options, path);
  return options;
}

SolverOptions parseSolverOptions(const std::string& json, const std::string& field) {
  return readSolverOptions(*Document(parseJson(json, field, field)), field);
}

std::string writeSolverOptions(const SolverOptions& options) {
  Json document = {{"method", options.method}};
  for (const SolverParameter& p : solverParameters()) document[p.name] = std::visit(WriteMember{options}, p.member);
  return document.dump();
}

std::string solverMethodsJson() {
  Json methods = Json::array();
  for (const SolverMethodInfo* method : solverMethods()) {
    const SolverOptions defaults = defaultSolverOptions(method->name);
    const MethodSupport& s = method->supports;
    Json parameters = Json::array();
    for (const char* name : commonSolverParameters())
      parameters.push_back(parameterJson(*findSolverParameter(name), defaults));
    for (const char* name : method->parameters)
      parameters.push_back(parameterJson(*findSolverParameter(name), defaults));
    methods.push_back({{"name", method->name},
                       {"label", method->label},
                       {"summary", method->summary},
                       {"formulas", method->formulas},
                       {"supports",
                        {{"jacobian", s.jacobian},
                         {"orientation", s.orientation},
                         {"multipleEffectors", s.multipleEffectors},
                         {"limits", s.limits},
                         {"nullspace", s.nullspace},
                         {"velocityStep", s.velocityStep},
                         {"restarts", s.restarts}}},
                       {"parameters", parameters}});
  }
  return methods.dump();
}

}  // namespace ikplay
