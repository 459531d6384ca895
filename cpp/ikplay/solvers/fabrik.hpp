// FABRIK (Aristidou and Lasenby 2011) for position goals: a forward and backward pass over the joint positions of
// each goal's chain, then the joint values fitted to the new positions root to leaf.
#pragma once

#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/solvers/joint_bounds.hpp"

namespace ikplay {

// One iteration for every enabled position goal in turn. Joints are general axes, not ball joints, so the points
// FABRIK finds are then approached by turning (or sliding) each joint, root first, to best place the points after
// it (the CCD alignment), within `bounds`. `data` holds the kinematics of `pose` before and after.
void fabrikIteration(const Model& model, const std::vector<Goal>& goals, const JointBounds& bounds,
                     std::vector<double>& pose, KinematicsData& data);

}  // namespace ikplay
