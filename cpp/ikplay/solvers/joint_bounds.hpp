// Joint limits as flat lower/upper arrays in pose order, shared by every solver that clamps, restarts or biases.
#pragma once

#include <vector>

#include "ikplay/model.hpp"

namespace ikplay {

struct JointBounds {
  std::vector<double> lower;  // -infinity for a joint without limits
  std::vector<double> upper;  // +infinity for a joint without limits
};

// The model's limits; all infinite when `enforced` is false.
JointBounds jointBounds(const Model& model, bool enforced);
double clampToBounds(const JointBounds& bounds, int joint, double value);
// The middle of each joint's limits, 0 for joints without limits.
std::vector<double> midLimitPose(const Model& model);

}  // namespace ikplay
