// Revolute joint: rotation by the value (radians) about the unit axis through the link's frame origin.
#include <cmath>

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

Transform motion(const Joint& joint, const double* q) { return {axisAngleRotation(joint.axis, q[0]), glm::dvec3(0.0)}; }

// A rotation about an axis through the frame's origin changes only the rotation, and about a coordinate axis (every
// DH joint turns about z; chains built from links often alternate x and y) it only mixes two columns: a third of the
// work of composing two full rotations, and no Rodrigues matrix to build.
void mixColumns(glm::dmat3& rotation, int a, int b, double c, double s) {
  const glm::dvec3 u = rotation[a];
  const glm::dvec3 v = rotation[b];
  rotation[a] = c * u + s * v;
  rotation[b] = c * v - s * u;
}

void moveFrame(Transform& frame, const Joint& joint, const double* q) {
  const glm::dvec3& axis = joint.axis;
  // The axis is normalised, so a coordinate axis has its one non-zero component at +-1.
  if (axis.x == 0.0 && axis.y == 0.0) {
    mixColumns(frame.rotation, 0, 1, std::cos(q[0]), axis.z * std::sin(q[0]));  // Rz: x' = c x + s y
  } else if (axis.y == 0.0 && axis.z == 0.0) {
    mixColumns(frame.rotation, 1, 2, std::cos(q[0]), axis.x * std::sin(q[0]));  // Rx: y' = c y + s z
  } else if (axis.x == 0.0 && axis.z == 0.0) {
    mixColumns(frame.rotation, 2, 0, std::cos(q[0]), axis.y * std::sin(q[0]));  // Ry: z' = c z + s x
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
