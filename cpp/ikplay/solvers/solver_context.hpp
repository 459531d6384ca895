// What a method's step works on: the problem (model, goals, options), the limits, the null-space bias, and the
// current point (pose, kinematics, Jacobian, error), with the operations every method shares.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "ikplay/flags.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/solvers/joint_bounds.hpp"
#include "ikplay/solvers/solver_types.hpp"
#include "ikplay/task_space.hpp"

namespace ikplay {

// The pose with its kinematics, stacked Jacobian (for methods that use it) and stacked weighted error, kept in step.
struct SolverPoint {
  std::vector<double> pose;
  KinematicsData data;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd error;
};

// What an iteration of a method ended in, before the driver's stop rules.
enum class StepOutcome {
  Moved,        // the pose changed (or stayed at the goals)
  Rejected,     // a trial step was not taken (lm, dogleg): the pose is unchanged, the method adapted
  Restarted,    // the method jumped to a new start (lm's random restarts)
  Singular,     // no step possible here
  Unreachable,  // the method proved the goals unreachable (analytic2)
  Stalled,      // the method can make no further progress (lm out of restarts, dogleg's trust region collapsed)
};

// The matrix a method applies to the error, for display: `kind` says what it is ("J⁺", "damped, λ = 0.05").
struct AppliedInverse {
  std::string kind;
  Eigen::MatrixXd matrix;
};

// SplitMix64: tiny, and the same sequence on every platform (std distributions are not specified bit for bit).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform(double low, double high);

 private:
  std::uint64_t state_;
};

struct SolverContext {
  Model model;
  std::vector<Goal> goals;
  SolverOptions options;
  bool usesJacobian = false;  // the method's supports.jacobian: refresh() builds J
  JointBounds bounds;         // enforced limits (infinite when limits are off)
  JointBounds sampling;       // where random poses are drawn: the limits, or each joint type's default range
  Flags continuous;           // periodic joints without limits: kept in (-pi, pi]
  Eigen::VectorXd rest;       // the null-space bias' rest pose
  Eigen::VectorXd gains;      // and its gains (all 0: no bias)
  TaskSpace task;             // the directions the goals can move in (a planar chain's plane)
  SolverPoint point;
  std::vector<GoalError> errors;  // per goal at point.pose
  std::vector<double> previous;   // the pose before this iteration
  // The search began at a pose given with the goals (setGoals(goals, pose): the last answer of a target followed),
  // believed close to their solution; false from the solver's start pose and after a jump to a random pose.
  bool warmStart = false;
  Random random{1};

  // Forward kinematics, Jacobian (when used), stacked error and per-goal errors at point.pose.
  void refresh();
  // The per-goal errors from point.error (after a method updated the error itself).
  void updateErrors();
  bool reached() const;
  bool hasBias() const { return gains.any(); }
  // Each goal's position error clamped to options.maxTargetDistance (the lecture's "too big a step", Buss's D_max).
  Eigen::VectorXd clampedError() const;
  // The lecture's control expression's second term: (I - J+ J) z with z = gains * (rest - q).
  Eigen::VectorXd restBias() const;
  // q <- q + step, clamped into the limits; then refresh().
  void moveBy(const Eigen::VectorXd& step);
  // Continuous joints back into (-pi, pi] (the same configuration, so kinematics and errors stay as they are).
  void wrapContinuousJoints();
};

}  // namespace ikplay
