// The one JSON reader: its own rules (duplicate keys, nesting cap, numbers beyond a double, how values are described)
// and the same rules and wording in every section that reads through it: the scene's links, dh, effectors and root,
// its targets and solver sections, and benchmark sets.
#include "ikplay/json_reader.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/scene.hpp"
#include "invalid_input_message.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

using json::Json;

// `base` with the first `from` replaced by `to` (fails the test when `from` is not there).
std::string edited(const std::string& base, const std::string& from, const std::string& to) {
  const size_t at = base.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? base : std::string(base).replace(at, from.size(), to);
}

std::string nested(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

// A benchmark set over the two-link arm, as text so that tests can edit it as text.
std::string twoLinkSet() {
  return std::string(R"({"scene": )") + fixtures::kTwoLinkArm +
         R"(, "seed": [0, 0], "targets": [{"position": [1, 0.5, 0]}, {"position": [0.5, 1, 0]}],
             "tolerance": {"position": 1e-5, "orientation": 1e-5}, "budgetMs": 5})";
}

// parseJson builds the tree itself (objects grow by moving their values, not copying them): the tree must be the one
// nlohmann's own parser builds, values, types and key order alike; dismantle must leave an empty container.
TEST(JsonReader, BuildsTheTreeNlohmannsParserBuildsAndDismantlesIt) {
  std::string text =
      R"({"k0": {"a": [1, -2, 3.5, "x", null, true, false, [], {}], "b": {"c": {"d": [[1], [2, [3]]]}}})";
  for (int i = 1; i < 40; ++i)
    text += ", \"k" + std::to_string(i) + "\": [" + std::to_string(i) + ", {\"v\": " + std::to_string(i) + "}]";
  text = R"({"first": "\u00e9\"\\", "doc": )" + text + "}, " + R"("big": 18446744073709551615, "last": [])" + "}";
  Json parsed = json::parseJson(text, "doc");
  const Json reference = Json::parse(text);
  EXPECT_EQ(parsed, reference);
  EXPECT_EQ(parsed.dump(), reference.dump());  // the same key order (== on objects compares them in order too)
  EXPECT_TRUE(parsed["big"].is_number_unsigned());
  json::dismantle(parsed);
  EXPECT_TRUE(parsed.is_object());
  EXPECT_TRUE(parsed.empty());
  Json array = Json::parse("[[1, [2]], {\"a\": {\"b\": [3]}}]");
  json::dismantle(array);
  EXPECT_EQ(array, Json::array());
}

TEST(JsonReader, DescribesAnOffendingValueByItsTextOrItsKindAndSize) {
  EXPECT_EQ(json::describe(Json("x")), "\"x\"");
  EXPECT_EQ(json::describe(Json(std::string(50, 'a'))), "\"" + std::string(37, 'a') + "...\"");
  EXPECT_EQ(json::describe(Json(2.5)), "2.5");
  EXPECT_EQ(json::describe(Json(-5)), "-5");
  EXPECT_EQ(json::describe(Json(true)), "true");
  EXPECT_EQ(json::describe(Json(nullptr)), "null");
  EXPECT_EQ(json::describe(Json::array({1})), "array of 1 element");
  EXPECT_EQ(json::describe(Json::array({1, 2})), "array of 2 elements");
  EXPECT_EQ(json::describe(Json::object()), "object");
}

TEST(JsonReader, RefusesADuplicateKeyNamingItWhereItStands) {
  EXPECT_EQ(errorOf([] { json::parseJson(R"({"a": 1, "b": {"c": 1, "c": 2}})", "doc"); }), "b.c: duplicate key");
  EXPECT_EQ(errorOf([] { json::parseJson(R"({"l": [{"x": 1}, [], {"y": 1, "x": 2, "y": 3}]})", "doc"); }),
            "l[2].y: duplicate key");
  EXPECT_EQ(errorOf([] { json::parseJson(R"([{"w": 1, "w": 1}])", "targets", "targets"); }),
            "targets[0].w: duplicate key");
  // The same key in sibling objects, or in an object and the one it holds, is no duplicate.
  EXPECT_NO_THROW(json::parseJson(R"({"x": {"x": 1}, "l": [{"x": 1}, {"x": 2}]})", "doc"));
}

TEST(JsonReader, CapsNestingAt64LevelsWhereverTheDeepValueStands) {
  EXPECT_EQ(json::kMaxNesting, 64);
  EXPECT_NO_THROW(json::parseJson(nested(64), "doc"));
  EXPECT_EQ(errorOf([] { json::parseJson(nested(65), "doc"); }),
            "doc: invalid JSON at line 1, column 65: nested deeper than 64 levels");
  EXPECT_EQ(errorOf([] { json::parseJson("{\"a\":\n [" + nested(64) + "]}", "doc"); }),
            "doc: invalid JSON at line 2, column 65: nested deeper than 64 levels");
  // Brackets inside strings, escaped quotes included, are text.
  EXPECT_NO_THROW(json::parseJson(R"({"a": "\"[[[[)" + std::string(100, '[') + "\"}", "doc"));
}

TEST(JsonReader, NamesTheFieldOfANumberTooLargeForADouble) {
  EXPECT_EQ(errorOf([] { json::parseJson(R"({"a": [1, {"b": 1e999}]})", "doc"); }),
            "a[1].b: must be finite and at most 1e9 in magnitude");
  EXPECT_EQ(errorOf([] { json::parseJson(R"([[0, 0], [0, -1e400]])", "seed", "seed"); }),
            "seed[1][1]: must be finite and at most 1e9 in magnitude");
  EXPECT_EQ(errorOf([] { json::parseJson("1e999", "doc"); }), "doc: must be finite and at most 1e9 in magnitude");
}

TEST(JsonReader, LocatesSyntaxErrorsByLineAndColumn) {
  EXPECT_EQ(errorOf([] {
              json::parseJson("{\"a\": 1,\n \"b\" 2}", "doc");
            }).rfind("doc: invalid JSON at line 2, column 6: ", 0),
            0u);
  EXPECT_EQ(errorOf([] { json::parseJson("[1, 2", "doc"); }).rfind("doc: invalid JSON at line 1, column 6: ", 0), 0u);
  EXPECT_EQ(errorOf([] { json::parseJson(" \n ", "doc"); }), "doc: empty document");
}

TEST(JsonReader, ReadsTypedValuesWithOneWording) {
  EXPECT_EQ(errorOf([] { json::readNumber(Json("x"), "solver.damping"); }),
            "solver.damping: must be a number, got \"x\"");
  EXPECT_EQ(errorOf([] { json::readNumber(Json(-2e9), "a"); }), "a: must be finite and at most 1e9 in magnitude");
  EXPECT_EQ(errorOf([] {
              json::readVec3(Json::array({1, 2}), "links[3].joint.axis");
            }),
            "links[3].joint.axis: must be an array of 3 numbers, got array of 2 elements");
  EXPECT_EQ(errorOf([] { json::readWholeNumber(Json(2.5), "n"); }), "n: must be an integer, got 2.5");
  EXPECT_EQ(json::readWholeNumber(Json(9007199254740991.0), "n"), 9007199254740991.0);
  EXPECT_EQ(errorOf([] { json::readWholeNumber(Json(1e20), "n"); }),
            "n: must be an integer of at most 2^53 in magnitude, got 1e+20");
  EXPECT_EQ(errorOf([] { json::readBool(Json("yes"), "b"); }), "b: must be true or false, got \"yes\"");
  EXPECT_EQ(errorOf([] { json::readNonEmptyString(Json(""), "s"); }), "s: must be a non-empty string, got \"\"");
  EXPECT_EQ(errorOf([] { json::JsonObject(Json::array(), "", {"a"}, "scene"); }),
            "scene: must be an object, got array of 0 elements");
  EXPECT_EQ(errorOf([] {
              json::JsonObject(Json::parse(R"({"a": 1, "z": 2})"), "p", {"a", "b"});
            }),
            "p.z: unknown key (allowed: a, b)");
  EXPECT_EQ(errorOf([] { json::JsonObject(Json::object(), "p", {"a"}).require("a", "a number"); }),
            "p.a: missing (must be a number)");
}

struct SectionCase {
  std::string name;
  std::function<void(const std::string&)> read;
  std::string text;     // an input holding the section's bad spot
  std::string message;  // the whole message expected
};

void PrintTo(const SectionCase& c, std::ostream* out) { *out << c.name; }

void parseAndBuild(const std::string& text) { buildModel(parseScene(text)); }

void goals(const std::string& text) { parseGoals(fixtures::planarArm({1.0, 0.5}), text); }

void solver(const std::string& text) { parseSolverOptions(text); }

void set(const std::string& text) { parseBenchmarkSet(text); }

const std::string kArm = fixtures::kTwoLinkArm;
const std::string kDh = R"({"format": "ikplay-scene", "version": 1,
  "dh": {"convention": "standard", "joints": [{"a": 0.5, "alpha": 0}], "tool": {"xyz": [0, 0, 0.1]}}})";

// A scene with `member` ("\"targets\": ...") added after its effectors.
std::string armWith(const std::string& member) {
  return edited(kArm, R"("offset": [0.7, 0, 0] } ])", R"("offset": [0.7, 0, 0] } ], )" + member);
}

// Every section nests under the same cap of 64 levels, counted over its whole document and refused at the bracket
// that goes one level deeper; at exactly 64 levels the reader gets to the value and says what is wrong with it.
std::vector<SectionCase> nestingCap() {
  std::vector<SectionCase> cases;
  const auto add = [&](const std::string& name, const std::function<void(const std::string&)>& read,
                       const std::string& before, int depthBefore, const std::string& after,
                       const std::string& document, const std::string& shallowProblem) {
    // 64 levels in all: no nesting error, but the section's own.
    cases.push_back({name + "At64", read, before + nested(64 - depthBefore) + after, shallowProblem});
    cases.push_back({name + "At65", read, before + nested(65 - depthBefore) + after,
                     document + ": invalid JSON at line 1, column " + std::to_string(before.size() + 65 - depthBefore) +
                         ": nested deeper than 64 levels"});
  };
  const std::string scene = R"({"format": "ikplay-scene", "version": 1, )";
  const std::string links = scene + R"("links": [], )";
  add("SceneName", parseAndBuild, links + R"("name": )", 1, "}", "scene",
      "name: must be a string, got array of 1 element");
  add("SceneRoot", parseAndBuild, links + R"("root": {"position": )", 2, "}}", "scene",
      "root.position: must be an array of 3 numbers, got array of 1 element");
  add("Links", parseAndBuild, scene + R"("links": )", 1, "}", "scene",
      "links[0]: must be an object, got array of 1 element");
  add("Dh", parseAndBuild, scene + R"("dh": {"convention": "standard", "joints": )", 2, "}}", "scene",
      "dh.joints[0]: must be an object, got array of 1 element");
  add("Effectors", parseAndBuild, links + R"("effectors": )", 1, "}", "scene",
      "effectors[0]: must be an object, got array of 1 element");
  add("SceneTargets", parseAndBuild, links + R"("targets": )", 1, "}", "scene",
      "targets[0]: must be an object, got array of 1 element");
  add("SceneSolver", parseAndBuild, links + R"("solver": {"nullspaceGains": )", 2, "}}", "scene",
      "solver.nullspaceGains[0]: must be a number, got array of 1 element");
  add("Targets", goals, "", 0, "", "targets", "targets[0]: must be an object, got array of 1 element");
  add("Solver", solver, R"({"restPose": )", 1, "}", "solver",
      "solver.restPose[0]: must be a number, got array of 1 element");
  add("SetScene", set, R"({"scene": )" + links + R"("effectors": )", 2, "}}", "set",
      "scene.effectors[0]: must be an object, got array of 1 element");
  add("SetSeed", set, R"({"seed": )", 1, "}", "set", "scene: missing (must be a scene)");
  add("SetTargets", set, R"({"scene": )" + Json::parse(kArm).dump() + R"(, "seed": [0, 0], "targets": )", 1, "}", "set",
      "targets[0][0]: must be an object, got array of 1 element");
  return cases;
}

// An object of a section: where a member can be put into it (before `before`, its first occurrence in `base`), its
// path, a key it has with another value for that key, and the keys it allows.
struct ObjectSpot {
  std::string name;
  std::function<void(const std::string&)> read;
  std::string base;
  std::string before;
  std::string path;
  std::string key, value;
  std::string allowed;
};

std::vector<ObjectSpot> objectSpots() {
  const std::string solverKeys =
      "method, positionTolerance, orientationTolerance, maxIterations, timeBudgetMs, damping, warmStartDamping, "
      "adaptiveDamping, adaptiveThreshold, svdCutoff, maxJointStep, maxTargetDistance, stepSize, nullspaceGains, "
      "restPose, limits, "
      "maxRestarts, seed, stallIterations, stallTolerance, restartIterations, restartTolerance, trustRadius, "
      "settleTolerance, recordTrace";
  const std::string targetKeys = "effector, position, quaternion, weight, enabled";
  const std::string sceneKeys = "format, version, name, root, links, dh, effectors, targets, solver";
  const std::string setKeys = "scene, seed, targets, positionOnly, tolerance, budgetMs";
  const std::string withTargets = armWith(R"("targets": [{"position": [1, 0, 0]}])");
  const std::string withSolver = armWith(R"("solver": {"method": "dls"})");
  return {
      {"SceneTop", parseAndBuild, kArm, R"("format")", "", "version", "1", sceneKeys},
      {"SceneRoot", parseAndBuild, kArm, R"("position": [0, 0, 0], "quaternion")", "root", "quaternion", "[0, 0, 1, 0]",
       "position, quaternion"},
      {"Link", parseAndBuild, kArm, R"("name": "fore")", "links[1]", "name", R"("elbow")",
       "name, parent, origin, joint"},
      {"LinkOrigin", parseAndBuild, kArm, R"("xyz": [1, 0, 0])", "links[1].origin", "xyz", "[2, 0, 0]", "xyz, rpy"},
      {"Joint", parseAndBuild, kArm, R"("type": "revolute", "axis": [0, 0, 1] })", "links[1].joint", "type",
       R"("prismatic")", "type, axis, axis2, pitch, limits, value, mimic"},
      {"Dh", parseAndBuild, kDh, R"("convention")", "dh", "convention", R"("modified")", "convention, joints, tool"},
      {"DhRow", parseAndBuild, kDh, R"("a": 0.5)", "dh.joints[0]", "a", "1", "type, a, alpha, d, theta, limits"},
      {"DhTool", parseAndBuild, kDh, R"("xyz": [0, 0, 0.1])", "dh.tool", "xyz", "[0, 0, 0]", "xyz, rpy"},
      {"Effector", parseAndBuild, kArm, R"("name": "hand")", "effectors[0]", "link", R"("upper")",
       "name, link, offset"},
      {"SceneTargets", parseAndBuild, withTargets, R"("position": [1, 0, 0]}])", "targets[0]", "position", "[0, 1, 0]",
       targetKeys},
      {"SceneSolver", parseAndBuild, withSolver, R"("method": "dls")", "solver", "method", R"("lm")", solverKeys},
      {"Targets", goals, R"([{"position": [1, 0, 0]}, {"position": [0, 1, 0]}])", R"("position": [0, 1, 0])",
       "targets[1]", "position", "[0, 0, 1]", targetKeys},
      {"Solver", solver, R"({"method": "dls"})", R"("method")", "solver", "method", R"("lm")", solverKeys},
      {"SetTop", set, twoLinkSet(), R"("scene")", "", "budgetMs", "6", setKeys},
      {"SetTolerance", set, twoLinkSet(), R"("position": 1e-5)", "tolerance", "orientation", "1",
       "position, orientation"},
      {"SetScene", set, twoLinkSet(), R"("name": "hand")", "scene.effectors[0]", "name", R"("grip")",
       "name, link, offset"},
      {"SetTarget", set, twoLinkSet(), R"("position": [0.5, 1, 0])", "targets[1]", "position", "[0, 0, 0]", targetKeys},
  };
}

// Each reader refuses a key given twice, naming the key by its whole path.
std::vector<SectionCase> duplicateKeys() {
  std::vector<SectionCase> cases;
  for (const ObjectSpot& o : objectSpots()) {
    // The key again, in front: the spot names the object's second use of it, its original.
    cases.push_back({o.name, o.read, edited(o.base, o.before, "\"" + o.key + "\": " + o.value + ", " + o.before),
                     json::member(o.path, o.key) + ": duplicate key"});
  }
  return cases;
}

// Each object of each section lists the keys it allows when it meets another.
std::vector<SectionCase> unknownKeys() {
  std::vector<SectionCase> cases;
  for (const ObjectSpot& o : objectSpots()) {
    cases.push_back({o.name, o.read, edited(o.base, o.before, R"("bogus": 1, )" + o.before),
                     json::member(o.path, "bogus") + ": unknown key (allowed: " + o.allowed + ")"});
  }
  return cases;
}

class EverySection : public testing::TestWithParam<SectionCase> {};

TEST_P(EverySection, RefusesItWithTheOneWording) {
  const SectionCase& c = GetParam();
  EXPECT_EQ(errorOf([&] { c.read(c.text); }), c.message) << c.text;
}

const auto kCaseName = [](const testing::TestParamInfo<SectionCase>& info) { return info.param.name; };

INSTANTIATE_TEST_SUITE_P(DuplicateKey, EverySection, testing::ValuesIn(duplicateKeys()), kCaseName);
INSTANTIATE_TEST_SUITE_P(Nesting, EverySection, testing::ValuesIn(nestingCap()), kCaseName);
INSTANTIATE_TEST_SUITE_P(UnknownKey, EverySection, testing::ValuesIn(unknownKeys()), kCaseName);

}  // namespace
}  // namespace ikplay
