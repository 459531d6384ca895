// The reachable workspace sampled by forward kinematics, and the estimate of its dextrous part (the points an
// effector reaches in nearly every orientation).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "ikplay/model.hpp"

namespace ikplay {

// Sample-major: sample s of effector e is entry s * effectors + e.
struct WorkspaceSamples {
  int effectors = 0;
  std::vector<glm::dvec3> points;      // the effector's position (world)
  std::vector<glm::dvec3> directions;  // its tool direction: the unit effector offset, or the link's z axis without
                                       // one, turned into the world
};

// `count` poses uniform within each joint's jointRange (its limits, else its type's default range), from a
// std::mt19937 seeded with `seed`: the same seed gives the same samples. Throws InvalidInput ("count: ...") when count
// is negative or above kMaxWorkspaceSamples.
constexpr int kMaxWorkspaceSamples = 1000000;
WorkspaceSamples sampleWorkspace(const Model& model, int count, std::uint32_t seed);

// Per sample, 1 when its cell counts as dextrous. The samples are binned in cubic cells of the workspace, per
// effector, and a cell counts when its samples' tool directions cover nearly every direction:
//  - a planar model (planeNormal): cells of reach / 8, directions in 12 sectors of the plane, 10 of them needed;
//  - otherwise: cells of reach / 5, directions to the nearest of 14 (the 6 axes and 8 diagonals), 12 needed;
// where reach is the largest distance of a sample from the root (at least 1e-9). An estimate whose quality grows with
// the samples per cell.
std::vector<std::uint8_t> dextrousMask(const Model& model, const WorkspaceSamples& samples);

}  // namespace ikplay
