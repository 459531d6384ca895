// The reference robots in tests/data/robots: their published end-effector poses are the oracle for DH import and FK.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/scene.hpp"

namespace ikplay {
namespace {

nlohmann::json readRobot(const std::string& file) {
  std::ifstream in(std::string(IKPLAY_ROBOTS_DIR) + "/" + file);
  return nlohmann::json::parse(in);
}

// The robot file's DH keys wrapped as the `dh` section of a scene, read back through the scene parser.
Model modelOf(const nlohmann::json& robot) {
  nlohmann::json dh = {{"convention", robot["convention"]}, {"joints", robot["joints"]}};
  if (robot.contains("tool")) dh["tool"] = robot["tool"];
  const nlohmann::json scene = {{"format", "ikplay-scene"}, {"version", 1}, {"name", robot["name"]}, {"dh", dh}};
  return buildModel(parseScene(scene.dump()));
}

void expectCasesReproduced(const std::string& file) {
  const nlohmann::json robot = readRobot(file);
  const Model model = modelOf(robot);
  const double tolerance = robot["tolerance"].get<double>();
  const int tool = model.findEffector("tool");
  ASSERT_GE(tool, 0);
  ASSERT_FALSE(robot["cases"].empty());
  for (const auto& example : robot["cases"]) {
    SCOPED_TRACE(example["label"].get<std::string>());
    const std::vector<double> q = example["q"].get<std::vector<double>>();
    for (auto fk : {forwardKinematics, forwardKinematicsTraversal}) {
      KinematicsData data;
      fk(model, q, data);
      const Transform& pose = data.effectors[tool];
      // GLM indexes [column][row]; the files give rows.
      if (example.contains("position")) {
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(pose.translation[r], example["position"][r].get<double>(), tolerance);
      }
      if (example.contains("rotation")) {
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(pose.rotation[c][r], example["rotation"][r][c].get<double>(), tolerance);
          }
        }
      }
      if (example.contains("T")) {
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) EXPECT_NEAR(pose.rotation[c][r], example["T"][r][c].get<double>(), tolerance);
          EXPECT_NEAR(pose.translation[r], example["T"][r][3].get<double>(), tolerance);
        }
      }
    }
  }
}

TEST(ReferenceRobots, Puma560StandardDhReproducesThePublishedPoses) { expectCasesReproduced("puma560.json"); }

TEST(ReferenceRobots, PandaModifiedDhWithToolReproducesThePublishedPose) { expectCasesReproduced("panda.json"); }

TEST(ReferenceRobots, DhImportKeepsThePublishedJointLimitsWithoutClamping) {
  const nlohmann::json robot = readRobot("puma560.json");
  const Model model = modelOf(robot);
  ASSERT_EQ(model.dof(), 6);
  for (int i = 0; i < 6; ++i) {
    const Joint& joint = model.links[model.poseLinks()[i]].joint;
    ASSERT_TRUE(joint.limits);
    EXPECT_EQ(joint.limits->min, robot["joints"][i]["limits"][0].get<double>());
    EXPECT_EQ(joint.limits->max, robot["joints"][i]["limits"][1].get<double>());
  }
}

}  // namespace
}  // namespace ikplay
