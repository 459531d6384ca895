// Forward kinematics: world frames of every link and effector for a pose.
#pragma once

#include <vector>

#include "ikplay/model.hpp"

namespace ikplay {

// What forward kinematics computes, kept apart from the Model so one model serves many solves.
struct KinematicsData {
  std::vector<Transform> links;      // world frame of each link (after its joint moved)
  std::vector<Transform> effectors;  // world frame of each effector (its link's rotation, at the offset)
};

// The fast path: one loop over the parent-before-child link array. Needs a pose of model.dof() finite values
// (Model::checkPose, done where the pose entered the library); fills data.links and data.effectors.
void forwardKinematics(const Model& model, const std::vector<double>& pose, KinematicsData& data);

// The lecture's traversal: depth first with an explicit stack of transforms, pushed on the way down and popped on the
// way back up. No recursion, so a 100,000-link chain works. Gives the same result as forwardKinematics; the same
// precondition.
void forwardKinematicsTraversal(const Model& model, const std::vector<double>& pose, KinematicsData& data);

}  // namespace ikplay
