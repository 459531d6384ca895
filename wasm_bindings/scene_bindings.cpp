// embind layer for scenes: parse and validate a scene, describe its tree, run forward kinematics in bulk, and the
// quantities the playground's lessons show (arcs, traversal, two-link cases, workspace, plane).
#include <emscripten/bind.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "ikplay/arc_transforms.hpp"
#include "ikplay/chain_analysis.hpp"
#include "ikplay/depth_first_traversal.hpp"
#include "ikplay/enum_names.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/joints/joint_type.hpp"
#include "ikplay/pose.hpp"
#include "ikplay/scene.hpp"
#include "ikplay/two_link_solution_count.hpp"
#include "ikplay/workspace.hpp"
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

// Column-major 4x4 homogeneous matrices, 16 numbers apiece: what three.js Matrix4.fromArray reads.
val packMatrices(const std::vector<Transform>& transforms) {
  std::vector<double> packed;
  packed.reserve(transforms.size() * 16);
  for (const Transform& t : transforms) {
    for (int c = 0; c < 3; ++c) packed.insert(packed.end(), {t.rotation[c].x, t.rotation[c].y, t.rotation[c].z, 0.0});
    packed.insert(packed.end(), {t.translation.x, t.translation.y, t.translation.z, 1.0});
  }
  return toFloat64Array(packed);
}

namespace {

val vec3(const glm::dvec3& v) { return toFloat64Array({v.x, v.y, v.z}); }

glm::dvec3 pointArgument(const val& point, const char* field) {
  const std::vector<double> v = toVector(point);
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
    throw InvalidInput(std::string(field) + ": must be 3 finite numbers");
  }
  return {v[0], v[1], v[2]};
}

void checkEffector(const Model& model, int effector) {
  if (effector < 0 || effector >= static_cast<int>(model.effectors.size())) {
    throw InvalidInput("effector: must be the index of an effector, got " + std::to_string(effector));
  }
}

}  // namespace

std::vector<double> poseArgument(const Model& model, const val& pose, const char* field) {
  std::vector<double> values = emscripten::convertJSArrayToNumberVector<double>(pose);
  model.checkPose(values, field);
  return values;
}

SceneModel::SceneModel(const std::string& json) : scene(parseScene(json)), model(buildModel(scene)) {}

SceneModel* SceneModel::create(const std::string& json) {
  return guarded("building the scene", [&] { return new SceneModel(json); });
}

// A JS string made here (toJsString): a scene's text may be too large for embind's unchecked copy on a full heap.
val SceneModel::toJson() const {
  return guarded("writing the scene", [&] { return toJsString(writeScene(scene)); });
}

val SceneModel::sectionsJson() const {
  return guarded("writing the scene's sections", [&] {
    std::string text = "{";
    if (!scene.targetsJson.empty()) text += "\"targets\":" + scene.targetsJson;
    if (!scene.solverJson.empty()) text += (text.size() > 1 ? ",\"solver\":" : "\"solver\":") + scene.solverJson;
    return toJsString(text + "}");
  });
}

val SceneModel::describe() const {
  return guarded("describing the scene", [&] { return describeModel(); });
}

val SceneModel::describeModel() const {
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
  val complexJoints = val::array();
  for (const ComplexJoint& joint : model.complexJoints) {
    val c = val::object();
    c.set("name", joint.name);
    c.set("kind", joint.kind);
    c.set("links", toInt32Array(joint.links));
    complexJoints.call<void>("push", c);
  }
  out.set("complexJoints", complexJoints);
  return out;
}

// Guarded like every call that allocates: on a full heap the pose's copy (80 kB for 10,000 links) fails too, and an
// unguarded bad_alloc reaches JS as a bare WebAssembly.Exception whose exception object is never freed.
val SceneModel::defaultPose() const {
  return guarded("copying the default pose", [&] { return toFloat64Array(model.defaultPose()); });
}

val SceneModel::forwardKinematics(const val& pose) {
  return guarded("computing forward kinematics", [&] {
    ikplay::forwardKinematics(model, poseArgument(model, pose, "pose"), data);
    val out = val::object();
    out.set("links", packTransforms(data.links));
    out.set("effectors", packTransforms(data.effectors));
    return out;
  });
}

unsigned SceneModel::scratch(int size) {
  // Growing it can fail on a full heap: an exception thrown through embind would reach JS as a bare number.
  return guarded("making room for a pose and its frames", [&] {
    if (size > static_cast<int>(scratchArea.size())) scratchArea.resize(static_cast<size_t>(size));
    return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(scratchArea.data()));
  });
}

unsigned SceneModel::forwardKinematicsInto() {
  return guarded("computing forward kinematics", [&] {
    const size_t dof = static_cast<size_t>(model.dof());
    const size_t frames = model.links.size() + model.effectors.size();
    if (scratchArea.size() < dof + 7 * frames) scratchArea.resize(dof + 7 * frames);
    scratchPose.assign(scratchArea.begin(), scratchArea.begin() + static_cast<std::ptrdiff_t>(dof));
    model.checkPose(scratchPose);
    ikplay::forwardKinematics(model, scratchPose, data);
    double* out = scratchArea.data() + dof;
    for (const std::vector<Transform>* list : {&data.links, &data.effectors}) {
      for (const Transform& t : *list) {
        const glm::dquat q = quaternionFromRotation(t.rotation);
        for (double v : {t.translation.x, t.translation.y, t.translation.z, q.x, q.y, q.z, q.w}) *out++ = v;
      }
    }
    return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(scratchArea.data()));
  });
}

val SceneModel::arcs(const val& pose) {
  return guarded([&] {
    arcTransforms(model, poseArgument(model, pose, "pose"), arcData);
    std::vector<Transform> attachments, articulations, arcs;
    for (const ArcTransform& arc : arcData.arcs) {
      attachments.push_back(arc.attachment);
      articulations.push_back(arc.articulation);
      arcs.push_back(arc.arc);
    }
    val out = val::object();
    out.set("root", packMatrices({model.root}));
    out.set("attachments", packMatrices(attachments));
    out.set("articulations", packMatrices(articulations));
    out.set("arcs", packMatrices(arcs));
    out.set("frames", packMatrices(arcData.frames.links));
    return out;
  });
}

val SceneModel::traversalEvents() const {
  return guarded("listing the traversal", [&] {
    val out = val::array();
    for (const TraversalEvent& e : ikplay::traversalEvents(model)) {
      val event = val::object();
      event.set("kind", std::string(enumName(kTraversalStepNames, e.step)));
      event.set("link", e.link);
      out.call<void>("push", event);
    }
    return out;
  });
}

val SceneModel::twoLinkArm(int effector) const {
  return guarded([&] {
    checkEffector(model, effector);
    const std::optional<TwoLinkArm> arm = detectTwoLinkArm(model, effector);
    if (!arm) return val::null();
    val out = val::object();
    out.set("effector", effector);
    out.set("origin", vec3(arm->origin));
    out.set("axis", vec3(arm->axis));
    out.set("xAxis", vec3(arm->xAxis));
    out.set("l1", arm->l1);
    out.set("l2", arm->l2);
    out.set("inner", std::abs(arm->l1 - arm->l2));
    out.set("outer", arm->l1 + arm->l2);
    return out;
  });
}

val SceneModel::twoLinkSolutions(const val& target, int effector) const {
  return guarded([&] {
    checkEffector(model, effector);
    const glm::dvec3 point = pointArgument(target, "target");
    const std::optional<TwoLinkArm> arm = detectTwoLinkArm(model, effector);
    if (!arm) return val::null();
    const TwoLinkSolutionCount n = countTwoLinkSolutions(*arm, point);
    val out = val::object();
    out.set("count", n.count < 0 ? val::global("Infinity") : val(n.count));
    out.set("case", std::string(twoLinkCaseName(n.where)));
    out.set("radius", n.radius);
    out.set("height", n.height);
    out.set("inner", n.inner);
    out.set("outer", n.outer);
    val poses = val::array();
    for (const std::vector<double>& p : n.solution.poses) poses.call<void>("push", toFloat64Array(p));
    out.set("poses", poses);
    out.set("reached", vec3(n.solution.reached));
    return out;
  });
}

val SceneModel::sampleWorkspace(int count, double seed) const {
  return guarded("sampling the workspace", [&] {
    if (!(seed >= 0.0 && seed <= 4294967295.0 && seed == std::floor(seed))) {
      throw InvalidInput("seed: must be an integer from 0 to 2^32 - 1");
    }
    const WorkspaceSamples samples = ikplay::sampleWorkspace(model, count, static_cast<std::uint32_t>(seed));
    std::vector<double> points, directions;
    points.reserve(samples.points.size() * 3);
    directions.reserve(samples.points.size() * 3);
    for (size_t i = 0; i < samples.points.size(); ++i) {
      const glm::dvec3& p = samples.points[i];
      const glm::dvec3& d = samples.directions[i];
      points.insert(points.end(), {p.x, p.y, p.z});
      directions.insert(directions.end(), {d.x, d.y, d.z});
    }
    val out = val::object();
    out.set("points", toFloat64Array(points));
    out.set("directions", toFloat64Array(directions));
    out.set("dextrous", toUint8Array(dextrousMask(model, samples)));
    return out;
  });
}

val SceneModel::planeNormal() const {
  return guarded("finding the plane of the chain", [&] {
    const std::optional<glm::dvec3> normal = ikplay::planeNormal(model);  // computes the frames of every link
    return normal ? vec3(*normal) : val::null();
  });
}

val SceneModel::interpolate(const val& from, const val& to, double t) const {
  return guarded([&] {
    // interpolatePose checks both poses (and names them), so they cross unchecked here.
    return toFloat64Array(interpolatePose(model, toVector(from), toVector(to), t));
  });
}

// The joint-type registry (cpp/ikplay/joints/), for interfaces: name, values, units, wrapping, default range.
val jointTypes() {
  val out = val::array();
  for (auto it = jointTypesBegin(); it != jointTypesEnd(); ++it) {
    const JointTypeInfo& info = **it;
    val entry = val::object();
    entry.set("name", std::string(info.name));
    entry.set("values", info.values);
    entry.set("angular", info.angular);
    entry.set("periodic", info.periodic);
    val range = val::array();
    range.call<void>("push", -info.defaultRange);
    range.call<void>("push", info.defaultRange);
    entry.set("defaultRange", range);
    val parameters = val::array();
    if (info.parameter) parameters.call<void>("push", std::string(info.parameter));
    entry.set("parameters", parameters);
    out.call<void>("push", entry);
  }
  return out;
}

EMSCRIPTEN_BINDINGS(ikplay_scene) {
  emscripten::class_<SceneModel>("SceneModel")
      .constructor(&SceneModel::create, emscripten::allow_raw_pointers())
      .function("toJson", &SceneModel::toJson)
      .function("sectionsJson", &SceneModel::sectionsJson)
      .function("describe", &SceneModel::describe)
      .function("defaultPose", &SceneModel::defaultPose)
      .function("forwardKinematics", &SceneModel::forwardKinematics)
      .function("scratch", &SceneModel::scratch)
      .function("forwardKinematicsInto", &SceneModel::forwardKinematicsInto)
      .function("interpolate", &SceneModel::interpolate)
      .function("arcs", &SceneModel::arcs)
      .function("traversalEvents", &SceneModel::traversalEvents)
      .function("twoLinkArm", &SceneModel::twoLinkArm)
      .function("twoLinkSolutions", &SceneModel::twoLinkSolutions)
      .function("sampleWorkspace", &SceneModel::sampleWorkspace)
      .function("planeNormal", &SceneModel::planeNormal);
  emscripten::function(
      "liveObjects", +[] { return LiveObject::count; });
  emscripten::function("jointTypes", &jointTypes);
}

}  // namespace ikplay::wasm
