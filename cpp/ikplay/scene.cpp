// Scene JSON format "ikplay-scene" version 1: reading with field-path errors, building the tree, writing.
#include "ikplay/scene.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <unordered_map>
#include <vector>

#include "ikplay/enum_names.hpp"
#include "ikplay/flags.hpp"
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

// Writes JSON text as nlohmann's dump(2) does (the same layout, numbers and escapes), straight into one string, with
// no document built: a document cannot be given back on a full heap. nlohmann 3.11's destructor of a non-empty
// array or object allocates (json_value::destroy moves the children to a std::vector so deep documents do not
// recurse), the destructor is noexcept, and building a document destroys containers all along (copies the
// initializer lists leave, an object's pairs copied when it grows): an allocation failure there was std::terminate,
// and the module aborted on the nth toJSON of a big scene on a full heap (issue 12). Here the only allocations are
// the text's growth and leaf values' copies, whose failure is a bad_alloc thrown where throwing is allowed.
class SceneWriter {
 public:
  explicit SceneWriter(std::string& out)
      : out_(out), leaf_(nlohmann::detail::output_adapter<char>(out), ' ', Json::error_handler_t::replace) {}

  // An object or array member: the key (nullptr inside an array), then its value with the calls below.
  void key(const char* name) {
    separate();
    if (name) {
      out_ += '"';
      out_ += name;
      out_ += "\": ";
    }
  }
  void open(char bracket) {
    out_ += bracket;
    first_.push_back(true);
  }
  void close(char bracket) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) newline();
    out_ += bracket;
  }
  void number(double v) { leaf(Json(v)); }
  void number(const char* name, double v) {
    key(name);
    number(v);
  }
  void integer(int v) { leaf(Json(v)); }
  void string(const std::string& v) { leaf(Json(v)); }
  void null() { out_ += "null"; }
  void vec3(const char* name, const glm::dvec3& v) { numbers(name, {v.x, v.y, v.z}); }
  void numbers(const char* name, std::initializer_list<double> values) {
    key(name);
    open('[');
    for (double v : values) {
      number(nullptr, v);
    }
    close(']');
  }
  void xyzRpy(const char* name, const glm::dvec3& xyz, const glm::dvec3& rpy) {
    key(name);
    open('{');
    vec3("xyz", xyz);
    vec3("rpy", rpy);
    close('}');
  }
  // A kept section: compact JSON that nlohmann wrote (parseScene), so canonical; re-indented as text rather than
  // parsed, which only whitespace tells apart from the document's own dump(2).
  void section(const char* name, const std::string& text) {
    key(name);
    char before = ':';  // the last structure outside strings: after '{', '[' or ',' a member or element begins
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if (inString) {
        out_ += c;
        if (c == '\\') {
          out_ += text[++i];  // an escaped character, never the string's end
        } else if (c == '"') {
          inString = false;
        }
        continue;
      }
      if (c == '}' || c == ']') {
        close(c);
        before = c;
      } else if (c == ',') {
        before = c;  // separate() writes it before the next member
      } else if (c == ':') {
        out_ += ": ";
        before = c;
      } else {
        if (before == '{' || before == '[' || before == ',') key(nullptr);
        before = 0;
        if (c == '{' || c == '[') {
          open(c);
          before = c;
        } else {
          out_ += c;
          inString = c == '"';
        }
      }
    }
  }

 private:
  void leaf(const Json& value) { leaf_.dump(value, false, false, 0); }
  // Before a member: a comma after the one before, then a new line at the member's depth.
  void separate() {
    if (first_.empty()) return;
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    newline();
  }
  void newline() {
    out_ += '\n';
    out_.append(2 * first_.size(), ' ');
  }

  std::string& out_;
  nlohmann::detail::serializer<Json> leaf_;
  Flags first_;  // per open container: no member written yet
};

}  // namespace

Scene parseScene(const std::string& text) { return readScene(*Document(parseJson(text, "scene")), ""); }

Scene readScene(const Json& value, const std::string& path) {
  const JsonObject top(value, path,
                       {"format", "version", "name", "root", "links", "dh", "effectors", "targets", "solver"}, "scene");
  const Json& format = top.require("format", "\"ikplay-scene\"");
  // Compared as a string: json's own == (a document against a document) is 1.2 kB of the module for this one test.
  if (!format.is_string() || format.get_ref<const std::string&>() != "ikplay-scene")
    fail(top.path("format"), "must be \"ikplay-scene\", got " + describe(format));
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
  std::string text;
  SceneWriter w(text);
  w.open('{');
  w.key("format");
  w.string("ikplay-scene");
  w.key("version");
  w.integer(1);
  w.key("name");
  w.string(scene.name);
  w.key("root");
  w.open('{');
  w.vec3("position", scene.rootPosition);
  const glm::dquat& q = scene.rootQuaternion;
  w.numbers("quaternion", {q.x, q.y, q.z, q.w});
  w.close('}');
  if (scene.dh) {
    w.key("dh");
    w.open('{');
    w.key("convention");
    w.string(enumName(kDhConventionNames, scene.dh->convention));
    w.key("joints");
    w.open('[');
    for (const DhJoint& row : scene.dh->joints) {
      w.key(nullptr);
      w.open('{');
      w.key("type");
      w.string(jointTypeName(row.type));
      w.number("a", row.a);
      w.number("alpha", row.alpha);
      w.number("d", row.d);
      w.number("theta", row.theta);
      if (row.limits) w.numbers("limits", {row.limits->min, row.limits->max});
      w.close('}');
    }
    w.close(']');
    if (scene.dh->tool) {
      w.xyzRpy("tool", scene.dh->tool->translation, rpyFromRotation(scene.dh->tool->rotation));
    }
    w.close('}');
  } else {
    w.key("links");
    w.open('[');
    for (const LinkSpec& spec : scene.links) {
      w.key(nullptr);
      w.open('{');
      w.key("name");
      w.string(spec.name);
      w.key("parent");
      if (spec.parent.empty()) {
        w.null();
      } else {
        w.string(spec.parent);
      }
      w.xyzRpy("origin", spec.xyz, spec.rpy);
      w.key("joint");
      w.open('{');
      w.key("type");
      w.string(spec.complex.empty() ? jointTypeName(spec.type) : spec.complex);
      if (spec.complex != "spherical") w.vec3("axis", spec.axis);
      if (spec.complex == "universal") w.vec3("axis2", spec.axis2);
      if (spec.type == JointType::Helical) w.number("pitch", spec.pitch);
      if (spec.limits) w.numbers("limits", {spec.limits->min, spec.limits->max});
      if (spec.value) w.number("value", *spec.value);
      if (spec.mimic) {
        w.key("mimic");
        w.open('{');
        w.key("link");
        w.string(spec.mimic->link);
        w.number("multiplier", spec.mimic->multiplier);
        w.number("offset", spec.mimic->offset);
        w.close('}');
      }
      w.close('}');
      w.close('}');
    }
    w.close(']');
  }
  w.key("effectors");
  w.open('[');
  for (const EffectorSpec& spec : scene.effectors) {
    w.key(nullptr);
    w.open('{');
    w.key("name");
    w.string(spec.name);
    w.key("link");
    w.string(spec.link);
    w.vec3("offset", spec.offset);
    w.close('}');
  }
  w.close(']');
  if (!scene.targetsJson.empty()) w.section("targets", scene.targetsJson);
  if (!scene.solverJson.empty()) w.section("solver", scene.solverJson);
  w.close('}');
  return text;
}

}  // namespace ikplay
