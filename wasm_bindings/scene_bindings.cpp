// Plain exports for scenes: parse and validate a scene, describe its tree, run forward kinematics in bulk, and the
// quantities the playground's lessons show (arcs, traversal, two-link cases, workspace, plane). Texts come in as
// UTF-8 bytes in the heap; structured results go out through Output (js_interop.hpp) as JSON text or numbers.
#include <emscripten/emscripten.h>

#include <algorithm>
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
#include "json_text.hpp"
#include "scene_model.hpp"

namespace ikplay::wasm {
namespace {

// Position then quaternion [x, y, z, w]: the 7 numbers per frame the JS face documents.
template <typename Sink>
void transformNumbers(const Transform& t, Sink&& sink) {
  const glm::dquat q = quaternionFromRotation(t.rotation);
  for (double v : {t.translation.x, t.translation.y, t.translation.z, q.x, q.y, q.z, q.w}) sink(v);
}

// Column-major 4x4 homogeneous matrices, 16 numbers apiece: what three.js Matrix4.fromArray reads.
void appendMatrix(const Transform& t, std::vector<double>& out) {
  for (int c = 0; c < 3; ++c) out.insert(out.end(), {t.rotation[c].x, t.rotation[c].y, t.rotation[c].z, 0.0});
  out.insert(out.end(), {t.translation.x, t.translation.y, t.translation.z, 1.0});
}

JsonText& vec3(JsonText& json, const glm::dvec3& v) {
  return json.numbers(std::initializer_list<double>{v.x, v.y, v.z});
}

glm::dvec3 pointArgument(const double* values, int count, const char* field) {
  if (count != 3 || !std::isfinite(values[0]) || !std::isfinite(values[1]) || !std::isfinite(values[2])) {
    throw InvalidInput(std::string(field) + ": must be 3 finite numbers");
  }
  return {values[0], values[1], values[2]};
}

void checkEffector(const Model& model, int effector) {
  if (effector < 0 || effector >= static_cast<int>(model.effectors.size())) {
    throw InvalidInput("effector: must be the index of an effector, got " + std::to_string(effector));
  }
}

void describeModel(const SceneModel& s, JsonText& json) {
  const Model& model = s.model;
  json.open('{');
  json.key("name").string(s.scene.name);
  json.key("dof").integer(model.dof());
  json.key("linkNames").open('[');
  for (const Link& link : model.links) json.string(link.name);
  json.close(']');
  json.key("linkParents").open('[');
  for (const Link& link : model.links) json.integer(link.parent);
  json.close(']');
  json.key("linkOrigins").open('[');
  for (const Link& link : model.links) transformNumbers(link.origin, [&](double v) { json.number(v); });
  json.close(']');
  json.key("jointTypes").open('[');
  for (const Link& link : model.links) json.string(jointTypeName(link.joint.type));
  json.close(']');
  json.key("jointAxes").open('[');
  for (const Link& link : model.links)
    json.number(link.joint.axis.x).number(link.joint.axis.y).number(link.joint.axis.z);
  json.close(']');
  json.key("jointPoseIndex").open('[');
  for (const Link& link : model.links) json.integer(link.poseIndex);
  json.close(']');
  json.key("poseLinks").integers(model.poseLinks());
  json.key("limits").open('[');
  for (int linkIndex : model.poseLinks()) {
    const auto& jointLimits = model.links[linkIndex].joint.limits;
    const double inf = std::numeric_limits<double>::infinity();
    json.number(jointLimits ? jointLimits->min : -inf).number(jointLimits ? jointLimits->max : inf);
  }
  json.close(']');
  json.key("effectorNames").open('[');
  for (const Effector& e : model.effectors) json.string(e.name);
  json.close(']');
  json.key("effectorLinks").open('[');
  for (const Effector& e : model.effectors) json.integer(e.link);
  json.close(']');
  json.key("effectorOffsets").open('[');
  for (const Effector& e : model.effectors) json.number(e.offset.x).number(e.offset.y).number(e.offset.z);
  json.close(']');
  json.key("root").open('[');
  transformNumbers(model.root, [&](double v) { json.number(v); });
  json.close(']');
  json.key("isDh").boolean(s.scene.dh.has_value());
  json.key("complexJoints").open('[');
  for (const ComplexJoint& joint : model.complexJoints) {
    json.open('{');
    json.key("name").string(joint.name);
    json.key("kind").string(joint.kind);
    json.key("links").integers(joint.links);
    json.close('}');
  }
  json.close(']');
  json.close('}');
}

}  // namespace

std::vector<double> poseArgument(const Model& model, const double* values, int count, const char* field) {
  std::vector<double> pose = numbersArgument(values, count);
  model.checkPose(pose, field);
  return pose;
}

SceneModel::SceneModel(const std::string& json) : scene(parseScene(json)), model(buildModel(scene)) {}

}  // namespace ikplay::wasm

using namespace ikplay;
using namespace ikplay::wasm;

extern "C" {

// nullptr and the CallError when the scene is refused (js_interop.hpp), so nothing leaks.
EMSCRIPTEN_KEEPALIVE SceneModel* ikplay_scene_create(const char* text, int length) {
  return guarded("building the scene", [&] {
    return new SceneModel(length > 0 ? std::string(text, static_cast<size_t>(length)) : std::string());
  });
}

EMSCRIPTEN_KEEPALIVE void ikplay_scene_delete(SceneModel* s) { delete s; }

// Written as text straight into the output (writeScene): a scene's text may be too large for a full heap twice.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_to_json(const SceneModel* s) {
  output("writing the scene", [&] { Output::text = writeScene(s->scene); });
}

// The targets and solver sections alone, as one object's JSON text: what a solver defaults to, without writing the
// whole scene (about 1.3 MB of text for 10,000 links, a third of a second of the playground's setup).
EMSCRIPTEN_KEEPALIVE void ikplay_scene_sections_json(const SceneModel* s) {
  output("writing the scene's sections", [&] {
    std::string& text = Output::text;
    text = "{";
    if (!s->scene.targetsJson.empty()) text += "\"targets\":" + s->scene.targetsJson;
    if (!s->scene.solverJson.empty()) text += (text.size() > 1 ? ",\"solver\":" : "\"solver\":") + s->scene.solverJson;
    text += "}";
  });
}

// { name, dof, linkNames, linkParents, linkOrigins (7 per link), jointTypes, jointAxes, jointPoseIndex, poseLinks,
// limits (lo, hi per pose value; +-infinity unlimited), effectorNames, effectorLinks, effectorOffsets, root, isDh,
// complexJoints }.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_describe(const SceneModel* s) {
  output("describing the scene", [&] {
    JsonText json(Output::text);
    describeModel(*s, json);
  });
}

// Guarded like every call that allocates: on a full heap the pose's copy (80 kB for 10,000 links) fails too.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_default_pose(const SceneModel* s) {
  output("copying the default pose", [&] { Output::numbers = s->model.defaultPose(); });
}

// The scratch area's address (bytes) with room for `size` doubles: JS writes a pose there for
// ikplay_scene_forward_kinematics_into.
EMSCRIPTEN_KEEPALIVE unsigned ikplay_scene_scratch(SceneModel* s, int size) {
  return guarded("making room for a pose and its frames", [&] {
    if (size > static_cast<int>(s->scratchArea.size())) s->scratchArea.resize(static_cast<size_t>(size));
    return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(s->scratchArea.data()));
  });
}

// Forward kinematics of the pose in the scratch area, its frames written after it (links, then effectors, 7 numbers
// each): one crossing, nothing allocated in JS. Returns the area's address.
EMSCRIPTEN_KEEPALIVE unsigned ikplay_scene_forward_kinematics_into(SceneModel* s) {
  return guarded("computing forward kinematics", [&] {
    const Model& model = s->model;
    const size_t dof = static_cast<size_t>(model.dof());
    const size_t frames = model.links.size() + model.effectors.size();
    if (s->scratchArea.size() < dof + 7 * frames) s->scratchArea.resize(dof + 7 * frames);
    s->scratchPose.assign(s->scratchArea.begin(), s->scratchArea.begin() + static_cast<std::ptrdiff_t>(dof));
    model.checkPose(s->scratchPose);
    ikplay::forwardKinematics(model, s->scratchPose, s->data);
    double* out = s->scratchArea.data() + dof;
    for (const std::vector<Transform>* list : {&s->data.links, &s->data.effectors}) {
      for (const Transform& t : *list) transformNumbers(t, [&](double v) { *out++ = v; });
    }
    return static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(s->scratchArea.data()));
  });
}

// Joint-space interpolation: the numbers of the pose between `from` and `to` (interpolatePose checks both and names
// them, so they cross unchecked).
EMSCRIPTEN_KEEPALIVE void ikplay_scene_interpolate(const SceneModel* s, const double* from, int fromCount,
                                                   const double* to, int toCount, double t) {
  output("answering the call", [&] {
    Output::numbers = interpolatePose(s->model, numbersArgument(from, fromCount), numbersArgument(to, toCount), t);
  });
}

// The numbers [arcs, links] then 16 per matrix (column-major): the model's root, then per arc its attachment,
// articulation and arc (each list in full before the next), then the world frame of every link.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_arcs(SceneModel* s, const double* pose, int count) {
  output("answering the call", [&] {
    arcTransforms(s->model, poseArgument(s->model, pose, count, "pose"), s->arcData);
    const std::vector<ArcTransform>& arcs = s->arcData.arcs;
    std::vector<double>& out = Output::numbers;
    out.reserve(2 + 16 * (1 + 3 * arcs.size() + s->arcData.frames.links.size()));
    out.push_back(static_cast<double>(arcs.size()));
    out.push_back(static_cast<double>(s->arcData.frames.links.size()));
    appendMatrix(s->model.root, out);
    for (const ArcTransform& arc : arcs) appendMatrix(arc.attachment, out);
    for (const ArcTransform& arc : arcs) appendMatrix(arc.articulation, out);
    for (const ArcTransform& arc : arcs) appendMatrix(arc.arc, out);
    for (const Transform& frame : s->arcData.frames.links) appendMatrix(frame, out);
  });
}

// [{ kind: "push" | "pop", link }], the depth-first walk.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_traversal_events(const SceneModel* s) {
  output("listing the traversal", [&] {
    JsonText json(Output::text);
    json.open('[');
    for (const TraversalEvent& e : ikplay::traversalEvents(s->model)) {
      json.open('{');
      json.key("kind").string(enumName(kTraversalStepNames, e.step));
      json.key("link").integer(e.link);
      json.close('}');
    }
    json.close(']');
  });
}

// null unless detectTwoLinkArm finds the arm for `effector`.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_two_link_arm(const SceneModel* s, int effector) {
  output("answering the call", [&] {
    checkEffector(s->model, effector);
    const std::optional<TwoLinkArm> arm = detectTwoLinkArm(s->model, effector);
    JsonText json(Output::text);
    if (!arm) {
      json.null();
      return;
    }
    json.open('{');
    json.key("effector").integer(effector);
    vec3(json.key("origin"), arm->origin);
    vec3(json.key("axis"), arm->axis);
    vec3(json.key("xAxis"), arm->xAxis);
    json.key("l1").number(arm->l1);
    json.key("l2").number(arm->l2);
    json.key("inner").number(std::abs(arm->l1 - arm->l2));
    json.key("outer").number(arm->l1 + arm->l2);
    json.close('}');
  });
}

// null when the scene is not a two-link arm; `count` is Infinity (1e999) for a target on the axis.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_two_link_solutions(const SceneModel* s, const double* target, int count,
                                                          int effector) {
  output("answering the call", [&] {
    checkEffector(s->model, effector);
    const glm::dvec3 point = pointArgument(target, count, "target");
    const std::optional<TwoLinkArm> arm = detectTwoLinkArm(s->model, effector);
    JsonText json(Output::text);
    if (!arm) {
      json.null();
      return;
    }
    const TwoLinkSolutionCount n = countTwoLinkSolutions(*arm, point);
    json.open('{');
    if (n.count < 0) {
      json.key("count").number(std::numeric_limits<double>::infinity());
    } else {
      json.key("count").integer(n.count);
    }
    json.key("case").string(twoLinkCaseName(n.where));
    json.key("radius").number(n.radius);
    json.key("height").number(n.height);
    json.key("inner").number(n.inner);
    json.key("outer").number(n.outer);
    json.key("poses").open('[');
    for (const std::vector<double>& p : n.solution.poses) json.numbers(p);
    json.close(']');
    vec3(json.key("reached"), n.solution.reached);
    json.close('}');
  });
}

// The numbers [points, mask] then the points (xyz each), their tool directions (xyz each) and the dextrous mask (0 or
// 1 each). `seed` arrives as a JS number and is checked to be a 32-bit unsigned integer.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_sample_workspace(const SceneModel* s, int count, double seed) {
  output("sampling the workspace", [&] {
    if (!(seed >= 0.0 && seed <= 4294967295.0 && seed == std::floor(seed))) {
      throw InvalidInput("seed: must be an integer from 0 to 2^32 - 1");
    }
    const WorkspaceSamples samples = ikplay::sampleWorkspace(s->model, count, static_cast<std::uint32_t>(seed));
    const std::vector<std::uint8_t> mask = dextrousMask(s->model, samples);
    std::vector<double>& out = Output::numbers;
    out.reserve(2 + 6 * samples.points.size() + mask.size());
    out.push_back(static_cast<double>(samples.points.size()));
    out.push_back(static_cast<double>(mask.size()));
    for (const glm::dvec3& p : samples.points) out.insert(out.end(), {p.x, p.y, p.z});
    for (const glm::dvec3& d : samples.directions) out.insert(out.end(), {d.x, d.y, d.z});
    out.insert(out.end(), mask.begin(), mask.end());
  });
}

// The plane's unit normal (3 numbers), or none.
EMSCRIPTEN_KEEPALIVE void ikplay_scene_plane_normal(const SceneModel* s) {
  output("finding the plane of the chain", [&] {
    const std::optional<glm::dvec3> normal = ikplay::planeNormal(s->model);  // computes the frames of every link
    if (normal) Output::numbers = {normal->x, normal->y, normal->z};
  });
}

// The joint-type registry (cpp/ikplay/joints/), for interfaces: name, values, units, wrapping, default range.
EMSCRIPTEN_KEEPALIVE void ikplay_joint_types() {
  output("answering the call", [&] {
    JsonText json(Output::text);
    json.open('[');
    for (auto it = jointTypesBegin(); it != jointTypesEnd(); ++it) {
      const JointTypeInfo& info = **it;
      json.open('{');
      json.key("name").string(info.name);
      json.key("values").integer(info.values);
      json.key("angular").boolean(info.angular);
      json.key("periodic").boolean(info.periodic);
      json.key("defaultRange").open('[').number(-info.defaultRange).number(info.defaultRange).close(']');
      json.key("parameters").open('[');
      if (info.parameter) json.string(info.parameter);
      json.close(']');
      json.close('}');
    }
    json.close(']');
  });
}
}
