// Scene JSON, format "ikplay-scene" version 1: reading with validation errors that name the field path, and writing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ikplay/dh.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

// A scene as written: either `links` or a `dh` table, plus effectors. Later sections (targets, solver) join here.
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
  // Sections a later format revision defines, kept as compact JSON text (empty when absent) so they round-trip.
  std::string targetsJson;
  std::string solverJson;
};

// Checks everything one field decides (types, unknown keys, ranges, zero axes, limit order) and throws InvalidInput:
// "scene: invalid JSON at line 1, column 7: ..." or "<field path>: <what is wrong>".
Scene parseScene(const std::string& json);
// Validates what needs several fields (parents, cycles, duplicate names, effector links) and builds the tree, links
// sorted parent before child and the pose in the scene's joint order.
Model buildModel(const Scene& scene);
// Full double precision, so parseScene reads it back to the same model.
std::string writeScene(const Scene& scene);

}  // namespace ikplay
