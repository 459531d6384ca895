// Reach bounds, the plane test and the stationary-pointing test behind `unreachable`.
#include "ikplay/solvers/reach_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ikplay/chain_analysis.hpp"
#include "ikplay/joints/joint_type.hpp"
#include "ikplay/number_text.hpp"
#include "ikplay/solvers/analytic_two_link.hpp"

namespace ikplay {
namespace {}  // namespace

ReachEvidence::ReachEvidence(const Model& model) : model_(&model) {
  KinematicsData data;
  const std::vector<double> zero(model.dof(), 0.0);
  forwardKinematics(model, zero, data);
  const std::optional<glm::dvec3> normal = ikplay::planeNormal(model);
  planar_ = normal.has_value();
  if (planar_) normal_ = *normal;
  for (int e = 0; e < static_cast<int>(model.effectors.size()); ++e) {
    Chain chain;
    const Effector& effector = model.effectors[e];
    // Walk up from the effector: each moving joint's frame origin lies on its axis, so a revolute joint turns the
    // part below it about a point and keeps the distance from there to the next joint below.
    glm::dvec3 below = data.effectors[e].translation;
    for (int link = effector.link; link >= 0; link = model.links[link].parent) {
      const Link& arc = model.links[link];
      if (!arc.moves()) continue;
      const glm::dvec3 origin = data.links[link].translation;
      chain.reach += glm::length(below - origin);
      if (!jointTypeInfo(arc.joint.type).angular || arc.joint.pitch != 0.0) {
        // A slide adds its largest travel (for a screw: pitch times the largest angle), counted from the zero pose.
        if (!arc.joint.limits) {
          chain.reach = std::numeric_limits<double>::infinity();
        } else {
          const double scale = jointTypeInfo(arc.joint.type).angular ? std::abs(arc.joint.pitch) : 1.0;
          chain.reach += scale * std::max(std::abs(arc.joint.limits->min), std::abs(arc.joint.limits->max));
        }
      }
      below = origin;
      chain.baseLink = link;
      chain.base = origin;
    }
    if (const std::optional<TwoLinkArm> arm = detectTwoLinkArm(model, e)) {
      chain.base = arm->origin;
      chain.reach = arm->l1 + arm->l2;
      chain.innerRadius = std::abs(arm->l1 - arm->l2);
    }
    chains_.push_back(chain);
    heights_.push_back(planar_ ? glm::dot(normal_, data.effectors[e].translation) : 0.0);
  }
}

double ReachEvidence::largestReach() const {
  double largest = 0.0;
  for (const Chain& chain : chains_) {
    if (std::isfinite(chain.reach)) largest = std::max(largest, chain.reach);
  }
  return largest > 0.0 ? largest : 1.0;
}

std::string ReachEvidence::beyondReach(const std::vector<Goal>& goals, double tolerance) const {
  for (size_t i = 0; i < goals.size(); ++i) {
    const Goal& goal = goals[i];
    if (!goal.enabled || !goal.position) continue;
    const Chain& chain = chains_[goal.effector];
    const double distance = glm::length(*goal.position - chain.base);
    if (chain.baseLink >= 0 && distance > chain.reach + tolerance) {
      return "target " + std::to_string(i) + " is " + numberText(distance) +
             " from the chain's first joint, beyond its reach " + numberText(chain.reach);
    }
    if (chain.innerRadius >= 0.0 && distance < chain.innerRadius - tolerance) {
      return "target " + std::to_string(i) + " is inside the two-link arm's inner circle (radius " +
             numberText(chain.innerRadius) + ")";
    }
    if (planar_) {
      const double off = std::abs(glm::dot(normal_, *goal.position) - heights_[goal.effector]);
      if (off > tolerance) {
        return "target " + std::to_string(i) + " is " + numberText(off) + " off the plane the chain moves in";
      }
    }
  }
  return {};
}

std::string ReachEvidence::stationaryPointingAt(const std::vector<Goal>& goals, const SolverPoint& point,
                                                const std::vector<GoalError>& errors, double tolerance) const {
  if (point.error.size() == 0 || point.jacobian.rows() != point.error.size()) return {};
  const double gradient = (point.jacobian.transpose() * point.error).norm();
  if (gradient > 1e-3 * point.jacobian.norm() * point.error.norm()) return {};
  for (size_t i = 0; i < goals.size(); ++i) {
    const Goal& goal = goals[i];
    if (!goal.enabled || !goal.position || errors[i].position <= tolerance) continue;
    const Chain& chain = chains_[goal.effector];
    if (chain.baseLink < 0) return {};
    const glm::dvec3 base = point.data.links[chain.baseLink].translation;
    const glm::dvec3 tip = point.data.effectors[goal.effector].translation;
    const glm::dvec3 toTarget = *goal.position - base;
    const double reach = glm::length(tip - base);
    if (glm::length(toTarget) <= reach) return {};
    const glm::dvec3 line = toTarget / glm::length(toTarget);
    // Stretched toward the target: every moving joint of the chain on the line from the base to the tip, in order.
    // A chain folded back along the line is stationary too, but shorter than it can be; so is a tree whose goals
    // pull against each other, which proves nothing.
    const double slack = 1e-6 * (reach + 1.0);
    if (glm::length(tip - base - line * reach) > slack) return {};
    double along = reach;
    for (int link = model_->effectors[goal.effector].link; link >= 0; link = model_->links[link].parent) {
      if (!model_->links[link].moves()) continue;
      const glm::dvec3 p = point.data.links[link].translation - base;
      const double t = glm::dot(p, line);
      if (glm::length(p - line * t) > slack || t > along + slack || t < -slack) return {};
      along = t;
    }
  }
  return "the error's gradient vanishes with the arm stretched toward the target: no pose does better";
}

}  // namespace ikplay
