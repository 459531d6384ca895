// Mimic (coupled) joints: the pose excludes them, FK moves them by multiplier * source + offset (checked against the
// same tree with the coupled joint given its value explicitly), scenes round-trip, solvers use the coupling, and
// every bad mimic section is refused with its field path. The Jacobian's coupled columns are checked against finite
// differences in jacobian_test.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "ikplay/forward_kinematics.hpp"
#include "ikplay/goals_json.hpp"
#include "ikplay/scene.hpp"
#include "ikplay/solvers/ik_solver.hpp"
#include "invalid_input_message.hpp"

namespace ikplay {
namespace {

using Json = nlohmann::ordered_json;

// A revolute arm with a two-finger gripper (the right finger mirrors the left) and a wrist whose second joint turns
// twice as far as its first, plus a quarter turn.
Json gripperScene() {
  return Json::parse(R"({
    "format": "ikplay-scene", "version": 1, "name": "gripper",
    "links": [
      { "name": "base", "parent": null, "joint": { "type": "revolute", "axis": [0, 0, 1], "limits": [-3, 3] } },
      { "name": "upper", "parent": "base", "origin": { "xyz": [0, 0, 0.4], "rpy": [0, 0, 0] },
        "joint": { "type": "revolute", "axis": [0, 1, 0], "limits": [-2, 2] } },
      { "name": "wrist2", "parent": "wrist1", "origin": { "xyz": [0.1, 0, 0], "rpy": [0.3, 0, 0] },
        "joint": { "type": "revolute", "axis": [0, 1, 0], "mimic": { "link": "wrist1", "multiplier": 2, "offset": 0.25 } } },
      { "name": "wrist1", "parent": "upper", "origin": { "xyz": [0.5, 0, 0], "rpy": [0, 0, 0] },
        "joint": { "type": "revolute", "axis": [1, 0, 0], "limits": [-1, 1] } },
      { "name": "left", "parent": "wrist2", "origin": { "xyz": [0.1, 0.02, 0], "rpy": [0, 0, 0] },
        "joint": { "type": "prismatic", "axis": [0, 1, 0], "limits": [0, 0.04] } },
      { "name": "right", "parent": "wrist2", "origin": { "xyz": [0.1, -0.02, 0], "rpy": [0, 0, 0] },
        "joint": { "type": "prismatic", "axis": [0, 1, 0], "mimic": { "link": "left", "multiplier": -1 } } }
    ],
    "effectors": [ { "name": "left tip", "link": "left", "offset": [0.05, 0, 0] },
                   { "name": "right tip", "link": "right", "offset": [0.05, 0, 0] } ]
  })");
}

Model build(const Json& scene) { return buildModel(parseScene(scene.dump())); }

TEST(MimicJoint, LeavesThePoseAndKeepsTheOthersInSceneOrder) {
  const Model model = build(gripperScene());
  ASSERT_EQ(model.dof(), 4);
  const std::vector<std::string> expected{"base", "upper", "wrist1", "left"};
  for (int i = 0; i < model.dof(); ++i) EXPECT_EQ(model.links[model.poseLinks()[i]].name, expected[i]);
  const Link& wrist2 = model.links[model.findLink("wrist2")];
  EXPECT_EQ(wrist2.poseIndex, -1);
  ASSERT_TRUE(wrist2.mimic);
  EXPECT_EQ(model.links[wrist2.mimic->source].name, "wrist1");
  EXPECT_EQ(wrist2.mimic->multiplier, 2.0);
  EXPECT_EQ(wrist2.mimic->offset, 0.25);
  EXPECT_TRUE(model.hasMimics());
}

TEST(MimicJoint, ForwardKinematicsEqualsTheUncoupledTreeAtTheCoupledValues) {
  const Model coupled = build(gripperScene());
  // The oracle: the same tree with no coupling, each former mimic joint given its own pose value.
  Json free = gripperScene();
  for (Json& link : free["links"]) link["joint"].erase("mimic");
  const Model uncoupled = build(free);
  ASSERT_EQ(uncoupled.dof(), 6);  // base, upper, wrist2, wrist1, left, right (scene order)
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> q{angle(rng), angle(rng), angle(rng), 0.01 * angle(rng)};
    const std::vector<double> expanded{q[0], q[1], 2.0 * q[2] + 0.25, q[2], q[3], -q[3]};
    KinematicsData a, b, c;
    forwardKinematics(coupled, q, a);
    forwardKinematics(uncoupled, expanded, b);
    forwardKinematicsTraversal(coupled, q, c);
    for (size_t i = 0; i < a.links.size(); ++i) {
      EXPECT_LT(glm::length(a.links[i].translation - b.links[i].translation), 1e-14) << coupled.links[i].name;
      EXPECT_LT(glm::length(c.links[i].translation - b.links[i].translation), 1e-14) << coupled.links[i].name;
      for (int col = 0; col < 3; ++col) {
        EXPECT_LT(glm::length(a.links[i].rotation[col] - b.links[i].rotation[col]), 1e-14);
      }
    }
  }
}

TEST(MimicJoint, RoundTripsThroughTheSceneFormat) {
  const Scene scene = parseScene(gripperScene().dump());
  const Json written = Json::parse(writeScene(scene));
  EXPECT_EQ(written["links"][2]["joint"]["mimic"],
            Json::parse(R"({"link": "wrist1", "multiplier": 2, "offset": 0.25})"));
  EXPECT_EQ(written["links"][5]["joint"]["mimic"], Json::parse(R"({"link": "left", "multiplier": -1, "offset": 0})"));
  EXPECT_EQ(buildModel(parseScene(written.dump())).dof(), 4);
}

TEST(MimicJoint, JacobianMethodsMoveTheCoupledFingerToo) {
  const Model model = build(gripperScene());
  // Where the gripper reaches with the left finger half open: the right tip must then be where the coupling puts it.
  const std::vector<double> goal{0.4, -0.3, 0.2, 0.03};
  KinematicsData data;
  forwardKinematics(model, goal, data);
  Json targets = Json::array();
  for (int e = 0; e < 2; ++e) {
    const glm::dvec3 p = data.effectors[e].translation;
    targets.push_back({{"effector", model.effectors[e].name}, {"position", {p.x, p.y, p.z}}});
  }
  for (const char* method : {"dls", "lm"}) {
    SolverOptions options = parseSolverOptions(Json{{"method", method}, {"timeBudgetMs", 0}}.dump());
    IkSolver solver(model, parseGoals(model, targets.dump()), options, model.defaultPose());
    const SolveResult result = solver.solve();
    EXPECT_EQ(result.status, SolveStatus::Converged) << method << ": " << result.reason;
    forwardKinematics(model, result.pose, data);
    for (int e = 0; e < 2; ++e) {
      const auto& p = targets[e]["position"];
      EXPECT_LT(glm::length(data.effectors[e].translation - glm::dvec3(p[0], p[1], p[2])), 1e-4) << method;
    }
  }
}

std::string refusal(const std::function<void(Json&)>& edit) {
  Json scene = gripperScene();
  edit(scene);
  return errorOf([&] { build(scene); });
}

TEST(MimicJoint, RefusesEveryBadMimicWithItsFieldPath) {
  auto mimicOf = [](Json& s, int link) -> Json& { return s["links"][link]["joint"]["mimic"]; };
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 5)["link"] = "nowhere"; }),
            "links[5].joint.mimic.link: unknown link \"nowhere\"");
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 5)["link"] = "right"; }),
            "links[5].joint.mimic.link: a joint cannot follow itself");
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 5)["link"] = "wrist2"; }),
            "links[5].joint.mimic.link: \"wrist2\" follows another joint itself; name that one instead");
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 2)["link"] = "right"; }).rfind("links[", 0), 0u);
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 5)["multiplier"] = "two"; }),
            "links[5].joint.mimic.multiplier: must be a number, got \"two\"");
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 5)["offset"] = 1e12; }),
            "links[5].joint.mimic.offset: must be finite and at most 1e9 in magnitude");
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 5)["gain"] = 1; }).rfind("links[5].joint.mimic.gain: unknown key", 0),
            0u);
  EXPECT_EQ(refusal([&](Json& s) { mimicOf(s, 5).erase("link"); }),
            "links[5].joint.mimic.link: missing (must be the name of a link)");
  EXPECT_EQ(refusal([&](Json& s) {
              s["links"][5]["joint"]["limits"] = {0, 0.04};
            }),
            "links[5].joint.limits: a mimic joint has none: its source's limits apply");
  EXPECT_EQ(refusal([&](Json& s) { s["links"][5]["joint"]["value"] = 0.01; }),
            "links[5].joint.value: a mimic joint has none: it follows its source");
  EXPECT_EQ(refusal([&](Json& s) {
              s["links"][5]["joint"] = {{"type", "fixed"}, {"mimic", {{"link", "left"}}}};
            }),
            "links[5].joint.mimic: only joints with one value (revolute, prismatic, helical) can follow another");
  EXPECT_EQ(refusal([&](Json& s) {
              s["links"][5]["joint"] = {{"type", "spherical"}, {"mimic", {{"link", "left"}}}};
            }),
            "links[5].joint.mimic: only joints with one value (revolute, prismatic, helical) can follow another");
  EXPECT_EQ(refusal([&](Json& s) {
              s["links"][4]["joint"] = {{"type", "fixed"}};
            }),
            "links[5].joint.mimic.link: \"left\" must have a joint with one value (revolute, prismatic, helical)");
  EXPECT_EQ(refusal([&](Json& s) {
              s["links"][4]["joint"] = {{"type", "universal"}, {"axis", {1, 0, 0}}};
            }),
            "links[5].joint.mimic.link: \"left\" has a universal joint; a mimic joint follows a joint with one value");
}

TEST(MimicJoint, TheModelBuilderRefusesChainsAndLimits) {
  Model model = build(gripperScene());
  const int base = model.findLink("base"), upper = model.findLink("upper"), wrist1 = model.findLink("wrist1");
  EXPECT_EQ(errorOf([&] { model.coupleJoint(wrist1, base, 1.0, 0.0, "m"); }),
            "m: \"wrist2\" follows this joint, so it cannot follow another");
  EXPECT_EQ(errorOf([&] { model.coupleJoint(upper, base, 1.0, 0.0, "m"); }),
            "m: a joint that follows another has no limits of its own (its source's apply)");
  EXPECT_EQ(model.dof(), 4);  // a refused coupling changes nothing
}

}  // namespace
}  // namespace ikplay
