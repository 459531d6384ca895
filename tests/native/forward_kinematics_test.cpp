// Forward kinematics against independent oracles: a plain 4x4 recursive implementation on random trees, the same
// robots built by hand and by DH, closed forms for 100,000-link chains, and the traversal against the flat loop.
#include "ikplay/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <random>

#include "ikplay/dh.hpp"
#include "ikplay/scene.hpp"

namespace ikplay {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectSameFrames(const std::vector<Transform>& a, const std::vector<Transform>& b, double tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(glm::length(a[i].translation - b[i].translation), 0.0, tolerance) << "frame " << i;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(glm::length(a[i].rotation[c] - b[i].rotation[c]), 0.0, tolerance) << "frame " << i;
    }
  }
}

// A link as a test writes it, kept apart from the library's Transform so the oracle below reads only these numbers.
struct RawLink {
  int parent;
  glm::dvec3 xyz, rpy;
  JointType type;
  glm::dvec3 axis;
  int poseIndex;
  double pitch;  // helical
};

struct RandomTree {
  glm::dvec3 rootPosition;
  glm::dquat rootQuaternion;
  std::vector<RawLink> links;
  std::vector<std::pair<int, glm::dvec3>> effectors;
  int dof = 0;
};

RandomTree randomTree(std::mt19937& random, int size) {
  std::uniform_real_distribution<double> length(-1.0, 1.0), angle(-kPi, kPi);
  std::uniform_int_distribution<int> type(0, 3);  // revolute, prismatic, helical, fixed
  const auto vector = [&] { return glm::dvec3(length(random), length(random), length(random)); };
  RandomTree tree;
  tree.rootPosition = vector();
  tree.rootQuaternion = glm::normalize(glm::dquat(length(random), length(random), length(random), length(random)));
  for (int i = 0; i < size; ++i) {
    // Parents drawn from all earlier links give branches of every depth and many leaves.
    const int parent = std::uniform_int_distribution<int>(-1, i - 1)(random);
    const JointType joint = static_cast<JointType>(type(random));
    const int poseIndex = joint == JointType::Fixed ? -1 : tree.dof++;
    tree.links.push_back({parent,
                          vector(),
                          {angle(random), angle(random), angle(random)},
                          joint,
                          vector() + glm::dvec3(0.0, 0.0, 2.0),
                          poseIndex,
                          length(random)});
    if (i % 3 == 0) tree.effectors.emplace_back(i, vector());
  }
  return tree;
}

Model buildModel(const RandomTree& tree) {
  Model model;
  model.root = fromPositionQuaternion(tree.rootPosition, tree.rootQuaternion);
  for (size_t i = 0; i < tree.links.size(); ++i) {
    const RawLink& raw = tree.links[i];
    Joint joint;
    joint.type = raw.type;
    joint.axis = raw.axis;
    if (raw.type == JointType::Helical) joint.pitch = raw.pitch;
    model.addLink("link" + std::to_string(i), raw.parent, fromXyzRpy(raw.xyz, raw.rpy), joint);
  }
  for (size_t i = 0; i < tree.effectors.size(); ++i) {
    model.addEffector("effector" + std::to_string(i), tree.effectors[i].first, tree.effectors[i].second);
  }
  return model;
}

// The oracle: homogeneous 4x4 matrices from GLM's own builders, and recursion on parent pointers.
glm::dmat4 oracleWorld(const RandomTree& tree, int i, const std::vector<double>& pose) {
  const RawLink& link = tree.links[i];
  const glm::dmat4 parent =
      link.parent < 0 ? glm::translate(glm::dmat4(1.0), tree.rootPosition) * glm::mat4_cast(tree.rootQuaternion)
                      : oracleWorld(tree, link.parent, pose);
  glm::dmat4 local = glm::translate(glm::dmat4(1.0), link.xyz);
  local = glm::rotate(local, link.rpy.z, glm::dvec3(0.0, 0.0, 1.0));
  local = glm::rotate(local, link.rpy.y, glm::dvec3(0.0, 1.0, 0.0));
  local = glm::rotate(local, link.rpy.x, glm::dvec3(1.0, 0.0, 0.0));
  if (link.type == JointType::Revolute) local = glm::rotate(local, pose[link.poseIndex], link.axis);
  if (link.type == JointType::Prismatic) {
    local = glm::translate(local, pose[link.poseIndex] * glm::normalize(link.axis));
  }
  if (link.type == JointType::Helical) {  // a screw: the turn and the advance along the same axis commute
    local = glm::translate(local, link.pitch * pose[link.poseIndex] * glm::normalize(link.axis));
    local = glm::rotate(local, pose[link.poseIndex], link.axis);
  }
  return parent * local;
}

void expectFramesMatchOracle(const RandomTree& tree, const std::vector<double>& pose, const KinematicsData& data) {
  for (size_t i = 0; i < tree.links.size(); ++i) {
    const glm::dmat4 expected = oracleWorld(tree, static_cast<int>(i), pose);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(glm::length(data.links[i].rotation[c] - glm::dvec3(expected[c])), 0.0, 1e-12) << "link " << i;
    }
    EXPECT_NEAR(glm::length(data.links[i].translation - glm::dvec3(expected[3])), 0.0, 1e-12) << "link " << i;
  }
  for (size_t e = 0; e < tree.effectors.size(); ++e) {
    const glm::dmat4 link = oracleWorld(tree, tree.effectors[e].first, pose);
    const glm::dvec3 expected(link * glm::dvec4(tree.effectors[e].second, 1.0));
    EXPECT_NEAR(glm::length(data.effectors[e].translation - expected), 0.0, 1e-12) << "effector " << e;
    EXPECT_NEAR(glm::length(data.effectors[e].rotation[0] - glm::dvec3(link[0])), 0.0, 1e-12) << "effector " << e;
  }
}

std::vector<double> randomPose(std::mt19937& random, int dof) {
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::vector<double> pose(dof);
  for (double& q : pose) q = value(random);
  return pose;
}

TEST(ForwardKinematics, RandomBranchingTreesMatchAPlainMatrixImplementation) {
  std::mt19937 random(2024);
  for (int trial = 0; trial < 30; ++trial) {
    const RandomTree tree = randomTree(random, 1 + trial * 2);
    const Model model = buildModel(tree);
    ASSERT_EQ(model.dof(), tree.dof);
    const std::vector<double> pose = randomPose(random, tree.dof);
    KinematicsData flat, traversal;
    forwardKinematics(model, pose, flat);
    forwardKinematicsTraversal(model, pose, traversal);
    expectFramesMatchOracle(tree, pose, flat);
    expectFramesMatchOracle(tree, pose, traversal);
  }
}

TEST(ForwardKinematics, TraversalAgreesWithTheFlatLoopOnLargeRandomTrees) {
  std::mt19937 random(99);
  for (int size : {1, 10, 1000, 5000}) {
    const Model model = buildModel(randomTree(random, size));
    const std::vector<double> pose = randomPose(random, model.dof());
    KinematicsData flat, traversal;
    forwardKinematics(model, pose, flat);
    forwardKinematicsTraversal(model, pose, traversal);
    expectSameFrames(flat.links, traversal.links, 1e-12);
    expectSameFrames(flat.effectors, traversal.effectors, 1e-12);
  }
}

TEST(ForwardKinematics, EmptyModelGivesNoFrames) {
  const Model model;
  KinematicsData flat, traversal;
  forwardKinematics(model, {}, flat);
  forwardKinematicsTraversal(model, {}, traversal);
  EXPECT_TRUE(flat.links.empty());
  EXPECT_TRUE(traversal.links.empty());
}

TEST(ForwardKinematics, EffectorSitsAtTheOffsetInItsLinksFrameWithTheLinksRotation) {
  Model model;
  Joint joint;
  joint.type = JointType::Revolute;
  model.addLink("arm", -1, translation({1.0, 0.0, 0.0}), joint);
  model.addEffector("tip", 0, {2.0, 0.0, 0.5});
  KinematicsData data;
  forwardKinematics(model, {kPi / 2}, data);
  EXPECT_NEAR(glm::length(data.effectors[0].translation - glm::dvec3(1.0, 2.0, 0.5)), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(data.effectors[0].rotation[0] - glm::dvec3(0.0, 1.0, 0.0)), 0.0, 1e-15);
}

// Forward kinematics runs per iteration and does not check; the pose check at the input boundary does.
TEST(ForwardKinematics, ThePoseCheckRejectsAPoseOfTheWrongLength) {
  Model model;
  Joint joint;
  joint.type = JointType::Revolute;
  model.addLink("arm", -1, Transform{}, joint);
  EXPECT_THROW(model.checkPose({}), InvalidInput);
  EXPECT_THROW(model.checkPose({0.0, 1.0}), InvalidInput);
}

constexpr int kLongChain = 100000;

TEST(ForwardKinematics, HundredThousandLinkPlanarChainMatchesTheClosedForm) {
  // Unit links, every joint at angle a: link k is at sum_{j=1..k} (cos ja, sin ja), turned by (k + 1) a.
  const double a = 1e-5;
  Model model;
  Joint joint;
  joint.type = JointType::Revolute;
  for (int i = 0; i < kLongChain; ++i) {
    model.addLink("l" + std::to_string(i), i - 1, translation({i == 0 ? 0.0 : 1.0, 0.0, 0.0}), joint);
  }
  model.addEffector("tip", kLongChain - 1, {1.0, 0.0, 0.0});
  const std::vector<double> pose(kLongChain, a);
  const double n = kLongChain, scale = std::sin(n * a / 2) / std::sin(a / 2);
  const glm::dvec3 tip(scale * std::cos((n + 1) * a / 2), scale * std::sin((n + 1) * a / 2), 0.0);
  for (auto fk : {forwardKinematics, forwardKinematicsTraversal}) {
    KinematicsData data;
    fk(model, pose, data);
    // Each of the 100,000 products in sequence rounds off (about 2e-8 in all, measured): allow 1e-12 of the length.
    EXPECT_NEAR(glm::length(data.effectors[0].translation - tip), 0.0, n * 1e-12);
    EXPECT_NEAR(data.links.back().rotation[0].x, std::cos(n * a), 1e-8);
    EXPECT_NEAR(data.links.back().rotation[0].y, std::sin(n * a), 1e-8);
  }
}

TEST(ForwardKinematics, HundredThousandLinkPrismaticChainMatchesTheExactSum) {
  Model model;
  Joint joint;
  joint.type = JointType::Prismatic;
  joint.axis = {1.0, 0.0, 0.0};
  for (int i = 0; i < kLongChain; ++i)
    model.addLink("l" + std::to_string(i), i - 1, translation({1.0, 0.0, 0.0}), joint);
  // Every partial sum of 1.5s is a multiple of 0.5 below 2^52, so the expected values are exact.
  const std::vector<double> pose(kLongChain, 0.5);
  for (auto fk : {forwardKinematics, forwardKinematicsTraversal}) {
    KinematicsData data;
    fk(model, pose, data);
    EXPECT_EQ(data.links.back().translation, glm::dvec3(1.5 * kLongChain, 0.0, 0.0));
    EXPECT_EQ(data.links[41].translation, glm::dvec3(1.5 * 42, 0.0, 0.0));
  }
}

TEST(ForwardKinematics, HundredThousandLinkChainListedChildFirstBuildsFromAScene) {
  Scene scene;
  for (int i = kLongChain - 1; i >= 0; --i) {
    LinkSpec link;
    link.name = "l" + std::to_string(i);
    link.parent = i == 0 ? "" : "l" + std::to_string(i - 1);
    link.xyz = {1.0, 0.0, 0.0};
    link.type = JointType::Prismatic;
    link.axis = {1.0, 0.0, 0.0};
    link.value = i;
    scene.links.push_back(link);
  }
  const Model model = ikplay::buildModel(scene);
  ASSERT_EQ(model.dof(), kLongChain);
  EXPECT_EQ(model.links.front().name, "l0");
  // The pose follows the scene's order: its first value moves the last link of the chain.
  EXPECT_EQ(model.defaultPose().front(), kLongChain - 1);
  KinematicsData data;
  forwardKinematicsTraversal(model, model.defaultPose(), data);
  EXPECT_EQ(data.links.back().translation.x, kLongChain + (kLongChain - 1.0) * kLongChain / 2);
}

// PUMA 560 by hand: with theta = 0 each standard DH row Tz(d) Tx(a) Rx(alpha) is a URDF origin
// xyz [a, 0, d], rpy [alpha, 0, 0], placed before the next joint.
const char* kHandBuiltPuma = R"({
  "format": "ikplay-scene", "version": 1, "name": "PUMA 560 by hand",
  "links": [
    { "name": "link1", "parent": null, "joint": { "type": "revolute", "axis": [0, 0, 1] } },
    { "name": "link2", "parent": "link1", "origin": { "rpy": [1.5707963267948966, 0, 0] },
      "joint": { "type": "revolute", "axis": [0, 0, 1] } },
    { "name": "link3", "parent": "link2", "origin": { "xyz": [0.4318, 0, 0] },
      "joint": { "type": "revolute", "axis": [0, 0, 1] } },
    { "name": "link4", "parent": "link3", "origin": { "xyz": [0.0203, 0, 0.15005], "rpy": [-1.5707963267948966, 0, 0] },
      "joint": { "type": "revolute", "axis": [0, 0, 1] } },
    { "name": "link5", "parent": "link4", "origin": { "xyz": [0, 0, 0.4318], "rpy": [1.5707963267948966, 0, 0] },
      "joint": { "type": "revolute", "axis": [0, 0, 1] } },
    { "name": "link6", "parent": "link5", "origin": { "rpy": [-1.5707963267948966, 0, 0] },
      "joint": { "type": "revolute", "axis": [0, 0, 1] } },
    { "name": "tool", "parent": "link6", "joint": { "type": "fixed" } }
  ],
  "effectors": [ { "name": "tool", "link": "tool", "offset": [0, 0, 0] } ]
})";

Model robotFromDhFile(const std::string& file) {
  std::ifstream in(std::string(IKPLAY_ROBOTS_DIR) + "/" + file);
  const nlohmann::json robot = nlohmann::json::parse(in);
  nlohmann::json dh = {{"convention", robot["convention"]}, {"joints", robot["joints"]}};
  if (robot.contains("tool")) dh["tool"] = robot["tool"];
  const nlohmann::json scene = {{"format", "ikplay-scene"}, {"version", 1}, {"dh", dh}};
  return ikplay::buildModel(parseScene(scene.dump()));
}

void expectSameKinematics(const Model& a, const Model& b, int trials) {
  ASSERT_EQ(a.dof(), b.dof());
  std::mt19937 random(5);
  for (int trial = 0; trial < trials; ++trial) {
    const std::vector<double> pose = randomPose(random, a.dof());
    KinematicsData da, db;
    forwardKinematics(a, pose, da);
    forwardKinematics(b, pose, db);
    expectSameFrames(da.links, db.links, 1e-12);
    expectSameFrames(da.effectors, db.effectors, 1e-12);
  }
}

TEST(ForwardKinematics, StandardDhPumaMatchesThePumaBuiltByHand) {
  expectSameKinematics(ikplay::buildModel(parseScene(kHandBuiltPuma)), robotFromDhFile("puma560.json"), 20);
}

TEST(ForwardKinematics, ModifiedDhPandaMatchesThePandaBuiltByHand) {
  // Craig's row i is Rx(alpha) Tx(a) Rz(theta + q) Tz(d): the origin of link i is the previous row's Tz(d) followed
  // by this row's xyz [a, 0, 0], rpy [alpha, 0, 0].
  const double a[] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double alpha[] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  const double d[] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  Model hand;
  Joint joint;
  joint.type = JointType::Revolute;
  int parent = -1;
  for (int i = 0; i < 7; ++i) {
    const double previousD = i == 0 ? 0.0 : d[i - 1];
    parent =
        hand.addLink("link" + std::to_string(i + 1), parent, fromXyzRpy({a[i], 0, previousD}, {alpha[i], 0, 0}), joint);
  }
  const int tool = hand.addLink("tool", parent, fromXyzRpy({0, 0, d[6] + 0.21}, {0, 0, -kPi / 4}), Joint{});
  hand.addEffector("tool", tool, glm::dvec3(0.0));
  expectSameKinematics(hand, robotFromDhFile("panda.json"), 20);
}

TEST(ForwardKinematics, PrismaticDhRowSlidesAlongZ) {
  DhChain chain;
  chain.joints.push_back({JointType::Prismatic, 0.5, kPi / 2, 0.25, 0.0, JointLimits{0.0, 1.0}});
  for (DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
    chain.convention = convention;
    const Model model = modelFromDh(chain);
    KinematicsData data;
    forwardKinematics(model, {0.5}, data);
    // Standard: Tz(d + q) Tx(a) Rx(alpha); modified: Rx(alpha) Tx(a) Tz(d + q), z turned onto -y.
    const glm::dvec3 expected =
        convention == DhConvention::Standard ? glm::dvec3(0.5, 0.0, 0.75) : glm::dvec3(0.5, -0.75, 0.0);
    EXPECT_NEAR(glm::length(data.effectors[0].translation - expected), 0.0, 1e-15);
    ASSERT_TRUE(model.links[0].joint.limits);
    EXPECT_EQ(model.links[0].joint.limits->max, 1.0);
  }
}

}  // namespace
}  // namespace ikplay
