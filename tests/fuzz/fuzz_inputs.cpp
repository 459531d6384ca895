// libFuzzer target over every reader of outside input and over solving what they accept. The first byte picks the
// entry (its value modulo 5), the rest is the document:
//   0 a scene (parseScene, buildModel, forward kinematics at the default pose),
//   1 a targets section against a fixed arm, 2 a solver section,
//   3 solve: a scene with its targets and solver sections, solved a few iterations (every accepted input must run),
//   4 a benchmark set.
// Invalid input must end in InvalidInput; anything else (another exception, a crash, a sanitizer report, a
// non-finite result) is a finding. The seeds are in tests/fuzz/corpus (scripts/fuzz.sh runs it).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/scene.hpp"
#include "ikplay/solvers/ik_solver.hpp"

namespace {

using namespace ikplay;

const Model& fixedArm() {
  static const Model model = buildModel(parseScene(R"({"format":"ikplay-scene","version":1,"links":[
    {"name":"a","parent":null,"joint":{"type":"revolute","axis":[0,0,1],"limits":[-3,3]}},
    {"name":"b","parent":"a","origin":{"xyz":[1,0,0]},"joint":{"type":"prismatic","axis":[1,0,0],"limits":[0,1]}},
    {"name":"c","parent":"b","origin":{"xyz":[1,0,0]},"joint":{"type":"spherical"}}],
    "effectors":[{"name":"tip","link":"c","offset":[0.5,0,0]},{"name":"elbow","link":"a"}]})"));
  return model;
}

void require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

bool finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

void fuzzScene(const std::string& text) {
  const Scene scene = parseScene(text);
  const Model model = buildModel(scene);
  KinematicsData data;
  forwardKinematics(model, model.defaultPose(), data);
  for (const Transform& t : data.effectors) require(std::isfinite(t.translation.x), "non-finite FK");
  const Model again = buildModel(parseScene(writeScene(scene)));
  require(again.links.size() == model.links.size(), "a written scene reads back to another tree");
}

void fuzzSolve(const std::string& text) {
  const Scene scene = parseScene(text);
  const Model model = buildModel(scene);
  std::vector<Goal> goals = scene.targetsJson.empty() ? std::vector<Goal>{} : parseGoals(model, scene.targetsJson);
  SolverOptions options = parseSolverOptions(scene.solverJson.empty() ? "{}" : scene.solverJson);
  // Bounded work per input: a few iterations, no time budget to wait out, a short trace.
  options.maxIterations = std::min(options.maxIterations, 20);
  options.maxRestarts = std::min(options.maxRestarts, 2);
  options.timeBudgetMs = 0.0;
  IkSolver solver(model, goals, options, model.defaultPose());
  const SolveResult result = solver.solve();
  require(finite(result.pose) && finite(result.lastPose), "a solve returned a non-finite pose");
  require(std::isfinite(result.error), "a solve returned a non-finite error");
  require(!result.reason.empty(), "a solve stopped without a reason");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 5) {
      case 0:
        fuzzScene(text);
        break;
      case 1:
        parseGoals(fixedArm(), text);
        break;
      case 2:
        parseSolverOptions(text);
        break;
      case 3:
        fuzzSolve(text);
        break;
      default:
        parseBenchmarkSet(text);
        break;
    }
  } catch (const InvalidInput&) {
    // the answer to invalid input
  }
  return 0;
}
