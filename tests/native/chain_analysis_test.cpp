// planeNormal on the arms whose planarity is known: the two- and three-link planar arms, a planar arm with a sliding
// joint, the UR5 (spatial), and each way a chain can leave its plane.
#include "ikplay/chain_analysis.hpp"

#include <gtest/gtest.h>

#include "ikplay/scene.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

Joint joint(JointType type, glm::dvec3 axis) {
  Joint j;
  j.type = type;
  j.axis = axis;
  return j;
}

void expectNormal(const std::optional<glm::dvec3>& normal, const glm::dvec3& expected) {
  ASSERT_TRUE(normal.has_value());
  EXPECT_NEAR(glm::length(*normal - expected), 0.0, 1e-12);
}

TEST(ChainAnalysis, TheTwoLinkArmMovesInThePlaneNormalToItsAxes) {
  expectNormal(planeNormal(buildModel(parseScene(fixtures::kTwoLinkArm))), {0.0, 0.0, 1.0});
}

TEST(ChainAnalysis, TheThreeLinkPlanarArmMovesInThePlaneNormalToItsAxes) {
  expectNormal(planeNormal(fixtures::planarArm({1.0, 0.8, 0.6})), {0.0, 0.0, 1.0});
}

TEST(ChainAnalysis, TheUr5IsNotPlanar) { EXPECT_FALSE(planeNormal(fixtures::loadRobot("ur5.json")).has_value()); }

TEST(ChainAnalysis, APrismaticJointSlidingWithinThePlaneKeepsTheArmPlanar) {
  Model model;
  const int shoulder = model.addLink("shoulder", -1, Transform{}, joint(JointType::Revolute, {0.0, 0.0, 1.0}));
  const int slide =
      model.addLink("slide", shoulder, translation({1.0, 0.0, 0.0}), joint(JointType::Prismatic, {0.6, 0.8, 0.0}));
  const int wrist = model.addLink("wrist", slide, translation({0.5, 0.0, 0.0}), joint(JointType::Revolute, {0, 0, -1}));
  model.addEffector("hand", wrist, {0.3, 0.0, 0.0});
  expectNormal(planeNormal(model), {0.0, 0.0, 1.0});
}

TEST(ChainAnalysis, APrismaticJointSlidingOutOfThePlaneMakesItSpatial) {
  Model model;
  const int shoulder = model.addLink("shoulder", -1, Transform{}, joint(JointType::Revolute, {0.0, 0.0, 1.0}));
  model.addLink("lift", shoulder, translation({1.0, 0.0, 0.0}), joint(JointType::Prismatic, {0.0, 0.6, 0.8}));
  EXPECT_FALSE(planeNormal(model).has_value());
}

TEST(ChainAnalysis, ALinkOffsetAlongTheAxesLeavesThePlane) {
  Model model;
  const int shoulder = model.addLink("shoulder", -1, Transform{}, joint(JointType::Revolute, {0.0, 0.0, 1.0}));
  model.addLink("elbow", shoulder, translation({1.0, 0.0, 0.1}), joint(JointType::Revolute, {0.0, 0.0, 1.0}));
  EXPECT_FALSE(planeNormal(model).has_value());
}

TEST(ChainAnalysis, AnEffectorOffThePlaneMakesItSpatial) {
  Model model = fixtures::planarArm({1.0, 0.8});
  model.addEffector("tool", 1, {0.2, 0.0, 0.05});
  EXPECT_FALSE(planeNormal(model).has_value());
}

TEST(ChainAnalysis, NonParallelRevoluteAxesMakeItSpatial) {
  Model model;
  const int shoulder = model.addLink("shoulder", -1, Transform{}, joint(JointType::Revolute, {0.0, 0.0, 1.0}));
  model.addLink("elbow", shoulder, translation({1.0, 0.0, 0.0}), joint(JointType::Revolute, {0.0, 1e-6, 1.0}));
  EXPECT_FALSE(planeNormal(model).has_value());
}

TEST(ChainAnalysis, ATiltedRootTiltsTheNormalWithIt) {
  Model model = fixtures::planarArm({1.0, 0.8, 0.6});
  model.root = fromXyzRpy({0.5, -1.0, 2.0}, {0.4, -0.3, 1.1});
  expectNormal(planeNormal(model), model.root.rotation * glm::dvec3(0.0, 0.0, 1.0));
}

TEST(ChainAnalysis, AChainWithoutARevoluteJointHasNoNormal) {
  Model model;
  const int x = model.addLink("x", -1, Transform{}, joint(JointType::Prismatic, {1.0, 0.0, 0.0}));
  model.addLink("y", x, Transform{}, joint(JointType::Prismatic, {0.0, 1.0, 0.0}));
  EXPECT_FALSE(planeNormal(model).has_value());
  EXPECT_FALSE(planeNormal(Model{}).has_value());
}

}  // namespace
}  // namespace ikplay
