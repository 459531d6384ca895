// The lecture's closed-form IK of the planar two-link arm: reachability annulus, both elbow solutions, and the
// nearest reachable point outside the annulus.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "ikplay/model.hpp"

namespace ikplay {

// The arm's geometry, measured from the model at the zero pose.
struct TwoLinkArm {
  int effector = 0;
  glm::dvec3 origin{0.0};           // on the first joint's axis, in the plane of motion
  glm::dvec3 axis{0.0, 0.0, 1.0};   // the first joint's axis (world)
  glm::dvec3 xAxis{1.0, 0.0, 0.0};  // in the plane: toward the second joint at the zero pose
  double l1 = 0.0;                  // first joint axis to second joint axis
  double l2 = 0.0;                  // second joint axis to the effector
  double elbowOffset = 0.0;         // angle of the second link relative to the first at the zero pose
  double secondSign = 1.0;          // -1 when the second axis points opposite to the first
  int firstIndex = 0;               // pose index of the first joint (the other is the second)
};

// The arm when the model has exactly two revolute joints with parallel axes, the second a descendant of the first
// and the effector of the second; nullopt otherwise.
std::optional<TwoLinkArm> detectTwoLinkArm(const Model& model, int effector);

struct TwoLinkSolution {
  bool reachable = false;                    // |L1 - L2| <= r <= L1 + L2 and the target lies in the plane of motion
  std::array<std::vector<double>, 2> poses;  // elbow one way, the other (equal at the annulus' edges)
  glm::dvec3 reached{0.0};                   // the target, or the nearest reachable point when unreachable
};

TwoLinkSolution solveTwoLinkArm(const TwoLinkArm& arm, const glm::dvec3& target);

}  // namespace ikplay
