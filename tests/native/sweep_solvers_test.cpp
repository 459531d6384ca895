// CCD and FABRIK: each iteration, which carries frames along instead of redoing forward kinematics per joint, gives
// exactly the pose of a straightforward implementation written here that does redo it (O(n^2) per sweep); limits
// hold; reachable targets on chains and a tree converge; reported errors are those of the returned pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "ikplay/benchmark_set.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/joints/joint_type.hpp"
#include "ikplay/solvers/cyclic_coordinate_descent.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "ikplay/solvers/joint_bounds.hpp"
#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

bool carries(const Model& model, int link, int effector) {
  for (int l = model.effectors[effector].link; l >= 0; l = model.links[l].parent) {
    if (l == link) return true;
  }
  return false;
}

double limitedChange(double change, double maxStep) {
  return maxStep > 0.0 ? std::min(std::max(change, -maxStep), maxStep) : change;
}

// A hinge's new value from q: q + best (the unconstrained best change) when within [lower, upper], else a whole turn
// from it when that is, else the end nearer q + best around the circle (the objective A cos(phi - best) falls off with
// that distance); turned past it by the over-relaxation factor (kSharedOverRelaxation) when several goals' effectors
// hang from the joint, clamped.
double hingeValue(double q, double best, double lower, double upper, bool shared) {
  constexpr double kTwoPi = 6.283185307179586;
  const auto around = [&](double value) { return std::abs(std::remainder(value - (q + best), kTwoPi)); };
  double value = around(lower) <= around(upper) ? lower : upper;
  for (double turns : {1.0, -1.0, 0.0}) {  // the best change, or a whole turn from it (the same configuration)
    if (q + best + turns * kTwoPi >= lower && q + best + turns * kTwoPi <= upper) value = q + best + turns * kTwoPi;
  }
  if (shared) value = std::clamp(q + kSharedOverRelaxation * (value - q), lower, upper);
  return value;
}

// CCD as its definition reads: leaf to root, each joint set from forward kinematics of the pose so far.
std::vector<double> referenceCcdSweep(const Model& model, const std::vector<Goal>& goals, double maxStep,
                                      std::vector<double> pose) {
  const JointBounds bounds = jointBounds(model, true);
  KinematicsData data;
  forwardKinematics(model, pose, data);
  for (int link = static_cast<int>(model.links.size()) - 1; link >= 0; --link) {
    const Link& arc = model.links[link];
    if (arc.poseCount == 0) continue;
    const Transform& frame = data.links[link];
    const glm::dvec3 axis = frame.rotation * arc.joint.axis;
    AxisAlignment alignment;
    double slide = 0.0;
    double weight = 0.0;
    for (const Goal& goal : goals) {
      if (!goal.enabled || !carries(model, link, goal.effector)) continue;
      const Transform& effector = data.effectors[goal.effector];
      if (goal.position) {
        alignment.add(axis, effector.translation - frame.translation, *goal.position - frame.translation, goal.weight);
        const double gap = glm::dot(*goal.position - effector.translation, axis);
        alignment.addAxial(gap, goal.weight);
        slide += goal.weight * gap;
        weight += goal.weight;
      }
      if (goal.orientation) {
        const glm::dmat3 target = glm::mat3_cast(*goal.orientation);
        for (int k = 0; k < 3; ++k) alignment.add(axis, effector.rotation[k], target[k], goal.weight);
      }
    }
    int carried = 0;
    for (const Goal& goal : goals) carried += goal.enabled && carries(model, link, goal.effector) ? 1 : 0;
    double& q = pose[arc.poseIndex];
    if (jointTypeInfo(arc.joint.type).angular && arc.joint.pitch == 0.0) {
      const double lower =
          maxStep > 0.0 ? std::max(bounds.lower[arc.poseIndex], q - maxStep) : bounds.lower[arc.poseIndex];
      const double upper =
          maxStep > 0.0 ? std::min(bounds.upper[arc.poseIndex], q + maxStep) : bounds.upper[arc.poseIndex];
      q = hingeValue(q, alignment.angle(), lower, upper, carried > 1);
    } else {
      const double change = jointTypeInfo(arc.joint.type).angular ? alignment.angle(arc.joint.pitch)
                            : weight > 0.0                        ? slide / weight
                                                                  : 0.0;
      q = clampToBounds(bounds, arc.poseIndex, q + limitedChange(change, maxStep));
    }
    forwardKinematics(model, pose, data);
  }
  return pose;
}

// FABRIK as fabrik.hpp describes it (in its passes, points and weights), on forward kinematics of the whole pose after
// every joint: the points are the moving joints on the goals' paths (where their frames sit before their motion) and
// the goals' effectors.
std::vector<double> referenceFabrikIteration(const Model& model, const std::vector<Goal>& goals,
                                             std::vector<double> pose) {
  const JointBounds bounds = jointBounds(model, true);
  const int links = static_cast<int>(model.links.size());
  // Point p: a link (p < links) or goal p - links.
  std::vector<bool> onPath(links, false);
  std::vector<int> pointGoals;
  for (size_t g = 0; g < goals.size(); ++g) {
    if (!goals[g].enabled || !goals[g].position) continue;
    pointGoals.push_back(static_cast<int>(g));
    for (int l = model.effectors[goals[g].effector].link; l >= 0; l = model.links[l].parent) {
      if (model.links[l].poseCount > 0) onPath[l] = true;
    }
  }
  const int points = links + static_cast<int>(pointGoals.size());
  const auto parentJoint = [&](int link) {
    for (; link >= 0; link = model.links[link].parent) {
      if (onPath[link]) return link;
    }
    return -1;
  };
  std::vector<int> parent(points, -1);
  std::vector<double> weight(points, 0.0);
  for (int l = 0; l < links; ++l) {
    if (onPath[l]) parent[l] = parentJoint(model.links[l].parent);
  }
  for (size_t k = 0; k < pointGoals.size(); ++k) {
    const Goal& goal = goals[pointGoals[k]];
    parent[links + k] = parentJoint(model.effectors[goal.effector].link);
    for (int p = links + static_cast<int>(k); p >= 0; p = parent[p]) weight[p] += goal.weight;
  }
  const auto children = [&](int p) {
    std::vector<int> list;
    for (int c = 0; c < points; ++c) {
      if (parent[c] == p && (c >= links || onPath[c])) list.push_back(c);
    }
    return list;
  };
  KinematicsData data;
  const auto position = [&](int p) {
    if (p >= links) return data.effectors[goals[pointGoals[p - links]].effector].translation;
    const Link& arc = model.links[p];
    return transformPoint(arc.parent < 0 ? model.root : data.links[arc.parent], arc.origin.translation);
  };
  forwardKinematics(model, pose, data);
  std::vector<glm::dvec3> reached(points);
  for (size_t k = 0; k < pointGoals.size(); ++k) reached[links + k] = *goals[pointGoals[k]].position;
  for (int l = links - 1; l >= 0; --l) {
    if (!onPath[l]) continue;
    glm::dvec3 sum(0.0);
    for (int c : children(l)) {
      const glm::dvec3 toPoint = position(l) - reached[c];
      const double length = glm::length(position(c) - position(l));
      sum += weight[c] * (reached[c] + toPoint * (length / glm::length(toPoint)));
    }
    reached[l] = sum / weight[l];
  }
  for (int l = 0; l < links; ++l) {
    if (!onPath[l]) continue;
    const Link& arc = model.links[l];
    const Transform& frame = data.links[l];
    const glm::dvec3 axis = frame.rotation * arc.joint.axis;
    const bool turns = jointTypeInfo(arc.joint.type).angular;
    AxisAlignment alignment;
    // The next two points off the axis below each child, looking through up to three on it.
    std::vector<std::array<int, 3>> open;  // point, bones left, passes left
    for (int c : children(l)) open.push_back({c, 2, 3});
    while (!open.empty()) {
      auto [p, bones, passes] = open.back();
      open.pop_back();
      const glm::dvec3 from = position(p) - frame.translation;
      const glm::dvec3 to = reached[p] - frame.translation;
      alignment.addAxial(glm::dot(to - from, axis), weight[p]);
      if (!turns || glm::length(from - glm::dot(from, axis) * axis) > 1e-9 * glm::length(from) + 1e-12) {
        alignment.add(axis, from, to, weight[p]);
        --bones;
      } else if (passes-- == 0) {
        continue;
      }
      if (bones == 0 || p >= links) continue;
      for (int c : children(p)) open.push_back({c, bones, passes});
    }
    // And the effectors it carries toward their targets, at three times their weight.
    for (int goal : pointGoals) {
      if (!carries(model, l, goals[goal].effector)) continue;
      const glm::dvec3 from = data.effectors[goals[goal].effector].translation - frame.translation;
      const glm::dvec3 to = *goals[goal].position - frame.translation;
      alignment.add(axis, from, to, 3.0 * goals[goal].weight);
      alignment.addAxial(glm::dot(to - from, axis), 3.0 * goals[goal].weight);
    }
    double& q = pose[arc.poseIndex];
    if (turns && arc.joint.pitch == 0.0) {
      q = hingeValue(q, alignment.angle(), bounds.lower[arc.poseIndex], bounds.upper[arc.poseIndex], false);
    } else {
      const double change = turns ? alignment.angle(arc.joint.pitch) : alignment.axialGap / alignment.axialWeight;
      q = clampToBounds(bounds, arc.poseIndex, q + change);
    }
    forwardKinematics(model, pose, data);
  }
  return pose;
}

// fixtures::goalsAt with unequal weights, so that the weighting is tested too.
std::vector<Goal> goalsAt(const Model& model, const std::vector<double>& pose, bool orientation) {
  std::vector<Goal> goals = fixtures::goalsAt(model, pose, orientation);
  for (size_t e = 0; e < goals.size(); ++e) goals[e].weight = 0.5 + static_cast<double>(e);
  return goals;
}

bool withinLimits(const Model& model, const std::vector<double>& pose) {
  const JointBounds limits = jointBounds(model, true);
  for (int i = 0; i < model.dof(); ++i) {
    if (!(pose[i] >= limits.lower[i] && pose[i] <= limits.upper[i])) return false;
  }
  return true;
}

// Random limited trees (revolute, prismatic, helical, fixed joints) and the 40-joint chain, far and near targets.
std::vector<std::pair<Model, std::vector<Goal>>> sweepCases(bool orientation) {
  std::mt19937 rng(41);
  std::vector<std::pair<Model, std::vector<Goal>>> cases;
  for (int trial = 0; trial < 6; ++trial) {
    Model model = fixtures::randomTree(rng, 12, true, true);
    cases.emplace_back(model, goalsAt(model, fixtures::randomPose(model, rng), orientation));
  }
  const Model chain = fixtures::loadRobot("chain40.json");
  cases.emplace_back(chain, goalsAt(chain, fixtures::randomPose(chain, rng), orientation));
  return cases;
}

// AxisAlignment::bestWithin for a hinge against a search of the interval (an oracle that knows nothing of the
// objective's shape): the value is within the limits and no sampled value aligns better; when it reports the
// unconstrained optimum, optimumTurn's cosine and sine are those of the change. Limits less than a turn apart with q
// inside take the fast path (no trigonometry); a start outside, wider limits and none take the general one.
TEST(SweepSolvers, AHingesBestValueWithinItsLimitsIsTheBestOfTheInterval) {
  std::mt19937 rng(53);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr double kTurn = 6.283185307179586;
  const double inf = std::numeric_limits<double>::infinity();
  int optima = 0, ends = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    AxisAlignment alignment;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(normal(rng), normal(rng), normal(rng)));
    for (int pair = 0; pair < 1 + trial % 3; ++pair) {
      alignment.add(axis, {normal(rng), normal(rng), normal(rng)}, {normal(rng), normal(rng), normal(rng)},
                    0.5 + unit(rng));
    }
    const int kind = trial % 10;  // 0-6 less than a turn with q inside, 7 q outside, 8 wider than a turn, 9 no limits
    const double span = kind == 8 ? kTurn * (1.0 + 2.0 * unit(rng)) : kTurn * unit(rng) * (trial % 2 ? 1.0 : 0.2);
    const double lower = kind == 9 ? -inf : 4.0 * normal(rng);
    const double upper = kind == 9 ? inf : lower + span;
    const double q = kind == 9   ? 4.0 * normal(rng)
                     : kind == 7 ? (unit(rng) < 0.5 ? lower - 3.0 * unit(rng) : upper + 3.0 * unit(rng))
                                 : lower + span * unit(rng);
    bool optimum = false;
    const double value = alignment.bestWithin(q, lower, upper, 0.0, &optimum);
    ASSERT_TRUE(value >= lower && value <= upper) << "trial " << trial;
    const auto objective = [&](double v) {
      return alignment.cosine * std::cos(v - q) + alignment.sine * std::sin(v - q);
    };
    const double scale = std::hypot(alignment.cosine, alignment.sine);
    // The interval, or for no limits the turn around q, in 20,000 steps and its ends.
    const double from = kind == 9 ? q - kTurn : lower;
    const double to = kind == 9 ? q + kTurn : upper;
    double sampled = std::max(objective(from), objective(to));
    for (int k = 1; k < 20000; ++k) sampled = std::max(sampled, objective(from + (to - from) * k / 20000.0));
    EXPECT_GE(objective(value), sampled - 1e-12 * scale)
        << "trial " << trial << " q " << q << " in [" << lower << ", " << upper << "]";
    if (optimum) {
      double cosine, sine;
      alignment.optimumTurn(cosine, sine);
      EXPECT_NEAR(cosine, std::cos(value - q), 1e-12) << "trial " << trial;
      EXPECT_NEAR(sine, std::sin(value - q), 1e-12) << "trial " << trial;
    }
    (value > lower && value < upper ? optima : ends) += 1;
  }
  // Both outcomes were exercised often.
  EXPECT_GT(optima, 500);
  EXPECT_GT(ends, 500);
}

TEST(SweepSolvers, EachCcdStepIsTheSweepThatRedoesForwardKinematicsPerJoint) {
  for (auto& [model, goals] : sweepCases(true)) {
    std::mt19937 rng(7);
    const std::vector<double> start = fixtures::randomPose(model, rng);
    const SolverOptions options = defaultSolverOptions("ccd");
    IkSolver solver(model, goals, options, start);
    std::vector<double> expected = start;
    for (int step = 0; step < 5; ++step) {
      expected = referenceCcdSweep(model, goals, options.maxJointStep, expected);
      solver.step();
      for (int i = 0; i < model.dof(); ++i) ASSERT_NEAR(solver.pose()[i], expected[i], 1e-9) << "step " << step;
    }
  }
}

TEST(SweepSolvers, EachFabrikStepIsTheIterationThatRedoesForwardKinematicsPerJoint) {
  for (auto& [model, goals] : sweepCases(false)) {
    std::mt19937 rng(8);
    const std::vector<double> start = fixtures::randomPose(model, rng);
    IkSolver solver(model, goals, defaultSolverOptions("fabrik"), start);
    std::vector<double> expected = start;
    for (int step = 0; step < 5; ++step) {
      expected = referenceFabrikIteration(model, goals, expected);
      solver.step();
      for (int i = 0; i < model.dof(); ++i) ASSERT_NEAR(solver.pose()[i], expected[i], 1e-9) << "step " << step;
    }
  }
}

// Every step's report is forward kinematics of the pose it left, and every pose is within the limits, on reachable
// and unreachable targets alike.
TEST(SweepSolvers, StepsStayWithinLimitsAndReportTheErrorsOfTheirPose) {
  std::mt19937 rng(13);
  for (const char* method : {"ccd", "fabrik"}) {
    for (int trial = 0; trial < 6; ++trial) {
      const Model model = fixtures::randomTree(rng, 10, true, true);
      std::vector<Goal> goals = goalsAt(model, fixtures::randomPose(model, rng), false);
      if (trial % 2) goals[0].position = *goals[0].position * 4.0;  // out of reach
      IkSolver solver(model, goals, defaultSolverOptions(method), fixtures::randomPose(model, rng));
      std::vector<double> previous = solver.pose();
      for (int step = 0; step < 60; ++step) {
        const StepReport report = solver.step();
        if (report.status != SolveStatus::Running && report.stepNorm == 0.0) break;
        ASSERT_TRUE(withinLimits(model, solver.pose())) << method << " step " << step;
        KinematicsData data;
        forwardKinematics(model, solver.pose(), data);
        const std::vector<GoalError> errors = goalErrors(data, goals);
        double squared = 0.0;
        for (size_t g = 0; g < goals.size(); ++g) {
          EXPECT_NEAR(report.errors[g].position, errors[g].position, 1e-12) << method;
          squared += goals[g].weight * errors[g].position * errors[g].position;
        }
        EXPECT_NEAR(report.error, std::sqrt(squared), 1e-12) << method;
        for (int i = 0; i < model.dof(); ++i) EXPECT_NEAR(report.delta[i], solver.pose()[i] - previous[i], 1e-12);
        previous = solver.pose();
      }
      const SolveResult result = solver.solve();
      EXPECT_TRUE(withinLimits(model, result.pose)) << method;
      KinematicsData data;
      forwardKinematics(model, result.pose, data);
      for (size_t g = 0; g < goals.size(); ++g) {
        EXPECT_NEAR(result.errors[g].position, goalError(data, goals[g]).position, 1e-12) << method;
      }
    }
  }
}

// Reachable targets from the middle of the limits, as in the benchmark, without a time budget (so without restarts):
// deterministic, and most converge with no help.
TEST(SweepSolvers, ReachableTargetsOnTheFortyJointChainsConverge) {
  for (const char* file : {"chain40.json", "snake40.json"}) {
    const Model model = fixtures::loadRobot(file);
    const std::vector<double> start = midLimitPose(model);
    for (const char* method : {"ccd", "fabrik"}) {
      std::mt19937 rng(29);
      int converged = 0;
      const int trials = 20;
      for (int trial = 0; trial < trials; ++trial) {
        std::vector<Goal> goals = goalsAt(model, fixtures::randomPose(model, rng), false);
        goals[0].weight = 1.0;
        const SolveResult result = IkSolver(model, goals, defaultSolverOptions(method), start).solve();
        const bool reached = poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5);
        EXPECT_EQ(reached, result.status == SolveStatus::Converged) << file << " " << method;
        EXPECT_NE(result.status, SolveStatus::Unreachable) << file << " " << method << ": " << result.reason;
        converged += reached ? 1 : 0;
      }
      EXPECT_GE(converged, trials - 2) << file << " " << method;
    }
  }
}

// The benchmark's tree: four effectors on branches of a shared spine, FABRIK's sub-base (the spine's last joint)
// between them, from a start near the target as when following a moving target.
TEST(SweepSolvers, ReachableTargetsOnATreeWithFourEffectorsConverge) {
  const Model model = fixtures::loadRobot("tree4.json");
  for (const char* method : {"ccd", "fabrik"}) {
    std::mt19937 rng(31);
    for (int trial = 0; trial < 8; ++trial) {
      const std::vector<double> target = fixtures::randomPose(model, rng);
      std::vector<double> start = target;
      for (double& q : start) q = std::clamp(q + std::uniform_real_distribution<double>(-0.1, 0.1)(rng), -2.0, 2.0);
      const std::vector<Goal> goals = goalsAt(model, target, false);
      SolverOptions options = defaultSolverOptions(method);
      options.maxIterations = 2000;
      const SolveResult result = IkSolver(model, goals, options, start).solve();
      EXPECT_EQ(result.status, SolveStatus::Converged) << method << " trial " << trial << ": " << result.reason;
      EXPECT_TRUE(poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5)) << method << " trial " << trial;
    }
  }
}

// Issue 11: far from the targets (the benchmark's start, the middle of the limits), one search each with the default
// options and no time budget (deterministic: no restarts), on targets that forward kinematics of random poses within
// the limits puts in reach, success judged by forward kinematics. Before ccd over-relaxed its shared joints
// (kSharedOverRelaxation) it reached 33 of these 100, after 47 (of 300: 106 -> 142); fabrik, which does not
// (fabrik.hpp), 46. The rest stop stalled, most in local minima at the limits, which a budget's restarts then leave.
TEST(SweepSolvers, TreeTargetsFromFarConvergeInFewerIterations) {
  const Model model = fixtures::loadRobot("tree4.json");
  const std::vector<double> start = midLimitPose(model);
  for (const auto& [method, least] : {std::pair<const char*, int>{"ccd", 45}, {"fabrik", 44}}) {
    std::mt19937 rng(43);
    int reached = 0;
    for (int trial = 0; trial < 100; ++trial) {
      const std::vector<Goal> goals = fixtures::goalsAt(model, fixtures::randomPose(model, rng), false);
      const SolveResult result = IkSolver(model, goals, defaultSolverOptions(method), start).solve();
      const bool ok = poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5);
      EXPECT_EQ(ok, result.status == SolveStatus::Converged) << method << " trial " << trial << ": " << result.reason;
      EXPECT_NE(result.status, SolveStatus::Unreachable) << method << " trial " << trial << ": " << result.reason;
      reached += ok ? 1 : 0;
    }
    EXPECT_GE(reached, least) << method;
  }
}

// A coupled joint (mimic) moves with its source: the sweeps take it into account and what they report is true.
TEST(SweepSolvers, AChainWithACoupledJointConvergesWithTrueErrors) {
  Model model = fixtures::planarArm({0.5, 0.4, 0.3, 0.2});
  model.coupleJoint(2, 1, 0.5, 0.1);
  std::mt19937 rng(37);
  for (const char* method : {"ccd", "fabrik"}) {
    const std::vector<Goal> goals = goalsAt(model, fixtures::randomPose(model, rng, 1.0), false);
    SolverOptions options = defaultSolverOptions(method);
    options.maxIterations = 5000;
    const SolveResult result = IkSolver(model, goals, options, std::vector<double>(model.dof(), 0.1)).solve();
    KinematicsData data;
    forwardKinematics(model, result.pose, data);
    EXPECT_NEAR(result.errors[0].position, goalError(data, goals[0]).position, 1e-12) << method;
    EXPECT_TRUE(poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5)) << method << ": " << result.reason;
  }
}

// A continuous joint that a coupled joint follows (multiplier 0.5) is not wrapped by a whole turn: that would move its
// follower by half a turn, so the pose a method returns would no longer be the one whose errors it reports. From a
// start near pi every method's steps cross it; the reported error must be the error at the returned pose (FK), and
// a converged status a pose that reaches the goal.
TEST(SweepSolvers, AJointACoupledJointFollowsIsNotWrappedByAWholeTurn) {
  Model model = fixtures::planarArm({0.5, 0.4, 0.3, 0.2});
  model.coupleJoint(2, 1, 0.5, 0.1);
  std::mt19937 rng(41);
  int converged = 0;
  for (const char* method : {"lm", "dls", "pinv", "ccd", "fabrik"}) {
    for (int k = 0; k < 20; ++k) {
      std::vector<double> target = fixtures::randomPose(model, rng, 3.0);
      const std::vector<Goal> goals = goalsAt(model, target, false);
      std::vector<double> start(model.dof(), 0.1);
      start[1] = 3.1;  // the followed joint, just under pi
      const SolveResult result = IkSolver(model, goals, defaultSolverOptions(method), start).solve();
      KinematicsData data;
      forwardKinematics(model, result.pose, data);
      EXPECT_NEAR(result.errors[0].position, goalError(data, goals[0]).position, 1e-9) << method << " target " << k;
      if (result.status == SolveStatus::Converged) {
        ++converged;
        EXPECT_TRUE(poseReachesGoals(model, result.pose, goals, 1e-5, 1e-5)) << method << " target " << k;
      }
    }
  }
  EXPECT_GT(converged, 50);  // the test sees converged solves, not only failures
}

}  // namespace
}  // namespace ikplay
