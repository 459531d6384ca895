// solveBatch against its oracle, the same solver driven one target at a time (setGoals, solve), and against forward
// kinematics of the poses it returns; its refusals name the field.
#include "ikplay/solvers/batch_solve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ikplay/forward_kinematics.hpp"
#include "invalid_input_message.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

SolverOptions lmOptions() {
  SolverOptions options;
  options.method = "lm";
  options.timeBudgetMs = 0.0;  // no clock in the comparison: both runs take the same iterations
  return options;
}

// Reachable targets: effector frames of random poses.
BatchTargets randomTargets(const Model& model, int count, bool orientation, std::mt19937& rng) {
  BatchTargets targets;
  targets.effectors = {0};
  KinematicsData data;
  for (int t = 0; t < count; ++t) {
    forwardKinematics(model, fixtures::randomPose(model, rng, 2.0), data);
    const Transform& frame = data.effectors[0];
    targets.positions.insert(targets.positions.end(), {frame.translation.x, frame.translation.y, frame.translation.z});
    if (orientation) {
      const glm::dquat q = quaternionFromRotation(frame.rotation);
      targets.quaternions.insert(targets.quaternions.end(), {q.x, q.y, q.z, q.w});
    }
  }
  return targets;
}

std::vector<Goal> goalsOf(const BatchTargets& targets, int t) {
  Goal goal;
  goal.position = glm::dvec3(targets.positions[3 * t], targets.positions[3 * t + 1], targets.positions[3 * t + 2]);
  if (!targets.quaternions.empty()) {
    const double* q = &targets.quaternions[4 * t];
    goal.orientation = glm::dquat(q[3], q[0], q[1], q[2]);
  }
  return {goal};
}

TEST(BatchSolve, EqualsOneSolvePerTargetAndItsPosesReachTheTargets) {
  const Model model = fixtures::loadRobot("ur5.json");
  std::mt19937 rng(7);
  const BatchTargets targets = randomTargets(model, 40, true, rng);
  const std::vector<double> start(model.dof(), 0.3);
  IkSolver batchSolver(model, goalsOf(targets, 0), lmOptions(), start);
  const BatchResults batch = solveBatch(batchSolver, targets);
  ASSERT_EQ(batch.count, 40);
  ASSERT_EQ(batch.poses.size(), 40u * model.dof());

  IkSolver single(model, goalsOf(targets, 0), lmOptions(), start);
  KinematicsData data;
  int converged = 0;
  for (int t = 0; t < batch.count; ++t) {
    single.setGoals(goalsOf(targets, t));
    const SolveResult r = single.solve();
    const std::vector<double> pose(batch.poses.begin() + t * model.dof(), batch.poses.begin() + (t + 1) * model.dof());
    EXPECT_EQ(pose, r.pose) << "target " << t;
    EXPECT_EQ(batch.statuses[t], r.status);
    EXPECT_EQ(batch.iterations[t], r.iterations);
    EXPECT_DOUBLE_EQ(batch.errors[t], r.error);
    // The reported errors are those of the returned pose, by forward kinematics.
    forwardKinematics(model, pose, data);
    const GoalError e = goalError(data, goalsOf(targets, t)[0]);
    EXPECT_NEAR(batch.positionErrors[t], e.position, 1e-12);
    EXPECT_NEAR(batch.orientationErrors[t], e.orientation, 1e-12);
    if (batch.statuses[t] == SolveStatus::Converged) {
      ++converged;
      EXPECT_LE(e.position, 1e-5);
    }
  }
  EXPECT_GE(converged, 36);
}

TEST(BatchSolve, WarmStartFollowsATrajectoryFromThePreviousResult) {
  const Model model = fixtures::planarArm({1.0, 0.8, 0.6});
  BatchTargets targets;
  targets.effectors = {0};
  for (int t = 0; t < 50; ++t) {
    const double a = 0.02 * t;
    targets.positions.insert(targets.positions.end(), {1.6 * std::cos(a), 1.6 * std::sin(a), 0.0});
  }
  targets.warmStart = true;
  SolverOptions options;
  options.method = "dls";
  IkSolver solver(model, goalsOf(targets, 0), options, std::vector<double>(3, 0.2));
  const BatchResults batch = solveBatch(solver, targets);
  IkSolver single(model, goalsOf(targets, 0), options, std::vector<double>(3, 0.2));
  std::vector<double> previous(3, 0.2);
  for (int t = 0; t < batch.count; ++t) {
    single.setGoals(goalsOf(targets, t), previous);
    const SolveResult r = single.solve();
    const std::vector<double> pose(batch.poses.begin() + 3 * t, batch.poses.begin() + 3 * t + 3);
    EXPECT_EQ(pose, r.pose) << "target " << t;
    EXPECT_EQ(batch.statuses[t], SolveStatus::Converged);
    previous = pose;
  }
  // Following the path from the last answer takes few iterations per step; from the fixed start it takes more.
  targets.warmStart = false;
  const BatchResults cold = solveBatch(solver, targets);
  int warmIterations = 0, coldIterations = 0;
  for (int t = 1; t < batch.count; ++t) {
    warmIterations += batch.iterations[t];
    coldIterations += cold.iterations[t];
  }
  EXPECT_LT(warmIterations, coldIterations);
}

// A warm start (a start pose given with the goals: here the previous answer of each target followed) begins lm at
// warmStartDamping, Madsen, Nielsen and Tingleff's tau = 1e-3 for a start believed close; the oracle is a solver
// started cold at the same pose with damping set to that value. Cold starts keep damping and ignore warmStartDamping.
TEST(BatchSolve, LmWarmStartsBeginAtWarmStartDamping) {
  const Model model = fixtures::loadRobot("ur5.json");
  SolverOptions options = lmOptions();
  options.positionTolerance = options.orientationTolerance = 1e-4;
  BatchTargets targets;
  targets.effectors = {0};
  KinematicsData data;
  std::vector<double> moving(model.dof());
  for (int t = 0; t < 60; ++t) {
    for (int i = 0; i < model.dof(); ++i) moving[i] = 0.3 + 0.4 * std::sin(0.05 * t + 1.3 * i);
    forwardKinematics(model, moving, data);
    const Transform& frame = data.effectors[0];
    const glm::dquat q = quaternionFromRotation(frame.rotation);
    targets.positions.insert(targets.positions.end(), {frame.translation.x, frame.translation.y, frame.translation.z});
    targets.quaternions.insert(targets.quaternions.end(), {q.x, q.y, q.z, q.w});
  }
  targets.warmStart = true;
  const std::vector<double> start(model.dof(), 0.3);
  IkSolver solver(model, goalsOf(targets, 0), options, start);
  const BatchResults warm = solveBatch(solver, targets);
  SolverOptions asCold = options;
  asCold.damping = options.warmStartDamping;
  std::vector<double> previous = start;
  int warmTrials = 0;
  for (int t = 0; t < warm.count; ++t) {
    const std::vector<double> pose(warm.poses.begin() + t * model.dof(), warm.poses.begin() + (t + 1) * model.dof());
    if (t > 0) {  // target 0 starts from the solver's start pose: a cold start
      IkSolver oracle(model, goalsOf(targets, t), asCold, previous);
      const SolveResult r = oracle.solve();
      EXPECT_EQ(pose, r.pose) << "target " << t;
      EXPECT_EQ(warm.iterations[t], r.iterations) << "target " << t;
      warmTrials += warm.iterations[t];
    }
    EXPECT_EQ(warm.statuses[t], SolveStatus::Converged) << "target " << t;
    forwardKinematics(model, pose, data);
    const GoalError e = goalError(data, goalsOf(targets, t)[0]);
    EXPECT_LE(e.position, 1e-4);
    EXPECT_LE(e.orientation, 1e-4);
    previous = pose;
  }
  // With warmStartDamping = damping (every start as it was before) the same path takes more trials.
  SolverOptions same = options;
  same.warmStartDamping = options.damping;
  IkSolver before(model, goalsOf(targets, 0), same, start);
  const BatchResults slower = solveBatch(before, targets);
  int slowerTrials = 0;
  for (int t = 1; t < slower.count; ++t) {
    EXPECT_EQ(slower.statuses[t], SolveStatus::Converged) << "target " << t;
    slowerTrials += slower.iterations[t];
  }
  EXPECT_LT(warmTrials, slowerTrials);
  // Cold starts (every target from the solver's start pose) do not read warmStartDamping.
  targets.warmStart = false;
  const BatchResults cold = solveBatch(solver, targets);
  const BatchResults coldBefore = solveBatch(before, targets);
  EXPECT_EQ(cold.poses, coldBefore.poses);
  EXPECT_EQ(cold.iterations, coldBefore.iterations);
  EXPECT_EQ(cold.statuses, coldBefore.statuses);
}

TEST(BatchSolve, StartsGiveEachTargetItsOwnStart) {
  const Model model = fixtures::planarArm({1.0, 1.0});
  BatchTargets targets;
  targets.effectors = {0};
  targets.positions = {1.0, 1.0, 0.0, 1.0, 1.0, 0.0};
  targets.starts = {0.1, 1.0, 1.5, -1.0};  // toward the two elbows
  SolverOptions options;
  IkSolver solver(model, goalsOf(targets, 0), options, {0.0, 0.0});
  const BatchResults batch = solveBatch(solver, targets);
  ASSERT_EQ(batch.count, 2);
  EXPECT_GT(batch.poses[1], 0.5);   // elbow one way
  EXPECT_LT(batch.poses[3], -0.5);  // and the other
}

TEST(BatchSolve, RefusalsNameTheField) {
  const Model model = fixtures::planarArm({1.0, 1.0});
  SolverOptions options;
  IkSolver solver(model, {Goal{0, glm::dvec3(1, 1, 0)}}, options, {0.0, 0.0});
  auto refusal = [&](BatchTargets targets) { return errorOf([&] { solveBatch(solver, targets); }); };
  BatchTargets ok;
  ok.effectors = {0};
  ok.positions = {1, 1, 0, 1, 0.5, 0};
  BatchTargets t = ok;
  t.positions.push_back(1);
  EXPECT_EQ(refusal(t), "positions: 7 numbers is not 3 per effector for 1 effector(s)");
  t = ok;
  t.positions[4] = std::nan("");
  EXPECT_EQ(refusal(t), "positions[4]: must be a finite number of magnitude at most 1e9");
  t = ok;
  t.effectors = {3};
  EXPECT_EQ(refusal(t), "effectors[0]: must be an effector of the scene, got 3");
  t = ok;
  t.quaternions = {0, 0, 0, 1, 0, 0, 0, 0};
  EXPECT_EQ(refusal(t), "quaternions[4..7]: must have non-zero length");
  t = ok;
  t.starts = {0, 0, 0};
  EXPECT_EQ(refusal(t), "starts: expected 4 numbers (2 per target), got 3");
  t = ok;
  t.starts = {0, 0, 0, 0};
  t.warmStart = true;
  EXPECT_EQ(refusal(t), "warmStart: cannot be combined with starts (each target has its own start)");
  EXPECT_EQ(refusal(ok), "");
}

}  // namespace
}  // namespace ikplay
