// embind layer for scenes: parse and validate a scene, describe its tree, run forward kinematics in bulk.
#include <emscripten/bind.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/pose.hpp"
#include "ikplay/scene.hpp"
#include "js_interop.hpp"
#include "scene_model.hpp"

namespace ikplay::wasm {

using emscripten::val;

val packTransforms(const std::vector<Transform>& transforms) {
  std::vector<double> packed;
  packed.reserve(transforms.size() * 7);
  for (const Transform& t : transforms) {
    const glm::dquat q = quaternionFromRotation(t.rotation);
    packed.insert(packed.end(), {t.translation.x, t.translation.y, t.translation.z, q.x, q.y, q.z, q.w});
  }
  return toFloat64Array(packed);
}

std::vector<double> poseArgument(const Model& model, const val& pose, const char* field) {
  std::vector<double> values = emscripten::convertJSArrayToNumberVector<double>(pose);
  model.checkPose(values, field);
  return values;
}

SceneModel::SceneModel(const std::string& json) : scene(parseScene(json)), model(buildModel(scene)) {}

SceneModel* SceneModel::create(const std::string& json) {
  return guarded([&] { return new SceneModel(json); });
}

std::string SceneModel::toJson() const {
  return guarded([&] { return writeScene(scene); });
}

val SceneModel::describe() const {
  val out = val::object();
  std::vector<std::string> linkNames, jointTypes, effectorNames;
  std::vector<int> parents, poseIndices, effectorLinks;
  std::vector<double> axes, origins, effectorOffsets, limits;
  for (const Link& link : model.links) {
    linkNames.push_back(link.name);
    jointTypes.push_back(jointTypeName(link.joint.type));
    parents.push_back(link.parent);
    poseIndices.push_back(link.poseIndex);
    axes.insert(axes.end(), {link.joint.axis.x, link.joint.axis.y, link.joint.axis.z});
  }
  for (int linkIndex : model.poseLinks()) {
    const auto& jointLimits = model.links[linkIndex].joint.limits;
    const double inf = std::numeric_limits<double>::infinity();
    limits.push_back(jointLimits ? jointLimits->min : -inf);
    limits.push_back(jointLimits ? jointLimits->max : inf);
  }
  for (const Effector& e : model.effectors) {
    effectorNames.push_back(e.name);
    effectorLinks.push_back(e.link);
    effectorOffsets.insert(effectorOffsets.end(), {e.offset.x, e.offset.y, e.offset.z});
  }
  std::vector<Transform> originTransforms;
  for (const Link& link : model.links) originTransforms.push_back(link.origin);
  out.set("name", scene.name);
  out.set("dof", model.dof());
  out.set("linkNames", toStringArray(linkNames));
  out.set("linkParents", toInt32Array(parents));
  out.set("linkOrigins", packTransforms(originTransforms));
  out.set("jointTypes", toStringArray(jointTypes));
  out.set("jointAxes", toFloat64Array(axes));
  out.set("jointPoseIndex", toInt32Array(poseIndices));
  out.set("poseLinks", toInt32Array(model.poseLinks()));
  out.set("limits", toFloat64Array(limits));
  out.set("effectorNames", toStringArray(effectorNames));
  out.set("effectorLinks", toInt32Array(effectorLinks));
  out.set("effectorOffsets", toFloat64Array(effectorOffsets));
  out.set("root", packTransforms({model.root}));
  out.set("isDh", scene.dh.has_value());
  return out;
}

val SceneModel::defaultPose() const { return toFloat64Array(model.defaultPose()); }

val SceneModel::forwardKinematics(const val& pose) {
  return guarded([&] {
    ikplay::forwardKinematics(model, poseArgument(model, pose, "pose"), data);
    val out = val::object();
    out.set("links", packTransforms(data.links));
    out.set("effectors", packTransforms(data.effectors));
    return out;
  });
}

val SceneModel::interpolate(const val& from, const val& to, double t) const {
  return guarded([&] {
    return toFloat64Array(interpolatePose(model, poseArgument(model, from, "from"), poseArgument(model, to, "to"), t));
  });
}

EMSCRIPTEN_BINDINGS(ikplay_scene) {
  emscripten::class_<SceneModel>("SceneModel")
      .constructor(&SceneModel::create, emscripten::allow_raw_pointers())
      .function("toJson", &SceneModel::toJson)
      .function("describe", &SceneModel::describe)
      .function("defaultPose", &SceneModel::defaultPose)
      .function("forwardKinematics", &SceneModel::forwardKinematics)
      .function("interpolate", &SceneModel::interpolate);
  emscripten::function(
      "liveObjects", +[] { return LiveObject::count; });
}

}  // namespace ikplay::wasm
