// The geometric Jacobian against central finite differences of forward kinematics, stacking, and its measures.
#include "ikplay/jacobian.hpp"

#include <gtest/gtest.h>

#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

// Central differences of the effector's position and of its orientation (as world rotation vectors).
Eigen::MatrixXd finiteDifferenceJacobian(const Model& model, const std::vector<double>& pose, int effector) {
  const double h = 1e-6;
  Eigen::MatrixXd jacobian(6, model.dof());
  KinematicsData plus;
  KinematicsData minus;
  for (int j = 0; j < model.dof(); ++j) {
    std::vector<double> up = pose;
    std::vector<double> down = pose;
    up[j] += h;
    down[j] -= h;
    forwardKinematics(model, up, plus);
    forwardKinematics(model, down, minus);
    const Transform& a = plus.effectors[effector];
    const Transform& b = minus.effectors[effector];
    const glm::dvec3 linear = (a.translation - b.translation) / (2.0 * h);
    const glm::dvec3 angular = orientationError(b.rotation, quaternionFromRotation(a.rotation)) / (2.0 * h);
    for (int k = 0; k < 3; ++k) {
      jacobian(k, j) = linear[k];
      jacobian(3 + k, j) = angular[k];
    }
  }
  return jacobian;
}

TEST(Jacobian, MatchesFiniteDifferencesOnRandomTreesWithRevolutePrismaticAndHelicalJoints) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Model model = fixtures::randomTree(rng, 12, false, true);
    const std::vector<double> pose = fixtures::randomPose(model, rng);
    KinematicsData data;
    forwardKinematics(model, pose, data);
    for (int e = 0; e < static_cast<int>(model.effectors.size()); ++e) {
      const Eigen::MatrixXd analytic = effectorJacobian(model, data, e);
      const Eigen::MatrixXd numeric = finiteDifferenceJacobian(model, pose, e);
      EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial << " effector " << e;
    }
  }
}

TEST(Jacobian, MatchesFiniteDifferencesOnTheReferenceArms) {
  std::mt19937 rng(3);
  for (const char* file : {"ur5.json", "puma560.json", "iiwa14.json"}) {
    const Model model = fixtures::loadRobot(file);
    const std::vector<double> pose = fixtures::randomPose(model, rng);
    KinematicsData data;
    forwardKinematics(model, pose, data);
    const Eigen::MatrixXd difference = effectorJacobian(model, data, 0) - finiteDifferenceJacobian(model, pose, 0);
    EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-7) << file;
  }
}

TEST(Jacobian, MatchesFiniteDifferencesWithMimicJoints) {
  // Random trees, then a third of the 1-value joints coupled to an earlier uncoupled one with a random multiplier.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> gain(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    Model model = fixtures::randomTree(rng, 12, false, true);
    std::vector<int> sources;
    for (int link = 0; link < static_cast<int>(model.links.size()); ++link) {
      Link& arc = model.links[link];
      if (arc.poseCount != 1) continue;
      if (!sources.empty() && link % 3 == 0) {
        arc.joint.limits.reset();
        model.coupleJoint(link, sources[rng() % sources.size()], gain(rng), gain(rng), "mimic");
      } else {
        sources.push_back(link);
      }
    }
    ASSERT_TRUE(model.hasMimics());
    const std::vector<double> pose = fixtures::randomPose(model, rng);
    KinematicsData data;
    forwardKinematics(model, pose, data);
    for (int e = 0; e < static_cast<int>(model.effectors.size()); ++e) {
      const Eigen::MatrixXd difference = effectorJacobian(model, data, e) - finiteDifferenceJacobian(model, pose, e);
      EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-7) << "trial " << trial << " effector " << e;
    }
  }
}

TEST(Jacobian, StacksEnabledGoalsInOrderWithRowsScaledBySqrtWeight) {
  std::mt19937 rng(11);
  const Model model = fixtures::randomTree(rng, 10, false);
  ASSERT_GE(model.effectors.size(), 2u);
  const std::vector<double> pose = fixtures::randomPose(model, rng);
  KinematicsData data;
  forwardKinematics(model, pose, data);
  std::vector<Goal> goals(3);
  goals[0].effector = 1;
  goals[0].position = glm::dvec3(1.0, 2.0, 3.0);
  goals[0].weight = 4.0;
  goals[1].effector = 0;
  goals[1].orientation = glm::dquat(1.0, 0.0, 0.0, 0.0);
  goals[1].enabled = false;
  goals[2].effector = 0;
  goals[2].position = glm::dvec3(0.0);
  goals[2].orientation = glm::dquat(1.0, 0.0, 0.0, 0.0);
  Eigen::MatrixXd stacked;
  stackedJacobian(model, data, goals, stacked);
  ASSERT_EQ(stacked.rows(), 9);
  ASSERT_EQ(stacked.cols(), model.dof());
  const Eigen::MatrixXd j1 = effectorJacobian(model, data, 1);
  const Eigen::MatrixXd j0 = effectorJacobian(model, data, 0);
  EXPECT_LT((stacked.topRows(3) - 2.0 * j1.topRows(3)).norm(), 1e-12);
  EXPECT_LT((stacked.bottomRows(6) - j0).norm(), 1e-12);

  Eigen::VectorXd error;
  stackedError(data, goals, error);
  ASSERT_EQ(error.size(), 9);
  const glm::dvec3 expected = 2.0 * (*goals[0].position - data.effectors[1].translation);
  EXPECT_NEAR(error[0], expected.x, 1e-12);
  EXPECT_NEAR(error[2], expected.z, 1e-12);
}

TEST(Jacobian, ManipulabilityIsSqrtDetJJtAndConditionNumberIsTheSingularValueRatio) {
  Eigen::MatrixXd jacobian(2, 3);
  jacobian << 1.0, 2.0, 0.5, -1.0, 0.3, 2.0;
  const double expected = std::sqrt((jacobian * jacobian.transpose()).determinant());
  EXPECT_NEAR(manipulability(jacobian), expected, 1e-12);
  const Eigen::VectorXd sigma = singularValues(jacobian);
  ASSERT_EQ(sigma.size(), 2);
  EXPECT_GE(sigma[0], sigma[1]);
  EXPECT_NEAR(conditionNumber(jacobian), sigma[0] / sigma[1], 1e-12);
  EXPECT_EQ(manipulability(jacobian.transpose()), 0.0);
}

TEST(Jacobian, StretchedPlanarArmIsSingular) {
  const Model model = fixtures::planarArm({1.0, 0.7});
  KinematicsData data;
  forwardKinematics(model, {0.0, 0.0}, data);
  const Eigen::MatrixXd planar = effectorJacobian(model, data, 0).topRows(2);
  EXPECT_NEAR(manipulability(planar), 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(conditionNumber(planar)) || conditionNumber(planar) > 1e12);
}

}  // namespace
}  // namespace ikplay
