// Yoshikawa's velocity manipulability ellipsoid of a point: the effector velocities J_v dq for joint rates of unit
// norm, |dq| = 1. Its axes are the left singular vectors of J_v and its radii the singular values.
#pragma once

#include <Eigen/Dense>
#include <glm/glm.hpp>

namespace ikplay {

struct ManipulabilityEllipsoid {
  glm::dvec3 radii{0.0};  // largest first; zero beyond the rank of J_v (fewer than 3 joints, or a singularity)
  glm::dmat3 axes{1.0};   // column k is the unit axis of radii[k]; orthonormal and right-handed
};

// `linearJacobian`: 3 x dof, the linear-velocity rows of a point's Jacobian (effectorJacobian's rows 0-2). Any dof,
// zero included (the ellipsoid is then a point: all radii 0).
ManipulabilityEllipsoid manipulabilityEllipsoid(const Eigen::MatrixXd& linearJacobian);

}  // namespace ikplay
