// Benchmark sets: reading and writing the SET format, solving every target from the seed, and the summary.
#include "ikplay/benchmark_set.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/json_reader.hpp"
#include "ikplay/number_text.hpp"

namespace ikplay {

using namespace json;

namespace {

// Tolerances and the budget must be usable by the solver, which refuses zero and negative ones.
double readPositive(const Json& value, const std::string& path) {
  const double number = readNumber(value, path);
  if (!(number > 0.0)) fail(path, "must be a number > 0, got " + describe(value));
  return number;
}

// A set's target is a scene target; a position-only set ignores its quaternion.
Goal readTarget(const Model& model, const Json& value, const std::string& path, bool positionOnly) {
  Goal goal = readGoal(model, value, path);
  if (positionOnly && goal.position) goal.orientation.reset();
  return goal;
}

Json targetJson(const Model& model, const Goal& goal) {
  Json entry = {{"effector", model.effectors[goal.effector].name}};
  if (goal.position) entry["position"] = Json::array({goal.position->x, goal.position->y, goal.position->z});
  if (goal.orientation) {
    const glm::dquat& q = *goal.orientation;
    entry["quaternion"] = Json::array({q.x, q.y, q.z, q.w});
  }
  return entry;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t index = static_cast<size_t>(std::ceil(fraction * values.size())) - (fraction > 0.0 ? 1 : 0);
  return values[std::min(index, values.size() - 1)];
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

}  // namespace

BenchmarkSet parseBenchmarkSet(const std::string& json) {
  const Document parsed(parseJson(json, "set"));
  const Json& document = *parsed;
  const JsonObject top(document, "", {"scene", "seed", "targets", "positionOnly", "tolerance", "budgetMs"}, "set");
  BenchmarkSet set;
  set.scene = readScene(top.require("scene", "a scene"), "scene");
  set.model = buildModel(set.scene, "scene");
  set.seed = readNumbers(top.require("seed", "a pose"), "seed");
  set.model.checkPose(set.seed, "seed");
  if (const Json* positionOnly = top.find("positionOnly")) set.positionOnly = readBool(*positionOnly, "positionOnly");
  if (const Json* toleranceValue = top.find("tolerance")) {
    const JsonObject tolerance(*toleranceValue, "tolerance", {"position", "orientation"});
    if (const Json* position = tolerance.find("position")) {
      set.positionTolerance = readPositive(*position, tolerance.path("position"));
    }
    if (const Json* orientation = tolerance.find("orientation")) {
      set.orientationTolerance = readPositive(*orientation, tolerance.path("orientation"));
    }
  }
  if (const Json* budget = top.find("budgetMs")) set.budgetMs = readPositive(*budget, "budgetMs");
  const Json& targets = readArray(top.require("targets", "an array of targets"), "targets");
  for (size_t i = 0; i < targets.size(); ++i) {
    const std::string path = element("targets", i);
    std::vector<Goal> goals;
    if (targets[i].is_array()) {
      for (size_t k = 0; k < targets[i].size(); ++k) {
        goals.push_back(readTarget(set.model, targets[i][k], element(path, k), set.positionOnly));
      }
    } else {
      goals.push_back(readTarget(set.model, targets[i], path, set.positionOnly));
    }
    set.targets.push_back(std::move(goals));
  }
  return set;
}

std::string writeBenchmarkSet(const BenchmarkSet& set) {
  Json document = {{"scene", Json::parse(writeScene(set.scene))}, {"seed", set.seed}};
  Json targets = Json::array();
  for (const std::vector<Goal>& goals : set.targets) {
    if (goals.size() == 1) {
      targets.push_back(targetJson(set.model, goals[0]));
      continue;
    }
    Json group = Json::array();
    for (const Goal& goal : goals) group.push_back(targetJson(set.model, goal));
    targets.push_back(group);
  }
  document["targets"] = targets;
  document["positionOnly"] = set.positionOnly;
  document["tolerance"] = {{"position", set.positionTolerance}, {"orientation", set.orientationTolerance}};
  document["budgetMs"] = set.budgetMs;
  return document.dump();
}

bool poseReachesGoals(const Model& model, const std::vector<double>& pose, const std::vector<Goal>& goals,
                      double positionTolerance, double orientationTolerance) {
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.links[model.poseLinks()[i]].joint.limits;
    if (limits && (pose[i] < limits->min || pose[i] > limits->max)) return false;
  }
  KinematicsData data;
  forwardKinematics(model, pose, data);
  return goalsReached(goalErrors(data, goals), goals, positionTolerance, orientationTolerance);
}

std::vector<BenchmarkSolution> runBenchmarkSet(const BenchmarkSet& set, SolverOptions options) {
  options.positionTolerance = set.positionTolerance;
  options.orientationTolerance = set.orientationTolerance;
  options.timeBudgetMs = set.budgetMs;
  options.recordTrace = false;
  std::vector<BenchmarkSolution> solutions;
  if (set.targets.empty()) return solutions;
  IkSolver solver(set.model, set.targets[0], options, set.seed);
  // Untimed warm-up on the first targets, so the times measure the solver rather than a WebAssembly engine still
  // compiling its optimised code (V8 starts on a baseline compiler) or cold caches.
  for (size_t i = 0; i < std::min<size_t>(set.targets.size(), 200); ++i) {
    solver.setGoals(set.targets[i]);
    solver.solve();
  }
  using Clock = std::chrono::steady_clock;
  for (const std::vector<Goal>& goals : set.targets) {
    solver.setGoals(goals);  // validates and resets: outside the timed region
    const auto started = Clock::now();
    solver.reset();
    const SolveResult result = solver.solve();
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - started).count();
    BenchmarkSolution solution{result.status, result.closestPose, us, result.iterations, false};
    solution.success =
        poseReachesGoals(set.model, solution.pose, goals, set.positionTolerance, set.orientationTolerance);
    solutions.push_back(std::move(solution));
  }
  return solutions;
}

BenchmarkSummary summarizeBenchmark(const std::string& solver, const std::vector<BenchmarkSolution>& solutions) {
  BenchmarkSummary summary;
  summary.solver = solver;
  summary.n = static_cast<int>(solutions.size());
  if (solutions.empty()) return summary;
  std::vector<double> times;
  std::vector<double> iterations;
  int successes = 0;
  for (const BenchmarkSolution& solution : solutions) {
    times.push_back(solution.us);
    iterations.push_back(solution.iterations);
    successes += solution.success ? 1 : 0;
  }
  summary.success = static_cast<double>(successes) / summary.n;
  summary.medianUs = median(times);
  double total = 0.0;
  for (double t : times) total += t;
  summary.meanUs = total / summary.n;
  summary.p95Us = percentile(times, 0.95);
  summary.medianIterations = median(iterations);
  return summary;
}

namespace {

// The results are written as text, not built as a JSON document: runBenchmark may run on a nearly full heap, and
// nlohmann's destructor of a non-empty array or object allocates and is noexcept (scene.cpp's SceneWriter says more),
// so a document cut short there was std::terminate. Here a failure is the text's growth throwing bad_alloc. Numbers
// with 17 significant digits read back as the same double; the only strings are status and method names (plain
// ASCII identifiers from the core's tables, nothing to escape).
void appendNumber(std::string& out, double value) { out += numberText(value, 17); }

// `"key":value`.
void appendMember(std::string& out, const char* key, double value) {
  out += '"';
  out += key;
  out += "\":";
  appendNumber(out, value);
}

}  // namespace

std::string benchmarkSummaryJson(const BenchmarkSummary& summary) {
  std::string out = "{\"solver\":\"" + summary.solver + '"';
  for (const auto& [key, value] : {std::pair{"n", static_cast<double>(summary.n)},
                                   {"success", summary.success},
                                   {"median_us", summary.medianUs},
                                   {"mean_us", summary.meanUs},
                                   {"p95_us", summary.p95Us},
                                   {"median_iterations", summary.medianIterations}}) {
    out += ',';
    appendMember(out, key, value);
  }
  out += '}';
  return out;
}

std::string benchmarkSolutionsJson(const std::vector<BenchmarkSolution>& solutions) {
  std::string out = "{\"solutions\":[";
  for (size_t i = 0; i < solutions.size(); ++i) {
    const BenchmarkSolution& solution = solutions[i];
    out += i ? ",{\"status\":\"" : "{\"status\":\"";
    out += statusName(solution.status);
    out += "\",\"pose\":[";
    for (size_t j = 0; j < solution.pose.size(); ++j) {
      if (j) out += ',';
      appendNumber(out, solution.pose[j]);
    }
    out += "],";
    appendMember(out, "us", solution.us);
    out += '}';
  }
  out += "]}";
  return out;
}

}  // namespace ikplay
