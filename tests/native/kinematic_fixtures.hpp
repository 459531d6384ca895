// Models shared by the Jacobian and solver tests: the benchmark's reference arms, planar arms and random trees.
#pragma once

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals.hpp"
#include "ikplay/model.hpp"
#include "ikplay/scene.hpp"

namespace ikplay::fixtures {

// The example from the format's specification.
inline const char* kTwoLinkArm = R"({
  "format": "ikplay-scene", "version": 1, "name": "two-link arm",
  "root": { "position": [0, 0, 0], "quaternion": [0, 0, 0, 1] },
  "links": [
    { "name": "upper", "parent": null, "origin": { "xyz": [0, 0, 0], "rpy": [0, 0, 0] },
      "joint": { "type": "revolute", "axis": [0, 0, 1], "limits": [-3.14, 3.14], "value": 0.3 } },
    { "name": "fore", "parent": "upper", "origin": { "xyz": [1, 0, 0], "rpy": [0, 0, 0] },
      "joint": { "type": "revolute", "axis": [0, 0, 1] } }
  ],
  "effectors": [ { "name": "hand", "link": "fore", "offset": [0.7, 0, 0] } ]
})";

inline Model loadRobot(const std::string& file) {
  std::ifstream in(std::string(IKPLAY_BENCH_ROBOTS_DIR) + "/" + file);
  std::stringstream text;
  text << in.rdbuf();
  return buildModel(parseScene(text.str()));
}

// A planar arm in the x-y plane: revolute joints about z, links along x, the effector "hand" at the tip.
inline Model planarArm(const std::vector<double>& lengths, bool limited = false) {
  Model model;
  int parent = -1;
  double offset = 0.0;
  for (size_t i = 0; i < lengths.size(); ++i) {
    Joint joint;
    joint.type = JointType::Revolute;
    joint.axis = {0.0, 0.0, 1.0};
    if (limited) joint.limits = JointLimits{-2.5, 2.5};
    parent = model.addLink("link" + std::to_string(i), parent, translation({offset, 0.0, 0.0}), joint);
    offset = lengths[i];
  }
  model.addEffector("hand", parent, {offset, 0.0, 0.0});
  return model;
}

// A random branching tree of revolute, prismatic and fixed joints (and helical ones when `helical`) with an effector
// on every leaf.
inline Model randomTree(std::mt19937& rng, int links, bool limited, bool helical = false) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 9);
  Model model;
  std::vector<bool> hasChild;
  for (int i = 0; i < links; ++i) {
    const int parent = i == 0 ? -1 : std::uniform_int_distribution<int>(std::max(0, i - 3), i - 1)(rng);
    Joint joint;
    const int k = kind(rng);
    joint.type = k < 7 ? JointType::Revolute : (k < 9 ? JointType::Prismatic : JointType::Fixed);
    if (helical && k >= 5 && k < 7) {
      joint.type = JointType::Helical;
      joint.pitch = 0.2 * unit(rng);
    }
    joint.axis = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    if (limited && joint.type != JointType::Fixed) joint.limits = JointLimits{-2.0, 2.0};
    const Transform origin =
        fromXyzRpy({0.3 * unit(rng), 0.3 * unit(rng), 0.3 + 0.2 * unit(rng)}, {unit(rng), unit(rng), unit(rng)});
    model.addLink("l" + std::to_string(i), parent, origin, joint);
    hasChild.push_back(false);
    if (parent >= 0) hasChild[parent] = true;
  }
  for (int i = 0; i < links; ++i) {
    if (!hasChild[i]) model.addEffector("e" + std::to_string(i), i, {0.1, 0.05, 0.2});
  }
  return model;
}

// Uniform within each joint's limits, or within [-range, range] for joints without limits.
inline std::vector<double> randomPose(const Model& model, std::mt19937& rng, double range = 3.14159) {
  std::vector<double> pose(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.links[model.poseLinks()[i]].joint.limits;
    const double low = limits ? limits->min : -range;
    const double high = limits ? limits->max : range;
    pose[i] = std::uniform_real_distribution<double>(low, high)(rng);
  }
  return pose;
}

// Goals at the effectors' frames in `pose`: reachable by construction.
inline std::vector<Goal> goalsAt(const Model& model, const std::vector<double>& pose, bool orientation) {
  KinematicsData data;
  forwardKinematics(model, pose, data);
  std::vector<Goal> goals;
  for (int e = 0; e < static_cast<int>(model.effectors.size()); ++e) {
    Goal goal;
    goal.effector = e;
    goal.position = data.effectors[e].translation;
    if (orientation) goal.orientation = quaternionFromRotation(data.effectors[e].rotation);
    goals.push_back(goal);
  }
  return goals;
}

}  // namespace ikplay::fixtures
