// Statuses that are true and defaults that work: the cases a lecturer's first demo meets, each checked against a
// truth known independently of the solver (targets made by forward kinematics are reachable; a target beyond the
// sum of the link lengths, or off the plane of a planar arm, is not).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/jacobian.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The lecture's three-link planar arm: unit links, the base limited to +-3.14, the others continuous.
Model threeLinkArm() {
  Model model = fixtures::planarArm({1.0, 1.0, 1.0});
  model.links[0].joint.limits = JointLimits{-3.14, 3.14};
  return model;
}

std::vector<Goal> positionGoal(int effector, const glm::dvec3& position) {
  Goal goal;
  goal.effector = effector;
  goal.position = position;
  return {goal};
}

// A position goal for every effector at forward kinematics of a random pose: reachable by construction.
std::vector<Goal> reachableGoals(const Model& model, std::mt19937& rng) {
  KinematicsData data;
  forwardKinematics(model, fixtures::randomPose(model, rng), data);
  std::vector<Goal> goals;
  for (int e = 0; e < static_cast<int>(model.effectors.size()); ++e) {
    goals.push_back(positionGoal(e, data.effectors[e].translation)[0]);
  }
  return goals;
}

double distanceOf(const Model& model, const std::vector<double>& pose, const Goal& goal) {
  KinematicsData data;
  forwardKinematics(model, pose, data);
  return glm::length(*goal.position - data.effectors[goal.effector].translation);
}

std::vector<std::string> methodsBut(std::initializer_list<const char*> skip) {
  std::vector<std::string> names;
  for (const SolverMethodInfo* method : solverMethods()) {
    bool skipped = false;
    for (const char* name : skip) skipped = skipped || name == std::string(method->name);
    if (!skipped) names.push_back(method->name);
  }
  return names;
}

TEST(SolverTruth, EveryMethodWithDefaultsReachesTheThreeLinkTargetFromTheStraightPoseAndWrapsContinuousJoints) {
  const Model model = threeLinkArm();
  const std::vector<Goal> goals = positionGoal(0, {1.0, 1.0, 0.0});
  for (const std::string& method : methodsBut({"analytic2", "pinv"})) {
    IkSolver solver(model, goals, defaultSolverOptions(method), {0.0, 0.0, 0.0});
    const SolveResult result = solver.solve();
    EXPECT_EQ(result.status, SolveStatus::Converged) << method << ": " << result.reason;
    EXPECT_LT(distanceOf(model, result.pose, goals[0]), 1e-5) << method;
    for (double q : result.pose) {
      EXPECT_GT(q, -kPi) << method;
      EXPECT_LE(q, kPi) << method;
    }
    // No null-space bias: the stop at tolerance is immediate (the landed dls ran to 83 iterations here).
    if (method == "dls" || method == "lm" || method == "dogleg") EXPECT_LE(result.iterations, 12) << method;
  }
}

TEST(SolverTruth, TheLuPseudoinverseSaysSingularAtTheStraightPoseWhereJIsRankOne) {
  const Model model = threeLinkArm();
  const std::vector<Goal> goals = positionGoal(0, {1.0, 1.0, 0.0});
  IkSolver solver(model, goals, defaultSolverOptions("pinv"), {0.0, 0.0, 0.0});
  KinematicsData data;
  forwardKinematics(model, {0.0, 0.0, 0.0}, data);
  const Eigen::MatrixXd jacobian = effectorJacobian(model, data, 0).topRows(2);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(jacobian).rank(), 1);
  EXPECT_EQ(solver.solve().status, SolveStatus::Singular);
}

TEST(SolverTruth, TargetsBeyondReachOrOffThePlaneAreUnreachableWithTheReasonNamed) {
  const Model model = threeLinkArm();
  for (const std::string& method : methodsBut({"analytic2"})) {
    const SolveResult beyond =
        IkSolver(model, positionGoal(0, {5.0, 0.0, 0.0}), defaultSolverOptions(method), {0.1, 0.2, 0.3}).solve();
    EXPECT_EQ(beyond.status, SolveStatus::Unreachable) << method;
    EXPECT_NE(beyond.reason.find("beyond its reach 3"), std::string::npos) << method << ": " << beyond.reason;
    const SolveResult off =
        IkSolver(model, positionGoal(0, {1.0, 1.0, 0.5}), defaultSolverOptions(method), {0.1, 0.2, 0.3}).solve();
    EXPECT_EQ(off.status, SolveStatus::Unreachable) << method;
    EXPECT_NE(off.reason.find("off the plane"), std::string::npos) << method << ": " << off.reason;
  }
}

// Reachable by construction, so `unreachable` would be false whatever the method did.
TEST(SolverTruth, NoMethodCallsAReachableTargetUnreachable) {
  std::mt19937 rng(11);
  const Model arms[] = {threeLinkArm(), fixtures::loadRobot("ur5.json"), fixtures::loadRobot("tree4.json")};
  for (const Model& model : arms) {
    for (int trial = 0; trial < 25; ++trial) {
      const std::vector<Goal> goals = reachableGoals(model, rng);
      for (const std::string& method : methodsBut({"analytic2"})) {
        if (method == "ccd" && goals.size() > 1) continue;
        SolverOptions options = defaultSolverOptions(method);
        options.timeBudgetMs = 2.0;
        const SolveResult result = IkSolver(model, goals, options, std::vector<double>(model.dof(), 0.0)).solve();
        EXPECT_NE(result.status, SolveStatus::Unreachable) << method << " trial " << trial << ": " << result.reason;
      }
    }
  }
}

TEST(SolverTruth, OnAFarTargetEveryMethodReturnsTheBestPoseItVisitedAndTheJacobianMethodsGetClose) {
  const Model model = fixtures::loadRobot("ur5.json");
  const std::vector<Goal> goals = positionGoal(0, {2.0, 1.0, 0.5});
  const std::vector<double> start(model.dof(), 0.0);
  double best = 1e300;
  std::vector<std::pair<std::string, double>> finals;
  for (const std::string& method : methodsBut({"analytic2"})) {
    SolverOptions options = defaultSolverOptions(method);
    options.recordTrace = true;
    const SolveResult result = IkSolver(model, goals, options, start).solve();
    EXPECT_EQ(result.status, SolveStatus::Unreachable) << method << ": " << result.reason;
    const double reached = distanceOf(model, result.pose, goals[0]);
    EXPECT_NEAR(reached, result.error, 1e-9) << method;
    for (const TraceEntry& entry : result.trace) EXPECT_LE(result.error, entry.error + 1e-12) << method;
    best = std::min(best, reached);
    finals.emplace_back(method, reached);
  }
  // The true closest approach: the arm stretched toward the target, about 1.32 m short.
  EXPECT_NEAR(best, 1.32, 0.01);
  for (const auto& [method, reached] : finals) {
    const SolverMethodInfo& info = *findSolverMethod(method);
    // The LU route stops where the stretching arm's J J^T turns singular (its status says so on a reachable target).
    if (info.supports.jacobian && method != "pinv") EXPECT_LE(reached, 1.05 * best) << method;
  }
}

TEST(SolverTruth, ALocalMinimumOfAReachableTreeIsStalledNotUnreachable) {
  const Model model = fixtures::loadRobot("tree4.json");
  std::mt19937 rng(3);
  int stalled = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<Goal> goals = reachableGoals(model, rng);
    const SolveResult result =
        IkSolver(model, goals, defaultSolverOptions("fabrik"), std::vector<double>(model.dof(), 0.0)).solve();
    EXPECT_NE(result.status, SolveStatus::Unreachable) << result.reason;
    stalled += result.status == SolveStatus::Stalled ? 1 : 0;
  }
  // FABRIK serves the four goals one after the other, so on some targets they pull its shared joints apart.
  EXPECT_GT(stalled, 0);
}

TEST(SolverTruth, LmWithDefaultsSolvesReachablePumaTargetsFromTheMidLimitPose) {
  const Model model = fixtures::loadRobot("puma560.json");
  std::mt19937 rng(17);
  int converged = 0;
  const int trials = 100;
  for (int trial = 0; trial < trials; ++trial) {
    const std::vector<double> target = fixtures::randomPose(model, rng);
    KinematicsData data;
    forwardKinematics(model, target, data);
    Goal goal;
    goal.effector = 0;
    goal.position = data.effectors[0].translation;
    goal.orientation = quaternionFromRotation(data.effectors[0].rotation);
    // Without a time budget (tests do not depend on the clock): the restarts run to the iteration limit.
    SolverOptions options = defaultSolverOptions("lm");
    options.timeBudgetMs = 0.0;
    options.maxIterations = 20000;
    const SolveResult result = IkSolver(model, {goal}, options, midLimitPose(model)).solve();
    converged += result.status == SolveStatus::Converged ? 1 : 0;
  }
  EXPECT_EQ(converged, trials);
}

TEST(SolverTruth, WithANullSpaceBiasConvergedWaitsForTheSelfMotionToSettle) {
  const Model model = threeLinkArm();
  const std::vector<Goal> goals = positionGoal(0, {1.5, 1.0, 0.0});
  const std::vector<double> rest{0.0, 0.5, 0.5};
  const auto distanceToRest = [&](const std::vector<double>& pose) {
    double sum = 0.0;
    for (size_t i = 0; i < pose.size(); ++i) sum += (pose[i] - rest[i]) * (pose[i] - rest[i]);
    return std::sqrt(sum);
  };
  SolverOptions options = defaultSolverOptions("dls");
  const SolveResult plain = IkSolver(model, goals, options, {0.3, 0.3, 0.3}).solve();
  options.nullspaceGains = {0.5};
  options.restPose = rest;
  options.recordTrace = true;
  const SolveResult biased = IkSolver(model, goals, options, {0.3, 0.3, 0.3}).solve();
  ASSERT_EQ(biased.status, SolveStatus::Converged) << biased.reason;
  EXPECT_NE(biased.reason.find("settled"), std::string::npos);
  EXPECT_GT(biased.iterations, plain.iterations);
  EXPECT_LT(distanceOf(model, biased.pose, goals[0]), 1e-5);
  EXPECT_LT(distanceToRest(biased.pose), distanceToRest(plain.pose));
  EXPECT_LE(biased.trace.back().stepNorm, options.settleTolerance);
}

TEST(SolverTruth, MethodsWithoutNullSpaceControlIgnoreTheBiasAndStopAtTolerance) {
  const Model model = threeLinkArm();
  for (const SolverMethodInfo* method : solverMethods()) {
    if (method->supports.nullspace || std::string(method->name) == "analytic2") continue;
    SolverOptions options = defaultSolverOptions(method->name);
    options.nullspaceGains = {0.5};
    const SolveResult result = IkSolver(model, positionGoal(0, {1.5, 1.0, 0.0}), options, {0.3, 0.3, 0.3}).solve();
    EXPECT_EQ(result.status, SolveStatus::Converged) << method->name;
    EXPECT_EQ(result.reason, "every goal is within tolerance") << method->name;
  }
}

// The restarts end by maxRestarts here, not by the clock (the budget is far away), so the test does not depend on
// the machine's speed.
TEST(SolverTruth, WithABudgetEveryMethodRestartsAfterAStallAndGetsCloseToTheBestApproach) {
  const Model model = fixtures::loadRobot("puma560.json");
  std::mt19937 rng(21);
  for (int trial = 0; trial < 6; ++trial) {
    const glm::dvec3 direction =
        glm::normalize(glm::dvec3(std::normal_distribution<double>()(rng), std::normal_distribution<double>()(rng),
                                  std::normal_distribution<double>()(rng)));
    const std::vector<Goal> goals = positionGoal(0, 2.0 * direction);  // twice PUMA's reach
    std::vector<std::pair<std::string, double>> reached;
    double best = 1e300;
    for (const std::string& method : methodsBut({"analytic2"})) {
      SolverOptions options = defaultSolverOptions(method);
      options.timeBudgetMs = 1e6;
      options.maxRestarts = 100;
      options.recordTrace = true;
      IkSolver solver(model, goals, options, midLimitPose(model));
      const SolveResult result = solver.solve();
      EXPECT_EQ(result.status, SolveStatus::Unreachable) << method;
      EXPECT_GT(result.restarts, 0) << method;
      // Restarts are in the trace: replaying it reaches the solver's last pose.
      const std::vector<double> replayed = replayTrace(midLimitPose(model), result.trace);
      for (size_t i = 0; i < replayed.size(); ++i) EXPECT_NEAR(replayed[i], solver.pose()[i], 1e-9) << method;
      reached.emplace_back(method, result.error);
      best = std::min(best, result.error);
    }
    for (const auto& [method, error] : reached) {
      // Every method, pinv included: its LU route has no inverse at the stretched, singular closest approach, but
      // each restarted search gets its own iterations to come near it.
      EXPECT_LE(error, 1.05 * best) << method << " trial " << trial;
    }
  }
}

// Each search after a restart has its own maxIterations: the limit counts from the restart, so a search that ends at
// its limit does not leave every later search a single iteration.
TEST(SolverTruth, EachRestartedSearchGetsItsOwnIterationLimit) {
  const Model model = fixtures::loadRobot("puma560.json");
  const std::vector<Goal> goals = positionGoal(0, {1.2, 1.2, 0.6});  // beyond reach: every search ends at a stall
  for (const std::string method : {"transpose", "dls", "pinv-svd"}) {
    SolverOptions options = defaultSolverOptions(method);
    options.timeBudgetMs = 1e6;
    options.maxIterations = 12;
    options.maxRestarts = 6;
    IkSolver solver(model, goals, options, midLimitPose(model));
    std::vector<int> restartsAt;
    while (solver.status() == SolveStatus::Running) {
      const StepReport report = solver.step();
      if (report.restarted) restartsAt.push_back(report.iteration);
    }
    ASSERT_EQ(restartsAt.size(), 6u) << method;
    EXPECT_EQ(solver.status(), SolveStatus::Unreachable) << method;
    for (size_t k = 1; k < restartsAt.size(); ++k) {
      EXPECT_GE(restartsAt[k] - restartsAt[k - 1], 2) << method << " restart " << k;
      EXPECT_LE(restartsAt[k] - restartsAt[k - 1], options.maxIterations) << method << " restart " << k;
    }
  }
}

TEST(SolverTruth, WithoutABudgetOnlyLmRestarts) {
  const Model model = fixtures::loadRobot("puma560.json");
  for (const std::string& method : methodsBut({"analytic2", "lm"})) {
    const SolveResult result =
        IkSolver(model, positionGoal(0, {1.5, 0.5, 0.3}), defaultSolverOptions(method), midLimitPose(model)).solve();
    EXPECT_EQ(result.restarts, 0) << method;
  }
}

TEST(SolverTruth, EverySolverSolvesAChainWithAHelicalJoint) {
  // A screw lifting a planar two-link arm: only the screw reaches heights off the plane.
  Model model;
  Joint screw;
  screw.type = JointType::Helical;
  screw.axis = {0.0, 0.0, 1.0};
  screw.pitch = 0.1;
  screw.limits = JointLimits{-6.0, 6.0};
  Joint hinge;
  hinge.type = JointType::Revolute;
  hinge.axis = {0.0, 0.0, 1.0};
  hinge.limits = JointLimits{-3.0, 3.0};
  const int a = model.addLink("screw", -1, Transform{}, screw);
  const int b = model.addLink("upper", a, translation({0.5, 0.0, 0.0}), hinge);
  const int c = model.addLink("fore", b, translation({0.4, 0.0, 0.0}), hinge);
  model.addEffector("hand", c, {0.3, 0.0, 0.0});
  const std::vector<double> target{2.0, 0.7, -0.9};  // the screw at 2 rad lifts the arm by 0.2
  KinematicsData data;
  forwardKinematics(model, target, data);
  const std::vector<Goal> goals = positionGoal(0, data.effectors[0].translation);
  for (const std::string& method : methodsBut({"analytic2"})) {
    SolverOptions options = defaultSolverOptions(method);
    options.maxIterations = 5000;
    const SolveResult result = IkSolver(model, goals, options, {0.0, 0.3, 0.3}).solve();
    EXPECT_EQ(result.status, SolveStatus::Converged) << method << ": " << result.reason;
    EXPECT_LT(distanceOf(model, result.pose, goals[0]), 1e-5) << method;
  }
}

}  // namespace
}  // namespace ikplay
