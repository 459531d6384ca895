// The registry of joint types: one line per type, in the order of the JointType enum.
#include <algorithm>

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {

extern const JointTypeInfo kRevoluteJoint;
extern const JointTypeInfo kPrismaticJoint;
extern const JointTypeInfo kHelicalJoint;
extern const JointTypeInfo kFixedJoint;

namespace {

const JointTypeInfo* const kJointTypes[] = {&kRevoluteJoint, &kPrismaticJoint, &kHelicalJoint, &kFixedJoint};
constexpr int kJointTypeCount = sizeof(kJointTypes) / sizeof(kJointTypes[0]);

}  // namespace

const JointTypeInfo& jointTypeInfo(JointType type) { return *kJointTypes[static_cast<int>(type)]; }

const char* jointTypeName(JointType type) { return jointTypeInfo(type).name; }

std::optional<JointType> jointTypeFromName(const std::string& name) {
  for (const JointTypeInfo* info : kJointTypes) {
    if (name == info->name) return info->type;
  }
  return std::nullopt;
}

std::string jointTypeNames() {
  std::string names;
  for (const JointTypeInfo* info : kJointTypes) names += (names.empty() ? "" : ", ") + std::string(info->name);
  return names;
}

const JointTypeInfo* const* jointTypesBegin() { return kJointTypes; }
const JointTypeInfo* const* jointTypesEnd() { return kJointTypes + kJointTypeCount; }

Transform jointMotion(const Joint& joint, const double* q) { return jointTypeInfo(joint.type).motion(joint, q); }

JointLimits jointRange(const Joint& joint) {
  if (joint.limits) return *joint.limits;
  const double range = jointTypeInfo(joint.type).defaultRange;
  return {-range, range};
}

}  // namespace ikplay
