// Task directions of planar and spatial chains.
#include "ikplay/task_space.hpp"

#include <cmath>

namespace ikplay {
namespace {

// Two in-plane axes for normal n, named by the world axes when the plane is a coordinate plane.
void planeAxes(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v, std::string names[3]) {
  const char* axes = "xyz";
  int normalAxis = -1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(n[k]) - 1.0) < 1e-9) normalAxis = k;
  }
  if (normalAxis >= 0) {
    const int a = (normalAxis + 1) % 3;
    const int b = (normalAxis + 2) % 3;
    u = glm::dvec3(0.0);
    v = glm::dvec3(0.0);
    u[a < b ? a : b] = 1.0;
    v[a < b ? b : a] = 1.0;
    names[0] = std::string(1, axes[a < b ? a : b]);
    names[1] = std::string(1, axes[a < b ? b : a]);
    names[2] = std::string(1, axes[normalAxis]);
    return;
  }
  const glm::dvec3 seed = std::abs(n.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
  u = glm::normalize(seed - n * glm::dot(seed, n));
  v = glm::cross(n, u);
  names[0] = "u";
  names[1] = "v";
  names[2] = "n";
}

}  // namespace

TaskSpace taskSpace(const Model& model, const std::vector<Goal>& goals, const std::optional<glm::dvec3>& normal) {
  TaskSpace space;
  const int stacked = stackedRows(goals);
  std::vector<Eigen::RowVectorXd> rows;
  const auto addRow = [&](int at, const glm::dvec3& direction, const std::string& label) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(stacked);
    for (int k = 0; k < 3; ++k) row[at + k] = direction[k];
    rows.push_back(row);
    space.labels.push_back(label);
  };
  glm::dvec3 u, v, n = normal.value_or(glm::dvec3(0.0, 0.0, 1.0));
  std::string names[3];
  planeAxes(n, u, v, names);
  const glm::dvec3 world[3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  const char* xyz[3] = {"x", "y", "z"};
  int row = 0;
  for (const Goal& goal : goals) {
    if (!goal.enabled) continue;
    const std::string& effector = model.effectors[goal.effector].name;
    if (goal.position) {
      if (normal) {
        addRow(row, u, effector + " v" + names[0]);
        addRow(row, v, effector + " v" + names[1]);
      } else {
        for (int k = 0; k < 3; ++k) addRow(row, world[k], effector + " v" + xyz[k]);
      }
      row += 3;
    }
    if (goal.orientation) {
      if (normal) {
        addRow(row, n, effector + " \u03c9" + names[2]);
      } else {
        for (int k = 0; k < 3; ++k) addRow(row, world[k], effector + " \u03c9" + xyz[k]);
      }
      row += 3;
    }
  }
  space.planar = normal.has_value();
  space.projection.resize(static_cast<Eigen::Index>(rows.size()), stacked);
  for (size_t i = 0; i < rows.size(); ++i) space.projection.row(static_cast<Eigen::Index>(i)) = rows[i];
  space.description = normal ? "the plane " + names[0] + "-" + names[1] +
                                   " the chain moves in: 2 directions per position goal, the rotation about " +
                                   names[2] + " per orientation goal"
                             : "3D: 3 directions per position goal, 3 per orientation goal";
  return space;
}

}  // namespace ikplay
