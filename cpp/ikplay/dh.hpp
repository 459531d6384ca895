// Denavit-Hartenberg tables (standard/distal and modified/proximal, Craig), turned into ordinary trees.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ikplay/model.hpp"

namespace ikplay {

enum class DhConvention { Standard, Modified };

// The scene format's names (enum_names.hpp).
constexpr std::pair<DhConvention, const char*> kDhConventionNames[] = {
    {DhConvention::Standard, "standard"},
    {DhConvention::Modified, "modified"},
};

struct DhJoint {
  JointType type = JointType::Revolute;  // revolute: theta = q + theta; prismatic: d = q + d
  double a = 0.0;
  double alpha = 0.0;
  double d = 0.0;
  double theta = 0.0;
  std::optional<JointLimits> limits;
};

struct DhChain {
  DhConvention convention = DhConvention::Standard;
  std::vector<DhJoint> joints;
  std::optional<Transform> tool;  // fixed transform after the last joint's frame
};

// Links "link1".."linkN" (one per row) and a fixed link "tool" at the last frame (after `tool` when given), which
// carries the effector "tool". Standard: T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
// Modified: T_i = Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i), with row i holding a_{i-1}, alpha_{i-1} as Craig writes it.
// Errors name the rows as "<field>.joints[i]" and the tool as "<field>.tool".
Model modelFromDh(const DhChain& chain, const Transform& root = Transform{}, const std::string& field = "dh");

}  // namespace ikplay
