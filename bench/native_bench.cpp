// Native benchmark: every ikplay solver and Orocos KDL's LMA and NR_JL solvers on the reference target sets
// (UR5, PUMA 560, iiwa 14 full pose; a 40-joint chain and a 4-effector tree position-only), and the writer of those
// sets in the `ikplay bench` format.
//   ikplay_bench [--n N] [--sets ur5,puma560,...] [--solvers lm,dls,...] [--write-sets DIR] [--out FILE.md]
//                [--json FILE.json]  (every row as {set, solver, n, success, median_us, ...}, for bench/run.mjs)
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/solvers/joint_bounds.hpp"

namespace {

using namespace ikplay;

struct SetSpec {
  std::string name;
  std::string file;
  bool positionOnly;
};

const std::vector<SetSpec> kSets = {{"ur5", "ur5.json", false},
                                    {"puma560", "puma560.json", false},
                                    {"iiwa14", "iiwa14.json", false},
                                    {"chain40", "chain40.json", true},
                                    {"tree4", "tree4.json", true}};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The options each method runs with, from bench/solver_options.json (the WebAssembly runner reads the same file):
// the 5 ms budget, not the iteration count, is the limit, and the non-lm methods clamp their joint steps.
SolverOptions benchOptions(const std::string& method) {
  const nlohmann::json all = nlohmann::json::parse(readFile(std::string(IKPLAY_BENCH_DIR) + "/solver_options.json"));
  nlohmann::json options = all.contains(method) ? all[method] : all["default"];
  options["method"] = method;
  return parseSolverOptions(options.dump());
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) items.push_back(item);
  return items;
}

// Targets from forward kinematics of poses uniform within the limits (fixed seed), solved from the mid-limit pose.
BenchmarkSet makeSet(const SetSpec& spec, int n) {
  BenchmarkSet set;
  set.scene = parseScene(readFile(std::string(IKPLAY_BENCH_DIR) + "/robots/" + spec.file));
  set.model = buildModel(set.scene);
  set.seed = midLimitPose(set.model);
  set.positionOnly = spec.positionOnly;
  std::mt19937_64 rng(20240601);
  const JointBounds bounds = jointBounds(set.model, true);
  KinematicsData data;
  std::vector<double> pose(set.model.dof());
  for (int t = 0; t < n; ++t) {
    for (int i = 0; i < set.model.dof(); ++i) {
      pose[i] = std::uniform_real_distribution<double>(bounds.lower[i], bounds.upper[i])(rng);
    }
    forwardKinematics(set.model, pose, data);
    std::vector<Goal> goals;
    for (int e = 0; e < static_cast<int>(set.model.effectors.size()); ++e) {
      Goal goal;
      goal.effector = e;
      goal.position = data.effectors[e].translation;
      if (!spec.positionOnly) goal.orientation = quaternionFromRotation(data.effectors[e].rotation);
      goals.push_back(goal);
    }
    set.targets.push_back(goals);
  }
  return set;
}

KDL::Chain kdlChain(const DhChain& dh) {
  KDL::Chain chain;
  for (const DhJoint& joint : dh.joints) {
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(joint.a, joint.alpha, joint.d, joint.theta)));
  }
  return chain;
}

KDL::Frame kdlFrame(const Goal& goal) {
  const glm::dquat& q = *goal.orientation;
  return KDL::Frame(KDL::Rotation::Quaternion(q.x, q.y, q.z, q.w),
                    KDL::Vector(goal.position->x, goal.position->y, goal.position->z));
}

// Runs a KDL position IK solver on every target and scores it with the same FK check as ours.
template <typename Solve>
BenchmarkSummary runKdl(const std::string& name, const BenchmarkSet& set, Solve solve) {
  const int dof = set.model.dof();
  KDL::JntArray seed(dof);
  KDL::JntArray out(dof);
  for (int i = 0; i < dof; ++i) seed(i) = set.seed[i];
  std::vector<BenchmarkSolution> solutions;
  for (const std::vector<Goal>& goals : set.targets) {
    const KDL::Frame frame = kdlFrame(goals[0]);
    const auto started = std::chrono::steady_clock::now();
    const int code = solve(seed, frame, out);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - started).count();
    BenchmarkSolution solution;
    solution.status = code >= 0 ? SolveStatus::Converged : SolveStatus::Unreachable;
    solution.pose.assign(out.data.data(), out.data.data() + dof);
    solution.us = us;
    solution.success =
        poseReachesGoals(set.model, solution.pose, goals, set.positionTolerance, set.orientationTolerance);
    solutions.push_back(solution);
  }
  return summarizeBenchmark(name, solutions);
}

// One row of --json: the set's name joined to the `ikplay bench` summary line.
std::string jsonRow(const std::string& set, const BenchmarkSummary& s) {
  return "{\"set\":\"" + set + "\"," + benchmarkSummaryJson(s).substr(1);
}

std::string row(const std::string& set, const BenchmarkSummary& s, bool iterations) {
  char line[256];
  std::snprintf(line, sizeof line, "| %s | %s | %.2f | %.1f | %.1f | %.1f | %s |", set.c_str(), s.solver.c_str(),
                100.0 * s.success, s.medianUs, s.meanUs, s.p95Us,
                iterations ? std::to_string(static_cast<int>(s.medianIterations)).c_str() : "-");
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 10000;
  std::vector<std::string> setNames;
  std::vector<std::string> solverNames = {"lm", "dls", "sdls", "pinv", "pinv-svd", "transpose", "ccd", "fabrik"};
  std::string writeDir;
  std::string out;
  std::string json;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--n")
      n = std::stoi(argv[i + 1]);
    else if (flag == "--sets")
      setNames = splitList(argv[i + 1]);
    else if (flag == "--solvers")
      solverNames = splitList(argv[i + 1]);
    else if (flag == "--write-sets")
      writeDir = argv[i + 1];
    else if (flag == "--out")
      out = argv[i + 1];
    else if (flag == "--json")
      json = argv[i + 1];
    else {
      std::cerr << "unknown flag " << flag << "\n";
      return 2;
    }
  }
  std::vector<std::string> lines = {"| set | solver | success % | median µs | mean µs | p95 µs | median iterations |",
                                    "| --- | --- | ---: | ---: | ---: | ---: | ---: |"};
  std::vector<std::string> jsonRows;
  const auto record = [&](const std::string& set, const BenchmarkSummary& summary, bool iterations) {
    lines.push_back(row(set, summary, iterations));
    jsonRows.push_back(jsonRow(set, summary));
    std::cerr << lines.back() << "\n";
  };
  for (const SetSpec& spec : kSets) {
    if (!setNames.empty() && std::find(setNames.begin(), setNames.end(), spec.name) == setNames.end()) continue;
    const BenchmarkSet set = makeSet(spec, n);
    if (!writeDir.empty()) {
      std::ofstream(writeDir + "/" + spec.name + ".json") << writeBenchmarkSet(set);
      continue;
    }
    for (const std::string& name : solverNames) {
      const SolverOptions options = benchOptions(name);
      if (options.method == "fabrik" && !spec.positionOnly) continue;
      record(spec.name, summarizeBenchmark(name, runBenchmarkSet(set, options)), true);
    }
    if (set.scene.dh && !spec.positionOnly) {
      const KDL::Chain chain = kdlChain(*set.scene.dh);
      Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
      KDL::ChainIkSolverPos_LMA lma(chain, weights, 1e-5, 500, 1e-15);
      record(spec.name, runKdl("KDL LMA", set, [&](auto& s, auto& f, auto& o) { return lma.CartToJnt(s, f, o); }),
             false);
      const JointBounds bounds = jointBounds(set.model, true);
      KDL::JntArray qmin(set.model.dof());
      KDL::JntArray qmax(set.model.dof());
      for (int i = 0; i < set.model.dof(); ++i) {
        qmin(i) = bounds.lower[i];
        qmax(i) = bounds.upper[i];
      }
      KDL::ChainFkSolverPos_recursive fk(chain);
      KDL::ChainIkSolverVel_pinv velocity(chain);
      KDL::ChainIkSolverPos_NR_JL nrjl(chain, qmin, qmax, fk, velocity, 100, 1e-5);
      record(spec.name, runKdl("KDL NR_JL", set, [&](auto& s, auto& f, auto& o) { return nrjl.CartToJnt(s, f, o); }),
             false);
    }
  }
  if (!writeDir.empty()) return 0;
  std::ostringstream table;
  for (const std::string& line : lines) table << line << "\n";
  std::cout << table.str();
  if (!out.empty()) std::ofstream(out) << table.str();
  if (!json.empty()) {
    std::ofstream file(json);
    file << "[\n";
    for (size_t i = 0; i < jsonRows.size(); ++i) file << jsonRows[i] << (i + 1 < jsonRows.size() ? ",\n" : "\n");
    file << "]\n";
  }
  return 0;
}
