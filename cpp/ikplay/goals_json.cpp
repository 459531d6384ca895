// The `targets` and `solver` sections of a scene, read and written.
#include "ikplay/goals_json.hpp"

#include <type_traits>
#include <utility>
#include <variant>

#include "ikplay/enum_names.hpp"
#include "ikplay/json_fields.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {
namespace {

Json vec3(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

// Reads and writes a parameter's value by the type of its SolverOptions member.
struct ReadMember {
  const Json& value;
  const std::string& path;
  SolverOptions& options;
  void operator()(double SolverOptions::*m) const { options.*m = readNumber(value, path); }
  void operator()(int SolverOptions::*m) const { options.*m = readInteger(value, path); }
  void operator()(bool SolverOptions::*m) const { options.*m = readBool(value, path); }
  void operator()(std::uint64_t SolverOptions::*m) const {
    const int number = readInteger(value, path);
    // An unsigned member would wrap a negative number round silently.
    if (number < 0) failField(path, "must be at least 0");
    options.*m = static_cast<std::uint64_t>(number);
  }
  void operator()(LimitsMode SolverOptions::*m) const {
    const std::string name = readString(value, path);
    const std::optional<LimitsMode> mode = enumFromName(kLimitsModeNames, name);
    if (!mode) failField(path, "unknown limits mode \"" + name + "\" (allowed: " + enumNames(kLimitsModeNames) + ")");
    options.*m = *mode;
  }
  // One number stands for every joint (nullspaceGains).
  void operator()(std::vector<double> SolverOptions::*m) const {
    options.*m = value.is_number() ? std::vector<double>{readNumber(value, path)} : readNumbers(value, path);
  }
};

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
        using T = std::remove_reference_t<decltype(defaults.*member)>;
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
  requireObject(value, path);
  rejectUnknownKeys(value, path, {"effector", "position", "quaternion", "weight", "enabled"});
  if (model.effectors.empty()) failField(path, "the scene has no effectors");
  Goal goal;
  if (value.contains("effector")) {
    const std::string name = readString(value["effector"], path + ".effector");
    goal.effector = model.findEffector(name);
    if (goal.effector < 0) failField(path + ".effector", "unknown effector \"" + name + "\"");
  }
  if (value.contains("position")) goal.position = readVec3(value["position"], path + ".position");
  if (value.contains("quaternion")) {
    const std::vector<double> q = readNumbers(value["quaternion"], path + ".quaternion");
    if (q.size() != 4) failField(path + ".quaternion", "must hold 4 numbers [x, y, z, w]");
    goal.orientation = glm::dquat(q[3], q[0], q[1], q[2]);
  }
  if (!goal.position && !goal.orientation) failField(path, "needs a position or a quaternion");
  if (value.contains("weight")) goal.weight = readNumber(value["weight"], path + ".weight");
  if (value.contains("enabled")) goal.enabled = readBool(value["enabled"], path + ".enabled");
  return goal;
}

std::vector<Goal> parseGoals(const Model& model, const std::string& json, const std::string& field) {
  const Json document = parseJsonText(json, field);
  requireArray(document, field);
  std::vector<Goal> goals;
  for (size_t i = 0; i < document.size(); ++i) goals.push_back(readGoal(model, document[i], fieldElement(field, i)));
  checkGoals(model, goals, field);
  return goals;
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

SolverOptions parseSolverOptions(const std::string& json, const std::string& field) {
  const Json document = parseJsonText(json, field);
  requireObject(document, field);
  // The method first: its own defaults apply to every key not given.
  std::string method = SolverOptions{}.method;
  if (document.contains("method")) method = readString(document["method"], fieldMember(field, "method"));
  requireSolverMethod(method, fieldMember(field, "method"));
  SolverOptions options = defaultSolverOptions(method);
  for (const auto& item : document.items()) {
    if (item.key() == "method") continue;
    const SolverParameter* parameter = findSolverParameter(item.key());
    if (!parameter) failField(fieldMember(field, item.key()), "unknown key");
    std::visit(ReadMember{item.value(), fieldMember(field, item.key()), options}, parameter->member);
  }
  return options;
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
                         {"velocityStep", s.velocityStep}}},
                       {"parameters", parameters}});
  }
  return methods.dump();
}

}  // namespace ikplay
