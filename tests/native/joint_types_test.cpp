// The joint-type registry and the helical (screw) joint: its motion against the screw's closed form, its scene form,
// and the complex joints the model records.
#include <gtest/gtest.h>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/jacobian.hpp"
#include "ikplay/joints/joint_type.hpp"
#include "ikplay/scene.hpp"

namespace ikplay {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(JointTypes, TheRegistryListsEveryTypeOnceInTheEnumsOrderAndNamesReadBack) {
  int index = 0;
  for (auto it = jointTypesBegin(); it != jointTypesEnd(); ++it, ++index) {
    EXPECT_EQ(static_cast<int>((*it)->type), index);
    EXPECT_EQ(jointTypeFromName((*it)->name), (*it)->type);
    EXPECT_LE((*it)->values, kMaxJointValues);
  }
  EXPECT_EQ(index, 4);
  EXPECT_EQ(jointTypeNames(), "revolute, prismatic, helical, fixed");
  EXPECT_FALSE(jointTypeFromName("ball"));
}

TEST(JointTypes, AHelicalJointTurnsAboutItsAxisAndAdvancesPitchTimesTheAngle) {
  Model model;
  Joint joint;
  joint.type = JointType::Helical;
  joint.axis = {0.0, 0.0, 2.0};  // normalised when built
  joint.pitch = 0.05;
  const int screw = model.addLink("screw", -1, translation({0.0, 0.0, 1.0}), joint);
  model.addEffector("tip", screw, {0.5, 0.0, 0.0});
  EXPECT_EQ(model.dof(), 1);
  EXPECT_EQ(model.links[screw].poseCount, 1);
  KinematicsData data;
  for (double theta : {0.0, kPi / 2, 3 * kPi, -7.0}) {
    forwardKinematics(model, {theta}, data);
    // The closed form of a screw about z through (0, 0, 1): a point at radius 0.5 on a helix.
    const glm::dvec3 expected(0.5 * std::cos(theta), 0.5 * std::sin(theta), 1.0 + 0.05 * theta);
    EXPECT_NEAR(glm::length(data.effectors[0].translation - expected), 0.0, 1e-14) << theta;
    forwardKinematicsTraversal(model, {theta}, data);
    EXPECT_NEAR(glm::length(data.effectors[0].translation - expected), 0.0, 1e-14) << theta;
  }
  // The Jacobian column: the helix's tangent, and the rotation rate about z.
  forwardKinematics(model, {0.3}, data);
  const Eigen::MatrixXd jacobian = effectorJacobian(model, data, 0);
  EXPECT_NEAR(jacobian(0, 0), -0.5 * std::sin(0.3), 1e-14);
  EXPECT_NEAR(jacobian(1, 0), 0.5 * std::cos(0.3), 1e-14);
  EXPECT_NEAR(jacobian(2, 0), 0.05, 1e-14);
  EXPECT_NEAR(jacobian(5, 0), 1.0, 1e-14);
}

TEST(JointTypes, JointRangesAreTheLimitsOrTheTypesDefault) {
  Joint joint;
  joint.type = JointType::Prismatic;
  EXPECT_DOUBLE_EQ(jointRange(joint).max, 1.0);
  joint.type = JointType::Revolute;
  EXPECT_DOUBLE_EQ(jointRange(joint).min, -kPi);
  joint.limits = JointLimits{-0.2, 0.4};
  EXPECT_DOUBLE_EQ(jointRange(joint).max, 0.4);
  EXPECT_TRUE(jointTypeInfo(JointType::Revolute).periodic);
  EXPECT_FALSE(jointTypeInfo(JointType::Helical).periodic);
}

constexpr const char* kScrewAndWrist = R"({
  "format": "ikplay-scene", "version": 1, "name": "screw and wrist",
  "links": [
    { "name": "screw", "parent": null, "joint": { "type": "helical", "axis": [0, 0, 1], "pitch": 0.1, "limits": [-6, 6] } },
    { "name": "wrist", "parent": "screw", "origin": { "xyz": [0.5, 0, 0] }, "joint": { "type": "spherical", "limits": [-1, 1] } },
    { "name": "hinge", "parent": "wrist", "origin": { "xyz": [0.3, 0, 0] },
      "joint": { "type": "universal", "axis": [0, 0, 1], "axis2": [0, 1, 0] } }
  ],
  "effectors": [{ "name": "tip", "link": "hinge", "offset": [0.2, 0, 0] }]
})";

TEST(JointTypes, SceneHelicalAndComplexJointsBuildRecordedGroupsAndWriteBackTheSame) {
  const Scene scene = parseScene(kScrewAndWrist);
  const Model model = buildModel(scene);
  EXPECT_EQ(model.dof(), 1 + 3 + 2);
  EXPECT_EQ(model.links.size(), 1u + 3u + 2u);
  ASSERT_EQ(model.complexJoints.size(), 2u);
  EXPECT_EQ(model.complexJoints[0].name, "wrist");
  EXPECT_EQ(model.complexJoints[0].kind, "spherical");
  EXPECT_EQ(model.complexJoints[1].kind, "universal");
  ASSERT_EQ(model.complexJoints[0].links.size(), 3u);
  EXPECT_EQ(model.links[model.complexJoints[0].links[0]].name, "wrist.1");
  EXPECT_EQ(model.links[model.complexJoints[0].links[2]].name, "wrist");
  // The pose follows the scene: screw, then the wrist's three angles, then the hinge's two.
  EXPECT_EQ(model.links[model.poseLinks()[0]].name, "screw");
  EXPECT_EQ(model.links[model.poseLinks()[1]].name, "wrist.1");
  EXPECT_EQ(model.links[model.poseLinks()[5]].name, "hinge");
  EXPECT_DOUBLE_EQ(model.links[model.findLink("wrist.2")].joint.limits->max, 1.0);
  EXPECT_DOUBLE_EQ(model.links[model.findLink("screw")].joint.pitch, 0.1);

  const Model again = buildModel(parseScene(writeScene(scene)));
  ASSERT_EQ(again.links.size(), model.links.size());
  KinematicsData a, b;
  const std::vector<double> pose{1.0, 0.2, -0.3, 0.4, 0.5, -0.6};
  forwardKinematics(model, pose, a);
  forwardKinematics(again, pose, b);
  EXPECT_NEAR(glm::length(a.effectors[0].translation - b.effectors[0].translation), 0.0, 1e-15);
  EXPECT_EQ(again.complexJoints.size(), 2u);
}

TEST(JointTypes, SceneJointKeysBelongToTheirTypes) {
  const auto error = [](const std::string& joint) {
    const std::string text = R"({"format": "ikplay-scene", "version": 1, "name": "x", "links": [
      {"name": "a", "parent": null, "joint": )" +
                             joint + R"(}], "effectors": []})";
    try {
      buildModel(parseScene(text));
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error(R"({"type": "helical", "axis": [0, 0, 1]})"), "links[0].joint.pitch: missing (must be a number)");
  EXPECT_EQ(error(R"({"type": "revolute", "axis": [0, 0, 1], "pitch": 1})"),
            "links[0].joint.pitch: only helical joints have it");
  EXPECT_EQ(error(R"({"type": "spherical", "axis": [0, 0, 1]})"),
            "links[0].joint.axis: only non-spherical joints have it");
  EXPECT_EQ(error(R"({"type": "helical", "axis": [0, 0, 1], "pitch": 1e300})"),
            "links[0].joint.pitch: must be finite and at most 1e9 in magnitude");
}

}  // namespace
}  // namespace ikplay
