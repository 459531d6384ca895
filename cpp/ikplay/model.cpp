// Building and validating the kinematic tree, and the numbering of its pose vector.
#include "ikplay/model.hpp"

#include <algorithm>
#include <cmath>

#include "ikplay/flags.hpp"
#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& problem) {
  throw InvalidInput(field + ": " + problem);
}

bool inRange(double x) { return std::isfinite(x) && std::abs(x) <= kMaxMagnitude; }

bool inRange(const glm::dvec3& v) { return inRange(v.x) && inRange(v.y) && inRange(v.z); }

constexpr const char* kRangeProblem = "must be finite and at most 1e9 in magnitude";

void checkOrigin(const Transform& origin, const std::string& field) {
  if (!inRange(origin.translation) || !inRange(origin.rotation[0]) || !inRange(origin.rotation[1]) ||
      !inRange(origin.rotation[2])) {
    fail(field, kRangeProblem);
  }
  // A non-rigid origin would silently scale or shear everything below it.
  const glm::dmat3 error = glm::transpose(origin.rotation) * origin.rotation - glm::dmat3(1.0);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      if (std::abs(error[c][r]) > 1e-6) fail(field, "rotation must be orthonormal");
    }
  }
}

}  // namespace

int Model::addLink(const std::string& name, int parent, const Transform& origin, const Joint& joint,
                   const std::string& field) {
  if (name.empty()) fail(field + ".name", "must be a non-empty string");
  if (linkNames_.count(name)) fail(field + ".name", "duplicate link name \"" + name + "\"");
  if (parent < -1 || parent >= static_cast<int>(links.size())) {
    fail(field + ".parent", "must be -1 or the index of an earlier link, got " + std::to_string(parent));
  }
  checkOrigin(origin, field + ".origin");
  const JointTypeInfo& type = jointTypeInfo(joint.type);
  Link link{name, parent, origin, joint, -1, 0, std::nullopt};
  if (!inRange(joint.axis)) fail(field + ".joint.axis", kRangeProblem);
  // Scaled by its largest component first: squaring a component below 1e-154 would lose its digits (or all of it)
  // to underflow, so any non-zero axis normalises to length 1 to rounding.
  const double largest = std::max({std::abs(joint.axis.x), std::abs(joint.axis.y), std::abs(joint.axis.z)});
  if (largest > 0.0) {
    link.joint.axis = glm::normalize(joint.axis / largest);
  } else if (type.values > 0) {
    fail(field + ".joint.axis", "must be a non-zero 3-vector");
  }
  if (!inRange(joint.pitch)) fail(field + ".joint.pitch", kRangeProblem);
  if (joint.limits) {
    if (!inRange(joint.limits->min) || !inRange(joint.limits->max)) fail(field + ".joint.limits", kRangeProblem);
    if (joint.limits->min > joint.limits->max) fail(field + ".joint.limits", "min must not exceed max");
  }
  if (!inRange(joint.value)) fail(field + ".joint.value", kRangeProblem);

  const int index = static_cast<int>(links.size());
  if (type.values > 0) {
    link.poseIndex = dof();
    link.poseCount = type.values;
    poseLinks_.insert(poseLinks_.end(), type.values, index);
  }
  links.push_back(link);
  linkNames_.emplace(name, index);
  return index;
}

int Model::addSphericalJoint(const std::string& name, int parent, const Transform& origin,
                             std::optional<JointLimits> limits, const std::string& field) {
  Joint joint;
  joint.type = JointType::Revolute;
  joint.limits = limits;
  joint.axis = {1.0, 0.0, 0.0};
  const int first = addLink(name + ".1", parent, origin, joint, field);
  joint.axis = {0.0, 1.0, 0.0};
  const int second = addLink(name + ".2", first, Transform{}, joint, field);
  joint.axis = {0.0, 0.0, 1.0};
  const int last = addLink(name, second, Transform{}, joint, field);
  complexJoints.push_back({name, "spherical", {first, second, last}});
  return last;
}

int Model::addUniversalJoint(const std::string& name, int parent, const Transform& origin, const glm::dvec3& axis1,
                             const glm::dvec3& axis2, std::optional<JointLimits> limits, const std::string& field) {
  Joint joint;
  joint.type = JointType::Revolute;
  joint.limits = limits;
  joint.axis = axis1;
  const int first = addLink(name + ".1", parent, origin, joint, field);
  joint.axis = axis2;
  const int last = addLink(name, first, Transform{}, joint, field);
  complexJoints.push_back({name, "universal", {first, last}});
  return last;
}

int Model::addEffector(const std::string& name, int link, const glm::dvec3& offset, const std::string& field) {
  if (name.empty()) fail(field + ".name", "must be a non-empty string");
  if (effectorNames_.count(name)) fail(field + ".name", "duplicate effector name \"" + name + "\"");
  if (link < 0 || link >= static_cast<int>(links.size())) {
    fail(field + ".link", "must be the index of a link, got " + std::to_string(link));
  }
  if (!inRange(offset)) fail(field + ".offset", kRangeProblem);
  const int index = static_cast<int>(effectors.size());
  effectors.push_back({name, link, offset});
  effectorNames_.emplace(name, index);
  return index;
}

void Model::coupleJoint(int link, int source, double multiplier, double offset, const std::string& field) {
  const int n = static_cast<int>(links.size());
  if (link < 0 || link >= n) fail(field, "link index " + std::to_string(link) + " out of range");
  if (source < 0 || source >= n) fail(field + ".link", "must be the index of a link, got " + std::to_string(source));
  if (source == link) fail(field + ".link", "a joint cannot follow itself");
  if (links[link].poseCount != 1) fail(field, "only a joint with one value (revolute, prismatic, helical) can follow");
  const Link& from = links[source];
  if (from.mimic) fail(field + ".link", "\"" + from.name + "\" follows another joint itself; name that one instead");
  if (from.poseCount != 1) {
    fail(field + ".link", "\"" + from.name + "\" must have a joint with one value (revolute, prismatic, helical)");
  }
  for (const Link& other : links) {
    if (other.mimic && other.mimic->source == link) {
      fail(field, "\"" + other.name + "\" follows this joint, so it cannot follow another");
    }
  }
  if (links[link].joint.limits)
    fail(field, "a joint that follows another has no limits of its own (its source's apply)");
  if (!inRange(multiplier)) fail(field + ".multiplier", kRangeProblem);
  if (!inRange(offset)) fail(field + ".offset", kRangeProblem);
  poseLinks_.erase(poseLinks_.begin() + links[link].poseIndex);
  links[link].poseIndex = -1;
  links[link].poseCount = 0;
  links[link].mimic = Mimic{source, multiplier, offset};
  ++mimics_;
  for (int i = dof() - 1; i >= 0; --i) links[poseLinks_[i]].poseIndex = i;
}

int Model::findLink(const std::string& name) const {
  const auto found = linkNames_.find(name);
  return found == linkNames_.end() ? -1 : found->second;
}

int Model::findEffector(const std::string& name) const {
  const auto found = effectorNames_.find(name);
  return found == effectorNames_.end() ? -1 : found->second;
}

Flags Model::mimicSources() const {
  Flags sources(dof(), false);
  for (const Link& link : links) {
    if (link.mimic) sources[links[link.mimic->source].poseIndex] = true;
  }
  return sources;
}

std::vector<double> Model::defaultPose() const {
  std::vector<double> pose(poseLinks_.size(), 0.0);
  for (const Link& link : links) {
    if (link.poseCount > 0) pose[link.poseIndex] = link.joint.value;
  }
  return pose;
}

void Model::orderPose(const std::vector<int>& order) {
  Flags taken(links.size(), false);
  std::vector<int> poseLinks;
  poseLinks.reserve(poseLinks_.size());
  for (int link : order) {
    if (link < 0 || link >= static_cast<int>(links.size())) {
      fail("orderPose", "link index " + std::to_string(link) + " out of range");
    }
    if (links[link].poseCount > 0 && !taken[link]) {
      taken[link] = true;
      poseLinks.insert(poseLinks.end(), links[link].poseCount, link);
    }
  }
  for (size_t i = 0; i < poseLinks_.size(); i += links[poseLinks_[i]].poseCount) {
    const int link = poseLinks_[i];
    if (!taken[link]) poseLinks.insert(poseLinks.end(), links[link].poseCount, link);
  }
  poseLinks_ = std::move(poseLinks);
  for (int i = dof() - 1; i >= 0; --i) links[poseLinks_[i]].poseIndex = i;
}

void Model::checkPose(const std::vector<double>& pose, std::string_view field) const {
  if (static_cast<int>(pose.size()) != dof()) {
    fail(std::string(field),
         "must have " + std::to_string(dof()) + " values (one per moving joint), got " + std::to_string(pose.size()));
  }
  for (size_t i = 0; i < pose.size(); ++i) {
    // The same bound as every other length and angle: beyond it FK overflows or loses all precision.
    if (!std::isfinite(pose[i]) || std::abs(pose[i]) > kMaxMagnitude) {
      fail(std::string(field) + "[" + std::to_string(i) + "]", "must be finite and at most 1e9 in magnitude");
    }
  }
}

}  // namespace ikplay
