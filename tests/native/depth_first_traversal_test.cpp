// The depth-first walk against a recursive oracle on random trees, and the stack its events describe.
#include "ikplay/depth_first_traversal.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>

namespace ikplay {
namespace {

Model randomTree(std::mt19937& random, int size) {
  Model model;
  Joint joint;
  joint.type = JointType::Revolute;
  for (int i = 0; i < size; ++i) {
    model.addLink("l" + std::to_string(i), std::uniform_int_distribution<int>(-1, i - 1)(random), Transform{}, joint);
  }
  return model;
}

// The oracle: recursion over children found by scanning the parent pointers, children in link order.
std::vector<TraversalEvent> recursiveEvents(const Model& model) {
  std::vector<TraversalEvent> events;
  std::function<void(int)> visit = [&](int node) {
    for (size_t i = 0; i < model.links.size(); ++i) {
      if (model.links[i].parent != node) continue;
      events.push_back({TraversalStep::Push, static_cast<int>(i)});
      visit(static_cast<int>(i));
      events.push_back({TraversalStep::Pop, static_cast<int>(i)});
    }
  };
  visit(-1);
  return events;
}

TEST(DepthFirstTraversal, EventsMatchARecursiveWalkOnRandomTrees) {
  std::mt19937 random(5);
  for (int size : {0, 1, 2, 7, 40, 300}) {
    const Model model = randomTree(random, size);
    const std::vector<TraversalEvent> events = traversalEvents(model);
    const std::vector<TraversalEvent> expected = recursiveEvents(model);
    ASSERT_EQ(events.size(), expected.size()) << size << " links";
    for (size_t k = 0; k < events.size(); ++k) {
      EXPECT_EQ(events[k].step, expected[k].step) << "event " << k;
      EXPECT_EQ(events[k].link, expected[k].link) << "event " << k;
    }
  }
}

TEST(DepthFirstTraversal, ReplayingTheEventsKeepsTheRootToNodePathOnTheStack) {
  std::mt19937 random(9);
  const Model model = randomTree(random, 200);
  std::vector<int> stack;
  for (const TraversalEvent& e : traversalEvents(model)) {
    if (e.step == TraversalStep::Push) {
      EXPECT_EQ(model.links[e.link].parent, stack.empty() ? -1 : stack.back()) << "push " << e.link;
      stack.push_back(e.link);
    } else {
      ASSERT_FALSE(stack.empty());
      EXPECT_EQ(stack.back(), e.link) << "pop";
      stack.pop_back();
    }
  }
  EXPECT_TRUE(stack.empty());
}

TEST(DepthFirstTraversal, AHundredThousandLinkChainNeedsNoRecursion) {
  Model model;
  Joint joint;
  joint.type = JointType::Revolute;
  for (int i = 0; i < 100000; ++i) model.addLink("l" + std::to_string(i), i - 1, Transform{}, joint);
  const std::vector<TraversalEvent> events = traversalEvents(model);
  ASSERT_EQ(events.size(), 200000u);
  EXPECT_EQ(events[99999].step, TraversalStep::Push);
  EXPECT_EQ(events[99999].link, 99999);
  EXPECT_EQ(events[100000].step, TraversalStep::Pop);
  EXPECT_EQ(events[100000].link, 99999);
  EXPECT_EQ(events.back().link, 0);
}

}  // namespace
}  // namespace ikplay
