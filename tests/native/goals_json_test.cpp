// The scene's `targets` and `solver` sections and the benchmark SET format: parsing, field-path errors, round trips.
#include "ikplay/goals_json.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "ikplay/benchmark_set.hpp"
#include "invalid_input_message.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

TEST(GoalsJson, ReadsPositionQuaternionWeightAndEnabled) {
  const Model model = fixtures::planarArm({1.0, 0.5});
  const std::vector<Goal> goals =
      parseGoals(model, R"([{"effector": "hand", "position": [1, 2, 3], "quaternion": [0, 0, 0, 2], "weight": 2},
                 {"position": [0, 1, 0], "enabled": false}])");
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_EQ(goals[0].effector, 0);
  EXPECT_EQ(*goals[0].position, glm::dvec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(goals[0].orientation->w, 1.0);  // normalised
  EXPECT_EQ(goals[0].weight, 2.0);
  EXPECT_FALSE(goals[1].enabled);
  EXPECT_FALSE(goals[1].orientation.has_value());
  const std::vector<Goal> again = parseGoals(model, writeGoals(model, goals));
  EXPECT_EQ(*again[0].position, *goals[0].position);
  EXPECT_EQ(again[1].enabled, false);
}

TEST(GoalsJson, BadTargetsAreRefusedWithTheFieldPath) {
  const Model model = fixtures::planarArm({1.0, 0.5});
  EXPECT_EQ(errorOf([&] { parseGoals(model, R"([{"position": [0, 0, 0], "quaternion": [0, 0, 0, 0]}])"); }),
            "targets[0].quaternion: must have non-zero length");
  EXPECT_EQ(
      errorOf([&] { parseGoals(model, R"([{"position": [0, 0, 0]}, {"effector": "foo", "position": [0, 0, 0]}])"); }),
      "targets[1].effector: unknown effector \"foo\"");
  // A number too large for a double never parses; the reader still names its field.
  EXPECT_EQ(errorOf([&] { parseGoals(model, R"([{"position": [0, 1e999, 0]}])"); }),
            "targets[0].position[1]: must be finite and at most 1e9 in magnitude");
  EXPECT_EQ(errorOf([&] { parseGoals(model, R"([{"position": [0, "x", 0]}])"); }),
            "targets[0].position[1]: must be a number, got \"x\"");
  EXPECT_EQ(errorOf([&] { parseGoals(model, R"([{"weight": 1}])"); }), "targets[0]: needs a position or a quaternion");
  EXPECT_EQ(errorOf([&] { parseGoals(model, R"([{"position": [0, 0, 0], "colour": 1}])"); }),
            "targets[0].colour: unknown key (allowed: effector, position, quaternion, weight, enabled)");
  EXPECT_EQ(errorOf([&] { parseGoals(model, R"({"position": [0, 0, 0]})"); }), "targets: must be an array, got object");
}

TEST(SolverJson, ReadsEveryOptionAndRefusesUnknownOnes) {
  const SolverOptions options = parseSolverOptions(
      R"({"method": "lm", "positionTolerance": 1e-4, "maxIterations": 50, "damping": 0.2, "adaptiveDamping": true,
          "nullspaceGains": 0.5, "restPose": [0, 1], "limits": "nullspace", "seed": 7, "recordTrace": true})");
  EXPECT_EQ(options.method, "lm");
  EXPECT_EQ(options.positionTolerance, 1e-4);
  EXPECT_EQ(options.maxIterations, 50);
  EXPECT_TRUE(options.adaptiveDamping);
  EXPECT_EQ(options.nullspaceGains, std::vector<double>{0.5});
  EXPECT_EQ(options.limits, LimitsMode::Nullspace);
  EXPECT_EQ(options.seed, 7u);
  const SolverOptions again = parseSolverOptions(writeSolverOptions(options));
  EXPECT_EQ(again.restPose, options.restPose);
  EXPECT_EQ(again.damping, 0.2);
  EXPECT_EQ(errorOf([] { parseSolverOptions(R"({"method": "x"})"); }),
            "solver.method: unknown solver \"x\" (allowed: analytic2, transpose, pinv, pinv-svd, dls, sdls, lm, "
            "dogleg, ccd, fabrik)");
  EXPECT_EQ(
      errorOf([] { parseSolverOptions(R"({"speed": 1})"); }).rfind("solver.speed: unknown key (allowed: method, ", 0),
      0u);
  EXPECT_EQ(errorOf([] { parseSolverOptions(R"({"limits": "soft"})"); }),
            "solver.limits: unknown limits mode \"soft\" (allowed: off, clamp, nullspace)");
  EXPECT_EQ(errorOf([] { parseSolverOptions(R"({"maxIterations": 2.5})"); }),
            "solver.maxIterations: must be an integer, got 2.5");
  // Ranges are the parameter table's (its wording, up to how the bound is printed), checked where the section is
  // read; a seed may exceed a 32-bit integer.
  EXPECT_EQ(errorOf([] {
              parseSolverOptions(R"({"maxIterations": -5})");
            }).rfind("solver.maxIterations: must be a finite number >= 1 and <= ", 0),
            0u);
  EXPECT_EQ(errorOf([] {
              parseSolverOptions(R"({"damping": -0.1})", "scene.solver");
            }).rfind("scene.solver.damping: must be a finite number >= 0 and <= ", 0),
            0u);
  EXPECT_EQ(parseSolverOptions(R"({"seed": 3000000000})").seed, 3000000000u);
}

// The kind of each parameter is the type of its SolverOptions member, which interfaces choose their controls by.
TEST(SolverJson, TheMethodTableDescribesEachParameterByItsMembersKind) {
  const nlohmann::json methods = nlohmann::json::parse(solverMethodsJson());
  std::map<std::string, std::string> kinds;
  for (const auto& method : methods) {
    for (const auto& p : method["parameters"]) kinds[p["name"]] = p["kind"];
  }
  EXPECT_EQ(kinds["recordTrace"], "boolean");
  EXPECT_EQ(kinds["adaptiveDamping"], "boolean");
  EXPECT_EQ(kinds["limits"], "choice");
  EXPECT_EQ(kinds["nullspaceGains"], "numbers");
  EXPECT_EQ(kinds["restPose"], "numbers");
  EXPECT_EQ(kinds["damping"], "number");
  EXPECT_EQ(kinds["maxIterations"], "integer");
  EXPECT_EQ(kinds["seed"], "integer");
}

TEST(BenchmarkSet, RoundTripsAndScoresSolutionsByForwardKinematics) {
  const std::string text = R"({"scene": {"format": "ikplay-scene", "version": 1, "name": "arm",
      "links": [{"name": "a", "parent": null, "joint": {"type": "revolute", "axis": [0, 0, 1], "limits": [-3, 3]}},
                {"name": "b", "parent": "a", "origin": {"xyz": [1, 0, 0]}, "joint": {"type": "revolute", "axis": [0, 0, 1], "limits": [-3, 3]}}],
      "effectors": [{"name": "hand", "link": "b", "offset": [0.5, 0, 0]}]},
    "seed": [0.1, 0.1], "targets": [{"position": [1, 0.5, 0]}, {"effector": "hand", "position": [0.3, 1.2, 0]}],
    "positionOnly": true, "budgetMs": 5})";
  const BenchmarkSet set = parseBenchmarkSet(text);
  ASSERT_EQ(set.targets.size(), 2u);
  EXPECT_EQ(set.seed, (std::vector<double>{0.1, 0.1}));
  const BenchmarkSet again = parseBenchmarkSet(writeBenchmarkSet(set));
  EXPECT_EQ(*again.targets[1][0].position, *set.targets[1][0].position);
  SolverOptions options;
  options.method = "lm";
  const std::vector<BenchmarkSolution> solutions = runBenchmarkSet(set, options);
  ASSERT_EQ(solutions.size(), 2u);
  for (size_t i = 0; i < solutions.size(); ++i) {
    EXPECT_TRUE(solutions[i].success);
    EXPECT_TRUE(poseReachesGoals(set.model, solutions[i].pose, set.targets[i], 1e-5, 1e-5));
  }
  const BenchmarkSummary summary = summarizeBenchmark("lm", solutions);
  EXPECT_EQ(summary.n, 2);
  EXPECT_EQ(summary.success, 1.0);
  // Written as text (no document built): nlohmann reads it back to the very values, in the order it would write them.
  const nlohmann::ordered_json summaryRead = nlohmann::ordered_json::parse(benchmarkSummaryJson(summary));
  const nlohmann::ordered_json summaryBuilt = {{"solver", "lm"},
                                               {"n", 2},
                                               {"success", 1.0},
                                               {"median_us", summary.medianUs},
                                               {"mean_us", summary.meanUs},
                                               {"p95_us", summary.p95Us},
                                               {"median_iterations", summary.medianIterations}};
  ASSERT_EQ(summaryRead.size(), summaryBuilt.size());
  auto read = summaryRead.begin();
  for (auto built = summaryBuilt.begin(); built != summaryBuilt.end(); ++built, ++read) {
    EXPECT_EQ(read.key(), built.key());
    if (built->is_string()) {
      EXPECT_EQ(*read, *built);
    } else {
      EXPECT_EQ(read->get<double>(), built->get<double>()) << built.key();
    }
  }
  const nlohmann::ordered_json solutionsRead = nlohmann::ordered_json::parse(benchmarkSolutionsJson(solutions));
  ASSERT_EQ(solutionsRead.at("solutions").size(), 2u);
  for (size_t i = 0; i < solutions.size(); ++i) {
    const nlohmann::ordered_json& s = solutionsRead["solutions"][i];
    EXPECT_EQ(s.at("status"), "converged");
    EXPECT_EQ(s.at("pose").get<std::vector<double>>(), solutions[i].pose);  // exactly: 17 digits round-trip
    EXPECT_EQ(s.at("us").get<double>(), solutions[i].us);
  }
  EXPECT_EQ(nlohmann::ordered_json::parse(benchmarkSolutionsJson({})).dump(), R"({"solutions":[]})");
  EXPECT_EQ(errorOf([&] { parseBenchmarkSet(R"({"scene": {}, "seed": [], "targets": []})"); }).rfind("scene", 0), 0u);
}

TEST(BenchmarkSet, ErrorsNameTheFieldInTheSetIncludingTheScenesOwn) {
  const std::string scene = fixtures::kTwoLinkArm;
  const auto setWith = [&](const std::string& sceneText, const std::string& targets) {
    return R"({"scene": )" + sceneText + R"(, "seed": [0, 0], "targets": )" + targets + "}";
  };
  const std::string fine = R"({"position": [1, 0.5, 0]})";
  EXPECT_EQ(errorOf([&] {
              parseBenchmarkSet(setWith(scene, "[" + fine + ", " + fine + R"(, {"quaternion": [0, 0, 0, 0]}])"));
            }),
            "targets[2].quaternion: must have non-zero length");
  EXPECT_EQ(errorOf([&] {
              parseBenchmarkSet(
                  setWith(scene, "[" + fine + R"(, [)" + fine + R"(, {"weight": -1, "position": [0, 0, 0]}]])"));
            }),
            "targets[1][1].weight: must be a finite number >= 0");
  const std::string badParent =
      std::string(scene).replace(scene.find(R"("parent": "upper")"), 17, R"("parent": "nobody")");
  EXPECT_EQ(errorOf([&] { parseBenchmarkSet(setWith(badParent, "[]")); }),
            "scene.links[1].parent: unknown link \"nobody\"");
  const std::string dh =
      R"({"format": "ikplay-scene", "version": 1, "dh": {"convention": "modified", "joints": [{"a": 1, "alpha": 0, "limits": [1, -1]}]}})";
  EXPECT_EQ(errorOf([&] { parseBenchmarkSet(R"({"scene": )" + dh + R"(, "seed": [0], "targets": []})"); }),
            "scene.dh.joints[0].limits: min must not exceed max, got [1,-1]");
  EXPECT_EQ(errorOf([&] { parseBenchmarkSet(R"({"scene": )" + scene + R"(, "seed": [0, 1e999], "targets": []})"); }),
            "seed[1]: must be finite and at most 1e9 in magnitude");
  EXPECT_EQ(errorOf([&] { parseBenchmarkSet(R"({"seed": [0, 0], "targets": []})"); }),
            "scene: missing (must be a scene)");
}

}  // namespace
}  // namespace ikplay
