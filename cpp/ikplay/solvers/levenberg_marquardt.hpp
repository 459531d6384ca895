// Levenberg-Marquardt iterations for the stacked goal error, with Nielsen's damping update, projected onto the joint
// limits; the workspace is allocated once so iterating does not allocate.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "ikplay/flags.hpp"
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
    gradientCurrent_ = false;
  }
  // One trial step from `point`; on acceptance `point` moves (pose, kinematics, Jacobian and error).
  Outcome iterate(const Model& model, const std::vector<Goal>& goals, const JointBounds& bounds, double initialDamping,
                  SolverPoint& point);
  double damping() const { return mu_ < 0.0 ? 0.0 : mu_; }

 private:
  // The step for the joints not held, the held ones' steps given: in joint space, (J^T J + mu I) h = J^T e (n x n);
  // in task space, h = J^T (J J^T + mu I)^-1 e (m x m, the same h), used when there are fewer goal rows than joints.
  bool solveJointSpace();
  bool solveTaskSpace(const SolverPoint& point);

  bool taskSpace_ = false;
  Eigen::MatrixXd normal_;        // J^T J at the point (joint space only)
  Eigen::VectorXd gradient_;      // J^T e at the point
  double largestDiagonal_ = 0.0;  // max diag(J^T J): the scale of the initial damping
  bool gradientCurrent_ = false;
  Eigen::MatrixXd system_;   // the damped system with the held joints taken out; then its factor
  Eigen::VectorXd rhs_;      // its right-hand side; then its solution
  Eigen::VectorXd scratch_;  // the factorization's column
  Eigen::VectorXd step_;
  Eigen::VectorXd image_;
  Flags held_;  // joints held at a limit in this trial
  // Task space: per column of J at the point, the rows [first_, end_) outside which it is zero.
  std::vector<int> first_;
  std::vector<int> end_;
  SolverPoint trial_;
  double mu_ = -1.0;
  double nu_ = 2.0;
};

}  // namespace ikplay
