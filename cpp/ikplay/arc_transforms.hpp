// The factors of the lecture's forward-kinematics product for a pose: per arc its attachment A (the link's origin),
// its articulation J (the joint's motion at its values) and their product A J, with the world frame it leads to.
#pragma once

#include <vector>

#include "ikplay/forward_kinematics.hpp"

namespace ikplay {

struct ArcTransform {
  Transform attachment;    // A_i: the link's origin, fixed
  Transform articulation;  // J_i(q): identity for a fixed joint
  Transform arc;           // A_i J_i(q)
};

// What arcTransforms fills: one arc per link (link order) and the world frames forwardKinematics gives, so
// root * arcs[first] * ... * arcs[i] along the path to link i equals frames.links[i].
struct ArcData {
  std::vector<ArcTransform> arcs;
  KinematicsData frames;
};

// Needs a pose of model.dof() finite values (Model::checkPose); resizes `data` to the model.
void arcTransforms(const Model& model, const std::vector<double>& pose, ArcData& data);

}  // namespace ikplay
