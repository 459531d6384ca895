// Reliability: every request is bounded (limits.hpp) and refused above its limits with the field named; a solver never
// reports on a pose its limits forbid, never leaves the range of joint values, and a refused change changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ikplay/goals_json.hpp"
#include "ikplay/limits.hpp"
#include "ikplay/scene.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "ikplay/solvers/solver_method.hpp"
#include "ikplay/workspace.hpp"
#include "invalid_input_message.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

// A scene of `links` revolute links in a row, its text built directly so the size can pass any limit.
std::string chainScene(int links) {
  std::string text = R"({"format":"ikplay-scene","version":1,"links":[)";
  for (int i = 0; i < links; ++i) {
    text += (i ? "," : "") + std::string(R"({"name":"l)") + std::to_string(i) + R"(","parent":)" +
            (i ? "\"l" + std::to_string(i - 1) + "\"" : "null") +
            R"(,"origin":{"xyz":[0.1,0,0]},"joint":{"type":"revolute","axis":[0,0,1]}})";
  }
  return text + R"(],"effectors":[{"name":"tip","link":"l)" + std::to_string(links - 1) + R"("}]})";
}

Goal positionGoal(double x, double y, double z) {
  Goal goal;
  goal.position = glm::dvec3(x, y, z);
  return goal;
}

TEST(ReliabilityLimits, ScenesAboveTheLinkLimitAreRefusedByField) {
  EXPECT_EQ(errorOf([] { parseScene(chainScene(kMaxLinks + 1)); }), "links: at most 100000 links, got 100001");
}

TEST(ReliabilityLimits, DocumentsAboveTheSizeLimitAreRefusedBeforeParsing) {
  const std::string text = "[" + std::string(kMaxDocumentBytes, ' ') + "]";
  EXPECT_EQ(errorOf([&] { parseScene(text); }).rfind("scene: the document is 33554434 bytes, more than the 32 MiB", 0),
            0u);
}

TEST(ReliabilityLimits, IterationAndRestartLimitsAreTheParametersRanges) {
  EXPECT_EQ(errorOf([] { parseSolverOptions(R"({"maxIterations": 1000000})"); }), "");
  EXPECT_EQ(errorOf([] { parseSolverOptions(R"({"maxIterations": 1e9})"); }),
            "solver.maxIterations: must be a finite number >= 1 and <= 1000000");
  EXPECT_EQ(errorOf([] { parseSolverOptions(R"({"maxRestarts": 1e9})"); }),
            "solver.maxRestarts: must be a finite number >= 0 and <= 100000");
}

TEST(ReliabilityLimits, TooManyTargetsAreRefusedByTheReaderAndTheSolver) {
  const Model model = fixtures::planarArm({1.0, 1.0});
  std::string many = "[";
  for (int i = 0; i <= kMaxTargets; ++i) many += std::string(i ? "," : "") + R"({"position":[1,1,0]})";
  many += "]";
  EXPECT_EQ(errorOf([&] { parseGoals(model, many); }), "targets: at most 100 targets, got 101");
  const std::vector<Goal> goals(kMaxTargets + 1, positionGoal(1.0, 1.0, 0.0));
  EXPECT_EQ(errorOf([&] {
              IkSolver(model, goals, SolverOptions{}, {0.0, 0.0});
            }),
            "targets: at most 100 targets, got 101");
}

TEST(ReliabilityLimits, LmTakesAtMostItsOwnJointCountOthersTakeTheScenes) {
  const Model model = buildModel(parseScene(chainScene(2001)));
  const std::vector<double> start(2001, 0.0);
  SolverOptions lm = defaultSolverOptions("lm");
  EXPECT_EQ(errorOf([&] {
              IkSolver(model, {positionGoal(1, 1, 0)}, lm, start);
            }).rfind("solver.method: lm takes at most 2000 joint values", 0),
            0u);
  SolverOptions dls = defaultSolverOptions("dls");
  dls.maxIterations = 2;
  IkSolver solver(model, {positionGoal(1, 1, 0)}, dls, start);
  EXPECT_EQ(solver.step().iteration, 1);
}

TEST(ReliabilityLimits, AStartPoseOutsideTheLimitsIsMovedIntoThemAndEveryStopSaysSo) {
  const Model model = fixtures::planarArm({1.0, 1.0}, true);  // limits [-2.5, 2.5]
  // The target is where the out-of-limits start puts the hand: before, every method said "converged" at iteration 0
  // on that pose.
  KinematicsData data;
  forwardKinematics(model, {3.0, 0.5}, data);
  const Goal goal = positionGoal(data.effectors[0].translation.x, data.effectors[0].translation.y, 0.0);
  const std::string note = "; the start pose was outside the joint limits and was moved into them (pose[0])";
  for (const SolverMethodInfo* method : solverMethods()) {
    SolverOptions options = defaultSolverOptions(method->name);
    options.timeBudgetMs = 0.0;
    IkSolver solver(model, {goal}, options, {3.0, 0.5});
    EXPECT_EQ(solver.pose(), (std::vector<double>{2.5, 0.5})) << method->name;
    const SolveResult result = solver.solve();
    // analytic2's closed form does not keep limits (supports.limits), so its solutions may lie outside them.
    if (method->supports.limits) {
      for (double q : result.pose) EXPECT_LE(std::abs(q), 2.5) << method->name;
    }
    ASSERT_GE(result.reason.size(), note.size()) << method->name;
    EXPECT_EQ(result.reason.substr(result.reason.size() - note.size()), note) << method->name << ": " << result.reason;
    if (result.status == SolveStatus::Converged) {
      forwardKinematics(model, result.pose, data);
      EXPECT_LT(glm::length(data.effectors[0].translation - *goal.position), options.positionTolerance * 1.01);
    }
    // With limits off the start stands, and so does "converged" at iteration 0.
    options.limits = LimitsMode::Off;
    IkSolver free(model, {goal}, options, {3.0, 0.5});
    EXPECT_EQ(free.status(), SolveStatus::Converged) << method->name;
    EXPECT_EQ(free.reason().find("moved into"), std::string::npos);
  }
}

TEST(ReliabilityLimits, ARefusedSetOfGoalsChangesNothing) {
  const Model model = fixtures::planarArm({1.0, 1.0});
  IkSolver solver(model, {positionGoal(1.2, 0.8, 0)}, defaultSolverOptions("analytic2"), {0.0, 0.0});
  EXPECT_EQ(errorOf([&] { solver.setGoals({}); }), "targets: analytic2 needs exactly one enabled target");
  ASSERT_EQ(solver.goals().size(), 1u);
  EXPECT_EQ(solver.step().status, SolveStatus::Converged);
  KinematicsData data;
  forwardKinematics(model, solver.pose(), data);
  EXPECT_NEAR(glm::length(data.effectors[0].translation - glm::dvec3(1.2, 0.8, 0.0)), 0.0, 1e-9);
}

TEST(ReliabilityLimits, AStepThatWouldLeaveTheRangeOfJointValuesEndsTheSolveAsDiverged) {
  // A prismatic joint without limits reaches anywhere on its axis; a target 9e8 away with an Euler step of 1000 and
  // no clamps asks for a move of 9e11.
  Model model;
  Joint slide;
  slide.type = JointType::Prismatic;
  slide.axis = {1.0, 0.0, 0.0};
  model.addEffector("tip", model.addLink("slide", -1, Transform{}, slide), {0.0, 0.0, 0.0});
  SolverOptions options = defaultSolverOptions("pinv-svd");
  options.stepSize = 1000.0;
  options.maxTargetDistance = 0.0;
  options.maxJointStep = 0.0;
  IkSolver solver(model, {positionGoal(9e8, 0, 0)}, options, {0.0});
  const SolveResult result = solver.solve();
  EXPECT_EQ(result.status, SolveStatus::Diverged) << result.reason;
  EXPECT_EQ(result.reason, "a step left the range of joint values (magnitude at most 1e9)");
  EXPECT_LE(std::abs(solver.pose()[0]), kMaxMagnitude);
  EXPECT_EQ(errorOf([&] { model.checkPose(result.lastPose); }), "");
}

TEST(ReliabilityLimits, ARecordedTraceStopsTheSolveWhenFull) {
  const Model model = buildModel(parseScene(chainScene(1000)));
  SolverOptions options = defaultSolverOptions("transpose");
  options.recordTrace = true;
  options.maxIterations = kMaxIterations;
  options.stallIterations = kMaxIterations;  // no window ever judges the search: only the trace can stop it
  // Two targets for the one effector, 120 apart: a compromise that never converges.
  IkSolver solver(model, {positionGoal(60.0, 30.0, 0.0), positionGoal(-60.0, 30.0, 0.0)}, options,
                  std::vector<double>(1000, 0.0));
  const SolveResult result = solver.solve();
  EXPECT_EQ(result.status, SolveStatus::MaxIterations);
  EXPECT_EQ(result.reason.rfind("the trace is full", 0), 0u) << result.reason;
  const size_t perEntry = 2 * 1000 + 2 * 2 + 3;
  EXPECT_LE(result.trace.size() * perEntry, kMaxTraceValues + perEntry);
  EXPECT_GE(result.trace.size() * perEntry, kMaxTraceValues);
}

TEST(ReliabilityLimits, TinyAxesNormaliseToUnitLengthWhateverTheirScale) {
  for (const char* axis : {"[0, 0, 1e-160]", "[1e-200, 0, 0]", "[3e-308, 4e-308, 0]", "[0, 5, 0]"}) {
    const std::string text =
        std::string(R"({"format":"ikplay-scene","version":1,"links":[{"name":"a","parent":null,)") +
        R"("joint":{"type":"revolute","axis":)" + axis + "}}]}";
    const Model model = buildModel(parseScene(text));
    EXPECT_NEAR(glm::length(model.links[0].joint.axis), 1.0, 1e-15) << axis;
  }
  EXPECT_EQ(errorOf([] {
              parseScene(R"({"format":"ikplay-scene","version":1,"links":[{"name":"a","parent":null,)"
                         R"("joint":{"type":"revolute","axis":[0,0,0]}}]})");
            }),
            "links[0].joint.axis: must be a non-zero 3-vector");
}

TEST(ReliabilityLimits, WorkspaceSamplesAreBoundedByPointsOverEveryEffector) {
  Model model = fixtures::planarArm({1.0, 1.0});
  model.addEffector("elbow", 0, {1.0, 0.0, 0.0});
  EXPECT_EQ(errorOf([&] { sampleWorkspace(model, kMaxWorkspaceSamples / 2 + 1, 1); }),
            "count: must be 0 to 500000 (1000000 points over 2 effectors), got 500001");
}

}  // namespace
}  // namespace ikplay
