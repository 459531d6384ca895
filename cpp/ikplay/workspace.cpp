// Workspace sampling by the core's forward kinematics, and the direction-coverage estimate of the dextrous part.
#include "ikplay/workspace.hpp"

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <random>
#include <string>
#include <unordered_map>

#include "ikplay/chain_analysis.hpp"
#include "ikplay/forward_kinematics.hpp"
#include "ikplay/joints/joint_type.hpp"

namespace ikplay {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The 14 directions of the spatial estimate: the 6 axes, then the 8 diagonals.
std::array<glm::dvec3, 14> spatialDirections() {
  std::array<glm::dvec3, 14> directions;
  int k = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      glm::dvec3 d(0.0);
      d[axis] = sign;
      directions[k++] = d;
    }
  }
  for (double x : {-1.0, 1.0}) {
    for (double y : {-1.0, 1.0}) {
      for (double z : {-1.0, 1.0}) directions[k++] = glm::dvec3(x, y, z) / std::sqrt(3.0);
    }
  }
  return directions;
}

struct CellKey {
  int effector;
  std::int64_t x, y, z;
  bool operator==(const CellKey& o) const { return effector == o.effector && x == o.x && y == o.y && z == o.z; }
};

struct CellHash {
  size_t operator()(const CellKey& k) const {
    size_t h = std::hash<std::int64_t>()(k.x);
    for (std::int64_t v : {k.y, k.z, static_cast<std::int64_t>(k.effector)}) {
      h ^= std::hash<std::int64_t>()(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return h;
  }
};

}  // namespace

WorkspaceSamples sampleWorkspace(const Model& model, int count, std::uint32_t seed) {
  const int ne = static_cast<int>(model.effectors.size());
  // Each sample holds a point and a direction per effector: the bound is on points, so memory stays bounded.
  const int most = kMaxWorkspaceSamples / std::max(ne, 1);
  if (count < 0 || count > most) {
    const std::string over =
        ne > 1 ? " (" + std::to_string(kMaxWorkspaceSamples) + " points over " + std::to_string(ne) + " effectors)"
               : "";
    throw InvalidInput("count: must be 0 to " + std::to_string(most) + over + ", got " + std::to_string(count));
  }
  std::vector<JointLimits> ranges;
  for (int link : model.poseLinks()) ranges.push_back(jointRange(model.links[link].joint));
  std::vector<glm::dvec3> tools;
  for (const Effector& e : model.effectors) {
    const double length = glm::length(e.offset);
    tools.push_back(length > 1e-9 ? e.offset / length : glm::dvec3(0.0, 0.0, 1.0));
  }
  WorkspaceSamples samples;
  samples.effectors = ne;
  samples.points.reserve(static_cast<size_t>(count) * ne);
  samples.directions.reserve(static_cast<size_t>(count) * ne);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> pose(model.dof());
  KinematicsData data;
  for (int s = 0; s < count; ++s) {
    for (size_t i = 0; i < pose.size(); ++i) pose[i] = ranges[i].min + unit(rng) * (ranges[i].max - ranges[i].min);
    forwardKinematics(model, pose, data);
    for (int e = 0; e < ne; ++e) {
      samples.points.push_back(data.effectors[e].translation);
      samples.directions.push_back(data.effectors[e].rotation * tools[e]);
    }
  }
  return samples;
}

std::vector<std::uint8_t> dextrousMask(const Model& model, const WorkspaceSamples& samples) {
  const size_t n = samples.points.size();
  const std::optional<glm::dvec3> normal = planeNormal(model);
  double reach = 1e-9;
  for (const glm::dvec3& p : samples.points) reach = std::max(reach, glm::length(p - model.root.translation));
  const double cell = reach / (normal ? 8.0 : 5.0);
  const int needed = normal ? 10 : 12;
  // In-plane axes u, w for the planar sectors: world x projected on the plane (y when x is along the normal).
  glm::dvec3 u(1.0, 0.0, 0.0), w(0.0, 1.0, 0.0);
  if (normal) {
    u -= *normal * glm::dot(u, *normal);
    if (glm::length(u) < 1e-3) u = glm::dvec3(0.0, 1.0, 0.0) - *normal * normal->y;
    u = glm::normalize(u);
    w = glm::cross(*normal, u);
  }
  const std::array<glm::dvec3, 14> spatial = spatialDirections();
  std::unordered_map<CellKey, std::bitset<14>, CellHash> cells;
  std::vector<CellKey> keys(n);
  const int ne = std::max(1, samples.effectors);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 p = samples.points[i] / cell;
    keys[i] = {static_cast<int>(i % ne), static_cast<std::int64_t>(std::floor(p.x)),
               static_cast<std::int64_t>(std::floor(p.y)), static_cast<std::int64_t>(std::floor(p.z))};
    const glm::dvec3& d = samples.directions[i];
    int bin = 0;
    if (normal) {
      const double angle = std::atan2(glm::dot(d, w), glm::dot(d, u));
      bin = std::min(11, static_cast<int>(std::floor((angle + kPi) / (2.0 * kPi) * 12.0)));
    } else {
      double best = -2.0;
      for (int b = 0; b < 14; ++b) {
        const double dot = glm::dot(d, spatial[b]);
        if (dot > best) {
          best = dot;
          bin = b;
        }
      }
    }
    cells[keys[i]].set(bin);
  }
  std::vector<std::uint8_t> mask(n);
  for (size_t i = 0; i < n; ++i) mask[i] = cells[keys[i]].count() >= static_cast<size_t>(needed) ? 1 : 0;
  return mask;
}

}  // namespace ikplay
