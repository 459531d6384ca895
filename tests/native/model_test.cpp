// Model builders, multi-DOF joints, pose interpolation and the transform helpers' round trips.
#include "ikplay/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtx/euler_angles.hpp>
#include <random>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/pose.hpp"
#include "ikplay/transform.hpp"

namespace ikplay {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectNear(const glm::dmat3& a, const glm::dmat3& b, double tolerance) {
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << " row " << r;
  }
}

Joint revolute(const glm::dvec3& axis) {
  Joint joint;
  joint.type = JointType::Revolute;
  joint.axis = axis;
  return joint;
}

TEST(Model, AddLinkNormalisesTheAxisAndNumbersThePose) {
  Model model;
  const int a = model.addLink("a", -1, Transform{}, revolute({0.0, 0.0, 2.0}));
  const int b = model.addLink("b", a, translation({1.0, 0.0, 0.0}), Joint{});
  Joint slide;
  slide.type = JointType::Prismatic;
  slide.axis = {3.0, 4.0, 0.0};
  const int c = model.addLink("c", b, Transform{}, slide);
  EXPECT_EQ(model.dof(), 2);
  EXPECT_EQ(model.links[a].poseIndex, 0);
  EXPECT_EQ(model.links[b].poseIndex, -1);
  EXPECT_EQ(model.links[c].poseIndex, 1);
  EXPECT_DOUBLE_EQ(model.links[a].joint.axis.z, 1.0);
  EXPECT_DOUBLE_EQ(model.links[c].joint.axis.x, 0.6);
  EXPECT_DOUBLE_EQ(model.links[c].joint.axis.y, 0.8);
  EXPECT_EQ(model.findLink("b"), b);
  EXPECT_EQ(model.findLink("missing"), -1);
}

TEST(Model, AddLinkRejectsBadArgumentsNamingTheField) {
  Model model;
  model.addLink("a", -1, Transform{}, revolute({0.0, 0.0, 1.0}), "links[0]");
  const auto expectMessage = [&](const std::string& name, int parent, const Transform& origin, const Joint& joint,
                                 const std::string& prefix) {
    try {
      model.addLink(name, parent, origin, joint, "links[1]");
      ADD_FAILURE() << "no error for " << prefix;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(std::string(error.what()).rfind(prefix, 0), 0u) << error.what();
    }
  };
  expectMessage("", -1, Transform{}, Joint{}, "links[1].name: ");
  expectMessage("a", -1, Transform{}, Joint{}, "links[1].name: duplicate");
  expectMessage("b", 1, Transform{}, Joint{}, "links[1].parent: ");
  expectMessage("b", -2, Transform{}, Joint{}, "links[1].parent: ");
  expectMessage("b", 0, translation({0.0, 2e9, 0.0}), Joint{}, "links[1].origin: must be finite");
  expectMessage("b", 0, Transform{glm::dmat3(2.0), glm::dvec3(0.0)}, Joint{}, "links[1].origin: ");
  expectMessage("b", 0, Transform{}, revolute({0.0, 0.0, 0.0}), "links[1].joint.axis: must be a non-zero 3-vector");
  expectMessage("b", 0, Transform{}, revolute({NAN, 0.0, 1.0}), "links[1].joint.axis: must be finite");
  Joint limited = revolute({1.0, 0.0, 0.0});
  limited.limits = JointLimits{1.0, -1.0};
  expectMessage("b", 0, Transform{}, limited, "links[1].joint.limits: ");
  limited.limits = JointLimits{-INFINITY, 1.0};
  expectMessage("b", 0, Transform{}, limited, "links[1].joint.limits: ");
  Joint valued = revolute({1.0, 0.0, 0.0});
  valued.value = INFINITY;
  expectMessage("b", 0, Transform{}, valued, "links[1].joint.value: ");
  EXPECT_EQ(model.links.size(), 1u);  // nothing half-added
  EXPECT_EQ(model.dof(), 1);
}

TEST(Model, AddEffectorRejectsDuplicatesMissingLinksAndBadOffsets) {
  Model model;
  model.addLink("a", -1, Transform{}, Joint{});
  model.addEffector("hand", 0, {1.0, 0.0, 0.0});
  EXPECT_THROW(model.addEffector("hand", 0, {0.0, 0.0, 0.0}), InvalidInput);
  EXPECT_THROW(model.addEffector("foot", 1, {0.0, 0.0, 0.0}), InvalidInput);
  EXPECT_THROW(model.addEffector("foot", 0, {0.0, NAN, 0.0}), InvalidInput);
  EXPECT_THROW(model.addEffector("", 0, {0.0, 0.0, 0.0}), InvalidInput);
  EXPECT_EQ(model.findEffector("hand"), 0);
  EXPECT_EQ(model.effectors.size(), 1u);
}

TEST(Model, CheckPoseRejectsWrongLengthAndNonFiniteValues) {
  Model model;
  model.addLink("a", -1, Transform{}, revolute({0.0, 0.0, 1.0}));
  model.addLink("b", 0, Transform{}, revolute({0.0, 0.0, 1.0}));
  EXPECT_NO_THROW(model.checkPose({0.1, 0.2}));
  try {
    model.checkPose({0.1});
    ADD_FAILURE();
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()), "pose: must have 2 values (one per moving joint), got 1");
  }
  try {
    model.checkPose({0.1, NAN}, "goal.pose");
    ADD_FAILURE();
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()), "goal.pose[1]: must be finite and at most 1e9 in magnitude");
  }
  try {
    model.checkPose({1e308, 0.0});
    ADD_FAILURE();
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()), "pose[0]: must be finite and at most 1e9 in magnitude");
  }
}

TEST(Model, OrderPoseRenumbersJointsInTheGivenLinkOrder) {
  Model model;
  model.addLink("a", -1, Transform{}, revolute({0.0, 0.0, 1.0}));
  model.addLink("fixed", 0, Transform{}, Joint{});
  model.addLink("b", 1, Transform{}, revolute({0.0, 0.0, 1.0}));
  model.addLink("c", 2, Transform{}, revolute({0.0, 0.0, 1.0}));
  model.links[0].joint.value = 1.0;
  model.links[2].joint.value = 2.0;
  model.links[3].joint.value = 3.0;
  model.orderPose({3, 1, 0});
  EXPECT_EQ(model.poseLinks(), (std::vector<int>{3, 0, 2}));
  EXPECT_EQ(model.links[3].poseIndex, 0);
  EXPECT_EQ(model.links[0].poseIndex, 1);
  EXPECT_EQ(model.links[2].poseIndex, 2);
  EXPECT_EQ(model.defaultPose(), (std::vector<double>{3.0, 1.0, 2.0}));
}

TEST(Model, SphericalJointAnglesReproduceGlmEulerXyzRotations) {
  Model model;
  const Transform origin = fromXyzRpy({0.5, -0.2, 1.0}, {0.3, -0.4, 0.2});
  const int ball = model.addSphericalJoint("shoulder", -1, origin);
  EXPECT_EQ(model.dof(), 3);
  EXPECT_EQ(model.links[ball].name, "shoulder");
  EXPECT_GE(model.findLink("shoulder.1"), 0);
  EXPECT_GE(model.findLink("shoulder.2"), 0);
  KinematicsData data;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = angle(random), b = angle(random), c = angle(random);
    forwardKinematics(model, {a, b, c}, data);
    const glm::dmat3 expected = origin.rotation * glm::dmat3(glm::eulerAngleXYZ(a, b, c));
    expectNear(data.links[ball].rotation, expected, 1e-12);
    EXPECT_NEAR(glm::length(data.links[ball].translation - origin.translation), 0.0, 1e-15);
  }
}

TEST(Model, UniversalJointTurnsAboutTheFirstAxisThenTheCarriedSecond) {
  Model model;
  const glm::dvec3 axis1 = glm::normalize(glm::dvec3(1.0, 1.0, 0.0));
  const glm::dvec3 axis2(0.0, 0.0, 1.0);
  const int cross = model.addUniversalJoint("wrist", -1, Transform{}, axis1 * 3.0, axis2);
  EXPECT_EQ(model.dof(), 2);
  EXPECT_EQ(model.links[cross].name, "wrist");
  KinematicsData data;
  forwardKinematics(model, {0.7, -1.1}, data);
  const glm::dmat3 expected =
      glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.7, axis1) * glm::rotate(glm::dmat4(1.0), -1.1, axis2));
  expectNear(data.links[cross].rotation, expected, 1e-12);
}

Model continuousAndLimitedJoints() {
  Model model;
  model.addLink("continuous", -1, Transform{}, revolute({0.0, 0.0, 1.0}));
  Joint limited = revolute({0.0, 0.0, 1.0});
  limited.limits = JointLimits{-4.0, 4.0};
  model.addLink("limited", 0, Transform{}, limited);
  Joint slide;
  slide.type = JointType::Prismatic;
  slide.axis = {1.0, 0.0, 0.0};
  model.addLink("slide", 1, Transform{}, slide);
  return model;
}

TEST(Pose, InterpolationTakesContinuousJointsTheShortWayRound) {
  const Model model = continuousAndLimitedJoints();
  const std::vector<double> from{3.0, 3.0, 3.0}, to{-3.0, -3.0, -3.0};
  const std::vector<double> half = interpolatePose(model, from, to, 0.5);
  // 3 to -3 the short way crosses pi: the gap is 2 pi - 6, and halfway is at pi.
  EXPECT_NEAR(half[0], kPi, 1e-12);
  EXPECT_NEAR(half[1], 0.0, 1e-15);
  EXPECT_NEAR(half[2], 0.0, 1e-15);
  const std::vector<double> end = interpolatePose(model, from, to, 1.0);
  EXPECT_NEAR(std::remainder(end[0] - to[0], 2.0 * kPi), 0.0, 1e-12);
  EXPECT_EQ(end[1], -3.0);
  EXPECT_EQ(end[2], -3.0);
}

TEST(Pose, InterpolationIsLinearAndExactAtTheEnds) {
  const Model model = continuousAndLimitedJoints();
  const std::vector<double> from{0.1, -0.7, 0.3}, to{0.9, 2.1, -1.3};
  EXPECT_EQ(interpolatePose(model, from, to, 0.0), from);
  EXPECT_EQ(interpolatePose(model, from, to, 1.0), to);
  const std::vector<double> quarter = interpolatePose(model, from, to, 0.25);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(quarter[i], from[i] + 0.25 * (to[i] - from[i]), 1e-15);
}

TEST(Pose, InterpolationRejectsBadPosesAndParameters) {
  const Model model = continuousAndLimitedJoints();
  EXPECT_THROW(interpolatePose(model, {0.0, 0.0}, {0.0, 0.0, 0.0}, 0.5), InvalidInput);
  EXPECT_THROW(interpolatePose(model, {0.0, 0.0, 0.0}, {0.0, NAN, 0.0}, 0.5), InvalidInput);
  EXPECT_THROW(interpolatePose(model, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, NAN), InvalidInput);
}

TEST(Transform, RpyMatchesFixedAxisRotationsAndRoundTrips) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dvec3 rpy(angle(random), pitch(random), angle(random));
    const glm::dmat3 rotation = rotationFromRpy(rpy);
    const glm::dmat3 expected = glm::dmat3(glm::rotate(glm::dmat4(1.0), rpy.z, glm::dvec3(0, 0, 1)) *
                                           glm::rotate(glm::dmat4(1.0), rpy.y, glm::dvec3(0, 1, 0)) *
                                           glm::rotate(glm::dmat4(1.0), rpy.x, glm::dvec3(1, 0, 0)));
    expectNear(rotation, expected, 1e-14);
    const glm::dvec3 back = rpyFromRotation(rotation);
    EXPECT_NEAR(glm::length(back - rpy), 0.0, 1e-12);
  }
}

TEST(Transform, RpyRoundTripsThroughGimbalLock) {
  for (double pitch : {kPi / 2, -kPi / 2}) {
    const glm::dmat3 rotation = rotationFromRpy({0.4, pitch, -1.2});
    expectNear(rotationFromRpy(rpyFromRotation(rotation)), rotation, 1e-12);
  }
}

TEST(Transform, QuaternionRoundTripsIncludingHalfTurns) {
  std::mt19937 random(13);
  std::normal_distribution<double> normal;
  std::vector<glm::dquat> quaternions{
      {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}, {0.0, 0.0, 0.0, 1.0}, {1.0, 0.0, 0.0, 0.0}, {1e-9, 0.6, 0.8, 0.0}};
  for (int trial = 0; trial < 200; ++trial) {
    quaternions.emplace_back(normal(random), normal(random), normal(random), normal(random));
  }
  for (glm::dquat q : quaternions) {
    q = glm::normalize(q);
    if (q.w < 0.0) q = -q;
    const Transform t = fromPositionQuaternion({1.0, 2.0, 3.0}, q);
    const glm::dquat back = quaternionFromRotation(t.rotation);
    EXPECT_GE(back.w, 0.0);
    EXPECT_NEAR(glm::length(back), 1.0, 1e-15);
    // At w = 0, q and -q are both valid with w >= 0: compare the rotations they make.
    expectNear(glm::mat3_cast(back), t.rotation, 1e-14);
    if (q.w > 1e-6) {
      EXPECT_NEAR(std::abs(glm::dot(back, q)), 1.0, 1e-14);
    }
  }
}

TEST(Transform, ComposeInvertAndAxisAngleAgreeWithGlm) {
  const Transform a = fromXyzRpy({1.0, -2.0, 0.5}, {0.3, 0.2, -0.1});
  const Transform b = fromXyzRpy({-0.4, 0.1, 2.0}, {-1.0, 0.5, 2.0});
  const glm::dvec3 p(0.3, 0.7, -0.9);
  EXPECT_NEAR(glm::length(transformPoint(a * b, p) - transformPoint(a, transformPoint(b, p))), 0.0, 1e-14);
  const Transform identity = a * inverse(a);
  expectNear(identity.rotation, glm::dmat3(1.0), 1e-15);
  EXPECT_NEAR(glm::length(identity.translation), 0.0, 1e-15);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, -2.0, 0.5));
  expectNear(axisAngleRotation(axis, 1.3), glm::dmat3(glm::rotate(glm::dmat4(1.0), 1.3, axis)), 1e-15);
  expectNear(rotationX(0.4).rotation, glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(1, 0, 0))), 1e-15);
  expectNear(rotationZ(0.4).rotation, glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(0, 0, 1))), 1e-15);
}

}  // namespace
}  // namespace ikplay
