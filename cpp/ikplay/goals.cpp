// Goal validation and the errors between effectors and their goals.
#include "ikplay/goals.hpp"

#include <cmath>

namespace ikplay {
namespace {

bool finiteAndBounded(double value) { return std::isfinite(value) && std::abs(value) <= kMaxMagnitude; }

}  // namespace

int goalRows(const Goal& goal) {
  if (!goal.enabled) return 0;
  return (goal.position ? 3 : 0) + (goal.orientation ? 3 : 0);
}

int stackedRows(const std::vector<Goal>& goals) {
  int rows = 0;
  for (const Goal& goal : goals) rows += goalRows(goal);
  return rows;
}

namespace {

// What is wrong with a goal, found without making any text: the message and its field are made only for a goal that
// is refused (goalMessage), so checking the goals of every target of a loop builds no strings.
enum class GoalProblem { None, Effector, Parts, Position, Quaternion, QuaternionLength, Weight };

// Checks `goal` and normalises its quaternion (before the weight is looked at, as the messages' order has it).
GoalProblem goalProblem(const Model& model, Goal& goal) {
  if (goal.effector < 0 || goal.effector >= static_cast<int>(model.effectors.size())) return GoalProblem::Effector;
  if (!goal.position && !goal.orientation) return GoalProblem::Parts;
  if (goal.position) {
    for (int k = 0; k < 3; ++k) {
      if (!finiteAndBounded((*goal.position)[k])) return GoalProblem::Position;
    }
  }
  if (goal.orientation) {
    glm::dquat& q = *goal.orientation;
    for (int k = 0; k < 4; ++k) {
      if (!finiteAndBounded(q[k])) return GoalProblem::Quaternion;
    }
    const double length = glm::length(q);
    if (!(length > 1e-12)) return GoalProblem::QuaternionLength;
    q = q / length;
  }
  if (!std::isfinite(goal.weight) || goal.weight < 0.0 || goal.weight > kMaxMagnitude) return GoalProblem::Weight;
  return GoalProblem::None;
}

// The message after the goal's path ("targets[3]"): ".effector: no effector with index 7".
std::string goalMessage(GoalProblem problem, const Goal& goal) {
  switch (problem) {
    case GoalProblem::Effector:
      return ".effector: no effector with index " + std::to_string(goal.effector);
    case GoalProblem::Parts:
      return ": needs a position or a quaternion";
    case GoalProblem::Position:
      return ".position: must hold finite numbers of magnitude at most 1e9";
    case GoalProblem::Quaternion:
      return ".quaternion: must hold finite numbers";
    case GoalProblem::QuaternionLength:
      return ".quaternion: must have non-zero length";
    case GoalProblem::Weight:
      return ".weight: must be a finite number >= 0";
    case GoalProblem::None:
      break;
  }
  return {};
}

}  // namespace

void checkGoal(const Model& model, Goal& goal, std::string_view path) {
  const GoalProblem problem = goalProblem(model, goal);
  if (problem != GoalProblem::None) throw InvalidInput(std::string(path) + goalMessage(problem, goal));
}

void checkGoals(const Model& model, std::vector<Goal>& goals, std::string_view field) {
  for (size_t i = 0; i < goals.size(); ++i) {
    const GoalProblem problem = goalProblem(model, goals[i]);
    if (problem != GoalProblem::None) {
      throw InvalidInput(std::string(field) + "[" + std::to_string(i) + "]" + goalMessage(problem, goals[i]));
    }
  }
}

glm::dvec3 orientationError(const glm::dmat3& current, const glm::dquat& target) {
  glm::dquat difference = target * glm::conjugate(quaternionFromRotation(current));
  if (difference.w < 0.0) difference = -difference;  // the short way round
  const glm::dvec3 v(difference.x, difference.y, difference.z);
  const double sine = glm::length(v);
  if (sine < 1e-300) return glm::dvec3(0.0);
  // atan2 keeps full precision for tiny angles, where acos(w) would not.
  return v * (2.0 * std::atan2(sine, difference.w) / sine);
}

GoalError goalError(const KinematicsData& data, const Goal& goal) {
  const Transform& frame = data.effectors[goal.effector];
  GoalError error;
  if (goal.position) error.position = glm::length(*goal.position - frame.translation);
  if (goal.orientation) error.orientation = glm::length(orientationError(frame.rotation, *goal.orientation));
  return error;
}

std::vector<GoalError> goalErrors(const KinematicsData& data, const std::vector<Goal>& goals) {
  std::vector<GoalError> errors;
  errors.reserve(goals.size());
  for (const Goal& goal : goals) errors.push_back(goalError(data, goal));
  return errors;
}

bool goalsReached(const std::vector<GoalError>& errors, const std::vector<Goal>& goals, double positionTolerance,
                  double orientationTolerance) {
  for (size_t i = 0; i < goals.size(); ++i) {
    if (!goals[i].enabled) continue;
    if (errors[i].position > positionTolerance || errors[i].orientation > orientationTolerance) return false;
  }
  return true;
}

}  // namespace ikplay
