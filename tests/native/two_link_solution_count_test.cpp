// The two-link arm's solution count on targets whose answer is known from the annulus |L1 - L2| <= r <= L1 + L2:
// two inside, one on either edge, none outside, in the hole or off the plane, infinitely many at the shoulder when
// L1 = L2; and agreement with the solver's own reachability at the edges.
#include "ikplay/two_link_solution_count.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/scene.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

TwoLinkArm arm(const Model& model) {
  const std::optional<TwoLinkArm> found = detectTwoLinkArm(model, 0);
  EXPECT_TRUE(found.has_value());
  return found.value_or(TwoLinkArm{});
}

// Where a pose puts the hand, by the closed form of the planar arm in the x-y plane (the oracle).
glm::dvec3 closedFormHand(double l1, double l2, const std::vector<double>& pose) {
  return {l1 * std::cos(pose[0]) + l2 * std::cos(pose[0] + pose[1]),
          l1 * std::sin(pose[0]) + l2 * std::sin(pose[0] + pose[1]), 0.0};
}

TEST(TwoLinkSolutionCount, CountsTheLecturesCasesAroundTheAnnulus) {
  const TwoLinkArm a = arm(buildModel(parseScene(fixtures::kTwoLinkArm)));  // L1 = 1, L2 = 0.7
  struct Case {
    glm::dvec3 target;
    TwoLinkCase where;
    int count;
  };
  const Case cases[] = {
      {{0.8, 0.6, 0.0}, TwoLinkCase::Inside, 2},        {{-0.2, -0.5, 0.0}, TwoLinkCase::Inside, 2},
      {{0.0, 1.7, 0.0}, TwoLinkCase::OuterBoundary, 1}, {{1.7, 0.0, 0.0}, TwoLinkCase::OuterBoundary, 1},
      {{0.3, 0.0, 0.0}, TwoLinkCase::InnerBoundary, 1}, {{0.0, -0.3, 0.0}, TwoLinkCase::InnerBoundary, 1},
      {{2.2, 0.4, 0.0}, TwoLinkCase::Outside, 0},       {{0.1, 0.05, 0.0}, TwoLinkCase::InHole, 0},
      {{0.8, 0.6, 0.3}, TwoLinkCase::OffPlane, 0},      {{0.0, 0.0, 0.0}, TwoLinkCase::InHole, 0},
  };
  for (const Case& c : cases) {
    const TwoLinkSolutionCount n = countTwoLinkSolutions(a, c.target);
    EXPECT_EQ(twoLinkCaseName(n.where), std::string(twoLinkCaseName(c.where))) << glm::length(c.target);
    EXPECT_EQ(n.count, c.count) << glm::length(c.target);
    EXPECT_NEAR(n.radius, std::hypot(c.target.x, c.target.y), 1e-15);
    EXPECT_NEAR(n.height, c.target.z, 1e-15);
    EXPECT_NEAR(n.inner, 0.3, 1e-15);
    EXPECT_NEAR(n.outer, 1.7, 1e-15);
    if (n.count > 0) {
      for (const std::vector<double>& pose : n.solution.poses) {
        EXPECT_NEAR(glm::length(closedFormHand(1.0, 0.7, pose) - c.target), 0.0, 1e-7);
      }
    }
    if (n.count == 2) {
      // Elbow up and elbow down: opposite elbow angles.
      EXPECT_NEAR(n.solution.poses[0][1], -n.solution.poses[1][1], 1e-12);
      EXPECT_GT(std::abs(n.solution.poses[0][1]), 1e-3);
    }
  }
}

TEST(TwoLinkSolutionCount, EqualLinksReachTheShoulderInInfinitelyManyWays) {
  const TwoLinkArm a = arm(fixtures::planarArm({0.8, 0.8}));
  const TwoLinkSolutionCount atShoulder = countTwoLinkSolutions(a, {0.0, 0.0, 0.0});
  EXPECT_EQ(atShoulder.where, TwoLinkCase::AtShoulder);
  EXPECT_EQ(atShoulder.count, -1);
  EXPECT_EQ(countTwoLinkSolutions(a, {0.01, 0.0, 0.0}).count, 2) << "just beside it: two again";
  EXPECT_EQ(countTwoLinkSolutions(a, {1.6, 0.0, 0.0}).count, 1);
}

TEST(TwoLinkSolutionCount, ATargetCountsAsReachableExactlyWhenTheSolverReachesIt) {
  const TwoLinkArm a = arm(buildModel(parseScene(fixtures::kTwoLinkArm)));
  for (double edge : {1.7, 0.3}) {
    for (double k : {-3.0, -2.0, -0.5, 0.0, 0.5, 2.0, 3.0}) {
      const double r = edge + k * kTwoLinkSlack * 1.7;
      const glm::dvec3 target(r * std::cos(0.7), r * std::sin(0.7), 0.0);
      const TwoLinkSolutionCount n = countTwoLinkSolutions(a, target);
      EXPECT_EQ(n.count > 0, solveTwoLinkArm(a, target).reachable) << "r = edge + " << k << " slack";
      EXPECT_EQ(n.count, std::abs(k) <= 1.0 ? 1 : ((edge == 1.7) == (k < 0) ? 2 : 0)) << edge << " + " << k;
    }
  }
}

TEST(TwoLinkSolutionCount, TheArmsPlaneNeedNotBeTheWorldsXy) {
  Model model = fixtures::planarArm({1.0, 0.5});
  model.root = fromXyzRpy({0.2, 0.3, -0.4}, {1.2, 0.1, -0.6});
  const TwoLinkArm a = arm(model);
  KinematicsData data;
  forwardKinematics(model, {0.4, 1.1}, data);
  const glm::dvec3 reached = data.effectors[0].translation;
  EXPECT_EQ(countTwoLinkSolutions(a, reached).count, 2);
  EXPECT_EQ(countTwoLinkSolutions(a, reached + 0.01 * (model.root.rotation * glm::dvec3(0, 0, 1))).count, 0);
}

}  // namespace
}  // namespace ikplay
