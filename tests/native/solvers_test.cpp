// Every IK method on the reference arms, random trees and planar arms, checked by forward kinematics of the pose
// it returns; plus the step API, null-space bias, limits, singular starts, unreachable goals and trace replay.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/solvers/analytic_two_link.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

using fixtures::goalsAt;

bool withinLimits(const Model& model, const std::vector<double>& pose) {
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.links[model.poseLinks()[i]].joint.limits;
    if (limits && (pose[i] < limits->min || pose[i] > limits->max)) return false;
  }
  return true;
}

bool allFinite(const std::vector<double>& pose) {
  for (double q : pose) {
    if (!std::isfinite(q)) return false;
  }
  return true;
}

SolverOptions optionsFor(std::string method) {
  SolverOptions options;
  options.method = method;
  options.maxIterations = 2000;
  options.damping = method == "lm" ? 1e-3 : 0.05;
  options.maxJointStep = method == "lm" ? 0.0 : 0.3;
  options.stallIterations = 50;
  // CCD's convergence is linear and slow near the goal.
  if (method == "ccd") options.maxIterations = 20000;
  return options;
}

struct ArmCase {
  const char* file;
  std::string method;
  bool orientation;
};

class ReferenceArm : public ::testing::TestWithParam<ArmCase> {};

TEST_P(ReferenceArm, ConvergesOnReachableTargetsCheckedByForwardKinematics) {
  const ArmCase& param = GetParam();
  const Model model = fixtures::loadRobot(param.file);
  std::mt19937 rng(5);
  SolverOptions options = optionsFor(param.method);
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> target = fixtures::randomPose(model, rng);
    // Start near the target, as the playground does while dragging; lm also gets the mid-limit start.
    std::vector<double> start = target;
    for (double& q : start) q += std::uniform_real_distribution<double>(-0.2, 0.2)(rng);
    const std::vector<Goal> goals = goalsAt(model, target, param.orientation);
    IkSolver solver(model, goals, options, start);
    const SolveResult result = solver.solve();
    EXPECT_EQ(result.status, SolveStatus::Converged) << param.file << " " << param.method;
    EXPECT_TRUE(poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5))
        << param.file << " " << param.method << " trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Methods, ReferenceArm,
    ::testing::Values(ArmCase{"puma560.json", "transpose", false}, ArmCase{"puma560.json", "pinv", true},
                      ArmCase{"ur5.json", "pinv", true}, ArmCase{"iiwa14.json", "pinv", true},
                      ArmCase{"puma560.json", "pinv-svd", true}, ArmCase{"iiwa14.json", "pinv-svd", true},
                      ArmCase{"puma560.json", "dls", true}, ArmCase{"ur5.json", "dls", true},
                      ArmCase{"iiwa14.json", "dls", true}, ArmCase{"puma560.json", "sdls", true},
                      ArmCase{"iiwa14.json", "sdls", true}, ArmCase{"puma560.json", "lm", true},
                      ArmCase{"ur5.json", "lm", true}, ArmCase{"iiwa14.json", "lm", true},
                      ArmCase{"puma560.json", "ccd", false}, ArmCase{"iiwa14.json", "ccd", false},
                      ArmCase{"ur5.json", "fabrik", false}, ArmCase{"iiwa14.json", "fabrik", false},
                      ArmCase{"puma560.json", "dogleg", true}, ArmCase{"ur5.json", "dogleg", true},
                      ArmCase{"iiwa14.json", "dogleg", true}),
    [](const ::testing::TestParamInfo<ArmCase>& info) {
      std::string name =
          std::string(info.param.file).substr(0, std::string(info.param.file).find('.')) + "_" + info.param.method;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(LevenbergMarquardt, SolvesFullPoseTargetsFromTheMidLimitPoseWithinLimits) {
  for (const char* file : {"ur5.json", "puma560.json", "iiwa14.json"}) {
    const Model model = fixtures::loadRobot(file);
    std::mt19937 rng(17);
    SolverOptions options;
    options.method = "lm";
    options.maxIterations = 5000;
    std::vector<double> mid(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      const auto& limits = *model.links[model.poseLinks()[i]].joint.limits;
      mid[i] = 0.5 * (limits.min + limits.max);
    }
    IkSolver solver(model, goalsAt(model, mid, true), options, mid);
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<Goal> goals = goalsAt(model, fixtures::randomPose(model, rng), true);
      solver.setGoals(goals);
      const SolveResult result = solver.solve();
      EXPECT_TRUE(poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5)) << file << " trial " << trial;
    }
  }
}

// setGoals defers its restart to the next call that reads the state; what every reader returns must be what a
// solver built afresh with those goals and that start gives (the oracle), and setGoals + reset must solve as reset.
TEST(Solvers, SetGoalsReadsAsAnImmediateRestart) {
  std::mt19937 rng(41);
  const Model model = fixtures::planarArm({1.0, 0.8, 0.6}, true);
  SolverOptions options;
  options.method = "lm";
  const std::vector<double> start = {0.1, 0.2, 0.3};
  const std::vector<Goal> first = goalsAt(model, fixtures::randomPose(model, rng, 1.0), false);
  const std::vector<Goal> second = goalsAt(model, fixtures::randomPose(model, rng, 1.0), false);
  IkSolver solver(model, first, options, start);
  solver.solve();
  const std::vector<double> elsewhere = {-0.4, 0.5, -0.2};

  solver.setGoals(second);  // back to the start pose
  IkSolver fresh(model, second, options, start);
  EXPECT_EQ(solver.pose(), fresh.pose());
  EXPECT_EQ(solver.iteration(), 0);
  EXPECT_EQ(solver.status(), fresh.status());
  EXPECT_EQ(solver.report().error, fresh.report().error);
  EXPECT_EQ(solver.solve().pose, fresh.solve().pose);

  solver.setGoals(first, elsewhere);  // continues from `elsewhere`
  IkSolver there(model, first, options, elsewhere);
  EXPECT_EQ(solver.pose(), elsewhere);
  EXPECT_EQ(solver.errors()[0].position, there.errors()[0].position);
  EXPECT_TRUE(solver.trace().empty());

  solver.setGoals(second, solver.pose());  // keepPose from a pose a pending restart gave
  EXPECT_EQ(solver.pose(), elsewhere);
  solver.setGoals(first, elsewhere);
  solver.reset();  // setTargets + reset: one restart, from the start pose
  IkSolver reset(model, first, options, start);
  EXPECT_EQ(solver.pose(), start);
  EXPECT_EQ(solver.solve().pose, reset.solve().pose);

  // A refused set leaves the goals and the pending start as they were.
  solver.setGoals(second, elsewhere);
  std::vector<Goal> bad = second;
  bad[0].effector = 7;
  EXPECT_THROW(solver.setGoals(bad), InvalidInput);
  EXPECT_EQ(solver.goals()[0].position, second[0].position);
  EXPECT_EQ(solver.pose(), elsewhere);
}

// The evidence behind `unreachable` (the reach and plane rules) is worked out when a search first ends short, for the
// goals then in force: after setGoals of every shape in turn (a reachable goal, one beyond the reach, two goals of
// which the second lies off the plane, a weight changed, a disabled goal) each solve must say what a solver built
// afresh with those goals says (the oracle), also after a refused set and through setGoals(goals, pose) + reset.
TEST(Solvers, SetGoalsGivesTheEvidenceOfAFreshSolver) {
  const Model model = fixtures::planarArm({1.0, 0.8, 0.6}, true);
  SolverOptions options;
  options.method = "lm";
  const std::vector<double> start = {0.1, 0.2, 0.3};
  const auto at = [](double x, double y, double z, double weight = 1.0, bool enabled = true) {
    Goal goal;
    goal.position = glm::dvec3(x, y, z);
    goal.weight = weight;
    goal.enabled = enabled;
    return goal;
  };
  const std::vector<std::vector<Goal>> sets = {
      {at(1.2, 1.0, 0.0)},                                 // reachable
      {at(4.0, 3.0, 0.0)},                                 // 5 from the base, beyond the reach 2.4
      {at(4.0, 3.0, 0.0), at(1.0, 1.0, 0.0)},              // the same first goal, a second of its own
      {at(1.2, 1.0, 0.0), at(1.0, 1.0, 0.5)},              // the second goal 0.5 off the plane
      {at(1.2, 1.0, 0.0), at(1.0, 1.0, 0.5, 2.0)},         // a weight changed: another shape
      {at(1.2, 1.0, 0.0), at(1.0, 1.0, 0.5, 2.0, false)},  // the goal off the plane disabled
      {at(4.0, 3.0, 0.0)},                                 // beyond the reach again
      {at(1.2, 1.0, 0.0)},                                 // and reachable again
  };
  IkSolver solver(model, sets[0], options, start);
  for (int order = 0; order < 2; ++order) {
    for (size_t k = 0; k < sets.size(); ++k) {
      const std::vector<Goal>& goals = sets[order == 0 ? k : sets.size() - 1 - k];
      if (k % 2 == 0) {
        solver.setGoals(goals);
      } else {
        solver.setGoals(goals, solver.pose());
        solver.reset();
      }
      const SolveResult got = solver.solve();
      const SolveResult want = IkSolver(model, goals, options, start).solve();
      EXPECT_EQ(statusName(got.status), std::string(statusName(want.status))) << "order " << order << ", set " << k;
      EXPECT_EQ(got.reason, want.reason) << "order " << order << ", set " << k;
      EXPECT_EQ(got.pose, want.pose) << "order " << order << ", set " << k;
    }
  }
  // The oracle says what each set is, so the sequence above did cross the rules: reachable, beyond, off the plane.
  EXPECT_EQ(IkSolver(model, sets[0], options, start).solve().status, SolveStatus::Converged);
  EXPECT_NE(IkSolver(model, sets[1], options, start).solve().reason.find("target 0 is 5 from the chain's first joint"),
            std::string::npos);
  EXPECT_NE(IkSolver(model, sets[3], options, start).solve().reason.find("target 1 is 0.5 off the plane"),
            std::string::npos);
  EXPECT_EQ(IkSolver(model, sets[5], options, start).solve().status, SolveStatus::Converged);

  // A refused set (another shape) keeps the goals in force and their evidence.
  solver.setGoals(sets[1]);
  std::vector<Goal> bad = sets[3];
  bad[1].weight = -1.0;
  EXPECT_THROW(solver.setGoals(bad), InvalidInput);
  EXPECT_EQ(solver.solve().reason, IkSolver(model, sets[1], options, start).solve().reason);
}

TEST(Solvers, ConvergeOnRandomTreesWithSeveralPositionGoals) {
  std::mt19937 rng(23);
  for (const char* method : {"dls", "sdls", "lm", "ccd", "pinv-svd"}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Model model = fixtures::randomTree(rng, 14, false);
      const std::vector<double> target = fixtures::randomPose(model, rng);
      std::vector<double> start = target;
      for (double& q : start) q += std::uniform_real_distribution<double>(-0.15, 0.15)(rng);
      std::vector<Goal> goals = goalsAt(model, target, false);
      // CCD serves one goal at a time, so goals pulling a shared joint apart make it crawl: it gets one goal.
      if (std::string(method) == "ccd") goals.resize(1);
      SolverOptions options = optionsFor(method);
      options.maxIterations = 5000;
      IkSolver solver(model, goals, options, start);
      const SolveResult result = solver.solve();
      EXPECT_TRUE(poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5))
          << method << " trial " << trial << " status " << statusName(result.status);
    }
  }
}

TEST(AnalyticTwoLink, ReturnsBothElbowsExactly) {
  const Model model = fixtures::planarArm({1.0, 0.7});
  const auto arm = detectTwoLinkArm(model, 0);
  ASSERT_TRUE(arm.has_value());
  EXPECT_NEAR(arm->l1, 1.0, 1e-15);
  EXPECT_NEAR(arm->l2, 0.7, 1e-15);
  Goal goal;
  goal.position = glm::dvec3(0.9, 0.8, 0.0);
  SolverOptions options;
  options.method = "analytic2";
  IkSolver solver(model, {goal}, options, {0.0, 0.0});
  const SolveResult result = solver.solve();
  EXPECT_EQ(result.status, SolveStatus::Converged);
  EXPECT_EQ(result.iterations, 1);
  ASSERT_EQ(result.solutions.size(), 2u);
  KinematicsData data;
  for (const std::vector<double>& pose : result.solutions) {
    forwardKinematics(model, pose, data);
    EXPECT_LT(glm::length(data.effectors[0].translation - *goal.position), 1e-14);
  }
  // Mirror images about the line to the target: opposite elbow angles.
  EXPECT_NEAR(result.solutions[0][1], -result.solutions[1][1], 1e-14);
  EXPECT_GT(std::abs(result.solutions[0][1]), 0.1);
  EXPECT_EQ(result.pose, result.solutions[0]);
}

TEST(AnalyticTwoLink, OutsideTheAnnulusIsUnreachableWithTheNearestReachablePoint) {
  const Model model = fixtures::planarArm({1.0, 0.4});
  SolverOptions options;
  options.method = "analytic2";
  for (const glm::dvec3& target : {glm::dvec3(3.0, 4.0, 0.0), glm::dvec3(0.3, 0.4, 0.0)}) {
    Goal goal;
    goal.position = target;
    IkSolver solver(model, {goal}, options, {0.0, 0.0});
    const SolveResult result = solver.solve();
    EXPECT_EQ(result.status, SolveStatus::Unreachable);
    ASSERT_EQ(result.nearestReachable.size(), 3u);
    const glm::dvec3 nearest(result.nearestReachable[0], result.nearestReachable[1], result.nearestReachable[2]);
    const double radius = glm::length(target) > 1.4 ? 1.4 : 0.6;
    EXPECT_NEAR(glm::length(nearest), radius, 1e-14);
    EXPECT_NEAR(glm::dot(glm::normalize(nearest), glm::normalize(target)), 1.0, 1e-14);
    KinematicsData data;
    forwardKinematics(model, result.pose, data);
    EXPECT_LT(glm::length(data.effectors[0].translation - nearest), 1e-12);
  }
}

TEST(AnalyticTwoLink, RefusesAnArmThatIsNotPlanarTwoLink) {
  const Model model = fixtures::planarArm({1.0, 0.7, 0.5});
  Goal goal;
  goal.position = glm::dvec3(1.0, 0.0, 0.0);
  SolverOptions options;
  options.method = "analytic2";
  EXPECT_THROW(IkSolver(model, {goal}, options, {0.0, 0.0, 0.0}), InvalidInput);
}

TEST(Nullspace, MovesTowardTheRestPoseWhileTheEffectorStaysWithinTolerance) {
  const Model model = fixtures::planarArm({1.0, 1.0, 1.0});
  const std::vector<double> start = {0.9, -1.2, 1.0};
  std::vector<Goal> goals = goalsAt(model, start, false);
  for (const char* method : {"pinv-svd", "dls", "lm"}) {
    SolverOptions options;
    options.method = method;
    options.damping = 1e-4;
    options.nullspaceGains = {0.05};
    options.positionTolerance = 1e-3;
    options.restPose = {0.0, 0.0, 0.0};
    options.maxIterations = 2000;
    IkSolver solver(model, goals, options, start);
    const auto distanceToRest = [&] {
      double sum = 0.0;
      for (double q : solver.pose()) sum += q * q;
      return std::sqrt(sum);
    };
    const double before = distanceToRest();
    KinematicsData data;
    double drift = 0.0;
    while (solver.status() == SolveStatus::Running) {
      solver.step();
      forwardKinematics(model, solver.pose(), data);
      drift = std::max(drift, glm::length(data.effectors[0].translation - *goals[0].position));
    }
    EXPECT_EQ(solver.status(), SolveStatus::Converged) << method;
    EXPECT_LT(distanceToRest(), 0.8 * before) << method;
    EXPECT_LT(drift, options.positionTolerance) << method;
  }
}

TEST(Limits, EnforcedLimitsAreNeverViolatedAtAnyStep) {
  const Model model = fixtures::loadRobot("puma560.json");
  std::mt19937 rng(31);
  for (LimitsMode mode : {LimitsMode::Clamp, LimitsMode::Nullspace}) {
    for (const char* method : {"dls", "lm", "ccd", "transpose"}) {
      SolverOptions options = optionsFor(method);
      options.limits = mode;
      options.recordTrace = true;
      options.maxIterations = 300;
      // Targets partly outside the reachable set push joints against their limits.
      std::vector<Goal> goals = goalsAt(model, fixtures::randomPose(model, rng), std::string(method) != "ccd");
      *goals[0].position *= 1.3;
      IkSolver solver(model, goals, options, std::vector<double>(model.dof(), 0.0));
      const SolveResult result = solver.solve();
      for (const TraceEntry& entry : result.trace) {
        ASSERT_TRUE(withinLimits(model, entry.pose)) << method << " step " << entry.iteration;
      }
      EXPECT_TRUE(withinLimits(model, result.pose));
    }
  }
}

TEST(Singularity, StretchedStartGivesNoNanWithDlsAndLm) {
  const Model model = fixtures::planarArm({1.0, 0.8, 0.6});
  for (const char* method : {"dls", "lm"}) {
    for (const glm::dvec3& target : {glm::dvec3(1.2, 0.9, 0.0), glm::dvec3(2.4, 0.0, 0.0), glm::dvec3(3.0, 0.0, 0.0)}) {
      Goal goal;
      goal.position = target;
      SolverOptions options = optionsFor(method);
      IkSolver solver(model, {goal}, options, {0.0, 0.0, 0.0});
      const StepReport first = solver.step();
      EXPECT_TRUE(allFinite(first.delta));
      const SolveResult result = solver.solve();
      EXPECT_TRUE(allFinite(result.pose)) << method;
      EXPECT_TRUE(std::isfinite(result.error));
      if (glm::length(target) < 2.4 - 1e-9) EXPECT_EQ(result.status, SolveStatus::Converged);
    }
  }
}

TEST(Singularity, PinvReportsASingularJacobian) {
  const Model model = fixtures::planarArm({1.0, 0.8});
  Goal goal;
  goal.position = glm::dvec3(1.0, 1.0, 0.0);
  SolverOptions options;
  options.method = "pinv";
  // x and y rows only through a 2-row goal are not expressible; a 3-row position goal on a planar 2-joint arm is
  // over-determined, and at the stretched pose J^T J is singular.
  IkSolver solver(model, {goal}, options, {0.0, 0.0});
  const StepReport report = solver.step();
  EXPECT_EQ(report.status, SolveStatus::Singular);
  EXPECT_TRUE(allFinite(solver.pose()));
}

TEST(Unreachable, TargetsBeyondReachEndUnreachableWithFiniteJoints) {
  const Model model = fixtures::planarArm({1.0, 0.8, 0.6});
  Goal goal;
  goal.position = glm::dvec3(2.0, 3.0, 0.5);
  for (const char* method : {"dls", "lm", "sdls", "ccd", "fabrik", "pinv-svd"}) {
    SolverOptions options = optionsFor(method);
    IkSolver solver(model, {goal}, options, {0.3, 0.2, 0.1});
    const SolveResult result = solver.solve();
    EXPECT_EQ(result.status, SolveStatus::Unreachable) << method;
    EXPECT_TRUE(allFinite(result.pose));
    // The closest approach points the stretched arm at the target's projection.
    KinematicsData data;
    forwardKinematics(model, result.closestPose, data);
    const double expected = glm::length(*goal.position - glm::dvec3(2.0, 3.0, 0.0) * (2.4 / std::sqrt(13.0)));
    EXPECT_NEAR(glm::length(data.effectors[0].translation - *goal.position), expected, 2e-2) << method;
  }
}

TEST(StepApi, StepsReportWhatTheyDidAndTheTraceReplaysToTheSamePose) {
  const Model model = fixtures::loadRobot("iiwa14.json");
  std::mt19937 rng(41);
  const std::vector<Goal> goals = goalsAt(model, fixtures::randomPose(model, rng), true);
  for (const char* method : {"dls", "lm", "ccd"}) {
    SolverOptions options = optionsFor(method);
    options.recordTrace = true;
    const std::vector<double> start(model.dof(), 0.1);
    IkSolver solver(model, goals, options, start);
    const StepReport first = solver.step();
    EXPECT_EQ(first.iteration, 1);
    EXPECT_EQ(first.errors.size(), goals.size());
    EXPECT_EQ(first.delta.size(), static_cast<size_t>(model.dof()));
    if (std::string(method) != "ccd") EXPECT_EQ(first.singularValues.size(), 6u);
    const StepReport second = solver.step();
    EXPECT_EQ(second.iteration, 2);
    const SolveResult result = solver.solve();
    ASSERT_EQ(result.trace.size(), static_cast<size_t>(result.iterations));
    const std::vector<double> replayed = replayTrace(start, result.trace);
    for (int i = 0; i < model.dof(); ++i) EXPECT_NEAR(replayed[i], result.pose[i], 1e-12);
    EXPECT_EQ(result.trace.back().pose, result.pose);
    const std::vector<double> atTwo = replayTrace(start, result.trace, 2);
    for (int i = 0; i < model.dof(); ++i) EXPECT_NEAR(atTwo[i], result.trace[1].pose[i], 1e-12);

    solver.reset();
    EXPECT_EQ(solver.iteration(), 0);
    EXPECT_EQ(solver.pose(), start);
    EXPECT_TRUE(solver.trace().empty());
    const SolveResult again = solver.solve();
    EXPECT_EQ(again.pose, result.pose) << "deterministic";
    const StepReport stopped = solver.step();
    EXPECT_EQ(stopped.status, again.status);
    EXPECT_EQ(stopped.stepNorm, 0.0);
  }
}

TEST(StepApi, ADisabledGoalDoesNotBlockConvergence) {
  const Model model = fixtures::planarArm({1.0, 0.8, 0.6});
  std::vector<Goal> goals(2);
  goals[0].position = glm::dvec3(1.0, 1.0, 0.0);
  goals[1].position = glm::dvec3(50.0, 0.0, 0.0);
  goals[1].enabled = false;
  IkSolver solver(model, goals, optionsFor("dls"), {0.2, 0.2, 0.2});
  EXPECT_EQ(solver.solve().status, SolveStatus::Converged);
}

TEST(Names, StatusAndMethodNamesAreSpelledAsTheIssueSpellsThem) {
  EXPECT_STREQ(statusName(SolveStatus::Converged), "converged");
  EXPECT_STREQ(statusName(SolveStatus::Unreachable), "unreachable");
  EXPECT_STREQ(statusName(SolveStatus::MaxIterations), "max-iterations");
  EXPECT_STREQ(statusName(SolveStatus::Singular), "singular");
  EXPECT_STREQ(statusName(SolveStatus::Timeout), "timeout");
  EXPECT_STREQ(statusName(SolveStatus::Running), "running");
  for (const char* name :
       {"analytic2", "transpose", "pinv", "pinv-svd", "dls", "sdls", "lm", "dogleg", "ccd", "fabrik"}) {
    const SolverMethodInfo* method = findSolverMethod(name);
    ASSERT_NE(method, nullptr) << name;
    EXPECT_STREQ(method->name, name);
  }
  EXPECT_EQ(findSolverMethod("newton"), nullptr);
}

TEST(BadInput, GoalsWithNonFiniteNumbersOrZeroQuaternionsAreRefused) {
  const Model model = fixtures::planarArm({1.0, 0.8});
  Goal goal;
  goal.position = glm::dvec3(std::nan(""), 0.0, 0.0);
  try {
    IkSolver(model, {goal}, SolverOptions{}, {0.0, 0.0});
    FAIL();
  } catch (const InvalidInput& error) {
    EXPECT_STREQ(error.what(), "targets[0].position: must hold finite numbers of magnitude at most 1e9");
  }
  goal.position = glm::dvec3(1.0, 0.0, 0.0);
  goal.orientation = glm::dquat(0.0, 0.0, 0.0, 0.0);
  try {
    IkSolver(model, {goal}, SolverOptions{}, {0.0, 0.0});
    FAIL();
  } catch (const InvalidInput& error) {
    EXPECT_STREQ(error.what(), "targets[0].quaternion: must have non-zero length");
  }
  goal.orientation.reset();
  goal.effector = 3;
  EXPECT_THROW(IkSolver(model, {goal}, SolverOptions{}, {0.0, 0.0}), InvalidInput);
  goal.effector = 0;
  EXPECT_THROW(IkSolver(model, {goal}, SolverOptions{}, {0.0}), InvalidInput);
  SolverOptions options;
  options.stepSize = -1.0;
  EXPECT_THROW(IkSolver(model, {goal}, options, {0.0, 0.0}), InvalidInput);
}

}  // namespace
}  // namespace ikplay
