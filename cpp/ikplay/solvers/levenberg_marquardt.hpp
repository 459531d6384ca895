// Levenberg-Marquardt iterations for the stacked goal error, with Nielsen's damping update, projected onto the joint
// limits; the workspace is allocated once so iterating does not allocate.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/solvers/joint_bounds.hpp"
#include "ikplay/solvers/solver_context.hpp"

namespace ikplay {

class LevenbergMarquardt {
 public:
  enum class Outcome {
    Accepted,  // the trial step lowered the error and was taken
    Rejected,  // it did not: damping raised, pose unchanged
    Stalled,   // the step vanished or the damping ran away: a local minimum (or the goals' best)
  };

  void resize(int rows, int dof);
  // Forget the damping (after a restart): the next iteration starts from initialDamping * max diag(J^T J).
  // Also call it whenever `point` was moved from outside.
  void reset() {
    mu_ = -1.0;
    normalCurrent_ = false;
  }
  // One trial step from `point`; on acceptance `point` moves (pose, kinematics, Jacobian and error).
  Outcome iterate(const Model& model, const std::vector<Goal>& goals, const JointBounds& bounds, double initialDamping,
                  SolverPoint& point);
  double damping() const { return mu_ < 0.0 ? 0.0 : mu_; }

 private:
  Eigen::MatrixXd normal_;    // J^T J at the point
  Eigen::VectorXd gradient_;  // J^T e at the point
  bool normalCurrent_ = false;
  Eigen::MatrixXd system_;  // the damped normal equations with the held joints taken out; then their factor
  Eigen::VectorXd rhs_;     // their right-hand side; then the step
  Eigen::VectorXd step_;
  Eigen::VectorXd image_;
  std::vector<bool> held_;  // joints held at a limit in this trial
  SolverPoint trial_;
  double mu_ = -1.0;
  double nu_ = 2.0;
};

}  // namespace ikplay
