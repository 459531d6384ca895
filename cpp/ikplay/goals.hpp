// IK goals: what an effector should reach (a position, an orientation or both, with a weight), and their errors.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/model.hpp"

namespace ikplay {

struct Goal {
  int effector = 0;                       // index into Model::effectors
  std::optional<glm::dvec3> position;     // world coordinates
  std::optional<glm::dquat> orientation;  // world orientation of the effector frame (unit quaternion)
  double weight = 1.0;                    // least-squares weight: its rows are scaled by sqrt(weight)
  bool enabled = true;                    // a disabled goal contributes no rows and never blocks convergence
};

// How far an effector is from its goal: distance in scene units, angle in radians (0 for an absent part).
struct GoalError {
  double position = 0.0;
  double orientation = 0.0;
};

// Rows the goal adds to the stacked Jacobian: 3 for position, 3 for orientation, 0 when disabled.
int goalRows(const Goal& goal);
int stackedRows(const std::vector<Goal>& goals);

// Throws InvalidInput naming `field` ("targets[1].effector: ...") for an unknown effector, a non-finite or huge
// number, a zero-length quaternion, a negative or non-finite weight. Normalises the quaternions. Builds no text unless
// it throws (it runs for every target of a solve loop).
void checkGoals(const Model& model, std::vector<Goal>& goals, std::string_view field = "targets");
// The same for one goal, named `path` ("targets[3]").
void checkGoal(const Model& model, Goal& goal, std::string_view path);

// Rotation vector (axis times angle, world frame) that turns `current` into `target`: log(R_target R_current^T).
glm::dvec3 orientationError(const glm::dmat3& current, const glm::dquat& target);

GoalError goalError(const KinematicsData& data, const Goal& goal);
std::vector<GoalError> goalErrors(const KinematicsData& data, const std::vector<Goal>& goals);
// True when every enabled goal is within both tolerances.
bool goalsReached(const std::vector<GoalError>& errors, const std::vector<Goal>& goals, double positionTolerance,
                  double orientationTolerance);

}  // namespace ikplay
