// The geometric Jacobian of effectors (linear and angular rows), stacked for several goals, and its measures.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

// 6 x dof Jacobian of one effector at the pose `data` was computed for: rows 0-2 linear velocity, rows 3-5 angular
// velocity, both in world coordinates. Columns of joints that are not ancestors of the effector are zero.
Eigen::MatrixXd effectorJacobian(const Model& model, const KinematicsData& data, int effector);

// Stacked Jacobian of the enabled goals, in goal order: 3 position rows and/or 3 orientation rows each, scaled by
// sqrt(weight). One pass over each effector's ancestors. `jacobian` is resized only when its shape changes.
void stackedJacobian(const Model& model, const KinematicsData& data, const std::vector<Goal>& goals,
                     Eigen::MatrixXd& jacobian);

// The matching error vector: target minus current position, and orientationError() for orientation rows, scaled by
// sqrt(weight). A Jacobian step J dq = error moves toward the goals.
void stackedError(const KinematicsData& data, const std::vector<Goal>& goals, Eigen::VectorXd& error);

// Singular values, largest first (min(rows, cols) of them).
Eigen::VectorXd singularValues(const Eigen::MatrixXd& jacobian);
// Yoshikawa's manipulability sqrt(det(J J^T)): the product of the singular values; 0 when J has more rows than
// columns (J J^T is then singular).
double manipulability(const Eigen::MatrixXd& jacobian);
// Largest over smallest singular value; infinity when the smallest is zero.
double conditionNumber(const Eigen::MatrixXd& jacobian);

}  // namespace ikplay
