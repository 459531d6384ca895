// Pose vectors: interpolation between two poses in joint space.
#pragma once

#include <vector>

#include "ikplay/model.hpp"

namespace ikplay {

// Linear in joint space at t in [0, 1]; continuous revolute joints (no limits) go the short way round.
std::vector<double> interpolatePose(const Model& model, const std::vector<double>& from, const std::vector<double>& to,
                                    double t);

}  // namespace ikplay
