#include "ikplay/solvers/jacobian_view.hpp"

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/jacobian.hpp"

namespace ikplay {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<double> rowMajorData(const RowMajor& m) { return {m.data(), m.data() + m.size()}; }

}  // namespace

JacobianView jacobianView(const IkSolver& solver, KinematicsData& data, Eigen::MatrixXd& jacobian) {
  const Model& model = solver.model();
  forwardKinematics(model, solver.pose(), data);
  stackedJacobian(model, data, solver.goals(), jacobian);
  // Over the task directions: a planar chain's J is its rows in the plane (P J), and the inverse the step applies
  // maps those rows back (A P^T), so the figures leave out the rows no pose can move.
  const TaskSpace& task = solver.taskSpace();
  const Eigen::MatrixXd taskJacobian = task.projection * jacobian;
  const AppliedInverse inverse = solver.appliedInverse(jacobian);
  JacobianView view;
  view.rows = static_cast<int>(taskJacobian.rows());
  view.cols = static_cast<int>(taskJacobian.cols());
  view.data = rowMajorData(taskJacobian);
  if (inverse.matrix.size() > 0) view.inverse = rowMajorData(inverse.matrix * task.projection.transpose());
  view.inverseKind = inverse.kind;
  view.singularValues = singularValues(taskJacobian);
  view.manipulability = manipulability(taskJacobian);
  view.condition = conditionNumber(taskJacobian);
  // The velocity ellipsoid from the effector's own (unweighted) J_v.
  for (const Goal& goal : solver.goals()) {
    if (!goal.enabled || !goal.position) continue;
    view.ellipsoid =
        JacobianView::Ellipsoid{goal.effector, data.effectors[goal.effector].translation,
                                manipulabilityEllipsoid(effectorJacobian(model, data, goal.effector).topRows(3))};
    break;
  }
  return view;
}

}  // namespace ikplay
