// The arcs' factors against an oracle of plain 4x4 matrices built from GLM's own builders out of the raw numbers a
// test writes: each attachment, articulation and product, and the chain of products from the root to every link.
#include "ikplay/arc_transforms.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <random>

namespace ikplay {
namespace {

struct RawArc {
  int parent;
  glm::dvec3 xyz, rpy, axis;
  JointType type;
};

glm::dmat4 asMatrix(const Transform& t) {
  glm::dmat4 m(t.rotation);
  m[3] = glm::dvec4(t.translation, 1.0);
  return m;
}

void expectNear(const glm::dmat4& actual, const glm::dmat4& expected, double tolerance, const std::string& what) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << what << " [" << r << c << "]";
  }
}

// URDF origin: translate, then Rz(yaw) Ry(pitch) Rx(roll).
glm::dmat4 oracleAttachment(const RawArc& arc) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), arc.xyz);
  m = glm::rotate(m, arc.rpy.z, glm::dvec3(0.0, 0.0, 1.0));
  m = glm::rotate(m, arc.rpy.y, glm::dvec3(0.0, 1.0, 0.0));
  return glm::rotate(m, arc.rpy.x, glm::dvec3(1.0, 0.0, 0.0));
}

glm::dmat4 oracleArticulation(const RawArc& arc, double q) {
  if (arc.type == JointType::Revolute) return glm::rotate(glm::dmat4(1.0), q, arc.axis);
  if (arc.type == JointType::Prismatic) return glm::translate(glm::dmat4(1.0), q * glm::normalize(arc.axis));
  return glm::dmat4(1.0);
}

TEST(ArcTransforms, FactorsAndTheirProductsMatchPlainMatricesOnRandomTrees) {
  std::mt19937 random(77);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto vector = [&] { return glm::dvec3(unit(random), unit(random), unit(random)); };
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<RawArc> raw;
    Model model;
    const glm::dvec3 rootXyz = vector(), rootRpy = 3.0 * vector();
    model.root = fromXyzRpy(rootXyz, rootRpy);
    std::vector<double> pose;
    std::vector<int> poseIndex;
    for (int i = 0; i < 3 + trial; ++i) {
      const JointType types[] = {JointType::Revolute, JointType::Prismatic, JointType::Fixed};
      const RawArc arc{std::uniform_int_distribution<int>(-1, i - 1)(random), vector(), 3.0 * vector(),
                       vector() + glm::dvec3(0.0, 0.0, 2.0), types[std::uniform_int_distribution<int>(0, 2)(random)]};
      Joint joint;
      joint.type = arc.type;
      joint.axis = arc.axis;
      model.addLink("l" + std::to_string(i), arc.parent, fromXyzRpy(arc.xyz, arc.rpy), joint);
      poseIndex.push_back(arc.type == JointType::Fixed ? -1 : static_cast<int>(pose.size()));
      if (arc.type != JointType::Fixed) pose.push_back(3.0 * unit(random));
      raw.push_back(arc);
    }
    ArcData data;
    arcTransforms(model, pose, data);
    ASSERT_EQ(data.arcs.size(), raw.size());
    std::vector<glm::dmat4> world(raw.size());
    for (size_t i = 0; i < raw.size(); ++i) {
      const std::string what = "trial " + std::to_string(trial) + " arc " + std::to_string(i);
      const double q = poseIndex[i] < 0 ? 0.0 : pose[poseIndex[i]];
      const glm::dmat4 a = oracleAttachment(raw[i]);
      const glm::dmat4 j = oracleArticulation(raw[i], q);
      expectNear(asMatrix(data.arcs[i].attachment), a, 1e-12, what + " attachment");
      expectNear(asMatrix(data.arcs[i].articulation), j, 1e-12, what + " articulation");
      expectNear(asMatrix(data.arcs[i].arc), a * j, 1e-12, what + " arc");
      const glm::dmat4 parent =
          raw[i].parent < 0 ? oracleAttachment({-1, rootXyz, rootRpy, {}, JointType::Fixed}) : world[raw[i].parent];
      world[i] = parent * a * j;
      expectNear(asMatrix(data.frames.links[i]), world[i], 1e-11, what + " world frame");
    }
  }
}

TEST(ArcTransforms, AFixedJointArticulatesAsTheIdentity) {
  Model model;
  model.addLink("base", -1, translation({0.0, 0.0, 0.5}), Joint{});
  ArcData data;
  arcTransforms(model, {}, data);
  ASSERT_EQ(data.arcs.size(), 1u);
  expectNear(asMatrix(data.arcs[0].articulation), glm::dmat4(1.0), 0.0, "fixed");
  expectNear(asMatrix(data.arcs[0].arc), glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, 0.5)), 0.0, "arc");
}

}  // namespace
}  // namespace ikplay
