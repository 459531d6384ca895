// What a joint type is: its articulation (the motion at its values), its Jacobian columns, its default range and
// whether it wraps. Each type is declared once, in its own file in this folder, and listed in joint_types.cpp; the
// rest of the library asks these functions and never switches on the type.
#pragma once

#include <optional>
#include <string>

#include "ikplay/model.hpp"

namespace ikplay {

// The velocity of a point (linear) and of the link (angular) per unit rate of one joint value, in world axes.
struct JointColumn {
  glm::dvec3 linear{0.0};
  glm::dvec3 angular{0.0};
};

// The most values one joint takes (a bound for workspace on the stack).
constexpr int kMaxJointValues = 3;

struct JointTypeInfo {
  JointType type;
  const char* name;  // the scene format's joint "type"
  int values;        // pose values the joint takes (0: fixed)
  bool angular;      // its values are angles (radians), else lengths (scene units)
  // The value and the value plus a whole turn are one configuration (revolute): without limits (a continuous joint)
  // solvers wrap it to (-pi, pi] and interpolation goes the short way round; with limits spanning more than a turn
  // a solver may move it by whole turns. A helical joint is not periodic: another turn is another position.
  bool periodic;
  // Where a joint without limits still needs a range (random restarts, workspace samples, sliders, a limit switched
  // on in the editor): [-defaultRange, defaultRange].
  double defaultRange;
  // The articulation: the joint's motion at `q` (`values` entries), in the link's frame after its origin.
  Transform (*motion)(const Joint& joint, const double* q);
  // frame <- frame * motion(q): forward kinematics' inner loop, which may exploit the motion's structure.
  void (*moveFrame)(Transform& frame, const Joint& joint, const double* q);
  // The columns of the geometric Jacobian for a point at `point` (world), one per value, given the link's world
  // frame after the motion (the motion leaves the joint axis fixed, so that frame carries the axis).
  void (*columns)(const Joint& joint, const Transform& frame, const glm::dvec3& point, JointColumn* out);
  // The key this type adds to the scene's joint section (helical: "pitch"), or nullptr.
  const char* parameter;
};

const JointTypeInfo& jointTypeInfo(JointType type);
const char* jointTypeName(JointType type);
std::optional<JointType> jointTypeFromName(const std::string& name);
// "revolute, prismatic, helical, fixed" for error messages and help.
std::string jointTypeNames();
// Every registered type, in the order above.
const JointTypeInfo* const* jointTypesBegin();
const JointTypeInfo* const* jointTypesEnd();

// The articulation of `joint` at `q` (jointTypeInfo(joint.type).motion).
Transform jointMotion(const Joint& joint, const double* q);

// The range solvers sample and interfaces offer for `joint`: its limits, else the type's default range.
JointLimits jointRange(const Joint& joint);

}  // namespace ikplay
