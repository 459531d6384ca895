// The planarity test: axis directions and point heights along the first revolute axis, at the zero pose.
#include "ikplay/chain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ikplay/forward_kinematics.hpp"

namespace ikplay {

std::optional<glm::dvec3> planeNormal(const Model& model) {
  KinematicsData data;
  forwardKinematics(model, std::vector<double>(model.dof(), 0.0), data);
  int first = -1;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const JointType type = model.links[i].joint.type;
    if (!model.links[i].moves()) continue;
    if (type != JointType::Revolute && type != JointType::Prismatic) return std::nullopt;
    if (type == JointType::Revolute && first < 0) first = static_cast<int>(i);
  }
  if (first < 0) return std::nullopt;
  // The joint's motion leaves its axis fixed, so the moved frame carries the world axis.
  const auto worldAxis = [&](size_t i) { return data.links[i].rotation * model.links[i].joint.axis; };
  const glm::dvec3 normal = glm::normalize(worldAxis(first));
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    if (!link.moves()) continue;
    const glm::dvec3 axis = glm::normalize(worldAxis(i));
    const bool fits = link.joint.type == JointType::Revolute ? glm::length(glm::cross(axis, normal)) <= kPlanarTolerance
                                                             : std::abs(glm::dot(axis, normal)) <= kPlanarTolerance;
    if (!fits) return std::nullopt;
  }
  const glm::dvec3 center = data.links[first].translation;
  std::vector<glm::dvec3> points;
  for (const Transform& frame : data.links) points.push_back(frame.translation);
  for (const Transform& frame : data.effectors) points.push_back(frame.translation);
  double size = 1.0;
  for (const glm::dvec3& p : points) size = std::max(size, glm::length(p - center));
  for (const glm::dvec3& p : points) {
    if (std::abs(glm::dot(p - center, normal)) > kPlanarTolerance * size) return std::nullopt;
  }
  return normal;
}

}  // namespace ikplay
