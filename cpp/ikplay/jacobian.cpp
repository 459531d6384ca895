// Geometric Jacobian by one walk up each effector's ancestors, and its singular-value measures.
#include "ikplay/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ikplay/joints/joint_type.hpp"
#include "ikplay/svd.hpp"

namespace ikplay {
namespace {

// Adds the linear (rows `linear`) and angular (rows `angular`) columns of every ancestor joint of `effector` to
// rows that start at zero; a negative row start skips that block. A coupled joint's column goes to its source's,
// times the multiplier (the chain rule through value = multiplier * source + offset).
void writeEffectorColumns(const Model& model, const KinematicsData& data, int effector, double scale, int linear,
                          int angular, Eigen::MatrixXd& jacobian) {
  const glm::dvec3 point = data.effectors[effector].translation;
  JointColumn columns[kMaxJointValues];
  for (int link = model.effectors[effector].link; link >= 0; link = model.links[link].parent) {
    const Link& arc = model.links[link];
    if (!arc.moves()) continue;
    jointTypeInfo(arc.joint.type).columns(arc.joint, data.links[link], point, columns);
    const int first = arc.mimic ? model.links[arc.mimic->source].poseIndex : arc.poseIndex;
    const double factor = arc.mimic ? scale * arc.mimic->multiplier : scale;
    for (int v = 0; v < std::max(arc.poseCount, 1); ++v) {
      for (int k = 0; k < 3; ++k) {
        if (linear >= 0) jacobian(linear + k, first + v) += factor * columns[v].linear[k];
        if (angular >= 0) jacobian(angular + k, first + v) += factor * columns[v].angular[k];
      }
    }
  }
}

}  // namespace

Eigen::MatrixXd effectorJacobian(const Model& model, const KinematicsData& data, int effector) {
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(6, model.dof());
  writeEffectorColumns(model, data, effector, 1.0, 0, 3, jacobian);
  return jacobian;
}

void stackedJacobian(const Model& model, const KinematicsData& data, const std::vector<Goal>& goals,
                     Eigen::MatrixXd& jacobian) {
  jacobian.resize(stackedRows(goals), model.dof());
  jacobian.setZero();
  int row = 0;
  for (const Goal& goal : goals) {
    if (!goal.enabled) continue;
    const int linear = goal.position ? row : -1;
    const int angular = goal.orientation ? row + (goal.position ? 3 : 0) : -1;
    writeEffectorColumns(model, data, goal.effector, std::sqrt(goal.weight), linear, angular, jacobian);
    row += goalRows(goal);
  }
}

void stackedError(const KinematicsData& data, const std::vector<Goal>& goals, Eigen::VectorXd& error) {
  error.resize(stackedRows(goals));
  int row = 0;
  for (const Goal& goal : goals) {
    if (!goal.enabled) continue;
    const Transform& frame = data.effectors[goal.effector];
    const double scale = std::sqrt(goal.weight);
    if (goal.position) {
      const glm::dvec3 d = *goal.position - frame.translation;
      for (int k = 0; k < 3; ++k) error[row++] = scale * d[k];
    }
    if (goal.orientation) {
      const glm::dvec3 d = orientationError(frame.rotation, *goal.orientation);
      for (int k = 0; k < 3; ++k) error[row++] = scale * d[k];
    }
  }
}

Eigen::VectorXd singularValues(const Eigen::MatrixXd& jacobian) {
  if (jacobian.size() == 0) return Eigen::VectorXd();
  return Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian).singularValues();
}

double manipulability(const Eigen::MatrixXd& jacobian) {
  if (jacobian.rows() > jacobian.cols()) return 0.0;
  return singularValues(jacobian).prod();
}

double conditionNumber(const Eigen::MatrixXd& jacobian) {
  const Eigen::VectorXd sigma = singularValues(jacobian);
  if (sigma.size() == 0 || sigma[sigma.size() - 1] == 0.0) return std::numeric_limits<double>::infinity();
  return sigma[0] / sigma[sigma.size() - 1];
}

}  // namespace ikplay
