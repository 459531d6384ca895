// Benchmark sets (`ikplay bench SET.json`): every target solved from one seed pose, timed per target, checked by
// forward kinematics, and summarised.
#pragma once

#include <string>
#include <vector>

#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/scene.hpp"
#include "ikplay/solvers/ik_solver.hpp"

namespace ikplay {

struct BenchmarkSet {
  Scene scene;
  Model model;
  std::vector<double> seed;
  // Each target: the goals solved together (one, unless the set gives several effectors at once).
  std::vector<std::vector<Goal>> targets;
  bool positionOnly = false;  // quaternions ignored
  double positionTolerance = 1e-5;
  double orientationTolerance = 1e-5;
  double budgetMs = 5.0;
};

// `{ "scene": <scene>, "seed": [pose], "targets": [ { "effector", "position", "quaternion" } ], "positionOnly",
//    "tolerance": { "position", "orientation" }, "budgetMs" }`. A target may also be an array of such objects
// (several effectors at once). Throws InvalidInput with the field path ("targets[3].position: ...").
BenchmarkSet parseBenchmarkSet(const std::string& json);
std::string writeBenchmarkSet(const BenchmarkSet& set);

struct BenchmarkSolution {
  SolveStatus status = SolveStatus::Running;
  std::vector<double> pose;
  double us = 0.0;  // wall time of reset + solve
  int iterations = 0;
  bool success = false;  // reaches the target within tolerance and the limits, by forward kinematics
};

struct BenchmarkSummary {
  std::string solver;
  int n = 0;
  double success = 0.0;  // fraction of targets, 0..1
  double medianUs = 0.0;
  double meanUs = 0.0;
  double p95Us = 0.0;
  double medianIterations = 0.0;
};

// Solves every target from the seed. The set's tolerances and budget replace those of `options`.
std::vector<BenchmarkSolution> runBenchmarkSet(const BenchmarkSet& set, SolverOptions options);
BenchmarkSummary summarizeBenchmark(const std::string& solver, const std::vector<BenchmarkSolution>& solutions);

// The success test: `pose` is within every joint's limits and forward kinematics puts each enabled goal within
// tolerance.
bool poseReachesGoals(const Model& model, const std::vector<double>& pose, const std::vector<Goal>& goals,
                      double positionTolerance, double orientationTolerance);

// `{ "solver", "n", "success", "median_us", "mean_us", "p95_us", "median_iterations" }` on one line.
std::string benchmarkSummaryJson(const BenchmarkSummary& summary);
// `{ "solutions": [ { "status", "pose": [...], "us" } ] }`.
std::string benchmarkSolutionsJson(const std::vector<BenchmarkSolution>& solutions);

}  // namespace ikplay
