// Robustness: mutated scenes and benchmark sets, and solver stress, must give finite results or a field-named error.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/scene.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

using Json = nlohmann::ordered_json;

// Keeps every solve short, so thousands of mutants fit the runtime budget.
constexpr int kMaxIterations = 50;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// ---------------------------------------------------------------------------------------------------------------
// Finiteness of everything a caller can read back.

class FiniteCheck {
 public:
  const std::string& problem() const { return problem_; }

  void number(double v, const std::string& what) {
    if (problem_.empty() && !std::isfinite(v)) problem_ = what + " = " + std::to_string(v);
  }
  void vec3(const glm::dvec3& v, const std::string& what) {
    for (int k = 0; k < 3; ++k) number(v[k], what + "[" + std::to_string(k) + "]");
  }
  void transform(const Transform& t, const std::string& what) {
    vec3(t.translation, what + ".translation");
    for (int c = 0; c < 3; ++c) vec3(t.rotation[c], what + ".rotation[" + std::to_string(c) + "]");
  }
  void numbers(const std::vector<double>& v, const std::string& what) {
    for (size_t i = 0; i < v.size(); ++i) number(v[i], what + "[" + std::to_string(i) + "]");
  }
  void errors(const std::vector<GoalError>& e, const std::string& what) {
    for (size_t i = 0; i < e.size(); ++i) {
      number(e[i].position, what + "[" + std::to_string(i) + "].position");
      number(e[i].orientation, what + "[" + std::to_string(i) + "].orientation");
    }
  }
  void kinematics(const KinematicsData& data) {
    for (size_t i = 0; i < data.links.size(); ++i) transform(data.links[i], "fk.links[" + std::to_string(i) + "]");
    for (size_t i = 0; i < data.effectors.size(); ++i) {
      transform(data.effectors[i], "fk.effectors[" + std::to_string(i) + "]");
    }
  }
  void report(const StepReport& r, const std::string& what) {
    errors(r.errors, what + ".errors");
    number(r.error, what + ".error");
    numbers(r.delta, what + ".delta");
    number(r.stepNorm, what + ".stepNorm");
    number(r.damping, what + ".damping");
    numbers(r.singularValues, what + ".singularValues");
  }
  void result(const SolveResult& r) {
    numbers(r.pose, "result.pose");
    errors(r.errors, "result.errors");
    number(r.error, "result.error");
    numbers(r.closestPose, "result.closestPose");
    number(r.closestError, "result.closestError");
    for (size_t i = 0; i < r.solutions.size(); ++i)
      numbers(r.solutions[i], "result.solutions[" + std::to_string(i) + "]");
    numbers(r.nearestReachable, "result.nearestReachable");
    for (size_t i = 0; i < r.trace.size(); ++i) {
      const std::string what = "result.trace[" + std::to_string(i) + "]";
      numbers(r.trace[i].pose, what + ".pose");
      numbers(r.trace[i].delta, what + ".delta");
      errors(r.trace[i].errors, what + ".errors");
      number(r.trace[i].error, what + ".error");
      number(r.trace[i].stepNorm, what + ".stepNorm");
    }
  }

 private:
  std::string problem_;
};

bool isStop(SolveStatus status) {
  switch (status) {
    case SolveStatus::Converged:
    case SolveStatus::Unreachable:
    case SolveStatus::Stalled:
    case SolveStatus::Diverged:
    case SolveStatus::MaxIterations:
    case SolveStatus::Singular:
    case SolveStatus::Timeout:
      return true;
    case SolveStatus::Running:
      break;
  }
  return false;
}

// A few steps, then solve: returns what went wrong (non-finite numbers, an undefined stop), empty when nothing did.
std::string exerciseSolver(IkSolver& solver) {
  FiniteCheck check;
  for (int k = 0; k < 3; ++k) {
    const StepReport report = solver.step();
    check.report(report, "step[" + std::to_string(k) + "]");
    if (report.iteration > kMaxIterations) return "step() ran past maxIterations";
  }
  check.numbers(solver.pose(), "pose after steps");
  const SolveResult result = solver.solve();
  check.result(result);
  if (!check.problem().empty()) return check.problem();
  if (!isStop(result.status)) return std::string("solve() ended with status ") + statusName(result.status);
  if (result.iterations > kMaxIterations) return "solve() ran " + std::to_string(result.iterations) + " iterations";
  return "";
}

// ---------------------------------------------------------------------------------------------------------------
// The pipelines a mutant runs through. Each returns "" on success or InvalidInput with a plausible field path, and
// a description of the failure otherwise.

const std::regex kSceneField(R"(^(scene|format|version|name|root|links|dh|effectors|targets|solver|pose)[\w\[\].]*: )");
const std::regex kSetField(R"(^(set|scene|seed|targets|positionOnly|tolerance|budgetMs)[\w\[\].]*: )");
// An unknown key is named as written, which after a byte insertion is any string.
const std::regex kUnknownKey(R"(^[\s\S]*: unknown key)");

std::string checkMessage(const std::string& message, const std::regex& field) {
  if (std::regex_search(message, field) || std::regex_search(message, kUnknownKey)) return "";
  return "InvalidInput without a plausible field path: " + message;
}

// What parseScene accepted, writeScene must write so that it reads back to the same tree.
std::string sceneRoundTrip(const Scene& scene, const Model& model, const KinematicsData& data) {
  try {
    const Model again = buildModel(parseScene(writeScene(scene)));
    if (again.links.size() != model.links.size() || again.dof() != model.dof() ||
        again.effectors.size() != model.effectors.size()) {
      return "writeScene read back to a different tree";
    }
    KinematicsData dataAgain;
    forwardKinematics(again, again.defaultPose(), dataAgain);
    for (size_t i = 0; i < data.effectors.size(); ++i) {
      if (!(glm::length(data.effectors[i].translation - dataAgain.effectors[i].translation) <= 1e-9)) {
        return "writeScene read back to a different effector position";
      }
    }
    return "";
  } catch (const std::exception& error) {
    return std::string("writeScene's output does not read back: ") + error.what();
  }
}

std::string runScene(const std::string& text) {
  try {
    const Scene scene = parseScene(text);
    const Model model = buildModel(scene);
    KinematicsData data;
    forwardKinematics(model, model.defaultPose(), data);
    FiniteCheck check;
    check.kinematics(data);
    if (!check.problem().empty()) return check.problem();
    if (const std::string problem = sceneRoundTrip(scene, model, data); !problem.empty()) return problem;
    if (scene.targetsJson.empty()) return "";
    const std::vector<Goal> goals = parseGoals(model, scene.targetsJson);
    SolverOptions options = scene.solverJson.empty() ? SolverOptions{} : parseSolverOptions(scene.solverJson);
    options.maxIterations = std::min(options.maxIterations, kMaxIterations);
    IkSolver solver(model, goals, options, model.defaultPose());
    return exerciseSolver(solver);
  } catch (const InvalidInput& error) {
    return checkMessage(error.what(), kSceneField);
  } catch (const std::exception& error) {
    return std::string("exception other than InvalidInput: ") + error.what();
  } catch (...) {
    return "non-std exception";
  }
}

std::string runSet(const std::string& text) {
  try {
    const BenchmarkSet set = parseBenchmarkSet(text);
    KinematicsData data;
    forwardKinematics(set.model, set.seed, data);
    FiniteCheck check;
    check.kinematics(data);
    return check.problem();
  } catch (const InvalidInput& error) {
    return checkMessage(error.what(), kSetField);
  } catch (const std::exception& error) {
    return std::string("exception other than InvalidInput: ") + error.what();
  } catch (...) {
    return "non-std exception";
  }
}

// Where a mutant's targets and solver sections parse, writeGoals and writeSolverOptions must write what parses back
// the same. Mutants refused earlier are not this check's concern ("").
std::string runSectionsRoundTrip(const std::string& text) {
  Model model;
  Scene scene;
  try {
    scene = parseScene(text);
    model = buildModel(scene);
  } catch (const std::exception&) {
    return "";
  }
  try {
    if (!scene.targetsJson.empty()) {
      std::vector<Goal> goals;
      try {
        goals = parseGoals(model, scene.targetsJson);
      } catch (const InvalidInput&) {
        return "";
      }
      const std::vector<Goal> again = parseGoals(model, writeGoals(model, goals));
      if (again.size() != goals.size()) return "writeGoals read back to a different number of goals";
      for (size_t i = 0; i < goals.size(); ++i) {
        if (again[i].effector != goals[i].effector || again[i].weight != goals[i].weight ||
            again[i].enabled != goals[i].enabled || again[i].position != goals[i].position) {
          return "writeGoals read back to a different goal " + std::to_string(i);
        }
      }
    }
    if (!scene.solverJson.empty()) {
      SolverOptions options;
      try {
        options = parseSolverOptions(scene.solverJson);
      } catch (const InvalidInput&) {
        return "";
      }
      const std::string written = writeSolverOptions(options);
      if (writeSolverOptions(parseSolverOptions(written)) != written) return "writeSolverOptions read back differently";
    }
    return "";
  } catch (const std::exception& error) {
    return std::string("a written section does not read back: ") + error.what();
  }
}

// A set that parses must run (the set's tolerances and budget go to the solver) and write what parses back.
std::string runSetSolve(const std::string& text) {
  BenchmarkSet set;
  try {
    set = parseBenchmarkSet(text);
  } catch (const InvalidInput&) {
    return "";
  } catch (const std::exception& error) {
    return std::string("exception other than InvalidInput: ") + error.what();
  }
  try {
    SolverOptions options;
    options.method = text.size() % 2 ? "dls" : "lm";
    options.maxIterations = 20;
    FiniteCheck check;
    for (const BenchmarkSolution& solution : runBenchmarkSet(set, options)) {
      check.numbers(solution.pose, "solution.pose");
      check.number(solution.us, "solution.us");
      if (!isStop(solution.status)) return std::string("solution status ") + statusName(solution.status);
    }
    if (!check.problem().empty()) return check.problem();
    const BenchmarkSet again = parseBenchmarkSet(writeBenchmarkSet(set));
    if (again.targets.size() != set.targets.size()) return "writeBenchmarkSet read back to different targets";
    return "";
  } catch (const std::exception& error) {
    return std::string("a parsed set fails later: ") + error.what();
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Mutations of a JSON tree and of its text.

class Mutator {
 public:
  explicit Mutator(std::uint32_t seed) : rng_(seed) {}

  // One to three structural mutations, then sometimes a text-level one.
  std::string mutate(Json document) {
    const int count = pick(3) + 1;
    for (int k = 0; k < count; ++k) mutateTree(document);
    std::string text = document.dump(pick(2) ? -1 : 1);
    switch (pick(8)) {
      case 0:
        text.resize(pick(static_cast<int>(text.size())));
        break;
      case 1:
        for (int k = pick(4) + 1; k > 0; --k)
          text.insert(text.begin() + pick(static_cast<int>(text.size()) + 1), randomByte());
        break;
      case 2:
        if (!text.empty()) text[pick(static_cast<int>(text.size()))] = randomByte();
        break;
      default:
        break;
    }
    return text;
  }

 private:
  int pick(int n) { return n <= 0 ? 0 : std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  char randomByte() {
    // Mostly JSON punctuation and digits, which survive the lexer long enough to reach deeper code.
    static const std::string kBytes = "{}[]\":,.-+eE0123456789 \n\\tnulfrsa\x01\x7f\xff\xc3";
    return pick(4) ? kBytes[pick(static_cast<int>(kBytes.size()))] : static_cast<char>(pick(256));
  }

  Json randomValue() {
    static const std::vector<Json> kValues = {"text",
                                              "",
                                              "revolute",
                                              "prismatic",
                                              "fixed",
                                              "standard",
                                              "modified",
                                              "upper",
                                              "tool",
                                              "hand",
                                              "dls",
                                              "lm",
                                              "analytic2",
                                              "fabrik",
                                              "ccd",
                                              "nullspace",
                                              "off",
                                              nullptr,
                                              true,
                                              false,
                                              Json::object(),
                                              Json::array(),
                                              Json{{"xyz", {0, 0, 0}}},
                                              Json::array({1, 2, 3}),
                                              Json::array({0, 0, 0}),
                                              Json::array({0, 0, 0, 0}),
                                              Json::array({1, -1}),
                                              Json::array({1e308, 0, 0}),
                                              0,
                                              -0.0,
                                              1,
                                              -1,
                                              0.5,
                                              3,
                                              1e9,
                                              -1e9,
                                              1e9 + 1,
                                              1e308,
                                              -1e308,
                                              1e-300,
                                              -1e-300,
                                              2147483648.0,
                                              -2147483649.0,
                                              1e20,
                                              std::numeric_limits<std::uint64_t>::max(),
                                              std::numeric_limits<std::int64_t>::min(),
                                              4.9e-324,
                                              1e5};
    return kValues[pick(static_cast<int>(kValues.size()))];
  }

  static void collect(Json& node, std::vector<Json*>& nodes) {
    nodes.push_back(&node);
    if (node.is_structured()) {
      for (auto& child : node) collect(child, nodes);
    }
  }

  void mutateTree(Json& document) {
    std::vector<Json*> nodes;
    // Often within one top-level section: otherwise the big link and DH tables take nearly every mutation and the
    // small targets and solver sections, which reach the solvers, are rarely touched.
    if (document.is_object() && !document.empty() && pick(2)) {
      auto section = document.begin();
      std::advance(section, pick(static_cast<int>(document.size())));
      collect(*section, nodes);
    } else {
      collect(document, nodes);
    }
    Json& node = *nodes[pick(static_cast<int>(nodes.size()))];
    switch (pick(9)) {
      case 0:
      case 1:
        node = randomValue();
        break;
      case 2:  // delete a key
        if (node.is_object() && !node.empty()) {
          auto it = node.begin();
          std::advance(it, pick(static_cast<int>(node.size())));
          node.erase(it);
        }
        break;
      case 3:  // add an unknown key
        if (node.is_object()) node["bogus" + std::to_string(pick(3))] = randomValue();
        break;
      case 4:  // duplicate an item
        if (node.is_array() && !node.empty()) node.push_back(node[pick(static_cast<int>(node.size()))]);
        break;
      case 5:  // empty an array or object
        if (node.is_structured()) node.clear();
        break;
      case 6:  // remove an item
        if (node.is_array() && !node.empty()) node.erase(pick(static_cast<int>(node.size())));
        break;
      case 7: {  // swap two strings (parent names, link names, enum values)
        std::vector<Json*> strings;
        for (Json* n : nodes) {
          if (n->is_string()) strings.push_back(n);
        }
        if (strings.size() >= 2)
          std::swap(*strings[pick(static_cast<int>(strings.size()))], *strings[pick(static_cast<int>(strings.size()))]);
        break;
      }
      default:  // a number pushed to an edge
        if (node.is_number()) {
          static const double kEdges[] = {0.0, -0.0, 1e-300, -1e-300, 1e9, -1e9, 1e308, 4.9e-324, 1e10};
          node = kEdges[pick(9)];
        } else {
          node = randomValue();
        }
        break;
    }
  }

  std::mt19937 rng_;
};

// ---------------------------------------------------------------------------------------------------------------
// The valid inputs that get mutated.

// The format's example scene with targets and solver sections.
Json twoLinkScene() {
  Json scene = Json::parse(fixtures::kTwoLinkArm);
  scene["targets"] =
      Json::parse(R"([ { "effector": "hand", "position": [1.2, 0.6, 0], "weight": 1, "enabled": true } ])");
  scene["solver"] = Json::parse(R"({ "method": "analytic2", "maxIterations": 20, "positionTolerance": 1e-6 })");
  return scene;
}

// Children listed before parents, prismatic and fixed joints, two effectors solved together.
Json treeScene() {
  return Json::parse(R"({
    "format": "ikplay-scene", "version": 1, "name": "tree",
    "root": { "position": [0, 0, 0.5], "quaternion": [0, 0, 0.3826834, 0.9238795] },
    "links": [
      { "name": "left", "parent": "spine", "origin": { "xyz": [0.2, 0, 0.3], "rpy": [0, 0.5, 0] },
        "joint": { "type": "revolute", "axis": [0, 1, 0], "limits": [-2, 2] } },
      { "name": "spine", "parent": null, "origin": { "xyz": [0, 0, 0] },
        "joint": { "type": "revolute", "axis": [0, 0, 1], "value": 0.1 } },
      { "name": "right", "parent": "spine", "origin": { "xyz": [-0.2, 0, 0.3] },
        "joint": { "type": "prismatic", "axis": [1, 1, 0], "limits": [-0.2, 0.4] } },
      { "name": "rightTip", "parent": "right", "origin": { "rpy": [0.1, 0.2, 0.3] },
        "joint": { "type": "revolute", "axis": [1, 0, 0] } },
      { "name": "cap", "parent": "spine", "origin": { "xyz": [0, 0, 0.6] }, "joint": { "type": "fixed" } }
    ],
    "effectors": [ { "name": "l", "link": "left", "offset": [0.3, 0, 0] },
                   { "name": "r", "link": "rightTip", "offset": [0, 0.3, 0] },
                   { "name": "c", "link": "cap" } ],
    "targets": [ { "effector": "l", "position": [0.3, 0.2, 1.0], "weight": 2 },
                 { "effector": "r", "position": [-0.3, 0.1, 0.9], "quaternion": [0, 0, 0, 1], "weight": 0.5 },
                 { "effector": "c", "position": [0, 0, 1.1], "enabled": false } ],
    "solver": { "method": "lm", "maxIterations": 40, "maxRestarts": 3, "seed": 7, "limits": "nullspace",
                "nullspaceGains": 0.1, "damping": 0.01 }
  })");
}

// A robot file of tests/data/robots (convention, joints, tool) as the `dh` section of a scene.
Json dhScene(const std::string& file, const Json& targets, const Json& solver) {
  const Json robot = Json::parse(readFile(std::string(IKPLAY_ROBOTS_DIR) + "/" + file));
  Json dh = {{"convention", robot["convention"]}, {"joints", robot["joints"]}};
  if (robot.contains("tool")) dh["tool"] = robot["tool"];
  Json scene = {{"format", "ikplay-scene"}, {"version", 1}, {"name", robot["name"]}, {"dh", dh}};
  scene["effectors"] = Json::array({{{"name", "flange"}, {"link", "link3"}, {"offset", {0.0, 0.1, 0.0}}}});
  scene["targets"] = targets;
  scene["solver"] = solver;
  return scene;
}

Json pumaScene() {
  return dhScene("puma560.json",
                 Json::parse(R"([ { "effector": "tool", "position": [0.4, -0.1, 0.5], "quaternion": [0, 0, 0, 1] } ])"),
                 Json::parse(R"({ "method": "pinv-svd", "svdCutoff": 1e-6, "maxJointStep": 0.2, "stepSize": 1,
                                   "maxIterations": 50 })"));
}

Json pandaScene() {
  return dhScene("panda.json",
                 Json::parse(R"([ { "effector": "tool", "position": [0.5, 0.1, 0.4], "quaternion": [1, 0, 0, 0] },
                                  { "effector": "flange", "position": [0.1, 0, 0.6], "weight": 0.1 } ])"),
                 Json::parse(R"({ "method": "dls", "adaptiveDamping": true, "adaptiveThreshold": 0.05,
                                  "maxTargetDistance": 0.3, "maxIterations": 50, "restPose": [0, 0, 0, -1.5, 0, 1.8, 0] })"));
}

// A scene without targets, so mutants stop after forward kinematics (the path the viewer takes).
Json bareScene() {
  Json scene = pandaScene();
  scene.erase("targets");
  scene.erase("solver");
  return scene;
}

Json benchSet(const std::string& robot, const Json& seed, const Json& targets, bool positionOnly) {
  return {{"scene", Json::parse(readFile(std::string(IKPLAY_BENCH_ROBOTS_DIR) + "/" + robot))},
          {"seed", seed},
          {"targets", targets},
          {"positionOnly", positionOnly},
          {"tolerance", {{"position", 1e-5}, {"orientation", 1e-4}}},
          {"budgetMs", 5}};
}

std::vector<Json> benchSets() {
  return {benchSet("puma560.json", Json::array({0, 0.5, -0.5, 0, 0.2, 0}),
                   Json::parse(R"([ { "effector": "tool", "position": [0.4, -0.1, 0.5], "quaternion": [0, 0, 0, 1] },
                                    { "position": [0.3, 0.2, 0.2] } ])"),
                   false),
          benchSet("tree4.json", Json(std::vector<double>(19, 0.1)),
                   Json::parse(R"([ [ { "effector": "e0", "position": [0.3, 0, 0.9] },
                                      { "effector": "e1", "position": [-0.3, 0, 0.9] } ],
                                    { "effector": "e2", "position": [0, 0.3, 0.9], "quaternion": [0, 0, 0, 1] } ])"),
                   true)};
}

// Runs `count` mutants of each base through `run`, failing (with the mutant) on any that is neither a success nor
// a clean InvalidInput. Stops listing after a few, so one bug does not flood the log.
void fuzz(const std::vector<Json>& bases, int count, std::uint32_t seed,
          const std::function<std::string(const std::string&)>& run) {
  int failures = 0;
  for (size_t b = 0; b < bases.size(); ++b) {
    // The unmutated base must pass, or the mutants test nothing.
    ASSERT_EQ(run(bases[b].dump()), "") << "base " << b << " fails: " << bases[b].dump();
    Mutator mutator(seed + static_cast<std::uint32_t>(b));
    for (int i = 0; i < count; ++i) {
      const std::string text = mutator.mutate(bases[b]);
      const std::string problem = run(text);
      if (problem.empty()) continue;
      if (++failures <= 5) ADD_FAILURE() << "base " << b << " mutant " << i << ": " << problem << "\n" << text;
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

TEST(Robustness, BaseScenesExerciseTheWholePipeline) {
  // The bases must get through to the solver, or the mutants would only test the parser.
  for (const Json& base : {twoLinkScene(), treeScene(), pumaScene(), pandaScene()}) {
    const Scene scene = parseScene(base.dump());
    const Model model = buildModel(scene);
    EXPECT_FALSE(scene.targetsJson.empty());
    IkSolver solver(model, parseGoals(model, scene.targetsJson), parseSolverOptions(scene.solverJson),
                    model.defaultPose());
    EXPECT_EQ(exerciseSolver(solver), "") << scene.solverJson;
  }
}

TEST(Robustness, MutatedScenesSucceedOrNameTheirField) {
  fuzz({twoLinkScene(), treeScene(), pumaScene(), pandaScene(), bareScene()}, 2500, 20240601, runScene);
}

TEST(Robustness, MutatedBenchmarkSetsSucceedOrNameTheirField) { fuzz(benchSets(), 2500, 777, runSet); }

// SOLVER SIDE (goals_json.cpp): the same mutants as above, for the sections' writers.
TEST(RobustnessSolverSide, MutatedTargetsAndSolverSectionsRoundTrip) {
  fuzz({twoLinkScene(), treeScene(), pumaScene(), pandaScene()}, 1500, 20240601, runSectionsRoundTrip);
}

// SOLVER SIDE (goals_json.cpp), the minimal case of the above: a negative seed is read as an int and cast to the
// unsigned seed (-1 becomes 2^64 - 1), which writeSolverOptions then writes as a number parseSolverOptions refuses.
TEST(RobustnessSolverSide, NegativeSolverSeedIsRefusedOrRoundTrips) {
  SolverOptions options;
  try {
    options = parseSolverOptions(R"({"seed": -1})");
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()).rfind("solver.seed: ", 0), 0u) << error.what();
    return;
  }
  EXPECT_NO_THROW(parseSolverOptions(writeSolverOptions(options))) << "seed read as " << options.seed;
}

// SOLVER SIDE (benchmark_set.cpp): what parseBenchmarkSet accepts, runBenchmarkSet must run.
TEST(RobustnessSolverSide, MutatedBenchmarkSetsThatParseAlsoRun) { fuzz(benchSets(), 1000, 777, runSetSolve); }

// SOLVER SIDE (benchmark_set.cpp), the minimal case of the above: parseBenchmarkSet takes any number for the
// tolerances and the budget; runBenchmarkSet then refuses them naming solver.* fields the set does not have.
TEST(RobustnessSolverSide, BenchmarkSetRefusesToleranceAndBudgetTheSolverRefuses) {
  const struct {
    const char* member;
    const char* field;
  } cases[] = {{R"("tolerance": {"position": 0})", "tolerance.position: "},
               {R"("tolerance": {"orientation": -1})", "tolerance.orientation: "},
               {R"("budgetMs": -1)", "budgetMs: "}};
  for (const auto& c : cases) {
    Json set = benchSets()[0];
    const Json member = Json::parse("{" + std::string(c.member) + "}");
    set.update(member);
    try {
      parseBenchmarkSet(set.dump());
      ADD_FAILURE() << "accepted " << c.member;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(std::string(error.what()).rfind(c.field, 0), 0u) << error.what();
    }
  }
}

// Death tests, so that a stack overflow fails one test instead of ending the run.
std::string deeplyNested() { return std::string(100000, '[') + std::string(100000, ']'); }

TEST(RobustnessDeathTest, DeeplyNestedSceneIsAnErrorNotAStackOverflow) {
  // nlohmann's dump and copy recurse once per level; the scene's sections are dumped to text while parsing.
  for (const char* section : {"targets", "solver", "links", "name"}) {
    const std::string text = R"({"format": "ikplay-scene", "version": 1, "links": [], ")" + std::string(section) +
                             "\": " + deeplyNested() + "}";
    EXPECT_EXIT(std::exit(runScene(text).empty() ? 0 : 1), ::testing::ExitedWithCode(0), "") << section;
  }
}

// SOLVER SIDE (benchmark_set.cpp, json_reader.cpp): a set holds a whole scene one level down; the reader's nesting cap
// counts over the set's text before anything is built, copied or dumped (each of which recurses once per level).
TEST(RobustnessSolverSideDeathTest, DeeplyNestedBenchmarkSetIsAnErrorNotAStackOverflow) {
  EXPECT_EXIT(std::exit(runSet(R"({"scene": )" + deeplyNested() + "}").empty() ? 0 : 1), ::testing::ExitedWithCode(0),
              "");
}

// ---------------------------------------------------------------------------------------------------------------
// Numeric stress: hostile goals, starts and options for every method. A solver may refuse a combination with
// InvalidInput (analytic2 on a six-axis arm, fabrik with an orientation goal), but whatever it accepts must end in a
// defined stop with finite numbers.

struct StressModel {
  std::string name;
  Model model;
};

std::vector<StressModel> stressModels() {
  std::vector<StressModel> models;
  for (const auto& [name, base] : {std::pair{"two-link", twoLinkScene()}, std::pair{"tree", treeScene()},
                                   std::pair{"puma560", pumaScene()}, std::pair{"panda", pandaScene()}}) {
    models.push_back({name, buildModel(parseScene(base.dump()))});
  }
  // Nothing moves: every Jacobian has no columns.
  Json rigid = twoLinkScene();
  for (Json& link : rigid["links"]) link["joint"] = {{"type", "fixed"}};
  models.push_back({"rigid", buildModel(parseScene(rigid.dump()))});
  return models;
}

struct StressGoals {
  std::string name;
  std::vector<Goal> goals;
};

Goal positionGoal(int effector, const glm::dvec3& position, double weight = 1.0) {
  Goal goal;
  goal.effector = effector;
  goal.position = position;
  goal.weight = weight;
  return goal;
}

std::vector<StressGoals> stressGoals(const Model& model) {
  KinematicsData data;
  forwardKinematics(model, model.defaultPose(), data);
  const glm::dvec3 here = data.effectors[0].translation;
  const glm::dvec3 base = model.root.translation;
  const glm::dvec3 joint = data.links[model.links.size() / 2].translation;
  const glm::dvec3 firstJoint = data.links[0].translation;
  std::vector<StressGoals> cases = {
      {"far", {positionGoal(0, {1e6, -1e6, 1e6})}},
      {"largest accepted", {positionGoal(0, {1e9, 1e9, -1e9})}},
      {"at the base", {positionGoal(0, base)}},
      {"at a middle joint", {positionGoal(0, joint)}},
      {"at the first joint", {positionGoal(0, firstJoint)}},
      {"tiny coordinates", {positionGoal(0, {1e-300, -1e-300, 4.9e-324})}},
      {"far along x (the stretched arm's axis)", {positionGoal(0, {5.0, 0.0, 0.0})}},
      {"at full stretch", {positionGoal(0, {1.7, 0.0, 0.0})}},
      {"already there", {positionGoal(0, here)}},
      {"zero weight", {positionGoal(0, here + glm::dvec3(0.1, 0.1, 0.0), 0.0)}},
      {"largest weight", {positionGoal(0, {1e6, 0.0, 0.0}, 1e9)}},
      {"tiny weight", {positionGoal(0, here + glm::dvec3(0.1, 0.1, 0.0), 1e-300)}},
  };
  Goal disabled = positionGoal(0, {1.0, 1.0, 0.0});
  disabled.enabled = false;
  cases.push_back({"all disabled", {disabled}});
  // Orientation goals, which fabrik and analytic2 refuse.
  const glm::dquat current = quaternionFromRotation(data.effectors[0].rotation);
  Goal turned = positionGoal(0, here);
  turned.orientation = current * glm::dquat(0.0, 1.0, 0.0, 0.0);  // half a turn: the error's direction is ambiguous
  cases.push_back({"half a turn away", {turned}});
  Goal orientationOnly;
  orientationOnly.orientation = glm::dquat(0.0, 0.0, 0.0, 1.0);
  cases.push_back({"orientation only", {orientationOnly}});
  Goal farAndTurned = positionGoal(0, {1e9, 0.0, 0.0});
  farAndTurned.orientation = glm::dquat(1e-300, 1.0, 1e-300, 0.0);
  cases.push_back({"far and turned", {farAndTurned}});
  // Every effector at one far point, and the same goal twice.
  StressGoals all{"every effector at one far point", {}};
  for (size_t e = 0; e < model.effectors.size(); ++e)
    all.goals.push_back(positionGoal(static_cast<int>(e), {0, 0, 1e7}));
  cases.push_back(all);
  cases.push_back({"the same goal twice", {positionGoal(0, {0.3, 0.3, 0.3}), positionGoal(0, {0.3, 0.3, 0.3})}});
  cases.push_back({"contradicting goals", {positionGoal(0, {1.0, 0.0, 0.0}), positionGoal(0, {-1.0, 0.0, 0.0})}});
  return cases;
}

struct StressOptions {
  std::string name;
  std::function<void(SolverOptions&)> apply;
};

const std::vector<StressOptions>& stressOptions() {
  static const std::vector<StressOptions> options = {
      {"defaults", [](SolverOptions&) {}},
      {"no damping, no cutoff",
       [](SolverOptions& o) {
         o.damping = 0.0;
         o.svdCutoff = 0.0;
       }},
      {"null-space limits and rest bias",
       [](SolverOptions& o) {
         o.limits = LimitsMode::Nullspace;
         o.nullspaceGains = {1.0};
       }},
      {"limits off, largest step size",
       [](SolverOptions& o) {
         o.limits = LimitsMode::Off;
         o.stepSize = 1e9;
       }},
      {"tiniest clamps",
       [](SolverOptions& o) {
         o.maxJointStep = 1e-300;
         o.maxTargetDistance = 1e-300;
       }},
      {"no stall window",
       [](SolverOptions& o) {
         o.stallIterations = 1;
         o.stallTolerance = 0.0;
       }},
      {"huge adaptive damping",
       [](SolverOptions& o) {
         o.adaptiveDamping = true;
         o.adaptiveThreshold = 1e9;
         o.damping = 1e9;
       }},
      {"cutoff drops everything", [](SolverOptions& o) { o.svdCutoff = 1e9; }},
      {"tiniest tolerances and budget",
       [](SolverOptions& o) {
         o.positionTolerance = 4.9e-324;
         o.orientationTolerance = 4.9e-324;
         o.timeBudgetMs = 1e-300;
       }},
  };
  return options;
}

const char* kMethods[] = {"analytic2", "transpose", "pinv", "pinv-svd", "dls", "sdls", "lm", "ccd", "fabrik"};

const std::regex kSolverField(R"(^(targets|solver|pose)[\w\[\].]*: )");

// Runs one combination; "" when it stops cleanly (or is refused with a field path).
std::string stress(const Model& model, const std::vector<Goal>& goals, SolverOptions options,
                   const std::vector<double>& start) {
  options.maxIterations = kMaxIterations;
  options.recordTrace = true;
  try {
    IkSolver solver(model, goals, options, start);
    return exerciseSolver(solver);
  } catch (const InvalidInput& error) {
    return std::regex_search(error.what(), kSolverField) ? "" : std::string("refused without a field: ") + error.what();
  } catch (const std::exception& error) {
    return std::string("exception other than InvalidInput: ") + error.what();
  }
}

// No rows (every goal disabled) or no columns (no moving joint): Eigen's JacobiSVD crashes on such a matrix, so
// these run in the death test below, one child process per combination.
bool emptyJacobian(const Model& model, const std::vector<Goal>& goals, std::string method) {
  const bool jacobianMethod = method != "analytic2" && method != "ccd" && method != "fabrik";
  return jacobianMethod && (stackedRows(goals) == 0 || model.dof() == 0);
}

TEST(Robustness, SolverStressEndsInADefinedStopWithFiniteNumbers) {
  std::vector<std::string> failures;
  int solved = 0;
  for (const StressModel& m : stressModels()) {
    const std::vector<std::vector<double>> starts = {m.model.defaultPose(),
                                                     std::vector<double>(m.model.dof(), 0.0)};  // stretched, singular
    for (const StressGoals& g : stressGoals(m.model)) {
      for (const char* method : kMethods) {
        for (const StressOptions& o : stressOptions()) {
          for (size_t s = 0; s < starts.size(); ++s) {
            SolverOptions options;
            options.method = method;
            o.apply(options);
            if (emptyJacobian(m.model, g.goals, method)) continue;
            const std::string problem = stress(m.model, g.goals, options, starts[s]);
            ++solved;
            if (!problem.empty()) {
              failures.push_back(m.name + " / " + method + " / " + g.name + " / " + o.name +
                                 (s ? " / zero start" : " / default start") + ": " + problem);
            }
          }
        }
      }
    }
  }
  std::string list;
  for (size_t i = 0; i < failures.size() && i < 40; ++i) list += failures[i] + "\n";
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << solved << " combinations failed:\n" << list;
}

struct NamedCase {
  std::string name;
  std::function<std::string()> run;  // "" when fine, else the problem
};

// Runs the cases in a child process, so that a crash fails only the case it happened in: the child announces each
// case before running it, and after a crash a new child resumes with the next one. Returns "name: problem" lines.
std::vector<std::string> runIsolated(const std::vector<NamedCase>& cases) {
  std::vector<std::string> failures;
  size_t next = 0;
  while (next < cases.size()) {
    int channel[2];
    if (pipe(channel) != 0) return {"pipe failed"};
    const pid_t child = fork();
    if (child == 0) {
      close(channel[0]);
      for (size_t i = next; i < cases.size(); ++i) {
        const std::string announce = "S" + std::to_string(i) + "\n";
        if (write(channel[1], announce.data(), announce.size()) != static_cast<ssize_t>(announce.size())) _exit(2);
        std::string problem = cases[i].run();
        if (problem.empty()) continue;
        std::replace(problem.begin(), problem.end(), '\n', ' ');
        const std::string line = "F" + problem + "\n";
        if (write(channel[1], line.data(), line.size()) != static_cast<ssize_t>(line.size())) _exit(2);
      }
      _exit(0);
    }
    close(channel[1]);
    std::string output;
    char buffer[4096];
    for (ssize_t n; (n = read(channel[0], buffer, sizeof buffer)) > 0;) output.append(buffer, n);
    close(channel[0]);
    int status = 0;
    waitpid(child, &status, 0);
    std::istringstream lines(output);
    size_t current = next;
    bool started = false;
    for (std::string line; std::getline(lines, line);) {
      if (line[0] == 'S') {
        current = std::stoul(line.substr(1));
        started = true;
      } else {
        failures.push_back(cases[current].name + ": " + line.substr(1));
      }
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;
    // A case that was announced ended the child: the one running when it crashed (or the first, if none began).
    const size_t crashed = started ? current : next;
    failures.push_back(
        cases[crashed].name + ": " +
        (WIFSIGNALED(status) ? "crashed with signal " + std::to_string(WTERMSIG(status)) : "child failed"));
    next = crashed + 1;
  }
  return failures;
}

// SOLVER SIDE (pseudoinverse.cpp, ik_solver.cpp): the Jacobian methods on an empty Jacobian, i.e. every goal
// disabled or no moving joint. Eigen 3.4's JacobiSVD segfaults on a matrix with no rows or no columns, which
// pinv-svd's step and the null-space projection (rest bias, nullspace limits) decompose.
TEST(RobustnessSolverSide, EmptyJacobianEndsInADefinedStop) {
  const std::vector<StressModel> models = stressModels();  // the cases refer to them
  std::vector<NamedCase> cases;
  for (const StressModel& m : models) {
    for (const StressGoals& g : stressGoals(m.model)) {
      for (const char* method : kMethods) {
        if (!emptyJacobian(m.model, g.goals, method)) continue;
        for (const StressOptions& o : stressOptions()) {
          for (const std::vector<double>& start : {m.model.defaultPose(), std::vector<double>(m.model.dof(), 0.0)}) {
            SolverOptions options;
            options.method = method;
            o.apply(options);
            cases.push_back({m.name + " / " + method + " / " + g.name + " / " + o.name,
                             [&m, goals = g.goals, options, start] { return stress(m.model, goals, options, start); }});
          }
        }
      }
    }
  }
  const std::vector<std::string> failures = runIsolated(cases);
  std::string list;
  for (size_t i = 0; i < failures.size() && i < 40; ++i) list += failures[i] + "\n";
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << cases.size() << " combinations failed:\n" << list;
}

}  // namespace ikplay
