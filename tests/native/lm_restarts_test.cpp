// lm's restarts on a tree of four effectors (bench/robots/tree4.json), where about a quarter of the targets put the
// search from the mid-limit pose in a local minimum: every target made by forward kinematics is solved, the answer
// checked by forward kinematics here (not by the solver's status), and the restarts' cost stays bounded.
#include <gtest/gtest.h>

#include <random>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "ikplay/solvers/joint_bounds.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

// Position goals for every effector at forward kinematics of a pose uniform within the limits: reachable.
std::vector<Goal> treeTarget(const Model& model, std::mt19937& rng) {
  KinematicsData data;
  forwardKinematics(model, fixtures::randomPose(model, rng), data);
  std::vector<Goal> goals;
  for (int e = 0; e < static_cast<int>(model.effectors.size()); ++e) {
    Goal goal;
    goal.effector = e;
    goal.position = data.effectors[e].translation;
    goals.push_back(goal);
  }
  return goals;
}

// The oracle: the pose is within every limit and puts each effector within `tolerance` of its target.
void expectReaches(const Model& model, const std::vector<double>& pose, const std::vector<Goal>& goals,
                   double tolerance, int target) {
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.links[model.poseLinks()[i]].joint.limits;
    ASSERT_TRUE(limits.has_value());
    EXPECT_GE(pose[i], limits->min) << "target " << target << ", joint " << i;
    EXPECT_LE(pose[i], limits->max) << "target " << target << ", joint " << i;
  }
  KinematicsData data;
  forwardKinematics(model, pose, data);
  for (const Goal& goal : goals) {
    EXPECT_LE(glm::length(data.effectors[goal.effector].translation - *goal.position), tolerance)
        << "target " << target << ", effector " << goal.effector;
  }
}

// Without a time budget (tests do not read the clock) the restarts run until the iteration limit, so what a restart
// costs shows as iterations. Before restarts started from the best of several random poses, these 200 targets took
// 40.4 iterations each on average (the worst 458); now 24.9 (the worst 256). The bounds sit between, with room for
// the harmless changes of an unrelated edit.
TEST(LmRestarts, EveryReachableTreeTargetIsSolvedAndRestartsStayCheap) {
  const Model model = fixtures::loadRobot("tree4.json");
  std::mt19937 rng(20261221);
  SolverOptions options = defaultSolverOptions("lm");
  options.timeBudgetMs = 0.0;
  options.maxIterations = 20000;
  IkSolver solver(model, treeTarget(model, rng), options, midLimitPose(model));
  const int targets = 200;
  long iterations = 0;
  int worst = 0;
  for (int t = 0; t < targets; ++t) {
    const std::vector<Goal> goals = treeTarget(model, rng);
    solver.setGoals(goals);
    const SolveResult result = solver.solve();
    ASSERT_EQ(result.status, SolveStatus::Converged) << "target " << t << ": " << result.reason;
    expectReaches(model, result.pose, goals, options.positionTolerance, t);
    iterations += result.iterations;
    worst = std::max(worst, result.iterations);
  }
  EXPECT_LE(static_cast<double>(iterations) / targets, 32.0);
  EXPECT_LE(worst, 400);
}

// A restart's pose is drawn within the sampling ranges, so every pose the solver reports stays inside the limits even
// when it restarts many times; and the same seed gives the same answer (the candidates come from the seeded
// generator).
TEST(LmRestarts, RestartsAreDeterministicAndStayWithinTheLimits) {
  const Model model = fixtures::loadRobot("tree4.json");
  std::mt19937 rng(5);
  SolverOptions options = defaultSolverOptions("lm");
  options.timeBudgetMs = 0.0;
  options.maxIterations = 20000;
  int restarted = 0;
  for (int t = 0; t < 40; ++t) {
    const std::vector<Goal> goals = treeTarget(model, rng);
    const SolveResult first = IkSolver(model, goals, options, midLimitPose(model)).solve();
    const SolveResult second = IkSolver(model, goals, options, midLimitPose(model)).solve();
    ASSERT_EQ(first.status, SolveStatus::Converged) << "target " << t << ": " << first.reason;
    EXPECT_EQ(first.iterations, second.iterations) << "target " << t;
    EXPECT_EQ(first.restarts, second.restarts) << "target " << t;
    EXPECT_EQ(first.pose, second.pose) << "target " << t;
    expectReaches(model, first.pose, goals, options.positionTolerance, t);
    restarted += first.restarts > 0 ? 1 : 0;
  }
  EXPECT_GT(restarted, 0);  // the case the test is about did occur
}

}  // namespace
}  // namespace ikplay
