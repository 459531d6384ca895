// What the playground's Jacobian panel shows of a solver at its current pose: the Jacobian over the task directions,
// the inverse the method applies there, its singular values, manipulability and condition, and the velocity ellipsoid
// of the first goal with a position. Computed here, in the core's numeric code (-O3), so that the bindings only copy:
// under LTO a template instantiated in a size-optimised file can replace the solvers' copy (CMakeLists.txt).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/manipulability_ellipsoid.hpp"
#include "ikplay/solvers/ik_solver.hpp"

namespace ikplay {

struct JacobianView {
  int rows = 0;
  int cols = 0;
  std::vector<double> data;     // P J, row-major (rows x cols)
  std::vector<double> inverse;  // A P^T, row-major (cols x rows); empty for a method that applies none
  std::string inverseKind;
  Eigen::VectorXd singularValues;
  double manipulability = 0.0;
  double condition = 0.0;
  struct Ellipsoid {
    int effector = 0;
    glm::dvec3 center{0.0};
    ManipulabilityEllipsoid shape;
  };
  std::optional<Ellipsoid> ellipsoid;  // none without an enabled goal with a position
};

// `data` and `jacobian` are the caller's scratch (kept between calls so a panel's refresh does not reallocate).
JacobianView jacobianView(const IkSolver& solver, KinematicsData& data, Eigen::MatrixXd& jacobian);

}  // namespace ikplay
