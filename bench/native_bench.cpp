// Native benchmark: every method of the core's table with its default options (and, labelled "tuned", the options of
// bench/solver_options.json) and Orocos KDL's LMA and NR_JL solvers on the reference target sets, and the writer of
// those sets in the `ikplay bench` format. Reachable sets: UR5, PUMA 560, iiwa 14 (full pose), a 40-joint chain, a
// 4-effector tree and the lecture's three-link planar arm (position only). Unreachable sets ("-far"): position targets
// at 1.2 to 3 times the chain's reach, for the arms and the three-link arm.
//   ikplay_bench [--n N] [--sets ur5,puma560,...] [--solvers lm,dls,...] [--tuned] [--write-sets DIR]
//                [--out FILE.md] [--json FILE.json]
// --json writes every row as {set, solver, options, applies, reason, statuses, n, success, median_us, ...} for
// bench/run.mjs; --write-sets writes each set and DIR/index.json (the sets' names and kinds, for bench/run.mjs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/json_reader.hpp"
#include "ikplay/solvers/joint_bounds.hpp"
#include "ikplay/solvers/reach_evidence.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace {

using namespace ikplay;
using Json = nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

enum class Seed { MidLimits, Zero };
enum class Targets { Reachable, Beyond };

struct SetSpec {
  std::string name;
  std::string file;
  bool positionOnly;
  Seed seed;
  Targets targets;
  // Beyond targets in the chain's plane (the three-link arm), else in every direction.
  bool inPlane = false;
};

// The lecture's arm starts straight (all zeros, which is also the middle of its base's limits); the arms start at
// the middle of their limits.
const std::vector<SetSpec> kSets = {
    {"ur5", "ur5.json", false, Seed::MidLimits, Targets::Reachable},
    {"puma560", "puma560.json", false, Seed::MidLimits, Targets::Reachable},
    {"iiwa14", "iiwa14.json", false, Seed::MidLimits, Targets::Reachable},
    {"chain40", "chain40.json", true, Seed::MidLimits, Targets::Reachable},
    {"snake40", "snake40.json", true, Seed::MidLimits, Targets::Reachable},
    {"tree4", "tree4.json", true, Seed::MidLimits, Targets::Reachable},
    {"threelink", "threelink.json", true, Seed::Zero, Targets::Reachable},
    {"ur5-far", "ur5.json", true, Seed::MidLimits, Targets::Beyond},
    {"puma560-far", "puma560.json", true, Seed::MidLimits, Targets::Beyond},
    {"iiwa14-far", "iiwa14.json", true, Seed::MidLimits, Targets::Beyond},
    {"threelink-far", "threelink.json", true, Seed::Zero, Targets::Beyond, true},
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// bench/solver_options.json: per method, the options of its "tuned" row (the WebAssembly runner reads the same file).
// Read by the core's reader, which refuses a repeated key (nlohmann's parse keeps the last one silently).
Json tunedOptions() {
  const std::string text = readFile(std::string(IKPLAY_BENCH_DIR) + "/solver_options.json");
  return Json::parse(json::parseJson(text, "bench/solver_options.json").dump());
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) items.push_back(item);
  return items;
}

// The first moving joint of an effector's chain: its frame origin lies on its axis, the point the chain turns about
// (the core's reach bound is measured from there, reach_evidence.hpp).
glm::dvec3 chainBase(const Model& model, int effector, const KinematicsData& data) {
  glm::dvec3 base = data.effectors[effector].translation;
  for (int link = model.effectors[effector].link; link >= 0; link = model.links[link].parent) {
    if (model.links[link].poseCount > 0) base = data.links[link].translation;
  }
  return base;
}

// Reachable: forward kinematics of poses uniform within each joint's range (its limits; -pi..pi for a continuous
// joint), fixed seed. Beyond: for each effector, a point at 1.2 to 3 times the chain's reach bound from its base, in
// a uniformly random direction (in the plane for a planar chain), so that the core's reach rule applies to all.
BenchmarkSet makeSet(const SetSpec& spec, int n) {
  BenchmarkSet set;
  set.scene = parseScene(readFile(std::string(IKPLAY_BENCH_DIR) + "/robots/" + spec.file));
  set.model = buildModel(set.scene);
  set.seed = spec.seed == Seed::Zero ? std::vector<double>(set.model.dof(), 0.0) : midLimitPose(set.model);
  set.positionOnly = spec.positionOnly;
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const JointBounds bounds = samplingBounds(set.model);
  const double reach = ReachEvidence(set.model).largestReach();
  KinematicsData data;
  forwardKinematics(set.model, set.seed, data);
  const KinematicsData seedData = data;
  std::vector<double> pose(set.model.dof());
  for (int t = 0; t < n; ++t) {
    if (spec.targets == Targets::Reachable) {
      for (int i = 0; i < set.model.dof(); ++i) {
        pose[i] = std::uniform_real_distribution<double>(bounds.lower[i], bounds.upper[i])(rng);
      }
      forwardKinematics(set.model, pose, data);
    }
    std::vector<Goal> goals;
    for (int e = 0; e < static_cast<int>(set.model.effectors.size()); ++e) {
      Goal goal;
      goal.effector = e;
      if (spec.targets == Targets::Reachable) {
        goal.position = data.effectors[e].translation;
        if (!spec.positionOnly) goal.orientation = quaternionFromRotation(data.effectors[e].rotation);
      } else {
        const double scale = 1.2 + 1.8 * unit(rng);
        const double azimuth = 2.0 * kPi * unit(rng);
        const double z = spec.inPlane ? 0.0 : 2.0 * unit(rng) - 1.0;
        const double r = std::sqrt(1.0 - z * z);
        const glm::dvec3 direction(r * std::cos(azimuth), r * std::sin(azimuth), z);
        goal.position = chainBase(set.model, e, seedData) + scale * reach * direction;
      }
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

// A serial chain of revolute links as KDL segments: each link's origin (fixed), then its joint about its axis, then the
// effector's offset. Empty when the model is not one revolute chain to a single effector.
std::optional<KDL::Chain> kdlChain(const Model& model) {
  if (model.effectors.size() != 1) return std::nullopt;
  std::vector<int> path;
  for (int link = model.effectors[0].link; link >= 0; link = model.links[link].parent) path.insert(path.begin(), link);
  if (static_cast<int>(path.size()) != static_cast<int>(model.links.size())) return std::nullopt;
  KDL::Chain chain;
  for (const int index : path) {
    const Link& link = model.links[index];
    if (link.joint.type != JointType::Revolute || link.mimic) return std::nullopt;
    const glm::dmat3& r = link.origin.rotation;  // column-major: r[column][row]
    const glm::dvec3& t = link.origin.translation;
    chain.addSegment(KDL::Segment(
        KDL::Joint(KDL::Joint::None),
        KDL::Frame(KDL::Rotation(r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]),
                   KDL::Vector(t.x, t.y, t.z))));
    const glm::dvec3& a = link.joint.axis;
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Vector(0, 0, 0), KDL::Vector(a.x, a.y, a.z), KDL::Joint::RotAxis)));
  }
  const glm::dvec3& offset = model.effectors[0].offset;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(offset.x, offset.y, offset.z))));
  return chain;
}

KDL::Frame kdlFrame(const Goal& goal) {
  if (!goal.orientation) return KDL::Frame(KDL::Vector(goal.position->x, goal.position->y, goal.position->z));
  const glm::dquat& q = *goal.orientation;
  return KDL::Frame(KDL::Rotation::Quaternion(q.x, q.y, q.z, q.w),
                    KDL::Vector(goal.position->x, goal.position->y, goal.position->z));
}

// Runs a KDL position IK solver on every target and scores it with the same FK check as ours.
template <typename Solve>
std::vector<BenchmarkSolution> runKdl(const BenchmarkSet& set, Solve solve) {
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
    // KDL's codes say only whether it met its own tolerance.
    solution.status = code >= 0 ? SolveStatus::Converged : SolveStatus::MaxIterations;
    solution.pose.assign(out.data.data(), out.data.data() + dof);
    solution.us = us;
    solution.success =
        poseReachesGoals(set.model, solution.pose, goals, set.positionTolerance, set.orientationTolerance);
    solutions.push_back(solution);
  }
  return solutions;
}

struct Row {
  std::string set;
  std::string solver;
  Json options = Json::object();  // the options that differ from the method's defaults (tuned rows)
  std::string notApplicable;      // why the method does not take this set, or empty
  BenchmarkSummary summary;
  std::map<std::string, int> statuses;
};

Row makeRow(const std::string& set, const std::string& solver, const std::vector<BenchmarkSolution>& solutions) {
  Row row{set, solver};
  row.summary = summarizeBenchmark(solver, solutions);
  for (const BenchmarkSolution& solution : solutions) ++row.statuses[statusName(solution.status)];
  return row;
}

Json rowJson(const Row& row) {
  Json json = Json::parse(benchmarkSummaryJson(row.summary));
  json["set"] = row.set;
  json["solver"] = row.solver;
  json["options"] = row.options;
  json["applies"] = row.notApplicable.empty();
  json["reason"] = row.notApplicable;
  json["statuses"] = row.statuses;
  return json;
}

std::string statusText(const std::map<std::string, int>& statuses) {
  std::string text;
  for (const auto& [name, count] : statuses) text += (text.empty() ? "" : ", ") + name + " " + std::to_string(count);
  return text;
}

std::string tableLine(const Row& row) {
  const std::string label = row.options.empty() ? row.solver : row.solver + " tuned " + row.options.dump();
  if (!row.notApplicable.empty()) return "| " + row.set + " | " + label + " | n/a: " + row.notApplicable + " |";
  const BenchmarkSummary& s = row.summary;
  char line[256];
  std::snprintf(line, sizeof line, "| %s | %s | %.2f | %.1f | %.1f | %.1f | %g | ", row.set.c_str(), label.c_str(),
                100.0 * s.success, s.medianUs, s.meanUs, s.p95Us, s.medianIterations);
  return line + statusText(row.statuses) + " |";
}

// Why a method of the table does not take a set, from what the table says it supports (empty: it does).
std::string unsupported(const SolverMethodInfo& method, const SetSpec& spec, const Model& model) {
  if (!spec.positionOnly && !method.supports.orientation) return "position goals only";
  if (model.effectors.size() > 1 && !method.supports.multipleEffectors) return "one effector only";
  return "";
}

// One method on one set: the default options with `overrides` (the tuned row's) applied; a method that refuses the
// problem (analytic2 off a two-link arm) gives a row saying why.
Row runMethod(const SetSpec& spec, const BenchmarkSet& set, const std::string& name, const Json& overrides) {
  const SolverMethodInfo& method = requireSolverMethod(name, "--solvers");
  Row row{spec.name, name, overrides};
  row.notApplicable = unsupported(method, spec, set.model);
  if (!row.notApplicable.empty()) return row;
  Json section = overrides;
  section["method"] = name;
  const SolverOptions options = parseSolverOptions(section.dump());
  try {
    Row ran = makeRow(spec.name, name, runBenchmarkSet(set, options));
    ran.options = overrides;
    return ran;
  } catch (const InvalidInput& refusal) {
    row.notApplicable = refusal.what();
    return row;
  }
}

std::vector<Row> runKdlPeers(const SetSpec& spec, const BenchmarkSet& set) {
  const KDL::Chain chain = kdlChain(*set.scene.dh);
  Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA lma(chain, weights, 1e-5, 500, 1e-15);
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
  return {
      makeRow(spec.name, "KDL LMA", runKdl(set, [&](auto& s, auto& f, auto& o) { return lma.CartToJnt(s, f, o); })),
      makeRow(spec.name, "KDL NR_JL", runKdl(set, [&](auto& s, auto& f, auto& o) { return nrjl.CartToJnt(s, f, o); }))};
}

// KDL's LMA on a position-only serial chain: the orientation rows weighted 0 (its NR_JL has no such weights).
std::vector<Row> runKdlPositionPeer(const SetSpec& spec, const BenchmarkSet& set, const KDL::Chain& chain) {
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1, 1, 1, 0, 0, 0;
  KDL::ChainIkSolverPos_LMA lma(chain, weights, 1e-5, 500, 1e-15);
  return {
      makeRow(spec.name, "KDL LMA", runKdl(set, [&](auto& s, auto& f, auto& o) { return lma.CartToJnt(s, f, o); }))};
}

void writeSets(const std::string& dir, int n) {
  Json index = Json::array();
  for (const SetSpec& spec : kSets) {
    std::ofstream(dir + "/" + spec.name + ".json") << writeBenchmarkSet(makeSet(spec, n));
    index.push_back({{"name", spec.name},
                     {"robot", spec.file},
                     {"positionOnly", spec.positionOnly},
                     {"seed", spec.seed == Seed::Zero ? "zero" : "mid-limits"},
                     {"reachable", spec.targets == Targets::Reachable}});
  }
  std::ofstream(dir + "/index.json") << index.dump(2) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  int n = 1000;
  std::vector<std::string> setNames;
  std::vector<std::string> solverNames;
  for (const SolverMethodInfo* method : solverMethods()) solverNames.push_back(method->name);
  bool tuned = false;
  std::string writeDir;
  std::string out;
  std::string json;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--tuned") {
      tuned = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::cerr << flag << ": needs a value\n";
      return 2;
    }
    const std::string value = argv[++i];
    if (flag == "--n")
      n = std::stoi(value);
    else if (flag == "--sets")
      setNames = splitList(value);
    else if (flag == "--solvers")
      solverNames = splitList(value);
    else if (flag == "--write-sets")
      writeDir = value;
    else if (flag == "--out")
      out = value;
    else if (flag == "--json")
      json = value;
    else {
      std::cerr << "unknown flag " << flag << "\n";
      return 2;
    }
  }
  if (!writeDir.empty()) {
    writeSets(writeDir, n);
    return 0;
  }
  const Json tunedByMethod = tuned ? tunedOptions() : Json::object();
  std::vector<std::string> lines = {
      "| set | solver | success % | median µs | mean µs | p95 µs | median iterations | statuses |",
      "| --- | --- | ---: | ---: | ---: | ---: | ---: | --- |"};
  Json rows = Json::array();
  const auto record = [&](const Row& row) {
    lines.push_back(tableLine(row));
    rows.push_back(rowJson(row));
    std::cerr << lines.back() << "\n";
  };
  try {
    for (const SetSpec& spec : kSets) {
      if (!setNames.empty() && std::find(setNames.begin(), setNames.end(), spec.name) == setNames.end()) continue;
      const BenchmarkSet set = makeSet(spec, n);
      for (const std::string& name : solverNames) {
        record(runMethod(spec, set, name, Json::object()));
        if (tunedByMethod.contains(name) && spec.targets == Targets::Reachable) {
          record(runMethod(spec, set, name, tunedByMethod[name]));
        }
      }
      if (set.scene.dh && !spec.positionOnly) {
        for (const Row& row : runKdlPeers(spec, set)) record(row);
      } else if (const auto chain = kdlChain(set.model);
                 chain && spec.positionOnly && spec.targets == Targets::Reachable && !set.scene.dh) {
        for (const Row& row : runKdlPositionPeer(spec, set, *chain)) record(row);
      }
    }
  } catch (const std::exception& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
  std::ostringstream table;
  for (const std::string& line : lines) table << line << "\n";
  std::cout << table.str();
  if (!out.empty()) std::ofstream(out) << table.str();
  if (!json.empty()) std::ofstream(json) << rows.dump() << "\n";
  return 0;
}
