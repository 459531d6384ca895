// The shared half of the velocity methods (transpose, pinv, pinv-svd, dls, sdls): a joint velocity solved from the
// Jacobian and the (clamped) error, then the lecture's control expression and an Euler step. Each method supplies
// only its velocity.
#pragma once

#include <vector>

#include "ikplay/flags.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {

class VelocityStep : public MethodStep {
 public:
  // theta <- theta + h (velocity + (I - J+ J) z), the largest joint change clamped to maxJointStep, limits applied
  // (clamped, or first pushed back through the null space); Singular when the velocity cannot be solved or vanishes.
  StepOutcome iterate(SolverContext& context) final;

 protected:
  // Whether the velocity may be solved over a planar chain's task rows (sdls may not: it reads the rows in blocks of
  // three, one per goal part).
  virtual bool overTaskRows() const { return true; }

  // The joint velocity for error `error` at Jacobian `jacobian` into `velocity` (sized to the dof); false when none
  // can be solved (singular J for the LU route, J J^T e = 0 for the transpose).
  virtual bool velocity(const SolverContext& context, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& error,
                        Eigen::VectorXd& velocity) = 0;

 private:
  bool solveWithinLimits(SolverContext& context);

  Eigen::VectorXd step_;
  Eigen::MatrixXd jacobian_;   // a planar chain's J over its plane
  Flags held_;                 // joints held at a limit in this step
  Eigen::MatrixXd masked_;     // J without the held joints' columns
  Eigen::VectorXd remaining_;  // the error less the held joints' motion
  Eigen::VectorXd heldStep_;
  Eigen::VectorXd free_;  // the step before the last masked solve
};

}  // namespace ikplay
