// The Jacobian panel's figures (jacobianView) against the two-link arm's closed forms: its planar Jacobian, |det J| =
// l1 l2 |sin q2| as the manipulability and the product of the singular values, and the pseudoinverse as J's inverse.
#include "ikplay/solvers/jacobian_view.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

TEST(JacobianView, TwoLinkArmMatchesItsClosedForms) {
  const double l1 = 1.0, l2 = 0.7;
  const Model model = fixtures::planarArm({l1, l2});
  const std::vector<double> pose = {0.4, 1.1};
  Goal goal;
  goal.position = glm::dvec3(0.9, 0.8, 0.0);
  SolverOptions options;
  options.method = "pinv";
  const IkSolver solver(model, {goal}, options, pose);
  KinematicsData data;
  Eigen::MatrixXd scratch;
  const JacobianView view = jacobianView(solver, data, scratch);

  // In the arm's plane: the rows are the plane's two directions (x, y here), the columns the two joints.
  ASSERT_EQ(view.rows, 2);
  ASSERT_EQ(view.cols, 2);
  const double s1 = std::sin(pose[0]), c1 = std::cos(pose[0]);
  const double s12 = std::sin(pose[0] + pose[1]), c12 = std::cos(pose[0] + pose[1]);
  const double expected[2][2] = {{-l1 * s1 - l2 * s12, -l2 * s12}, {l1 * c1 + l2 * c12, l2 * c12}};
  // Row-major; the plane's in-plane axes may be any orthonormal pair, so compare what does not depend on them: each
  // column's length and the columns' dot product.
  auto column = [&](int c) { return glm::dvec2(view.data[c], view.data[2 + c]); };
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(glm::length(column(c)), std::hypot(expected[0][c], expected[1][c]), 1e-12);
  }
  EXPECT_NEAR(glm::dot(column(0), column(1)), expected[0][0] * expected[0][1] + expected[1][0] * expected[1][1], 1e-12);

  const double det = l1 * l2 * std::abs(std::sin(pose[1]));
  EXPECT_NEAR(view.manipulability, det, 1e-12);
  ASSERT_EQ(view.singularValues.size(), 2);
  EXPECT_NEAR(view.singularValues[0] * view.singularValues[1], det, 1e-12);
  EXPECT_NEAR(view.condition, view.singularValues[0] / view.singularValues[1], 1e-9);

  // A full-rank square J: the pseudoinverse is its inverse, (A P^T)(P J) = I.
  ASSERT_EQ(view.inverse.size(), 4u);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      double sum = 0.0;
      for (int k = 0; k < 2; ++k) sum += view.inverse[2 * r + k] * view.data[2 * k + c];
      EXPECT_NEAR(sum, r == c ? 1.0 : 0.0, 1e-12) << r << ", " << c;
    }
  }

  // The hand's velocity ellipse: radii are the singular values, centred at the hand.
  ASSERT_TRUE(view.ellipsoid.has_value());
  EXPECT_EQ(view.ellipsoid->effector, 0);
  EXPECT_NEAR(view.ellipsoid->center.x, l1 * c1 + l2 * c12, 1e-12);
  EXPECT_NEAR(view.ellipsoid->center.y, l1 * s1 + l2 * s12, 1e-12);
  EXPECT_NEAR(view.ellipsoid->shape.radii.x * view.ellipsoid->shape.radii.y, det, 1e-12);
  EXPECT_NEAR(view.ellipsoid->shape.radii.z, 0.0, 1e-12);
}

TEST(JacobianView, NoEllipsoidWithoutAPositionGoal) {
  const Model model = fixtures::planarArm({1.0, 0.7});
  Goal goal;
  goal.orientation = glm::dquat(1.0, 0.0, 0.0, 0.0);
  SolverOptions options;
  options.method = "dls";
  const IkSolver solver(model, {goal}, options, {0.2, 0.3});
  KinematicsData data;
  Eigen::MatrixXd scratch;
  EXPECT_FALSE(jacobianView(solver, data, scratch).ellipsoid.has_value());
}

}  // namespace
}  // namespace ikplay
