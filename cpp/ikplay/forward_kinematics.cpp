// Forward kinematics two ways: the flat parent-before-child loop and the lecture's stack traversal.
#include "ikplay/forward_kinematics.hpp"

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

// The arc of link `i`: attachment transform followed by the joint's motion at its pose values.
Transform arc(const Model& model, int i, const std::vector<double>& pose) {
  const Link& link = model.links[i];
  return link.poseCount > 0 ? link.origin * jointMotion(link.joint, &pose[link.poseIndex]) : link.origin;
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

void forwardKinematics(const Model& model, const std::vector<double>& pose, KinematicsData& data) {
  const int n = static_cast<int>(model.links.size());
  data.links.resize(n);
  for (int i = 0; i < n; ++i) {
    const Link& link = model.links[i];
    Transform& frame = data.links[i];
    frame = (link.parent < 0 ? model.root : data.links[link.parent]) * link.origin;
    if (link.poseCount > 0) jointTypeInfo(link.joint.type).moveFrame(frame, link.joint, &pose[link.poseIndex]);
  }
  placeEffectors(model, data);
}

void forwardKinematicsTraversal(const Model& model, const std::vector<double>& pose, KinematicsData& data) {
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
