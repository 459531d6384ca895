// Cyclic coordinate descent sweep, O(n): each joint's change carried to the effectors it moves.
#include "ikplay/solvers/cyclic_coordinate_descent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ikplay/joints/joint_type.hpp"
#include "ikplay/solvers/sweep_step.hpp"

namespace ikplay {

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

double AxisAlignment::bestWithin(double q, double lower, double upper, double pitch, bool* optimum) const {
  if (optimum) *optimum = false;
  if (pitch != 0.0) return std::min(std::max(q + angle(pitch), lower), upper);
  const double best = std::atan2(sine, cosine);
  constexpr double kTurn = 6.283185307179586;
  constexpr double kHalfTurn = 3.141592653589793;
  // The optimum, or a whole turn from it, when inside: the objective A cos(phi - best) is largest there (staying or
  // an end cannot beat it). The turns align alike, so the nearest to q (the order below) is taken without weighing
  // them: evaluated, rounding picked among them, and a whole turn more moves a joint coupled to this one (a mimic
  // follows the value) to another configuration.
  for (double turns : {0.0, -kTurn, kTurn}) {
    const double candidate = q + best + turns;
    if (candidate >= lower && candidate <= upper) {
      if (optimum) *optimum = true;
      return candidate;
    }
  }
  // Else the better end: the one nearer the optimum around the circle (the objective falls off with that distance),
  // without trigonometry; ties go to the end nearer q. Staying does not count: from inside the limits it cannot beat
  // both ends, and a start outside must move in. (An infinite end is no distance: the other is taken.)
  if (std::isnan(best)) return std::min(std::max(q, lower), upper);
  const auto around = [&](double end) {
    double gap = (end - q) - best;
    // From inside limits less than a turn apart (each sweep's case) the gap lies within 3 half turns.
    if (std::abs(gap) > 3.0 * kHalfTurn) {
      gap = std::remainder(gap, kTurn);
    } else if (gap > kHalfTurn) {
      gap -= kTurn;
    } else if (gap < -kHalfTurn) {
      gap += kTurn;
    }
    return std::abs(gap);
  };
  const double toLower = around(lower);
  const double toUpper = around(upper);
  const bool upperNearer =
      toUpper < toLower || !(toLower == toLower) || (toUpper == toLower && std::abs(upper - q) < std::abs(lower - q));
  return upperNearer ? upper : lower;
}

void AxisAlignment::optimumTurn(double& cosineOut, double& sineOut) const {
  const double length = std::sqrt(cosine * cosine + sine * sine);
  if (length > 0.0 && length <= std::numeric_limits<double>::max()) {
    cosineOut = cosine / length;
    sineOut = sine / length;
  } else {  // nothing to align (the optimum is no turn), or the sums' squares overflow
    const double best = std::atan2(sine, cosine);
    cosineOut = std::cos(best);
    sineOut = std::sin(best);
  }
}

double overRelaxed(double before, double best, double lower, double upper) {
  return std::min(std::max(before + kSharedOverRelaxation * (best - before), lower), upper);
}

namespace {

// Per link: the enabled goals whose effector the link's joint moves.
std::vector<std::vector<int>> goalsBelow(const Model& model, const std::vector<Goal>& goals) {
  std::vector<std::vector<int>> below(model.links.size());
  for (size_t g = 0; g < goals.size(); ++g) {
    if (!goals[g].enabled) continue;
    for (int link = model.effectors[goals[g].effector].link; link >= 0; link = model.links[link].parent) {
      if (model.links[link].poseCount > 0) below[link].push_back(static_cast<int>(g));
    }
  }
  return below;
}

void sweepJoints(SolverContext& c, const std::vector<std::vector<int>>& goalsBelow, std::vector<Transform>& effectors) {
  const Model& model = c.model;
  const KinematicsData& data = c.point.data;
  const double maxStep = c.options.maxJointStep;
  effectors.resize(c.goals.size());
  for (size_t g = 0; g < c.goals.size(); ++g) effectors[g] = data.effectors[c.goals[g].effector];
  // Leaf to root: a link's own frame depends only on its ancestors, which this sweep has not moved yet, so the frame
  // forward kinematics gave before the sweep is still the link's (with coupled joints it is kept current).
  for (int link = static_cast<int>(model.links.size()) - 1; link >= 0; --link) {
    const Link& arc = model.links[link];
    if (arc.poseCount == 0 || goalsBelow[link].empty()) continue;
    const Transform& frame = data.links[link];
    const glm::dvec3 axis = frame.rotation * arc.joint.axis;
    AxisAlignment alignment;
    double slide = 0.0;
    double slideWeight = 0.0;
    for (int g : goalsBelow[link]) {
      const Goal& goal = c.goals[g];
      const Transform& effector = effectors[g];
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
    double& q = c.point.pose[arc.poseIndex];
    const double before = q;
    const bool hinge = jointTypeInfo(arc.joint.type).angular && arc.joint.pitch == 0.0;
    bool optimum = false;  // the hinge turned by the alignment's optimum
    if (jointTypeInfo(arc.joint.type).angular) {
      // The best angle within the limits and the max joint step (an interval around q).
      double lower = c.bounds.lower[arc.poseIndex];
      double upper = c.bounds.upper[arc.poseIndex];
      if (maxStep > 0.0 && q >= lower && q <= upper) {
        lower = std::max(lower, q - maxStep);
        upper = std::min(upper, q + maxStep);
      }
      q = alignment.bestWithin(q, lower, upper, arc.joint.pitch, &optimum);
      if (goalsBelow[link].size() > 1 && arc.joint.pitch == 0.0) {
        const double best = q;
        q = overRelaxed(before, q, lower, upper);
        optimum = optimum && q == best;
      }
    } else if (slideWeight > 0.0) {
      double change = slide / slideWeight;
      if (maxStep > 0.0) change = std::min(std::max(change, -maxStep), maxStep);
      q = clampToBounds(c.bounds, arc.poseIndex, q + change);
    }
    if (q == before) continue;
    if (model.hasMimics()) {
      // A coupled joint anywhere may follow this one: forward kinematics places everything (O(n) per joint).
      forwardKinematics(model, c.point.pose, c.point.data);
      for (size_t g = 0; g < c.goals.size(); ++g) effectors[g] = data.effectors[c.goals[g].effector];
      continue;
    }
    Transform moved;
    if (hinge) {
      // A hinge's displacement is the turn by q - before about its world axis through the frame's origin: one
      // rotation, whose cosine and sine are the alignment's own when the joint took its optimum.
      double cosine, sine;
      if (optimum) {
        alignment.optimumTurn(cosine, sine);
      } else {
        cosine = std::cos(q - before);
        sine = std::sin(q - before);
      }
      moved.rotation = axisAngleRotation(axis, cosine, sine);
      moved.translation = frame.translation - moved.rotation * frame.translation;
    } else {
      moved = jointDisplacement(arc, frame, before, q);
    }
    for (int g : goalsBelow[link]) effectors[g] = moved * effectors[g];
  }
}

class CyclicCoordinateDescentStep final : public SweepStep {
 public:
  explicit CyclicCoordinateDescentStep(const SolverContext& c) : goalsBelow_(goalsBelow(c.model, c.goals)) {}

 private:
  void sweep(SolverContext& c) override { sweepJoints(c, goalsBelow_, effectors_); }

  std::vector<std::vector<int>> goalsBelow_;
  std::vector<Transform> effectors_;  // each goal's effector frame, current during a sweep
};

}  // namespace

extern const SolverMethodInfo kCyclicCoordinateDescentMethod{
    "ccd",
    "Cyclic coordinate descent",
    "One joint at a time, leaf to root, each turned (or slid) toward its best alignment of the effectors with their "
    "targets, by at most the max joint step; a joint that several effectors hang from turns 1.6 times as far "
    "(over-relaxation), within its limits.",
    {},
    {false, true, true, true, false, false},
    {"limits", "maxJointStep"},
    // Turning each joint all the way to its best angle curls a limited chain into a local minimum (on the 40-joint
    // snake a third of the targets needed restarts); at most 0.3 per sweep, only a tenth did, and chains converged in
    // fewer sweeps. A sweep is cheap, so a search is judged stalled once ten sweeps remove less than 1 % of the error
    // (a restart then does better: the 4-effector tree in 5 ms went from 73 % to 88 %; no chain lost a target).
    {{"maxJointStep", 0.3}, {"stallTolerance", 0.01}},
    [](const SolverContext& c) -> std::unique_ptr<MethodStep> {
      return std::make_unique<CyclicCoordinateDescentStep>(c);
    }};

}  // namespace ikplay
