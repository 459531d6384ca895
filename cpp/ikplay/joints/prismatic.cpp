// Prismatic joint: translation by the value (scene units) along the unit axis.
#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

Transform motion(const Joint& joint, const double* q) { return translation(q[0] * joint.axis); }

void moveFrame(Transform& frame, const Joint& joint, const double* q) {
  frame.translation += frame.rotation * (q[0] * joint.axis);
}

void columns(const Joint& joint, const Transform& frame, const glm::dvec3&, JointColumn* out) {
  out[0] = {frame.rotation * joint.axis, glm::dvec3(0.0)};
}

}  // namespace

// One scene unit each way: the playground's chains are about a unit long.
extern const JointTypeInfo kPrismaticJoint{
    JointType::Prismatic, "prismatic", 1, false, false, 1.0, motion, moveFrame, columns, nullptr};

}  // namespace ikplay
