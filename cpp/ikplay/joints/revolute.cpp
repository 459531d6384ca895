// Revolute joint: rotation by the value (radians) about the unit axis through the link's frame origin.
#include <cmath>

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

Transform motion(const Joint& joint, const double* q) { return {axisAngleRotation(joint.axis, q[0]), glm::dvec3(0.0)}; }

// A rotation about an axis through the frame's origin changes only the rotation, and about z (every DH joint) it
// only mixes the first two columns: a third of the work of composing two full transforms.
void moveFrame(Transform& frame, const Joint& joint, const double* q) {
  const glm::dvec3& axis = joint.axis;
  if (axis.x == 0.0 && axis.y == 0.0) {
    const double c = std::cos(q[0]);
    const double s = axis.z * std::sin(q[0]);  // axis.z is +-1: the axis is normalised
    const glm::dvec3 x = frame.rotation[0];
    const glm::dvec3 y = frame.rotation[1];
    frame.rotation[0] = c * x + s * y;
    frame.rotation[1] = c * y - s * x;
  } else {
    frame.rotation = frame.rotation * axisAngleRotation(axis, q[0]);
  }
}

void columns(const Joint& joint, const Transform& frame, const glm::dvec3& point, JointColumn* out) {
  const glm::dvec3 axis = frame.rotation * joint.axis;
  out[0] = {glm::cross(axis, point - frame.translation), axis};
}

}  // namespace

extern const JointTypeInfo kRevoluteJoint{JointType::Revolute,    "revolute", 1,         true,    true,
                                          3.14159265358979323846, motion,     moveFrame, columns, nullptr};

}  // namespace ikplay
