// The Jacobian's figures over the directions a chain can move in: a planar arm's in-plane rows, checked against the
// planar Jacobian written out by hand.
#include "ikplay/task_space.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ikplay/chain_analysis.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

std::vector<Goal> handGoal(bool orientation) {
  Goal goal;
  goal.position = glm::dvec3(0.5, 0.5, 0.0);
  if (orientation) goal.orientation = glm::dquat(1.0, 0.0, 0.0, 0.0);
  return {goal};
}

TEST(TaskSpace, APlanarTwoLinkArmsFiguresAreThoseOfItsTwoByTwoPlanarJacobian) {
  const double l1 = 1.0, l2 = 0.7, q1 = 0.3, q2 = 0.5;
  const Model model = fixtures::planarArm({l1, l2});
  IkSolver solver(model, handGoal(false), defaultSolverOptions("dls"), {q1, q2});
  // The planar Jacobian by hand: d(x, y)/d(q1, q2).
  Eigen::Matrix2d expected;
  expected << -l1 * std::sin(q1) - l2 * std::sin(q1 + q2), -l2 * std::sin(q1 + q2),
      l1 * std::cos(q1) + l2 * std::cos(q1 + q2), l2 * std::cos(q1 + q2);
  const Eigen::Vector2d sigma = Eigen::JacobiSVD<Eigen::Matrix2d>(expected).singularValues();
  const StepReport report = solver.report();
  ASSERT_EQ(report.singularValues.size(), 2u);
  EXPECT_NEAR(report.singularValues[0], sigma[0], 1e-12);
  EXPECT_NEAR(report.singularValues[1], sigma[1], 1e-12);
  // Manipulability |det J| = l1 l2 |sin q2|, not the 0 a zero z row would give.
  EXPECT_NEAR(report.singularValues[0] * report.singularValues[1], l1 * l2 * std::abs(std::sin(q2)), 1e-12);
  const TaskSpace& space = solver.taskSpace();
  EXPECT_TRUE(space.planar);
  ASSERT_EQ(space.labels.size(), 2u);
  EXPECT_EQ(space.labels[0], "hand vx");
  EXPECT_EQ(space.labels[1], "hand vy");
}

TEST(TaskSpace, APlanarThreeLinkArmHasAFiniteConditionNumberAtOrdinaryPosesAndKeepsTheRotationAboutZ) {
  const Model model = fixtures::planarArm({1.0, 1.0, 1.0});
  IkSolver solver(model, handGoal(true), defaultSolverOptions("dls"), {0.2, 0.6, -0.4});
  const StepReport report = solver.report();
  ASSERT_EQ(report.singularValues.size(), 3u);  // vx, vy and ωz over three joints
  EXPECT_GT(report.singularValues[2], 0.1);
  EXPECT_LT(report.singularValues[0] / report.singularValues[2], 100.0);
  EXPECT_EQ(solver.taskSpace().labels[2], "hand \u03c9z");
}

TEST(TaskSpace, ASpatialArmKeepsAllSixRows) {
  const Model model = fixtures::loadRobot("ur5.json");
  const TaskSpace space = taskSpace(model, handGoal(true), planeNormal(model));
  EXPECT_FALSE(space.planar);
  EXPECT_EQ(space.projection.rows(), 6);
  EXPECT_TRUE(space.projection.isApprox(Eigen::MatrixXd::Identity(6, 6)));
}

}  // namespace
}  // namespace ikplay
