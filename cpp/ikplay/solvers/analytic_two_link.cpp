// Closed-form two-link IK (lecture): the cosine rule for the elbow, both signs, nearest point when unreachable.
#include "ikplay/solvers/analytic_two_link.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/solvers/solver_method.hpp"

namespace ikplay {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool isAncestorOrSelf(const Model& model, int ancestor, int link) {
  for (; link >= 0; link = model.links[link].parent) {
    if (link == ancestor) return true;
  }
  return false;
}

glm::dvec3 inPlane(const glm::dvec3& v, const glm::dvec3& axis) { return v - axis * glm::dot(axis, v); }

double wrapAngle(double angle) { return std::remainder(angle, 2.0 * kPi); }

}  // namespace

std::optional<TwoLinkArm> detectTwoLinkArm(const Model& model, int effector) {
  // A coupled joint moves the arm too: the closed form does not know it.
  if (model.dof() != 2 || model.hasMimics()) return std::nullopt;
  if (effector < 0 || effector >= static_cast<int>(model.effectors.size())) return std::nullopt;
  int first = model.poseLinks()[0];
  int second = model.poseLinks()[1];
  if (isAncestorOrSelf(model, second, first)) std::swap(first, second);
  const int effectorLink = model.effectors[effector].link;
  if (!isAncestorOrSelf(model, first, second) || !isAncestorOrSelf(model, second, effectorLink)) return std::nullopt;
  if (model.links[first].joint.type != JointType::Revolute || model.links[second].joint.type != JointType::Revolute) {
    return std::nullopt;
  }
  KinematicsData data;
  forwardKinematics(model, std::vector<double>(2, 0.0), data);
  const glm::dvec3 axis = data.links[first].rotation * model.links[first].joint.axis;
  const glm::dvec3 axis2 = data.links[second].rotation * model.links[second].joint.axis;
  if (glm::length(glm::cross(axis, axis2)) > 1e-9) return std::nullopt;
  const glm::dvec3 o1 = data.links[first].translation;
  const glm::dvec3 o2 = data.links[second].translation;
  const glm::dvec3 tip = data.effectors[effector].translation;
  const glm::dvec3 d1 = inPlane(o2 - o1, axis);
  const glm::dvec3 d2 = inPlane(tip - o2, axis);
  TwoLinkArm arm;
  arm.effector = effector;
  arm.l1 = glm::length(d1);
  arm.l2 = glm::length(d2);
  if (arm.l1 < 1e-12 || arm.l2 < 1e-12) return std::nullopt;
  arm.axis = axis;
  arm.origin = o1 + axis * glm::dot(axis, tip - o1);
  arm.xAxis = d1 / arm.l1;
  arm.elbowOffset = std::atan2(glm::dot(axis, glm::cross(d1, d2)), glm::dot(d1, d2));
  arm.secondSign = glm::dot(axis, axis2) > 0.0 ? 1.0 : -1.0;
  // Pose index order may differ from the chain order.
  arm.firstIndex = model.links[first].poseIndex;
  return arm;
}

TwoLinkSolution solveTwoLinkArm(const TwoLinkArm& arm, const glm::dvec3& target) {
  const glm::dvec3 yAxis = glm::cross(arm.axis, arm.xAxis);
  const glm::dvec3 planar = inPlane(target - arm.origin, arm.axis);
  double x = glm::dot(planar, arm.xAxis);
  double y = glm::dot(planar, yAxis);
  const double r = std::hypot(x, y);
  const double inner = std::abs(arm.l1 - arm.l2);
  const double outer = arm.l1 + arm.l2;
  const double slack = 1e-12 * outer;
  TwoLinkSolution solution;
  solution.reachable =
      r >= inner - slack && r <= outer + slack && std::abs(glm::dot(target - arm.origin, arm.axis)) <= slack;
  // The nearest reachable point lies in the plane, on the ray toward the target, at a radius inside the annulus.
  const double reach = std::clamp(r, inner, outer);
  if (r > 0.0) {
    x *= reach / r;
    y *= reach / r;
  } else {
    x = reach;
  }
  solution.reached = arm.origin + arm.xAxis * x + yAxis * y;
  // Cosine rule for the elbow angle; atan2 for the shoulder keeps precision at the annulus' edges.
  const double cosine =
      std::clamp((x * x + y * y - arm.l1 * arm.l1 - arm.l2 * arm.l2) / (2.0 * arm.l1 * arm.l2), -1.0, 1.0);
  for (int elbow = 0; elbow < 2; ++elbow) {
    const double theta2 = (elbow == 0 ? 1.0 : -1.0) * std::acos(cosine);
    const double theta1 = std::atan2(y, x) - std::atan2(arm.l2 * std::sin(theta2), arm.l1 + arm.l2 * std::cos(theta2));
    std::vector<double> pose(2);
    pose[arm.firstIndex] = wrapAngle(theta1);
    pose[1 - arm.firstIndex] = wrapAngle(arm.secondSign * (theta2 - arm.elbowOffset));
    solution.poses[elbow] = pose;
  }
  return solution;
}

namespace {

// The lecture's closed form: one iteration gives the first elbow (the other in `solutions`), or, for a target
// outside the annulus or off the plane, the pose that reaches the nearest reachable point.
class TwoLinkStep final : public MethodStep {
 public:
  TwoLinkStep(TwoLinkArm arm, int goal) : arm_(arm), goal_(goal) {}

  StepOutcome iterate(SolverContext& c) override {
    const TwoLinkSolution solution = solveTwoLinkArm(arm_, *c.goals[goal_].position);
    solutions_.assign(solution.poses.begin(), solution.poses.end());
    nearest_.clear();
    if (!solution.reachable) nearest_ = {solution.reached.x, solution.reached.y, solution.reached.z};
    c.point.pose = solution.poses[0];
    c.refresh();
    return solution.reachable ? StepOutcome::Moved : StepOutcome::Unreachable;
  }
  void reset(SolverContext&) override {
    solutions_.clear();
    nearest_.clear();
  }
  void describe(SolveResult& result) const override {
    result.solutions = solutions_;
    result.nearestReachable = nearest_;
  }

 private:
  TwoLinkArm arm_;
  int goal_;
  std::vector<std::vector<double>> solutions_;
  std::vector<double> nearest_;
};

// The index of the one enabled goal, or -1 when there is not exactly one.
int onlyEnabledGoal(const std::vector<Goal>& goals) {
  int enabled = 0;
  int goal = -1;
  for (size_t i = 0; i < goals.size(); ++i) {
    if (!goals[i].enabled) continue;
    ++enabled;
    goal = static_cast<int>(i);
  }
  return enabled == 1 ? goal : -1;
}

void checkTwoLinkProblem(const Model& model, const std::vector<Goal>& goals) {
  const int goal = onlyEnabledGoal(goals);
  if (goal < 0) throw InvalidInput("targets: analytic2 needs exactly one enabled target");
  if (!detectTwoLinkArm(model, goals[goal].effector)) {
    throw InvalidInput("solver.method: analytic2 needs a planar two-link arm (two revolute joints with parallel axes)");
  }
}

std::unique_ptr<MethodStep> createTwoLinkStep(const SolverContext& c) {
  const int goal = onlyEnabledGoal(c.goals);
  return std::make_unique<TwoLinkStep>(*detectTwoLinkArm(c.model, c.goals[goal].effector), goal);
}

}  // namespace

extern const SolverMethodInfo kAnalyticTwoLinkMethod{
    "analytic2",
    "Analytic two-link (closed form)",
    "The lecture's closed form for a planar two-link arm: the reachability annulus and both elbow solutions at once.",
    {R"(\cos(\pi - \theta_2) = \dfrac{L_1^2 + L_2^2 - (X^2 + Y^2)}{2L_1L_2})"},
    {false, false, false, false, false, false},
    {},
    {},
    createTwoLinkStep,
    checkTwoLinkProblem};

}  // namespace ikplay
