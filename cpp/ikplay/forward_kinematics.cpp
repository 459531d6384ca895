// Forward kinematics two ways: the flat parent-before-child loop and the lecture's stack traversal.
#include "ikplay/forward_kinematics.hpp"

#include <cmath>

namespace ikplay {
namespace {

// The arc of link `i`: attachment transform followed by the joint's motion at its pose value.
Transform arc(const Model& model, int i, const std::vector<double>& pose) {
  const Link& link = model.links[i];
  const double q = link.poseIndex >= 0 ? pose[link.poseIndex] : 0.0;
  return link.origin * jointMotion(link.joint, q);
}

// The flat loop's step: the parent frame times the arc, with the joint's motion applied to the product in place.
// Revolute motion turns about an axis through the frame's origin, so it changes only the rotation, and about z (every
// DH joint) it only mixes the first two columns: a third of the work of composing two full transforms.
Transform linkFrame(const Transform& parent, const Link& link, double q) {
  Transform frame = parent * link.origin;
  const glm::dvec3& axis = link.joint.axis;
  switch (link.joint.type) {
    case JointType::Revolute:
      if (axis.x == 0.0 && axis.y == 0.0) {
        const double c = std::cos(q);
        const double s = axis.z * std::sin(q);  // axis.z is +-1: the axis is normalised
        const glm::dvec3 x = frame.rotation[0];
        const glm::dvec3 y = frame.rotation[1];
        frame.rotation[0] = c * x + s * y;
        frame.rotation[1] = c * y - s * x;
      } else {
        frame.rotation = frame.rotation * axisAngleRotation(axis, q);
      }
      break;
    case JointType::Prismatic:
      frame.translation += frame.rotation * (q * axis);
      break;
    case JointType::Fixed:
      break;
  }
  return frame;
}

void placeEffectors(const Model& model, KinematicsData& data) {
  data.effectors.resize(model.effectors.size());
  for (size_t i = 0; i < model.effectors.size(); ++i) {
    const Effector& effector = model.effectors[i];
    const Transform& link = data.links[effector.link];
    data.effectors[i] = {link.rotation, transformPoint(link, effector.offset)};
  }
}

}  // namespace

Transform jointMotion(const Joint& joint, double q) {
  switch (joint.type) {
    case JointType::Revolute:
      return {axisAngleRotation(joint.axis, q), glm::dvec3(0.0)};
    case JointType::Prismatic:
      return translation(q * joint.axis);
    case JointType::Fixed:
      break;
  }
  return Transform{};
}

void forwardKinematics(const Model& model, const std::vector<double>& pose, KinematicsData& data) {
  model.checkPose(pose);
  const int n = static_cast<int>(model.links.size());
  data.links.resize(n);
  for (int i = 0; i < n; ++i) {
    const Link& link = model.links[i];
    const double q = link.poseIndex >= 0 ? pose[link.poseIndex] : 0.0;
    data.links[i] = linkFrame(link.parent < 0 ? model.root : data.links[link.parent], link, q);
  }
  placeEffectors(model, data);
}

void forwardKinematicsTraversal(const Model& model, const std::vector<double>& pose, KinematicsData& data) {
  model.checkPose(pose);
  const int n = static_cast<int>(model.links.size());
  data.links.resize(n);

  // Children of every node in one flat array (node 0 is the root, node i + 1 is link i): childStart[v] ..
  // childStart[v + 1] indexes `children`.
  std::vector<int> childStart(n + 2, 0);
  for (const Link& link : model.links) ++childStart[link.parent + 2];
  for (int v = 0; v <= n; ++v) childStart[v + 1] += childStart[v];
  std::vector<int> children(n);
  std::vector<int> fill(childStart.begin(), childStart.end() - 1);
  for (int i = 0; i < n; ++i) children[fill[model.links[i].parent + 1]++] = i;

  // The stack of transforms holds the world frame of every node on the current path; `path` holds each one's
  // node and the next child to visit.
  struct Visit {
    int node;
    int nextChild;
  };
  std::vector<Transform> transforms{model.root};
  std::vector<Visit> path{{0, childStart[0]}};
  while (!path.empty()) {
    Visit& top = path.back();
    if (top.nextChild == childStart[top.node + 1]) {
      // Every child explored: backtrack.
      transforms.pop_back();
      path.pop_back();
      continue;
    }
    const int link = children[top.nextChild++];
    const Transform world = transforms.back() * arc(model, link, pose);
    data.links[link] = world;
    transforms.push_back(world);
    path.push_back({link + 1, childStart[link + 1]});
  }
  placeEffectors(model, data);
}

}  // namespace ikplay
