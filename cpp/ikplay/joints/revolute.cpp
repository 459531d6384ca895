// Revolute joint: rotation by the value (radians) about the unit axis through the link's frame origin.
#include <cmath>

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

Transform motion(const Joint& joint, const double* q) { return {axisAngleRotation(joint.axis, q[0]), glm::dvec3(0.0)}; }

// A rotation about an axis through the frame's origin changes only the rotation (turnAboutAxis: about a coordinate
// axis it mixes two columns).
void moveFrame(Transform& frame, const Joint& joint, const double* q) {
  turnAboutAxis(frame.rotation, joint.axis, std::cos(q[0]), std::sin(q[0]));
}

void columns(const Joint& joint, const Transform& frame, const glm::dvec3& point, JointColumn* out) {
  const glm::dvec3 axis = frame.rotation * joint.axis;
  out[0] = {glm::cross(axis, point - frame.translation), axis};
}

}  // namespace

extern const JointTypeInfo kRevoluteJoint{JointType::Revolute,    "revolute", 1,         true,    true,
                                          3.14159265358979323846, motion,     moveFrame, columns, nullptr};

}  // namespace ikplay
