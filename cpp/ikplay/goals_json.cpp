// The `targets` and `solver` sections of a scene, read and written.
#include "ikplay/goals_json.hpp"

#include <functional>
#include <utility>

#include "ikplay/json_fields.hpp"

namespace ikplay {
namespace {

Json vec3(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

const char* limitsModeName(LimitsMode mode) {
  switch (mode) {
    case LimitsMode::Off:
      return "off";
    case LimitsMode::Clamp:
      return "clamp";
    case LimitsMode::Nullspace:
      break;
  }
  return "nullspace";
}

// One entry per SolverOptions member: its JSON key, how to read it and how to write it.
struct OptionField {
  const char* key;
  std::function<void(const Json&, const std::string&, SolverOptions&)> read;
  std::function<Json(const SolverOptions&)> write;
};

template <typename T>
OptionField numberField(const char* key, T SolverOptions::*member) {
  return {key,
          [member](const Json& value, const std::string& path, SolverOptions& options) {
            if constexpr (std::is_same_v<T, double>) {
              options.*member = readNumber(value, path);
            } else if constexpr (std::is_same_v<T, bool>) {
              options.*member = readBool(value, path);
            } else {
              const int number = readInteger(value, path);
              // Unsigned members (the seed) would wrap a negative number round silently.
              if (std::is_unsigned_v<T> && number < 0) failField(path, "must be at least 0");
              options.*member = static_cast<T>(number);
            }
          },
          [member](const SolverOptions& options) { return Json(options.*member); }};
}

const std::vector<OptionField>& optionFields() {
  static const std::vector<OptionField> fields = {
      {"method",
       [](const Json& value, const std::string& path, SolverOptions& options) {
         const std::string name = readString(value, path);
         const auto method = solverMethodFromName(name);
         if (!method) failField(path, "unknown solver \"" + name + "\" (allowed: " + solverMethodNames() + ")");
         options.method = *method;
       },
       [](const SolverOptions& options) { return Json(solverMethodName(options.method)); }},
      numberField("positionTolerance", &SolverOptions::positionTolerance),
      numberField("orientationTolerance", &SolverOptions::orientationTolerance),
      numberField("maxIterations", &SolverOptions::maxIterations),
      numberField("timeBudgetMs", &SolverOptions::timeBudgetMs),
      numberField("damping", &SolverOptions::damping),
      numberField("adaptiveDamping", &SolverOptions::adaptiveDamping),
      numberField("adaptiveThreshold", &SolverOptions::adaptiveThreshold),
      numberField("svdCutoff", &SolverOptions::svdCutoff),
      numberField("maxJointStep", &SolverOptions::maxJointStep),
      numberField("maxTargetDistance", &SolverOptions::maxTargetDistance),
      numberField("stepSize", &SolverOptions::stepSize),
      {"nullspaceGains",
       [](const Json& value, const std::string& path, SolverOptions& options) {
         options.nullspaceGains =
             value.is_number() ? std::vector<double>{readNumber(value, path)} : readNumbers(value, path);
       },
       [](const SolverOptions& options) { return Json(options.nullspaceGains); }},
      {"restPose",
       [](const Json& value, const std::string& path, SolverOptions& options) {
         options.restPose = readNumbers(value, path);
       },
       [](const SolverOptions& options) { return Json(options.restPose); }},
      {"limits",
       [](const Json& value, const std::string& path, SolverOptions& options) {
         const std::string name = readString(value, path);
         for (LimitsMode mode : {LimitsMode::Off, LimitsMode::Clamp, LimitsMode::Nullspace}) {
           if (name == limitsModeName(mode)) {
             options.limits = mode;
             return;
           }
         }
         failField(path, "unknown limits mode \"" + name + "\" (allowed: off, clamp, nullspace)");
       },
       [](const SolverOptions& options) { return Json(limitsModeName(options.limits)); }},
      numberField("maxRestarts", &SolverOptions::maxRestarts),
      numberField("seed", &SolverOptions::seed),
      numberField("stallIterations", &SolverOptions::stallIterations),
      numberField("stallTolerance", &SolverOptions::stallTolerance),
      numberField("restartIterations", &SolverOptions::restartIterations),
      numberField("restartTolerance", &SolverOptions::restartTolerance),
      numberField("recordTrace", &SolverOptions::recordTrace),
  };
  return fields;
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
  SolverOptions options;
  for (const auto& item : document.items()) {
    const auto& fields = optionFields();
    const auto match = std::find_if(fields.begin(), fields.end(),
                                    [&](const OptionField& candidate) { return item.key() == candidate.key; });
    if (match == fields.end()) failField(fieldMember(field, item.key()), "unknown key");
    match->read(item.value(), fieldMember(field, item.key()), options);
  }
  return options;
}

std::string writeSolverOptions(const SolverOptions& options) {
  Json document = Json::object();
  for (const OptionField& entry : optionFields()) document[entry.key] = entry.write(options);
  return document.dump();
}

}  // namespace ikplay
