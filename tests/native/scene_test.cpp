// Scene JSON: the issue's example, round trips, link ordering, and every bad input with its field path.
#include "ikplay/scene.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "ikplay/forward_kinematics.hpp"
#include "invalid_input_message.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

using Json = nlohmann::ordered_json;

const char* kDhArm = R"({
  "format": "ikplay-scene", "version": 1, "name": "dh arm",
  "dh": { "convention": "standard",
          "joints": [ { "type": "revolute", "a": 0, "alpha": 1.5708, "d": 0, "theta": 0, "limits": [-2.8, 2.8] },
                      { "a": 0.5, "alpha": 0 } ],
          "tool": { "xyz": [0, 0, 0.1], "rpy": [0, 0, 0] } }
})";

KinematicsData kinematics(const Model& model, const std::vector<double>& pose) {
  KinematicsData data;
  forwardKinematics(model, pose, data);
  return data;
}

void expectSameKinematics(const Model& a, const Model& b, const std::vector<double>& pose) {
  const KinematicsData da = kinematics(a, pose), db = kinematics(b, pose);
  ASSERT_EQ(da.links.size(), db.links.size());
  ASSERT_EQ(da.effectors.size(), db.effectors.size());
  for (size_t i = 0; i < da.links.size(); ++i) {
    EXPECT_EQ(a.links[i].name, b.links[i].name);
    EXPECT_NEAR(glm::length(da.links[i].translation - db.links[i].translation), 0.0, 1e-14);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(da.links[i].rotation[c] - db.links[i].rotation[c]), 0.0, 1e-14);
  }
  for (size_t i = 0; i < da.effectors.size(); ++i) {
    EXPECT_EQ(a.effectors[i].name, b.effectors[i].name);
    EXPECT_NEAR(glm::length(da.effectors[i].translation - db.effectors[i].translation), 0.0, 1e-14);
  }
}

TEST(Scene, TheSpecificationsExampleReadsAsWritten) {
  const Scene scene = parseScene(fixtures::kTwoLinkArm);
  EXPECT_EQ(scene.name, "two-link arm");
  ASSERT_EQ(scene.links.size(), 2u);
  EXPECT_EQ(scene.links[0].parent, "");
  EXPECT_EQ(scene.links[1].parent, "upper");
  EXPECT_EQ(scene.links[0].type, JointType::Revolute);
  ASSERT_TRUE(scene.links[0].limits);
  EXPECT_EQ(scene.links[0].limits->min, -3.14);
  EXPECT_EQ(scene.links[0].value, 0.3);
  EXPECT_FALSE(scene.links[1].value);
  ASSERT_EQ(scene.effectors.size(), 1u);
  EXPECT_EQ(scene.effectors[0].offset, glm::dvec3(0.7, 0.0, 0.0));

  const Model model = buildModel(scene);
  EXPECT_EQ(model.defaultPose(), (std::vector<double>{0.3, 0.0}));
  const KinematicsData data = kinematics(model, {0.0, 3.14159265358979323846 / 2});
  EXPECT_NEAR(glm::length(data.effectors[0].translation - glm::dvec3(1.0, 0.7, 0.0)), 0.0, 1e-15);
}

TEST(Scene, RootPoseMovesTheWholeTreeAndItsQuaternionIsNormalised) {
  Json json = Json::parse(fixtures::kTwoLinkArm);
  json["root"] = {{"position", {1, 2, 3}}, {"quaternion", {0, 0, 2, 2}}};  // 90 degrees about z, not unit length
  const Scene scene = parseScene(json.dump());
  EXPECT_NEAR(glm::length(scene.rootQuaternion), 1.0, 1e-15);
  const KinematicsData data = kinematics(buildModel(scene), {0.0, 0.0});
  EXPECT_NEAR(glm::length(data.effectors[0].translation - glm::dvec3(1.0, 3.7, 3.0)), 0.0, 1e-14);
}

TEST(Scene, WrittenLinksSceneReadsBackToTheSameModelAndKeepsReservedSections) {
  Json json = Json::parse(fixtures::kTwoLinkArm);
  json["root"] = {{"position", {0.1, 1.0 / 3.0, -2e-7}}, {"quaternion", {0.1, 0.2, 0.3, 0.9}}};
  json["links"][1]["origin"]["rpy"] = {0.1, 2.0 / 3.0, -1e-300};
  json["links"][1]["joint"]["type"] = "prismatic";
  json["links"][1]["joint"]["axis"] = {1, 2, 3};
  json["links"].push_back({{"name", "wrist"}, {"parent", "fore"}, {"joint", {{"type", "fixed"}}}});
  json["targets"] = Json::parse(R"([{"effector": "hand", "position": [1, 2, 3], "enabled": false}])");
  json["solver"] = {{"method", "dls"}, {"damping", 0.1}};
  const Scene scene = parseScene(json.dump());
  const Scene again = parseScene(writeScene(scene));
  EXPECT_EQ(again.links[1].axis, glm::dvec3(1.0, 2.0, 3.0));  // as written, normalised only in the model
  EXPECT_EQ(again.links[1].rpy, scene.links[1].rpy);
  EXPECT_EQ(again.rootPosition, scene.rootPosition);
  EXPECT_EQ(Json::parse(again.targetsJson), json["targets"]);
  EXPECT_EQ(Json::parse(again.solverJson), json["solver"]);
  EXPECT_EQ(writeScene(again), writeScene(scene));
  expectSameKinematics(buildModel(scene), buildModel(again), {0.4, -0.2});
}

TEST(Scene, WrittenDhSceneReadsBackToTheSameModel) {
  Json json = Json::parse(kDhArm);
  json["dh"]["tool"]["rpy"] = {0.3, -0.2, 1.1};
  json["dh"]["joints"][1]["type"] = "prismatic";
  json["effectors"] = {{{"name", "elbow"}, {"link", "link2"}, {"offset", {0.1, 0, 0}}}};
  const Scene scene = parseScene(json.dump());
  const std::string written = writeScene(scene);
  EXPECT_TRUE(Json::parse(written).contains("dh"));
  EXPECT_FALSE(Json::parse(written).contains("links"));
  const Scene again = parseScene(written);
  ASSERT_TRUE(again.dh);
  EXPECT_EQ(again.dh->convention, DhConvention::Standard);
  EXPECT_EQ(again.dh->joints[1].type, JointType::Prismatic);
  const Model model = buildModel(again);
  EXPECT_GE(model.findEffector("tool"), 0);
  EXPECT_GE(model.findEffector("elbow"), 0);
  expectSameKinematics(buildModel(scene), model, {0.7, 0.2});
}

// writeScene writes its text directly (no document: a document's destructor allocates, which on a full heap aborted
// the module): the text must be what nlohmann's dump(2) makes of the same content, byte for byte, sections included.
TEST(Scene, WrittenTextIsTheCanonicalPrettyDumpOfItsContent) {
  Json json = Json::parse(fixtures::kTwoLinkArm);
  json["name"] = "arm \"\u00e9\\ \n\t\u0001 \u4e2d";
  json["root"] = {{"position", {1, 2.5, -3}}, {"quaternion", {0, 0, 0.7071067811865476, 0.7071067811865476}}};
  json["links"][0]["joint"]["value"] = 1e-7;
  json["links"][1]["joint"] = {{"type", "helical"}, {"axis", {1, 0, 0}}, {"pitch", 0.01}, {"limits", {-1, 1}}};
  json["links"].push_back(
      {{"name", "u"}, {"parent", "fore"}, {"joint", {{"type", "universal"}, {"axis2", {0, 0, 1}}}}});
  json["links"].push_back({{"name", "s"}, {"parent", "u"}, {"joint", {{"type", "spherical"}}}});
  json["links"].push_back({{"name", "m"},
                           {"parent", "upper"},
                           {"origin", {{"xyz", {123456789, 0, 0}}, {"rpy", {0, 1e-300, 3}}}},
                           {"joint", {{"type", "revolute"}, {"mimic", {{"link", "upper"}, {"multiplier", -2}}}}}});
  json["effectors"][0]["name"] = "h\"and\\";
  json["effectors"].push_back({{"name", "tip"}, {"link", "s"}});
  json["targets"] = Json::parse(R"([{"effector": "h\"and\\", "position": [1, 2, 3], "quaternion": [0, 0, 0, 1]},
                                    {"effector": "tip", "position": [0.5, 0, 0], "enabled": false}])");
  json["solver"] = {
      {"method", "dls"}, {"damping", 0.2}, {"restPose", {0, 0.1, 0, 0, 0, 0, 0}}, {"nullspaceGains", Json::array()}};
  const Scene scene = parseScene(json.dump());
  const std::string written = writeScene(scene);
  EXPECT_EQ(written, Json::parse(written).dump(2));
  EXPECT_EQ(Json::parse(written)["name"], json["name"]);
  EXPECT_EQ(Json::parse(written)["targets"], json["targets"]);
  EXPECT_EQ(Json::parse(written)["solver"], json["solver"]);
  expectSameKinematics(buildModel(scene), buildModel(parseScene(written)), buildModel(scene).defaultPose());

  Json dh = Json::parse(kDhArm);
  dh["effectors"] = Json::array();
  const std::string writtenDh = writeScene(parseScene(dh.dump()));
  EXPECT_EQ(writtenDh, Json::parse(writtenDh).dump(2));
}

TEST(Scene, LinksMayComeBeforeTheirParentsAndThePoseKeepsTheScenesOrder) {
  Json json = Json::parse(fixtures::kTwoLinkArm);
  json["links"][1]["joint"]["value"] = -0.5;
  Json reversed = json;
  reversed["links"] = {json["links"][1], json["links"][0]};
  const Model sorted = buildModel(parseScene(json.dump()));
  const Model model = buildModel(parseScene(reversed.dump()));
  EXPECT_EQ(model.links[0].name, "upper");
  EXPECT_EQ(model.defaultPose(), (std::vector<double>{-0.5, 0.3}));
  const KinematicsData a = kinematics(sorted, {0.3, -0.5}), b = kinematics(model, {-0.5, 0.3});
  EXPECT_NEAR(glm::length(a.effectors[0].translation - b.effectors[0].translation), 0.0, 1e-15);
}

TEST(Scene, BothDhConventionsAreWrittenByTheirNames) {
  for (const char* convention : {"standard", "modified"}) {
    Json json = Json::parse(kDhArm);
    json["dh"]["convention"] = convention;
    const Scene scene = parseScene(json.dump());
    EXPECT_EQ(scene.dh->convention,
              std::string(convention) == "standard" ? DhConvention::Standard : DhConvention::Modified);
    EXPECT_EQ(Json::parse(writeScene(scene))["dh"]["convention"], convention);
  }
}

TEST(Scene, CheckPoseRejectsAPoseOfTheWrongLength) {
  const Model model = buildModel(parseScene(fixtures::kTwoLinkArm));
  try {
    model.checkPose({0.1, 0.2, 0.3});
    ADD_FAILURE() << "no error";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()).rfind("pose: ", 0), 0u) << error.what();
  }
}

struct BadInput {
  std::string name;
  std::string text;
  std::string message;  // the message's expected start: the field path and usually the whole problem
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

std::string changed(const char* base, const std::function<void(Json&)>& change) {
  Json json = Json::parse(base);
  change(json);
  return json.dump(2);
}

// The targets and solver sections are checked when the scene is loaded, not first when a solver is made from them.
TEST(Scene, TargetsAndSolverSectionsAreValidatedWhenTheSceneIsLoaded) {
  const auto loadError = [](const std::function<void(Json&)>& change) {
    return errorOf([&] { buildModel(parseScene(changed(fixtures::kTwoLinkArm, change))); });
  };
  EXPECT_EQ(loadError([](Json& j) {
              j["solver"] = {{"maxIterations", -5}};
            }).rfind("solver.maxIterations: must be a finite number >= 1 and <= ", 0),
            0u);
  EXPECT_EQ(loadError([](Json& j) {
              j["solver"] = {{"recordTrace", "yes"}};
            }),
            "solver.recordTrace: must be true or false, got \"yes\"");
  EXPECT_EQ(loadError([](Json& j) {
              j["solver"] = {{"method", "dls"}, {"damping", "x"}};
            }),
            "solver.damping: must be a number, got \"x\"");
  EXPECT_EQ(loadError([](Json& j) {
              j["solver"] = {{"method", 3}};
            }).rfind("solver.method: must be a string (one of analytic2, ", 0),
            0u);
  EXPECT_EQ(loadError([](Json& j) { j["solver"] = "dls"; }), "solver: must be an object, got \"dls\"");
  // What needs the model: a rest pose of the wrong length, an effector the scene does not have.
  EXPECT_EQ(loadError([](Json& j) {
              j["solver"] = {{"restPose", {0, 0, 0}}};
            }),
            "solver.restPose: must have 2 values (one per moving joint), got 3");
  EXPECT_EQ(loadError([](Json& j) {
              j["targets"] = {{{"effector", "ghost"}, {"position", {1, 0, 0}}}};
            }),
            "targets[0].effector: unknown effector \"ghost\"");
  EXPECT_EQ(loadError([](Json& j) {
              j["targets"] = {{"position", {1, 0, 0}}};
            }),
            "targets: must be an array, got object");
  EXPECT_EQ(loadError([](Json& j) {
              j["targets"] = {{{"position", {1, 0, 0}}, {"quaternion", {0, 0, 0, 0}}}};
            }),
            "targets[0].quaternion: must have non-zero length");
  EXPECT_EQ(loadError([](Json& j) {
              j["targets"] = {{{"effector", "hand"}, {"position", {1, 0, 0}}}};
              j["solver"] = {{"method", "dls"}, {"nullspaceGains", {0.1, 0.2}}, {"recordTrace", true}};
            }),
            "");
}

class SceneBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(SceneBadInput, FailsWithAMessageThatNamesTheFieldAndLeavesParsingUsable) {
  const BadInput& input = GetParam();
  try {
    buildModel(parseScene(input.text));
    ADD_FAILURE() << "no error for:\n" << input.text;
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.substr(0, input.message.size()), input.message) << message;
  }
  const Model model = buildModel(parseScene(fixtures::kTwoLinkArm));
  EXPECT_EQ(model.dof(), 2);
}

std::vector<BadInput> badInputs() {
  const char* arm = fixtures::kTwoLinkArm;
  const char* dh = kDhArm;
  return {
      {"InvalidJson", "{\n  \"format\": \"ikplay-scene\",\n  \"version\" 1\n}",
       "scene: invalid JSON at line 3, column 13: syntax error"},
      {"TruncatedJson", "{\"format\": ", "scene: invalid JSON at line 1, column 12: "},
      {"EmptyDocument", "", "scene: empty document"},
      {"BlankDocument", " \n\t ", "scene: empty document"},
      {"ArrayDocument", "[1, 2]", "scene: must be an object, got array of 2 elements"},
      {"NumberDocument", "42", "scene: must be an object, got 42"},
      {"MissingFormat", changed(arm, [](Json& j) { j.erase("format"); }), "format: missing"},
      {"WrongFormat", changed(arm, [](Json& j) { j["format"] = "urdf"; }), "format: must be \"ikplay-scene\""},
      {"WrongVersion", changed(arm, [](Json& j) { j["version"] = 2; }), "version: must be 1, got 2"},
      {"NeitherLinksNorDh", changed(arm, [](Json& j) { j.erase("links"); }), "scene: must have links or dh"},
      {"BothLinksAndDh", changed(arm, [](Json& j) { j["dh"] = Json::parse(kDhArm)["dh"]; }),
       "scene: must have exactly one of links or dh"},
      {"UnknownTopLevelKey", changed(arm, [](Json& j) { j["colour"] = "red"; }),
       "colour: unknown key (allowed: format, version, name, root, links, dh, effectors, targets, solver)"},
      {"UnknownJointKey",
       changed(arm,
               [](Json& j) {
                 j["links"][1]["joint"]["axes"] = {0, 0, 1};
               }),
       "links[1].joint.axes: unknown key (allowed: type, axis, axis2, pitch, limits, value, mimic)"},
      {"UnknownDhRowKey", changed(dh, [](Json& j) { j["dh"]["joints"][1]["offset"] = 0; }),
       "dh.joints[1].offset: unknown key (allowed: type, a, alpha, d, theta, limits)"},
      {"ZeroAxis",
       changed(arm,
               [](Json& j) {
                 j["links"][1]["joint"]["axis"] = {0, 0, 0};
               }),
       "links[1].joint.axis: must be a non-zero 3-vector"},
      {"UnknownParent", changed(arm, [](Json& j) { j["links"][1]["parent"] = "foo"; }),
       "links[1].parent: unknown link \"foo\""},
      {"DuplicateLinkNames", changed(arm, [](Json& j) { j["links"][1]["name"] = "upper"; }),
       "links[1].name: duplicate link name \"upper\""},
      {"DuplicateEffectorNames", changed(arm, [](Json& j) { j["effectors"].push_back(j["effectors"][0]); }),
       "effectors[1].name: duplicate effector name \"hand\""},
      {"EffectorNamedLikeTheDhTool",
       changed(dh,
               [](Json& j) {
                 j["effectors"] = {{{"name", "tool"}, {"link", "link1"}}};
               }),
       "effectors[0].name: duplicate effector name \"tool\""},
      {"Cycle",
       changed(arm,
               [](Json& j) {
                 j["links"][0]["parent"] = "fore";
                 j["links"].push_back({{"name", "free"}, {"parent", nullptr}});
               }),
       "links[0].parent: cycle through \"upper\" -> \"fore\" -> \"upper\""},
      {"LinkIsItsOwnParent", changed(arm, [](Json& j) { j["links"][1]["parent"] = "fore"; }),
       "links[1].parent: cycle through \"fore\" -> \"fore\""},
      {"LimitsMinAboveMax",
       changed(arm,
               [](Json& j) {
                 j["links"][0]["joint"]["limits"] = {1, -1};
               }),
       "links[0].joint.limits: min must not exceed max, got [1,-1]"},
      {"DhLimitsMinAboveMax",
       changed(dh,
               [](Json& j) {
                 j["dh"]["joints"][0]["limits"] = {2.8, -2.8};
               }),
       "dh.joints[0].limits: min must not exceed max"},
      {"NumberTooLargeForADouble", std::string(arm).replace(std::string(arm).find("[1, 0, 0]"), 9, "[1, 1e999, 0]"),
       "links[1].origin.xyz[1]: must be finite and at most 1e9 in magnitude"},
      {"HugeNumber", changed(arm, [](Json& j) { j["links"][0]["joint"]["value"] = 2e9; }),
       "links[0].joint.value: must be finite and at most 1e9 in magnitude"},
      {"HugeDhLength", changed(dh, [](Json& j) { j["dh"]["joints"][1]["a"] = -1e10; }),
       "dh.joints[1].a: must be finite and at most 1e9 in magnitude"},
      {"HugeRootPosition", changed(arm, [](Json& j) { j["root"]["position"][2] = 1e300; }),
       "root.position[2]: must be finite and at most 1e9 in magnitude"},
      {"StringForAVector", changed(arm, [](Json& j) { j["links"][0]["origin"]["xyz"] = "0 0 0"; }),
       "links[0].origin.xyz: must be an array of 3 numbers, got \"0 0 0\""},
      {"ShortVector",
       changed(arm,
               [](Json& j) {
                 j["links"][0]["origin"]["rpy"] = {0, 0};
               }),
       "links[0].origin.rpy: must be an array of 3 numbers, got array of 2 elements"},
      {"BooleanInAVector", changed(arm, [](Json& j) { j["effectors"][0]["offset"][1] = true; }),
       "effectors[0].offset[1]: must be a number, got true"},
      {"NumberForAName", changed(arm, [](Json& j) { j["links"][0]["name"] = 7; }),
       "links[0].name: must be a non-empty string, got 7"},
      {"EmptyName", changed(arm, [](Json& j) { j["links"][0]["name"] = ""; }), "links[0].name: must be a non-empty"},
      {"NumberForAParent", changed(arm, [](Json& j) { j["links"][1]["parent"] = 0; }),
       "links[1].parent: must be null or the name of a link, got 0"},
      {"ObjectForLinks", changed(arm, [](Json& j) { j["links"] = Json::object(); }),
       "links: must be an array, got object"},
      {"StringForAJoint", changed(arm, [](Json& j) { j["links"][0]["joint"] = "revolute"; }),
       "links[0].joint: must be an object, got \"revolute\""},
      {"StringForALimit", changed(arm, [](Json& j) { j["links"][0]["joint"]["limits"][0] = "-pi"; }),
       "links[0].joint.limits[0]: must be a number, got \"-pi\""},
      {"StringForTheSceneName", changed(arm, [](Json& j) { j["name"] = Json::array(); }),
       "name: must be a string, got array of 0 elements"},
      {"MissingJointType", changed(arm, [](Json& j) { j["links"][0]["joint"].erase("type"); }),
       "links[0].joint.type: missing"},
      {"UnknownJointType", changed(arm, [](Json& j) { j["links"][1]["joint"]["type"] = "ball"; }),
       "links[1].joint.type: unknown joint type \"ball\" (allowed: revolute, prismatic, helical, fixed, spherical, "
       "universal)"},
      {"FixedDhRow", changed(dh, [](Json& j) { j["dh"]["joints"][0]["type"] = "fixed"; }),
       "dh.joints[0].type: unknown joint type \"fixed\" (allowed: revolute, prismatic)"},
      {"UnknownDhConvention", changed(dh, [](Json& j) { j["dh"]["convention"] = "distal"; }),
       "dh.convention: unknown convention \"distal\" (allowed: standard, modified)"},
      {"MissingDhLength", changed(dh, [](Json& j) { j["dh"]["joints"][1].erase("a"); }), "dh.joints[1].a: missing"},
      {"StringForDhTool", changed(dh, [](Json& j) { j["dh"]["tool"] = "flange"; }),
       "dh.tool: must be an object, got \"flange\""},
      {"EffectorOnAMissingLink", changed(arm, [](Json& j) { j["effectors"][0]["link"] = "nowhere"; }),
       "effectors[0].link: unknown link \"nowhere\""},
      {"EffectorOnAMissingDhLink",
       changed(dh,
               [](Json& j) {
                 j["effectors"] = {{{"name", "e"}, {"link", "link3"}}};
               }),
       "effectors[0].link: unknown link \"link3\""},
      {"ZeroRootQuaternion",
       changed(arm,
               [](Json& j) {
                 j["root"]["quaternion"] = {0, 0, 0, 0};
               }),
       "root.quaternion: must have non-zero length"},
      {"ThreeNumberRootQuaternion",
       changed(arm,
               [](Json& j) {
                 j["root"]["quaternion"] = {0, 0, 1};
               }),
       "root.quaternion: must be an array of 4 numbers, got array of 3 elements"},
  };
}

INSTANTIATE_TEST_SUITE_P(Scene, SceneBadInput, testing::ValuesIn(badInputs()),
                         [](const testing::TestParamInfo<BadInput>& info) { return info.param.name; });

}  // namespace
}  // namespace ikplay
