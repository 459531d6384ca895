// Cyclic coordinate descent sweep.
#include "ikplay/solvers/cyclic_coordinate_descent.hpp"

#include <cmath>

#include "ikplay/joints/joint_type.hpp"
#include "ikplay/solvers/sweep_step.hpp"

namespace ikplay {
namespace {

bool isAncestorOrSelf(const Model& model, int ancestor, int link) {
  for (; link >= 0; link = model.links[link].parent) {
    if (link == ancestor) return true;
  }
  return false;
}

}  // namespace

void AxisAlignment::add(const glm::dvec3& axis, const glm::dvec3& from, const glm::dvec3& to, double weight) {
  // Only the components perpendicular to the axis turn.
  cosine += weight * (glm::dot(from, to) - glm::dot(axis, from) * glm::dot(axis, to));
  sine += weight * glm::dot(axis, glm::cross(from, to));
}

void AxisAlignment::addAxial(double gap, double weight) {
  axialGap += weight * gap;
  axialWeight += weight;
}

double AxisAlignment::angle(double pitch) const {
  double phi = std::atan2(sine, cosine);
  if (pitch == 0.0 || axialWeight == 0.0) return phi;
  // Minimise -(c cos phi + s sin phi) + W (pitch phi)^2 / 2 - pitch A phi; its second derivative is positive near
  // the rotation's optimum, and the quadratic term only adds to it.
  for (int i = 0; i < 20; ++i) {
    const double slope =
        cosine * std::sin(phi) - sine * std::cos(phi) + axialWeight * pitch * pitch * phi - pitch * axialGap;
    const double curvature = cosine * std::cos(phi) + sine * std::sin(phi) + axialWeight * pitch * pitch;
    if (!(curvature > 0.0)) break;
    const double change = slope / curvature;
    phi -= change;
    if (std::abs(change) < 1e-14) break;
  }
  return phi;
}

void cyclicCoordinateDescentSweep(const Model& model, const std::vector<Goal>& goals, const JointBounds& bounds,
                                  std::vector<double>& pose, KinematicsData& data) {
  for (int link = static_cast<int>(model.links.size()) - 1; link >= 0; --link) {
    const Link& arc = model.links[link];
    if (arc.poseIndex < 0) continue;
    const Transform& frame = data.links[link];
    const glm::dvec3 axis = frame.rotation * arc.joint.axis;
    AxisAlignment alignment;
    double slide = 0.0;
    double slideWeight = 0.0;
    for (const Goal& goal : goals) {
      if (!goal.enabled || !isAncestorOrSelf(model, link, model.effectors[goal.effector].link)) continue;
      const Transform& effector = data.effectors[goal.effector];
      if (goal.position) {
        alignment.add(axis, effector.translation - frame.translation, *goal.position - frame.translation, goal.weight);
        const double gap = glm::dot(*goal.position - effector.translation, axis);
        alignment.addAxial(gap, goal.weight);
        slide += goal.weight * gap;
        slideWeight += goal.weight;
      }
      if (goal.orientation) {
        const glm::dmat3 target = glm::mat3_cast(*goal.orientation);
        for (int k = 0; k < 3; ++k) alignment.add(axis, effector.rotation[k], target[k], goal.weight);
      }
    }
    double& q = pose[arc.poseIndex];
    if (jointTypeInfo(arc.joint.type).angular) {
      q = clampToBounds(bounds, arc.poseIndex, q + alignment.angle(arc.joint.pitch));
    } else if (slideWeight > 0.0) {
      q = clampToBounds(bounds, arc.poseIndex, q + slide / slideWeight);
    }
    forwardKinematics(model, pose, data);
  }
}

extern const SolverMethodInfo kCyclicCoordinateDescentMethod{
    "ccd",
    "Cyclic coordinate descent",
    "One joint at a time, leaf to root, each turned (or slid) to best align the effector with its target.",
    {},
    {false, true, true, true, false, false},
    {"limits"},
    {},
    [](const SolverContext&) -> std::unique_ptr<MethodStep> {
      return std::make_unique<SweepStep<cyclicCoordinateDescentSweep>>();
    }};

}  // namespace ikplay
