// Joint limits as flat lower/upper arrays in pose order, shared by every solver that clamps, restarts or biases.
#pragma once

#include <vector>

#include "ikplay/flags.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

struct JointBounds {
  std::vector<double> lower;  // -infinity for a joint without limits
  std::vector<double> upper;  // +infinity for a joint without limits
  Flags periodic;             // an angle and the same angle plus a whole number of turns are one configuration
};

// The model's limits; all infinite when `enforced` is false.
JointBounds jointBounds(const Model& model, bool enforced);
double clampToBounds(const JointBounds& bounds, int joint, double value);
// Like clampToBounds, but a periodic (revolute) joint's angle outside its limits first moves by the fewest whole turns
// that bring it inside (possible where the limits span more than a turn, e.g. a PUMA wrist's +-266 degrees): the same
// configuration, so a solver heading past a limit keeps going instead of being pinned at it.
double projectToBounds(const JointBounds& bounds, int joint, double value);
// The middle of each joint's limits, 0 for joints without limits.
std::vector<double> midLimitPose(const Model& model);
// Where a joint without limits still needs a range (restarts, samples): jointRange of each pose value's joint.
JointBounds samplingBounds(const Model& model);

}  // namespace ikplay
