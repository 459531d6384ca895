// Forward kinematics two ways: the flat parent-before-child loop and the lecture's stack traversal.
#include "ikplay/forward_kinematics.hpp"

#include "ikplay/depth_first_traversal.hpp"
#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

const glm::dmat3 kNoTurn(1.0);

// The arc of link `i`: attachment transform followed by the joint's motion at its pose values.
Transform arc(const Model& model, int i, const std::vector<double>& pose) {
  const Link& link = model.links[i];
  double coupled;
  return link.moves() ? link.origin * jointMotion(link.joint, model.jointValues(link, pose.data(), coupled))
                      : link.origin;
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
    const Transform& parent = link.parent < 0 ? model.root : data.links[link.parent];
    frame.translation = parent.rotation * link.origin.translation + parent.translation;
    // Most origins only translate (every link of a chain built from offsets): nine comparisons instead of a 3 x 3
    // product per link and evaluation.
    frame.rotation = link.origin.rotation == kNoTurn ? parent.rotation : parent.rotation * link.origin.rotation;
    if (link.moves()) {
      double coupled;
      jointTypeInfo(link.joint.type).moveFrame(frame, link.joint, model.jointValues(link, pose.data(), coupled));
    }
  }
  placeEffectors(model, data);
}

void forwardKinematicsTraversal(const Model& model, const std::vector<double>& pose, KinematicsData& data) {
  data.links.resize(model.links.size());
  // The stack of transforms holds the world frame of every node on the current path, the root's at the bottom.
  std::vector<Transform> transforms{model.root};
  depthFirstTraversal(
      model,
      [&](int link) {
        transforms.push_back(transforms.back() * arc(model, link, pose));
        data.links[link] = transforms.back();
      },
      [&](int) { transforms.pop_back(); });
  placeEffectors(model, data);
}

}  // namespace ikplay
