// Workspace samples against what the arm can reach in closed form (the annulus of a two-link arm, joint limits seen in
// the samples), their reproducibility from a seed, and the dextrous estimate against a planar arm's known dextrous
// disk.
#include "ikplay/workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematic_fixtures.hpp"

namespace ikplay {
namespace {

TEST(Workspace, TwoLinkSamplesFillTheAnnulusInThePlane) {
  const Model model = fixtures::planarArm({1.0, 0.7});
  const WorkspaceSamples samples = sampleWorkspace(model, 4000, 3);
  ASSERT_EQ(samples.points.size(), 4000u);
  double nearest = 10.0, farthest = 0.0;
  for (size_t i = 0; i < samples.points.size(); ++i) {
    const glm::dvec3& p = samples.points[i];
    EXPECT_NEAR(p.z, 0.0, 1e-12);
    const double r = std::hypot(p.x, p.y);
    EXPECT_GE(r, 0.3 - 1e-12);
    EXPECT_LE(r, 1.7 + 1e-12);
    nearest = std::min(nearest, r);
    farthest = std::max(farthest, r);
    EXPECT_NEAR(glm::length(samples.directions[i]), 1.0, 1e-12);
  }
  EXPECT_LT(nearest, 0.35) << "the samples come near the inner edge";
  EXPECT_GT(farthest, 1.68) << "and near the outer edge";
}

TEST(Workspace, SamplesStayWithinTheJointsLimits) {
  Model model = fixtures::planarArm({1.0});
  model.links[0].joint.limits = JointLimits{-0.2, 0.5};
  const WorkspaceSamples samples = sampleWorkspace(model, 2000, 1);
  double low = 1.0, high = -1.0;
  for (const glm::dvec3& p : samples.points) {
    const double angle = std::atan2(p.y, p.x);
    low = std::min(low, angle);
    high = std::max(high, angle);
  }
  EXPECT_GE(low, -0.2 - 1e-12);
  EXPECT_LE(high, 0.5 + 1e-12);
  EXPECT_LT(low, -0.19);
  EXPECT_GT(high, 0.49);
}

TEST(Workspace, TheSameSeedGivesTheSameSamples) {
  const Model model = fixtures::planarArm({1.0, 0.8, 0.6});
  const WorkspaceSamples a = sampleWorkspace(model, 50, 42), b = sampleWorkspace(model, 50, 42);
  const WorkspaceSamples c = sampleWorkspace(model, 50, 43);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.directions, b.directions);
  EXPECT_NE(a.points, c.points);
}

TEST(Workspace, SamplesAreSampleMajorOverSeveralEffectors) {
  Model model = fixtures::planarArm({1.0, 0.5});
  model.addEffector("elbow", 1, {0.0, 0.0, 0.0});
  const WorkspaceSamples samples = sampleWorkspace(model, 100, 7);
  ASSERT_EQ(samples.effectors, 2);
  ASSERT_EQ(samples.points.size(), 200u);
  for (size_t s = 0; s < 100; ++s) {
    EXPECT_NEAR(glm::length(samples.points[2 * s + 1]), 1.0, 1e-12) << "the elbow is on the unit circle";
    EXPECT_NEAR(glm::length(samples.points[2 * s] - samples.points[2 * s + 1]), 0.5, 1e-12);
    EXPECT_NEAR(std::abs(samples.directions[2 * s + 1].z), 1.0, 1e-12) << "no offset: the link's z axis";
  }
}

TEST(Workspace, ACountOutOfRangeIsAnErrorNamingCount) {
  const Model model = fixtures::planarArm({1.0});
  EXPECT_THROW(
      {
        try {
          sampleWorkspace(model, -1, 0);
        } catch (const InvalidInput& e) {
          EXPECT_EQ(std::string(e.what()).rfind("count:", 0), 0u) << e.what();
          throw;
        }
      },
      InvalidInput);
  EXPECT_THROW(sampleWorkspace(model, kMaxWorkspaceSamples + 1, 0), InvalidInput);
  EXPECT_TRUE(sampleWorkspace(model, 0, 0).points.empty());
}

// A planar 3R arm reaches a point p in every orientation when the wrist, at p - L3 u for every unit u, stays within
// the two-link annulus: with L1 = L2 = 1 (annulus 0 <= r <= 2) and L3 = 0.5 that is the disk r <= 1.5; at r = 2 only
// 46 % of the orientations are reachable (cos of the angle to the inward direction >= (r^2 - 3.75) / r).
TEST(Workspace, DextrousCellsOfAPlanarArmLieNearItsDextrousDisk) {
  const Model model = fixtures::planarArm({1.0, 1.0, 0.5});
  const WorkspaceSamples samples = sampleWorkspace(model, 30000, 5);
  const std::vector<std::uint8_t> mask = dextrousMask(model, samples);
  ASSERT_EQ(mask.size(), samples.points.size());
  int inner = 0, innerDextrous = 0, outer = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    const double r = glm::length(samples.points[i]);
    if (mask[i]) EXPECT_LE(r, 2.0) << "a dextrous point where fewer than half the orientations are reachable";
    if (r > 2.0) ++outer;
    if (r < 1.2) {
      ++inner;
      innerDextrous += mask[i];
    }
  }
  ASSERT_GT(inner, 1000);
  ASSERT_GT(outer, 1000);
  EXPECT_GT(innerDextrous, 0.9 * inner) << "well inside the disk nearly every cell sees every direction";
}

TEST(Workspace, AOneLinkArmReachesEachPointInOneOrientationOnly) {
  const Model model = fixtures::planarArm({1.0});
  const std::vector<std::uint8_t> mask = dextrousMask(model, sampleWorkspace(model, 5000, 8));
  for (std::uint8_t m : mask) EXPECT_EQ(m, 0);
}

}  // namespace
}  // namespace ikplay
