// Interpolation between poses in joint space.
#include "ikplay/pose.hpp"

#include <cmath>

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {

std::vector<double> interpolatePose(const Model& model, const std::vector<double>& from, const std::vector<double>& to,
                                    double t) {
  model.checkPose(from, "from");
  model.checkPose(to, "to");
  if (!std::isfinite(t)) throw InvalidInput("t: must be finite");
  constexpr double kPi = 3.14159265358979323846;
  std::vector<double> pose(from.size());
  for (size_t i = 0; i < from.size(); ++i) {
    const Joint& joint = model.links[model.poseLinks()[i]].joint;
    if (jointTypeInfo(joint.type).periodic && !joint.limits) {
      // A continuous joint's angles are equal modulo 2 pi: take the difference in (-pi, pi].
      double difference = std::remainder(to[i] - from[i], 2.0 * kPi);
      if (difference <= -kPi) difference += 2.0 * kPi;
      pose[i] = from[i] + t * difference;
    } else {
      // This form returns the end points exactly at t = 0 and t = 1.
      pose[i] = (1.0 - t) * from[i] + t * to[i];
    }
  }
  return pose;
}

}  // namespace ikplay
