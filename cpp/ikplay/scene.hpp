// Scene JSON, format "ikplay-scene" version 1: reading with validation errors that name the field path, and writing.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ikplay/dh.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

// A scene as written: either `links` or a `dh` table, plus effectors, and the targets and solver sections.
// "mimic": {"link": <name>, "multiplier": m, "offset": o}: the joint follows the joint of link <name>.
struct MimicSpec {
  std::string link;
  double multiplier = 1.0;
  double offset = 0.0;
};

struct LinkSpec {
  std::string name;
  std::string parent;  // empty: attached to the root
  glm::dvec3 xyz{0.0};
  glm::dvec3 rpy{0.0};
  JointType type = JointType::Fixed;
  glm::dvec3 axis{0.0, 0.0, 1.0};  // as written (not normalised)
  std::optional<JointLimits> limits;
  std::optional<double> value;
  double pitch = 0.0;  // helical
  // A complex joint ("spherical": Rx Ry Rz; "universal": about axis, then axis2), built by Model's builders as
  // 1-DOF revolute joints on zero-length links and recorded in Model::complexJoints; empty for a 1-DOF joint.
  std::string complex;
  glm::dvec3 axis2{0.0, 1.0, 0.0};
  std::optional<MimicSpec> mimic;
};

struct EffectorSpec {
  std::string name;
  std::string link;
  glm::dvec3 offset{0.0};
};

struct Scene {
  std::string name;
  glm::dvec3 rootPosition{0.0};
  glm::dquat rootQuaternion{1.0, 0.0, 0.0, 0.0};
  std::vector<LinkSpec> links;
  std::optional<DhChain> dh;
  std::vector<EffectorSpec> effectors;  // for a dh scene: those besides the automatic "tool"
  // The targets and solver sections as compact JSON text (empty when absent), kept as written so they round-trip.
  // parseScene checks the solver section, buildModel the targets (they name effectors) and the solver's per-joint
  // lists; goals_json reads them.
  std::string targetsJson;
  std::string solverJson;
};

// Checks everything one field decides (JSON syntax, duplicate keys, types, unknown keys, ranges, zero axes, limit
// order, the solver section's parameters) and throws InvalidInput:
// "scene: invalid JSON at line 1, column 7: ..." or "<field path>: <what is wrong>".
Scene parseScene(const std::string& json);
// The same for a scene inside a larger document already parsed by json_reader: its fields are named "<path>.links[0]"
// (path "scene" in a benchmark set; "" for a document of its own).
Scene readScene(const nlohmann::ordered_json& value, const std::string& path);
// Validates what needs several fields (parents, cycles, duplicate names, effector links, the targets' effectors, the
// solver section's per-joint lists) and builds the tree, links sorted parent before child and the pose in the
// scene's joint order. `path` as for readScene.
Model buildModel(const Scene& scene, const std::string& path = "");
// Full double precision, so parseScene reads it back to the same model.
std::string writeScene(const Scene& scene);

}  // namespace ikplay
