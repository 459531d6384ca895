// Fixed joint: no motion, no pose value; the link moves with its parent through the attachment transform alone.
#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

Transform motion(const Joint&, const double*) { return Transform{}; }
void moveFrame(Transform&, const Joint&, const double*) {}
void columns(const Joint&, const Transform&, const glm::dvec3&, JointColumn*) {}

}  // namespace

extern const JointTypeInfo kFixedJoint{JointType::Fixed, "fixed",   0,       false,  false, 0.0,
                                       motion,           moveFrame, columns, nullptr};

}  // namespace ikplay
