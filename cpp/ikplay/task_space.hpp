// The task directions a chain can move its goals in, for the Jacobian's figures: a planar chain cannot move an
// effector off its plane nor turn it about an in-plane axis, so those rows of the stacked Jacobian are zero, and
// counting them would make the manipulability 0 and the condition number infinite at every pose of the lecture's
// planar arms.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

struct TaskSpace {
  bool planar = false;
  std::string description;          // "the plane x-y (2 directions per position, 1 rotation about z)" or "3D"
  Eigen::MatrixXd projection;       // task rows x stacked rows, orthonormal rows: J_task = P J, inverse_task = A P^T
  std::vector<std::string> labels;  // per task row: "hand vx", "hand ωz", ...
};

// For a chain with planeNormal(model) (chain_analysis.hpp; `normal` is that value, computed once by the caller):
// each enabled goal's position rows onto the plane's two in-plane axes and its orientation rows onto the normal; for
// any other chain (nullopt) the identity with v/ω x y z labels.
TaskSpace taskSpace(const Model& model, const std::vector<Goal>& goals, const std::optional<glm::dvec3>& normal);

}  // namespace ikplay
