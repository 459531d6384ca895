// Steps solved in task space when a chain has more joints than goal rows (lm's J^T (J J^T + mu I)^-1 e, dls's
// J^T (J J^T + lambda^2 I)^-1 e) and in joint space otherwise ((J^T J + mu I)^-1 J^T e): checked against Eigen's
// solve of the textbook formula, and against each other on one problem posed both ways.
#include <gtest/gtest.h>

#include <random>

#include "ikplay/jacobian.hpp"
#include "ikplay/solvers/damped_least_squares.hpp"
#include "ikplay/solvers/levenberg_marquardt.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

SolverPoint pointAt(const Model& model, const std::vector<Goal>& goals, const std::vector<double>& pose) {
  SolverPoint point;
  point.pose = pose;
  forwardKinematics(model, pose, point.data);
  stackedJacobian(model, point.data, goals, point.jacobian);
  stackedError(point.data, goals, point.error);
  return point;
}

Goal positionGoal(int effector, glm::dvec3 position, double weight = 1.0) {
  Goal goal;
  goal.effector = effector;
  goal.position = position;
  goal.weight = weight;
  return goal;
}

// A serial 3D chain of `joints` revolute joints with random axes, limited to +-limit when limit > 0.
Model serialChain(std::mt19937& rng, int joints, double limit) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Model model;
  int parent = -1;
  for (int i = 0; i < joints; ++i) {
    Joint joint;
    joint.type = JointType::Revolute;
    joint.axis = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    if (limit > 0.0) joint.limits = JointLimits{-limit, limit};
    parent = model.addLink("l" + std::to_string(i), parent, translation({0.0, 0.0, i == 0 ? 0.0 : 0.3}), joint);
  }
  model.addEffector("hand", parent, {0.0, 0.0, 0.3});
  return model;
}

// The first lm trial without limits is h = (J^T J + mu I)^-1 J^T e with mu = damping * max diag(J^T J); accepted
// when it lowers the error, which a small damping on a nearby target ensures.
void expectFirstTrialIsTheTextbookStep(const Model& model, const std::vector<Goal>& goals,
                                       const std::vector<double>& pose) {
  SolverPoint point = pointAt(model, goals, pose);
  const Eigen::MatrixXd normal = point.jacobian.transpose() * point.jacobian;
  const double mu = 1e-2 * normal.diagonal().maxCoeff();
  const Eigen::VectorXd expected = (normal + mu * Eigen::MatrixXd::Identity(model.dof(), model.dof()))
                                       .ldlt()
                                       .solve(point.jacobian.transpose() * point.error);
  LevenbergMarquardt lm;
  lm.resize(static_cast<int>(point.error.size()), model.dof());
  ASSERT_EQ(lm.iterate(model, goals, jointBounds(model, false), 1e-2, point), LevenbergMarquardt::Outcome::Accepted);
  for (int i = 0; i < model.dof(); ++i) EXPECT_NEAR(point.pose[i] - pose[i], expected[i], 1e-10) << i;
}

TEST(TaskSpaceSteps, LmTrialIsTheTextbookStepWithFewerRowsThanJoints) {
  std::mt19937 rng(3);
  const Model model = serialChain(rng, 12, 0.0);  // 3 rows, 12 joints: task space
  const std::vector<double> pose = fixtures::randomPose(model, rng, 1.0);
  KinematicsData data;
  forwardKinematics(model, pose, data);
  expectFirstTrialIsTheTextbookStep(model, {positionGoal(0, data.effectors[0].translation + glm::dvec3(0.05))}, pose);
}

TEST(TaskSpaceSteps, LmTrialIsTheTextbookStepWithMoreRowsThanJoints) {
  std::mt19937 rng(4);
  const Model model = serialChain(rng, 2, 0.0);  // 3 rows, 2 joints: joint space
  const std::vector<double> pose = {0.4, -0.7};
  KinematicsData data;
  forwardKinematics(model, pose, data);
  expectFirstTrialIsTheTextbookStep(model, {positionGoal(0, data.effectors[0].translation + glm::dvec3(0.01))}, pose);
}

// A tree of revolute joints with random axes: a spine of `spine` joints, then `branches` branches of `branchJoints`
// joints from its top, each ending in an effector. A branch joint's Jacobian column is non-zero only in its own
// effector's rows, so J J^T has the block structure the task-space solve exploits.
Model randomTree(std::mt19937& rng, int spine, int branches, int branchJoints) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto joint = [&] {
    Joint j;
    j.type = JointType::Revolute;
    j.axis = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    return j;
  };
  Model model;
  int top = -1;
  for (int i = 0; i < spine; ++i) {
    top = model.addLink("s" + std::to_string(i), top, translation({0.0, 0.0, i == 0 ? 0.0 : 0.3}), joint());
  }
  for (int b = 0; b < branches; ++b) {
    int parent = top;
    for (int i = 0; i < branchJoints; ++i) {
      const glm::dvec3 offset = i == 0 ? glm::dvec3(0.1 * unit(rng), 0.1 * unit(rng), 0.1) : glm::dvec3(0.0, 0.0, 0.2);
      parent = model.addLink("b" + std::to_string(b) + "j" + std::to_string(i), parent, translation(offset), joint());
    }
    model.addEffector("hand" + std::to_string(b), parent, {0.0, 0.0, 0.2});
  }
  return model;
}

// A position goal per effector, each 0.02 from where the pose puts it.
std::vector<Goal> nearbyGoals(const Model& model, const std::vector<double>& pose) {
  KinematicsData data;
  forwardKinematics(model, pose, data);
  std::vector<Goal> goals;
  for (int e = 0; e < static_cast<int>(model.effectors.size()); ++e) {
    goals.push_back(positionGoal(e, data.effectors[e].translation + glm::dvec3(0.02, -0.01, 0.01 * e)));
  }
  return goals;
}

// Four effectors stack 12 rows: with 19 joints the step is solved in task space (a 12 x 12 system of blocks), with
// 10 in joint space (10 x 10); both against Eigen's solve of the textbook formula.
TEST(TaskSpaceSteps, LmTrialIsTheTextbookStepForATreeOfFourEffectors) {
  std::mt19937 rng(21);
  for (const int branchJoints : {4, 2}) {
    const Model model = randomTree(rng, branchJoints == 4 ? 3 : 2, 4, branchJoints);
    ASSERT_EQ(model.dof(), branchJoints == 4 ? 19 : 10);
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<double> pose = fixtures::randomPose(model, rng, 1.0);
      SCOPED_TRACE("branch joints " + std::to_string(branchJoints) + ", trial " + std::to_string(trial));
      expectFirstTrialIsTheTextbookStep(model, nearbyGoals(model, pose), pose);
    }
  }
}

// One goal of weight 1 and the same goal twice at weight 1/2 have the same J^T J and J^T e, so the same lm steps;
// with 5 joints the first has 3 rows (task space) and the second 6 (joint space). Limits make the active set hold
// joints on the way, in both.
TEST(TaskSpaceSteps, LmTakesTheSameStepsInTaskAndJointSpaceWithJointsHeldAtLimits) {
  std::mt19937 rng(11);
  int held = 0;  // joints found at a limit after a trial
  for (int trial = 0; trial < 50; ++trial) {
    const Model model = serialChain(rng, 5, 0.6);
    const std::vector<double> start = fixtures::randomPose(model, rng);
    const glm::dvec3 target(std::uniform_real_distribution<double>(-1.0, 1.0)(rng), 0.4, 0.9);
    const std::vector<Goal> once = {positionGoal(0, target)};
    const std::vector<Goal> twice = {positionGoal(0, target, 0.5), positionGoal(0, target, 0.5)};
    const JointBounds bounds = jointBounds(model, true);
    SolverPoint task = pointAt(model, once, start);
    SolverPoint joint = pointAt(model, twice, start);
    LevenbergMarquardt lmTask;
    LevenbergMarquardt lmJoint;
    lmTask.resize(3, 5);
    lmJoint.resize(6, 5);
    // The first trials: later ones may part by rounding where a joint lands on its limit to the last bit and one
    // of the two holds it.
    for (int k = 0; k < 4; ++k) {
      const auto a = lmTask.iterate(model, once, bounds, 1e-3, task);
      const auto b = lmJoint.iterate(model, twice, bounds, 1e-3, joint);
      ASSERT_EQ(a, b) << "trial " << trial << " iteration " << k;
      for (int i = 0; i < 5; ++i) {
        ASSERT_NEAR(task.pose[i], joint.pose[i], 1e-9) << "trial " << trial << " iteration " << k;
        held += std::abs(std::abs(task.pose[i]) - 0.6) < 1e-12 ? 1 : 0;
      }
      if (a == LevenbergMarquardt::Outcome::Stalled) break;
    }
  }
  EXPECT_GT(held, 10) << "few trials held a joint at a limit: the active set went untested";
}

TEST(TaskSpaceSteps, DampedLeastSquaresIsTheTextbookStepWideAndTall) {
  std::mt19937 rng(5);
  for (const int cols : {2, 3, 9}) {
    const Eigen::MatrixXd jacobian = Eigen::MatrixXd::Random(3, cols);
    const Eigen::VectorXd error = Eigen::VectorXd::Random(3);
    const double lambda = 0.3;
    const Eigen::MatrixXd normal =
        jacobian.transpose() * jacobian + lambda * lambda * Eigen::MatrixXd::Identity(cols, cols);
    const Eigen::VectorXd expected = normal.ldlt().solve(jacobian.transpose() * error);
    Eigen::VectorXd step;
    dampedLeastSquaresStep(jacobian, error, lambda, false, 0.1, step);
    ASSERT_EQ(step.size(), cols);
    for (int i = 0; i < cols; ++i) EXPECT_NEAR(step[i], expected[i], 1e-12) << cols << " columns";
  }
}

// Without damping a tall Jacobian (more rows than joints) has the least-squares step (J^T J)^-1 J^T e; J J^T is
// singular there, so the task-space form would not give it.
TEST(TaskSpaceSteps, UndampedTallJacobianGivesTheLeastSquaresStep) {
  const Eigen::MatrixXd jacobian = (Eigen::MatrixXd(3, 2) << 1.0, 0.2, -0.3, 0.8, 0.5, 0.1).finished();
  const Eigen::VectorXd error = (Eigen::VectorXd(3) << 0.3, -0.2, 0.7).finished();
  const Eigen::VectorXd expected = jacobian.colPivHouseholderQr().solve(error);
  Eigen::VectorXd step;
  dampedLeastSquaresStep(jacobian, error, 0.0, false, 0.1, step);
  ASSERT_EQ(step.size(), 2);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(step[i], expected[i], 1e-12);
}

}  // namespace
}  // namespace ikplay
