// Helical (screw) joint: rotation by the value theta (radians) about the unit axis together with the translation
// pitch * theta along it (pitch in scene units per radian). Pitch 0 is a revolute joint.
#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

Transform motion(const Joint& joint, const double* q) {
  return {axisAngleRotation(joint.axis, q[0]), joint.pitch * q[0] * joint.axis};
}

void moveFrame(Transform& frame, const Joint& joint, const double* q) {
  frame.translation += frame.rotation * (joint.pitch * q[0] * joint.axis);
  frame.rotation = frame.rotation * axisAngleRotation(joint.axis, q[0]);
}

// The screw's twist: turning about the axis moves the point by axis x r, and the joint advances pitch along it.
void columns(const Joint& joint, const Transform& frame, const glm::dvec3& point, JointColumn* out) {
  const glm::dvec3 axis = frame.rotation * joint.axis;
  out[0] = {glm::cross(axis, point - frame.translation) + joint.pitch * axis, axis};
}

}  // namespace

extern const JointTypeInfo kHelicalJoint{JointType::Helical,     "helical", 1,         true,    false,
                                         3.14159265358979323846, motion,    moveFrame, columns, "pitch"};

}  // namespace ikplay
