// Structural facts about a model that lessons and figures need, decided once in the core: whether it moves in a plane.
#pragma once

#include <glm/glm.hpp>
#include <optional>

#include "ikplay/model.hpp"

namespace ikplay {

// Relative tolerance of the planarity test: axes count as parallel when the sine of the angle between them is at most
// this, points as in the plane when their distance from it is at most this times the model's size (the largest
// distance of a link origin or effector from the first revolute joint, at least 1).
constexpr double kPlanarTolerance = 1e-9;

// The unit normal of the plane a model moves in, or nullopt when it does not move in one plane. The rule:
//  - it has at least one revolute joint, and every joint that moves is revolute or prismatic;
//  - every revolute axis is parallel to the first one's, n (in world coordinates; the normal returned is n, so its
//    sign is that axis's);
//  - every prismatic axis is perpendicular to n (it slides within the plane);
//  - every link origin and every effector lies in the plane through the first revolute joint normal to n.
// Turning about axes parallel to n and sliding perpendicular to it never changes a point's height along n, so the
// rule holds at every pose if it holds at one: it is checked at the zero pose, whatever the joints' limits.
std::optional<glm::dvec3> planeNormal(const Model& model);

}  // namespace ikplay
