// Scene JSON format "ikplay-scene" version 1: reading with field-path errors, building the tree, writing.
#include "ikplay/scene.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "ikplay/enum_names.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/joints/joint_type.hpp"
#include "ikplay/json_reader.hpp"
#include "ikplay/limits.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {

using namespace json;

namespace {

JointLimits readLimits(const Json& value, const std::string& path) {
  const std::vector<double> v = readNumbers(value, path, 2);
  if (v[0] > v[1]) fail(path, "min must not exceed max, got " + value.dump());
  return {v[0], v[1]};
}

// A joint type of the registry (joints/), or one of the scene's complex joints (expanded by buildModel).
JointType readJointType(const Json& value, const std::string& path, bool dh, std::string* complex) {
  const std::string allowed = dh ? "revolute, prismatic" : jointTypeNames() + ", spherical, universal";
  const std::string name = readChoice(value, path, allowed);
  const std::optional<JointType> type = jointTypeFromName(name);
  if (dh && type && (*type == JointType::Revolute || *type == JointType::Prismatic)) return *type;
  if (!dh && type) return *type;
  if (!dh && (name == "spherical" || name == "universal")) {
    *complex = name;
    return JointType::Revolute;
  }
  failUnknown(path, "joint type", name, allowed);
}

void readXyzRpy(const Json& value, const std::string& path, glm::dvec3& xyz, glm::dvec3& rpy) {
  const JsonObject object(value, path, {"xyz", "rpy"});
  if (const Json* v = object.find("xyz")) xyz = readVec3(*v, object.path("xyz"));
  if (const Json* v = object.find("rpy")) rpy = readVec3(*v, object.path("rpy"));
}

LinkSpec readLink(const Json& value, const std::string& path) {
  const JsonObject object(value, path, {"name", "parent", "origin", "joint"});
  LinkSpec link;
  link.name = readNonEmptyString(object.require("name", "a non-empty string"), object.path("name"));
  if (const Json* parent = object.find("parent"); parent && !parent->is_null()) {
    if (!parent->is_string() || parent->get_ref<const std::string&>().empty()) {
      fail(object.path("parent"), "must be null or the name of a link, got " + describe(*parent));
    }
    link.parent = parent->get<std::string>();
  }
  if (const Json* origin = object.find("origin")) readXyzRpy(*origin, object.path("origin"), link.xyz, link.rpy);
  // A link without a joint section is rigidly attached.
  if (const Json* jointValue = object.find("joint")) {
    const JsonObject joint(*jointValue, object.path("joint"),
                           {"type", "axis", "axis2", "pitch", "limits", "value", "mimic"});
    link.type = readJointType(joint.require("type", "one of " + jointTypeNames() + ", spherical, universal"),
                              joint.path("type"), false, &link.complex);
    const auto nonZeroAxis = [&](const char* key, glm::dvec3& axis) {
      if (const Json* value = joint.find(key)) {
        axis = readVec3(*value, joint.path(key));
        if (link.type != JointType::Fixed && axis == glm::dvec3(0.0))
          fail(joint.path(key), "must be a non-zero 3-vector");
      }
    };
    nonZeroAxis("axis", link.axis);
    const auto onlyFor = [&](const char* key, bool allowed, const char* types) {
      if (joint.find(key) && !allowed) fail(joint.path(key), std::string("only ") + types + " joints have it");
    };
    onlyFor("axis", link.complex != "spherical", "non-spherical");
    onlyFor("axis2", link.complex == "universal", "universal");
    onlyFor("pitch", link.type == JointType::Helical, "helical");
    onlyFor("value", link.complex.empty(), "1-DOF");
    nonZeroAxis("axis2", link.axis2);
    if (link.type == JointType::Helical)
      link.pitch = readNumber(joint.require("pitch", "a number"), joint.path("pitch"));
    if (const Json* limits = joint.find("limits")) link.limits = readLimits(*limits, joint.path("limits"));
    if (const Json* v = joint.find("value")) link.value = readNumber(*v, joint.path("value"));
    if (const Json* mimicValue = joint.find("mimic")) {
      if (!link.complex.empty() || jointTypeInfo(link.type).values != 1) {
        fail(joint.path("mimic"), "only joints with one value (revolute, prismatic, helical) can follow another");
      }
      // Its value is its source's, mapped: a value or limits of its own would contradict that.
      if (joint.find("limits")) fail(joint.path("limits"), "a mimic joint has none: its source's limits apply");
      if (joint.find("value")) fail(joint.path("value"), "a mimic joint has none: it follows its source");
      const JsonObject mimic(*mimicValue, joint.path("mimic"), {"link", "multiplier", "offset"});
      MimicSpec spec;
      spec.link = readNonEmptyString(mimic.require("link", "the name of a link"), mimic.path("link"));
      if (const Json* v = mimic.find("multiplier")) spec.multiplier = readNumber(*v, mimic.path("multiplier"));
      if (const Json* v = mimic.find("offset")) spec.offset = readNumber(*v, mimic.path("offset"));
      link.mimic = spec;
    }
  }
  return link;
}

DhChain readDh(const Json& value, const std::string& path) {
  const JsonObject object(value, path, {"convention", "joints", "tool"});
  DhChain chain;
  chain.convention = readEnum(object.require("convention", "one of " + enumNames(kDhConventionNames)),
                              object.path("convention"), "convention", kDhConventionNames);
  const Json& joints = readArray(object.require("joints", "an array"), object.path("joints"), kMaxLinks, "joints");
  for (size_t i = 0; i < joints.size(); ++i) {
    const JsonObject row(joints[i], element(object.path("joints"), i), {"type", "a", "alpha", "d", "theta", "limits"});
    DhJoint joint;
    if (const Json* type = row.find("type")) joint.type = readJointType(*type, row.path("type"), true, nullptr);
    joint.a = readNumber(row.require("a", "a number"), row.path("a"));
    joint.alpha = readNumber(row.require("alpha", "a number"), row.path("alpha"));
    if (const Json* d = row.find("d")) joint.d = readNumber(*d, row.path("d"));
    if (const Json* theta = row.find("theta")) joint.theta = readNumber(*theta, row.path("theta"));
    if (const Json* limits = row.find("limits")) joint.limits = readLimits(*limits, row.path("limits"));
    chain.joints.push_back(joint);
  }
  if (const Json* tool = object.find("tool")) {
    glm::dvec3 xyz(0.0), rpy(0.0);
    readXyzRpy(*tool, object.path("tool"), xyz, rpy);
    chain.tool = fromXyzRpy(xyz, rpy);
  }
  return chain;
}

EffectorSpec readEffector(const Json& value, const std::string& path) {
  const JsonObject object(value, path, {"name", "link", "offset"});
  EffectorSpec effector;
  effector.name = readNonEmptyString(object.require("name", "a non-empty string"), object.path("name"));
  effector.link = readNonEmptyString(object.require("link", "the name of a link"), object.path("link"));
  if (const Json* offset = object.find("offset")) effector.offset = readVec3(*offset, object.path("offset"));
  return effector;
}

Transform rootTransform(const Scene& scene, const std::string& path) {
  const glm::dquat& q = scene.rootQuaternion;
  const double length = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!std::isfinite(length) || length == 0.0) {
    fail(member(path, "root.quaternion"), "must be finite with non-zero length");
  }
  return fromPositionQuaternion(scene.rootPosition, q);
}

// Adds the links parent before child. Each link comes right after its not yet placed ancestors, so a list that is
// already in order keeps it. Walks up the parent chain iteratively: deep chains need no recursion.
void addLinks(const std::vector<LinkSpec>& specs, const std::string& path, Model& model) {
  const std::string links = member(path, "links");
  const size_t n = specs.size();
  std::unordered_map<std::string, int> byName;
  for (size_t i = 0; i < n; ++i) {
    if (specs[i].name.empty()) fail(element(links, i) + ".name", "must be a non-empty string");
    if (!byName.emplace(specs[i].name, static_cast<int>(i)).second) {
      fail(element(links, i) + ".name", "duplicate link name " + describe(specs[i].name));
    }
  }
  std::vector<int> parentOf(n, -1);
  for (size_t i = 0; i < n; ++i) {
    if (specs[i].parent.empty()) continue;
    const auto found = byName.find(specs[i].parent);
    if (found == byName.end()) fail(element(links, i) + ".parent", "unknown link " + describe(specs[i].parent));
    parentOf[i] = found->second;
  }

  enum class State { Waiting, OnWalk, Placed };
  std::vector<State> state(n, State::Waiting);
  std::vector<int> modelIndex(n, -1);
  std::vector<std::vector<int>> linksOf(n);  // the model links each scene link became
  std::vector<int> walk;
  for (size_t start = 0; start < n; ++start) {
    walk.clear();
    for (int j = static_cast<int>(start); j != -1 && state[j] != State::Placed; j = parentOf[j]) {
      if (state[j] == State::OnWalk) {
        std::string cycle;
        for (auto k = std::find(walk.begin(), walk.end(), j); k != walk.end(); ++k)
          cycle += describe(specs[*k].name) + " -> ";
        fail(element(links, j) + ".parent", "cycle through " + cycle + describe(specs[j].name));
      }
      state[j] = State::OnWalk;
      walk.push_back(j);
    }
    for (auto k = walk.rbegin(); k != walk.rend(); ++k) {
      const LinkSpec& spec = specs[*k];
      const int parent = parentOf[*k] < 0 ? -1 : modelIndex[parentOf[*k]];
      const Transform origin = fromXyzRpy(spec.xyz, spec.rpy);
      const size_t before = model.links.size();
      if (spec.complex == "spherical") {
        modelIndex[*k] = model.addSphericalJoint(spec.name, parent, origin, spec.limits, element(links, *k));
      } else if (spec.complex == "universal") {
        modelIndex[*k] =
            model.addUniversalJoint(spec.name, parent, origin, spec.axis, spec.axis2, spec.limits, element(links, *k));
      } else {
        Joint joint;
        joint.type = spec.type;
        joint.axis = spec.axis;
        joint.limits = spec.limits;
        joint.value = spec.value.value_or(0.0);
        joint.pitch = spec.pitch;
        modelIndex[*k] = model.addLink(spec.name, parent, origin, joint, element(links, *k));
      }
      for (size_t link = before; link < model.links.size(); ++link) linksOf[*k].push_back(static_cast<int>(link));
      state[*k] = State::Placed;
    }
  }
  // The pose in the scene's order; a complex joint's values in the order of its links.
  std::vector<int> order;
  for (const std::vector<int>& links : linksOf) order.insert(order.end(), links.begin(), links.end());
  model.orderPose(order);
  // Coupled joints leave the pose once every link (and so every source) is placed.
  for (size_t i = 0; i < n; ++i) {
    if (!specs[i].mimic) continue;
    const std::string field = element(links, i) + ".joint.mimic";
    const auto source = byName.find(specs[i].mimic->link);
    if (source == byName.end()) fail(field + ".link", "unknown link " + describe(specs[i].mimic->link));
    if (!specs[source->second].complex.empty()) {
      fail(field + ".link", describe(specs[i].mimic->link) + " has a " + specs[source->second].complex +
                                " joint; a mimic joint follows a joint with one value");
    }
    model.coupleJoint(modelIndex[i], modelIndex[source->second], specs[i].mimic->multiplier, specs[i].mimic->offset,
                      field);
  }
}

Json vec3(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

Json xyzRpy(const glm::dvec3& xyz, const glm::dvec3& rpy) { return {{"xyz", vec3(xyz)}, {"rpy", vec3(rpy)}}; }

Json limits(const JointLimits& l) { return Json::array({l.min, l.max}); }

// A kept section, parsed back from the text parseScene made of it.
Json section(const std::string& text, const std::string& key) { return parseJson(text, key, key); }

}  // namespace

Scene parseScene(const std::string& text) { return readScene(parseJson(text, "scene"), ""); }

Scene readScene(const Json& value, const std::string& path) {
  const JsonObject top(value, path,
                       {"format", "version", "name", "root", "links", "dh", "effectors", "targets", "solver"}, "scene");
  const Json& format = top.require("format", "\"ikplay-scene\"");
  if (format != "ikplay-scene") fail(top.path("format"), "must be \"ikplay-scene\", got " + describe(format));
  const Json& version = top.require("version", "1");
  if (!version.is_number() || version.get<double>() != 1.0)
    fail(top.path("version"), "must be 1, got " + describe(version));

  Scene scene;
  if (const Json* name = top.find("name")) scene.name = readString(*name, top.path("name"));
  if (const Json* rootValue = top.find("root")) {
    const JsonObject root(*rootValue, top.path("root"), {"position", "quaternion"});
    if (const Json* position = root.find("position")) scene.rootPosition = readVec3(*position, root.path("position"));
    if (const Json* quaternion = root.find("quaternion")) {
      const std::vector<double> q = readNumbers(*quaternion, root.path("quaternion"), 4);
      const glm::dquat rotation(q[3], q[0], q[1], q[2]);
      const double length = glm::length(rotation);
      if (length == 0.0) fail(root.path("quaternion"), "must have non-zero length");
      scene.rootQuaternion = rotation / length;
    }
  }

  const Json* links = top.find("links");
  const Json* dh = top.find("dh");
  if (links && dh) fail(top.name(), "must have exactly one of links or dh, not both");
  if (!links && !dh) fail(top.name(), "must have links or dh");
  if (links) {
    readArray(*links, top.path("links"), kMaxLinks, "links");
    for (size_t i = 0; i < links->size(); ++i) {
      scene.links.push_back(readLink((*links)[i], element(top.path("links"), i)));
    }
  } else {
    scene.dh = readDh(*dh, top.path("dh"));
  }
  if (const Json* effectors = top.find("effectors")) {
    readArray(*effectors, top.path("effectors"), kMaxEffectors, "effectors");
    for (size_t i = 0; i < effectors->size(); ++i) {
      scene.effectors.push_back(readEffector((*effectors)[i], element(top.path("effectors"), i)));
    }
  }
  // The targets name effectors, so buildModel reads them; the solver section is complete in itself.
  if (const Json* targets = top.find("targets")) {
    scene.targetsJson = readArray(*targets, top.path("targets"), kMaxTargets, "targets").dump();
  }
  if (const Json* solver = top.find("solver")) {
    readSolverOptions(*solver, top.path("solver"));
    scene.solverJson = solver->dump();
  }
  return scene;
}

Model buildModel(const Scene& scene, const std::string& path) {
  const Transform root = rootTransform(scene, path);
  Model model;
  if (scene.dh) {
    model = modelFromDh(*scene.dh, root, member(path, "dh"));
  } else {
    model.root = root;
    addLinks(scene.links, path, model);
  }
  const std::string effectors = member(path, "effectors");
  for (size_t i = 0; i < scene.effectors.size(); ++i) {
    const EffectorSpec& spec = scene.effectors[i];
    const int link = model.findLink(spec.link);
    if (link < 0) fail(element(effectors, i) + ".link", "unknown link " + describe(spec.link));
    model.addEffector(spec.name, link, spec.offset, element(effectors, i));
  }
  if (!scene.targetsJson.empty()) parseGoals(model, scene.targetsJson, member(path, "targets"));
  if (!scene.solverJson.empty()) {
    checkSolverOptions(parseSolverOptions(scene.solverJson, member(path, "solver")), model);
  }
  return model;
}

std::string writeScene(const Scene& scene) {
  Json document = {{"format", "ikplay-scene"}, {"version", 1}, {"name", scene.name}};
  const glm::dquat& q = scene.rootQuaternion;
  document["root"] = {{"position", vec3(scene.rootPosition)}, {"quaternion", Json::array({q.x, q.y, q.z, q.w})}};
  if (scene.dh) {
    Json joints = Json::array();
    for (const DhJoint& row : scene.dh->joints) {
      Json joint = {
          {"type", jointTypeName(row.type)}, {"a", row.a}, {"alpha", row.alpha}, {"d", row.d}, {"theta", row.theta}};
      if (row.limits) joint["limits"] = limits(*row.limits);
      joints.push_back(joint);
    }
    Json dh = {{"convention", enumName(kDhConventionNames, scene.dh->convention)}, {"joints", joints}};
    if (scene.dh->tool) dh["tool"] = xyzRpy(scene.dh->tool->translation, rpyFromRotation(scene.dh->tool->rotation));
    document["dh"] = dh;
  } else {
    Json links = Json::array();
    for (const LinkSpec& spec : scene.links) {
      Json joint = {{"type", spec.complex.empty() ? jointTypeName(spec.type) : spec.complex}};
      if (spec.complex != "spherical") joint["axis"] = vec3(spec.axis);
      if (spec.complex == "universal") joint["axis2"] = vec3(spec.axis2);
      if (spec.type == JointType::Helical) joint["pitch"] = spec.pitch;
      if (spec.limits) joint["limits"] = limits(*spec.limits);
      if (spec.value) joint["value"] = *spec.value;
      if (spec.mimic) {
        joint["mimic"] = {
            {"link", spec.mimic->link}, {"multiplier", spec.mimic->multiplier}, {"offset", spec.mimic->offset}};
      }
      links.push_back({{"name", spec.name},
                       {"parent", spec.parent.empty() ? Json(nullptr) : Json(spec.parent)},
                       {"origin", xyzRpy(spec.xyz, spec.rpy)},
                       {"joint", joint}});
    }
    document["links"] = links;
  }
  Json effectors = Json::array();
  for (const EffectorSpec& spec : scene.effectors) {
    effectors.push_back({{"name", spec.name}, {"link", spec.link}, {"offset", vec3(spec.offset)}});
  }
  document["effectors"] = effectors;
  if (!scene.targetsJson.empty()) document["targets"] = section(scene.targetsJson, "targets");
  if (!scene.solverJson.empty()) document["solver"] = section(scene.solverJson, "solver");
  return document.dump(2, ' ', false, Json::error_handler_t::replace);
}

}  // namespace ikplay
