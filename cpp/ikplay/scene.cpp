// Scene JSON format "ikplay-scene" version 1: parsing with field-path errors, building the tree, writing.
#include "ikplay/scene.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

// Ordered, so unknown keys are reported in document order and reserved sections keep their key order.
using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw InvalidInput(path + ": " + problem);
}

std::string member(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string element(const std::string& path, size_t index) { return path + "[" + std::to_string(index) + "]"; }

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

std::string describe(const Json& value) {
  if (value.is_array())
    return "array of " + std::to_string(value.size()) + (value.size() == 1 ? " element" : " elements");
  return value.type_name();
}

constexpr const char* kRangeProblem = "must be finite and at most 1e9 in magnitude";

// Walks the document again after a failed parse, keeping the path of the value being read, so that a number too
// large for a double (which nlohmann rejects while parsing) is reported at its field like any other bad number.
class ErrorLocator : public nlohmann::json_sax<Json> {
 public:
  explicit ErrorLocator(const std::string& text) : text_(text) {}

  [[noreturn]] void report() const {
    if (overflow_) fail(path(), kRangeProblem);
    const size_t end = std::min(errorByte_, text_.size());
    const size_t line = 1 + std::count(text_.begin(), text_.begin() + end, '\n');
    const size_t lineStart = text_.rfind('\n', end == 0 ? 0 : end - 1);
    const size_t column = lineStart == std::string::npos || end == 0 ? errorByte_ : errorByte_ - lineStart - 1;
    fail("scene",
         "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + detail_);
  }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& key) override {
    levels_.back().key = key;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string&, const Json::exception& error) override {
    overflow_ = error.id == 406;
    errorByte_ = position;
    // nlohmann's message repeats its own position ("... at line 1, column 6: detail"); keep the detail.
    const std::string message = error.what();
    const size_t column = message.find("column ");
    const size_t colon = message.find(": ", column == std::string::npos ? 0 : column);
    detail_ = colon == std::string::npos ? message : message.substr(colon + 2);
    return false;
  }

 private:
  struct Level {
    bool array;
    size_t index;
    std::string key;
  };

  bool value() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return true;
  }
  bool open(bool array) {
    levels_.push_back({array, 0, ""});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return value();
  }
  std::string path() const {
    std::string result;
    for (const Level& level : levels_) result = level.array ? element(result, level.index) : member(result, level.key);
    return result.empty() ? "scene" : result;
  }

  const std::string& text_;
  std::vector<Level> levels_;
  bool overflow_ = false;
  size_t errorByte_ = 0;
  std::string detail_;
};

// Far deeper than the format nests (5 levels), yet shallow enough for nlohmann's dump and copy, which recurse once
// per level: a pasted document nested 100,000 deep would otherwise overflow the stack (WebAssembly's is small).
constexpr int kMaxDepth = 64;

void checkDepth(const std::string& text) {
  int depth = 0;
  bool inString = false;
  size_t line = 1;
  size_t lineStart = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;  // the escaped character cannot end the string
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '\n') {
      ++line;
      lineStart = i + 1;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) {
        fail("scene", "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(i - lineStart + 1) +
                          ": nested deeper than " + std::to_string(kMaxDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

Json parseJson(const std::string& text) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) fail("scene", "empty document");
  checkDepth(text);
  try {
    return Json::parse(text);
  } catch (const Json::exception&) {
    ErrorLocator locator(text);
    Json::sax_parse(text, &locator);
    locator.report();
  }
}

// An object's members, after checking that it is an object and has no keys beyond `allowed`.
class Object {
 public:
  Object(const Json& value, const std::string& path, std::initializer_list<const char*> allowed)
      : value_(value), path_(path) {
    if (!value.is_object()) fail(path.empty() ? "scene" : path, "must be an object, got " + describe(value));
    for (const auto& entry : value.items()) {
      bool known = false;
      for (const char* key : allowed) known = known || entry.key() == key;
      if (known) continue;
      std::string list;
      for (const char* key : allowed) list += (list.empty() ? "" : ", ") + std::string(key);
      fail(member(path, entry.key()), "unknown key (allowed: " + list + ")");
    }
  }

  const Json* find(const char* key) const {
    const auto found = value_.find(key);
    return found == value_.end() ? nullptr : &*found;
  }
  const Json& require(const char* key, const std::string& expected) const {
    const Json* found = find(key);
    if (!found) fail(path(key), "missing (must be " + expected + ")");
    return *found;
  }
  std::string path(const char* key) const { return member(path_, key); }

 private:
  const Json& value_;
  std::string path_;
};

double readNumber(const Json& value, const std::string& path) {
  if (!value.is_number()) fail(path, "must be a number, got " + describe(value));
  const double number = value.get<double>();
  if (!std::isfinite(number) || std::abs(number) > kMaxMagnitude) fail(path, kRangeProblem);
  return number;
}

std::vector<double> readNumbers(const Json& value, const std::string& path, size_t count) {
  if (!value.is_array() || value.size() != count) {
    fail(path, "must be an array of " + std::to_string(count) + " numbers, got " + describe(value));
  }
  std::vector<double> numbers;
  for (size_t i = 0; i < count; ++i) numbers.push_back(readNumber(value[i], element(path, i)));
  return numbers;
}

glm::dvec3 readVec3(const Json& value, const std::string& path) {
  const std::vector<double> v = readNumbers(value, path, 3);
  return {v[0], v[1], v[2]};
}

std::string readName(const Json& value, const std::string& path) {
  if (!value.is_string() || value.get_ref<const std::string&>().empty()) {
    fail(path,
         "must be a non-empty string, got " + (value.is_string() ? std::string("empty string") : describe(value)));
  }
  return value.get<std::string>();
}

JointLimits readLimits(const Json& value, const std::string& path) {
  const std::vector<double> v = readNumbers(value, path, 2);
  if (v[0] > v[1]) fail(path, "min must not exceed max, got " + value.dump());
  return {v[0], v[1]};
}

// A joint type of the registry (joints/), or one of the scene's complex joints (expanded by buildModel).
JointType readJointType(const Json& value, const std::string& path, bool dh, std::string* complex) {
  const std::string allowed = dh ? "revolute, prismatic" : jointTypeNames() + ", spherical, universal";
  if (!value.is_string()) fail(path, "must be a string (one of " + allowed + "), got " + describe(value));
  const std::string& name = value.get_ref<const std::string&>();
  const std::optional<JointType> type = jointTypeFromName(name);
  if (dh && type && (*type == JointType::Revolute || *type == JointType::Prismatic)) return *type;
  if (!dh && type) return *type;
  if (!dh && (name == "spherical" || name == "universal")) {
    *complex = name;
    return JointType::Revolute;
  }
  fail(path, "unknown joint type " + quoted(name) + " (allowed: " + allowed + ")");
}

void readXyzRpy(const Json& value, const std::string& path, glm::dvec3& xyz, glm::dvec3& rpy) {
  const Object object(value, path, {"xyz", "rpy"});
  if (const Json* v = object.find("xyz")) xyz = readVec3(*v, object.path("xyz"));
  if (const Json* v = object.find("rpy")) rpy = readVec3(*v, object.path("rpy"));
}

const Json& readArray(const Json& value, const std::string& path) {
  if (!value.is_array()) fail(path, "must be an array, got " + describe(value));
  return value;
}

LinkSpec readLink(const Json& value, const std::string& path) {
  const Object object(value, path, {"name", "parent", "origin", "joint"});
  LinkSpec link;
  link.name = readName(object.require("name", "a non-empty string"), object.path("name"));
  if (const Json* parent = object.find("parent"); parent && !parent->is_null()) {
    if (!parent->is_string() || parent->get_ref<const std::string&>().empty()) {
      fail(object.path("parent"), "must be null or the name of a link, got " + describe(*parent));
    }
    link.parent = parent->get<std::string>();
  }
  if (const Json* origin = object.find("origin")) readXyzRpy(*origin, object.path("origin"), link.xyz, link.rpy);
  // A link without a joint section is rigidly attached.
  if (const Json* jointValue = object.find("joint")) {
    const Object joint(*jointValue, object.path("joint"), {"type", "axis", "axis2", "pitch", "limits", "value"});
    link.type = readJointType(joint.require("type", "one of " + jointTypeNames() + ", spherical, universal"),
                              joint.path("type"), false, &link.complex);
    const auto nonZeroAxis = [&](const char* key, glm::dvec3& axis) {
      if (const Json* value = joint.find(key)) {
        axis = readVec3(*value, joint.path(key));
        if (link.type != JointType::Fixed && glm::length(axis) == 0.0)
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
  }
  return link;
}

DhChain readDh(const Json& value) {
  const Object object(value, "dh", {"convention", "joints", "tool"});
  DhChain chain;
  const Json& convention = object.require("convention", "one of standard, modified");
  if (!convention.is_string()) {
    fail(object.path("convention"), "must be a string (one of standard, modified), got " + describe(convention));
  }
  if (convention == "standard") {
    chain.convention = DhConvention::Standard;
  } else if (convention == "modified") {
    chain.convention = DhConvention::Modified;
  } else {
    fail(object.path("convention"),
         "unknown convention " + quoted(convention.get<std::string>()) + " (allowed: standard, modified)");
  }
  const Json& joints = readArray(object.require("joints", "an array"), object.path("joints"));
  for (size_t i = 0; i < joints.size(); ++i) {
    const Object row(joints[i], element(object.path("joints"), i), {"type", "a", "alpha", "d", "theta", "limits"});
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
  const Object object(value, path, {"name", "link", "offset"});
  EffectorSpec effector;
  effector.name = readName(object.require("name", "a non-empty string"), object.path("name"));
  effector.link = readName(object.require("link", "the name of a link"), object.path("link"));
  if (const Json* offset = object.find("offset")) effector.offset = readVec3(*offset, object.path("offset"));
  return effector;
}

Transform rootTransform(const Scene& scene) {
  const glm::dquat& q = scene.rootQuaternion;
  const double length = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!std::isfinite(length) || length == 0.0) fail("root.quaternion", "must be finite with non-zero length");
  return fromPositionQuaternion(scene.rootPosition, q);
}

// Adds the links parent before child. Each link comes right after its not yet placed ancestors, so a list that is
// already in order keeps it. Walks up the parent chain iteratively: deep chains need no recursion.
void addLinks(const std::vector<LinkSpec>& specs, Model& model) {
  const size_t n = specs.size();
  std::unordered_map<std::string, int> byName;
  for (size_t i = 0; i < n; ++i) {
    if (specs[i].name.empty()) fail(element("links", i) + ".name", "must be a non-empty string");
    if (!byName.emplace(specs[i].name, static_cast<int>(i)).second) {
      fail(element("links", i) + ".name", "duplicate link name " + quoted(specs[i].name));
    }
  }
  std::vector<int> parentOf(n, -1);
  for (size_t i = 0; i < n; ++i) {
    if (specs[i].parent.empty()) continue;
    const auto found = byName.find(specs[i].parent);
    if (found == byName.end()) fail(element("links", i) + ".parent", "unknown link " + quoted(specs[i].parent));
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
          cycle += quoted(specs[*k].name) + " -> ";
        fail(element("links", j) + ".parent", "cycle through " + cycle + quoted(specs[j].name));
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
        modelIndex[*k] = model.addSphericalJoint(spec.name, parent, origin, spec.limits, element("links", *k));
      } else if (spec.complex == "universal") {
        modelIndex[*k] = model.addUniversalJoint(spec.name, parent, origin, spec.axis, spec.axis2, spec.limits,
                                                 element("links", *k));
      } else {
        Joint joint;
        joint.type = spec.type;
        joint.axis = spec.axis;
        joint.limits = spec.limits;
        joint.value = spec.value.value_or(0.0);
        joint.pitch = spec.pitch;
        modelIndex[*k] = model.addLink(spec.name, parent, origin, joint, element("links", *k));
      }
      for (size_t link = before; link < model.links.size(); ++link) linksOf[*k].push_back(static_cast<int>(link));
      state[*k] = State::Placed;
    }
  }
  // The pose in the scene's order; a complex joint's values in the order of its links.
  std::vector<int> order;
  for (const std::vector<int>& links : linksOf) order.insert(order.end(), links.begin(), links.end());
  model.orderPose(order);
}

Json vec3(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

Json xyzRpy(const glm::dvec3& xyz, const glm::dvec3& rpy) { return {{"xyz", vec3(xyz)}, {"rpy", vec3(rpy)}}; }

Json limits(const JointLimits& l) { return Json::array({l.min, l.max}); }

Json reserved(const std::string& text, const char* key) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& error) {
    fail(key, std::string("invalid JSON: ") + error.what());
  }
}

}  // namespace

Scene parseScene(const std::string& text) {
  const Json document = parseJson(text);
  const Object top(document, "",
                   {"format", "version", "name", "root", "links", "dh", "effectors", "targets", "solver"});
  const Json& format = top.require("format", "\"ikplay-scene\"");
  if (format != "ikplay-scene") fail("format", "must be \"ikplay-scene\", got " + format.dump());
  const Json& version = top.require("version", "1");
  if (!version.is_number() || version.get<double>() != 1.0) fail("version", "must be 1, got " + version.dump());

  Scene scene;
  if (const Json* name = top.find("name")) {
    if (!name->is_string()) fail("name", "must be a string, got " + describe(*name));
    scene.name = name->get<std::string>();
  }
  if (const Json* rootValue = top.find("root")) {
    const Object root(*rootValue, "root", {"position", "quaternion"});
    if (const Json* position = root.find("position")) scene.rootPosition = readVec3(*position, "root.position");
    if (const Json* quaternion = root.find("quaternion")) {
      const std::vector<double> q = readNumbers(*quaternion, "root.quaternion", 4);
      const glm::dquat value(q[3], q[0], q[1], q[2]);
      const double length = glm::length(value);
      if (length == 0.0) fail("root.quaternion", "must have non-zero length");
      scene.rootQuaternion = value / length;
    }
  }

  const Json* links = top.find("links");
  const Json* dh = top.find("dh");
  if (links && dh) fail("scene", "must have exactly one of links or dh, not both");
  if (!links && !dh) fail("scene", "must have links or dh");
  if (links) {
    readArray(*links, "links");
    for (size_t i = 0; i < links->size(); ++i) scene.links.push_back(readLink((*links)[i], element("links", i)));
  } else {
    scene.dh = readDh(*dh);
  }
  if (const Json* effectors = top.find("effectors")) {
    readArray(*effectors, "effectors");
    for (size_t i = 0; i < effectors->size(); ++i) {
      scene.effectors.push_back(readEffector((*effectors)[i], element("effectors", i)));
    }
  }
  if (const Json* targets = top.find("targets")) scene.targetsJson = targets->dump();
  if (const Json* solver = top.find("solver")) scene.solverJson = solver->dump();
  return scene;
}

Model buildModel(const Scene& scene) {
  const Transform root = rootTransform(scene);
  Model model;
  if (scene.dh) {
    model = modelFromDh(*scene.dh, root);
  } else {
    model.root = root;
    addLinks(scene.links, model);
  }
  for (size_t i = 0; i < scene.effectors.size(); ++i) {
    const EffectorSpec& spec = scene.effectors[i];
    const int link = model.findLink(spec.link);
    if (link < 0) fail(element("effectors", i) + ".link", "unknown link " + quoted(spec.link));
    model.addEffector(spec.name, link, spec.offset, element("effectors", i));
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
    Json dh = {{"convention", scene.dh->convention == DhConvention::Standard ? "standard" : "modified"},
               {"joints", joints}};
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
  if (!scene.targetsJson.empty()) document["targets"] = reserved(scene.targetsJson, "targets");
  if (!scene.solverJson.empty()) document["solver"] = reserved(scene.solverJson, "solver");
  return document.dump(2, ' ', false, Json::error_handler_t::replace);
}

}  // namespace ikplay
