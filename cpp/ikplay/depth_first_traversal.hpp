// The lecture's depth-first walk of the kinematic tree with an explicit stack: down an arc to a child (push), back up
// when a node's children are all explored (pop). Forward kinematics by traversal and the playground's step-through
// both walk it, so the order they show is the order the core computes in.
#pragma once

#include <utility>
#include <vector>

#include "ikplay/model.hpp"

namespace ikplay {

// Every node's children in one flat array, in link order: node 0 is the root, node i + 1 is link i, and the children
// of node v are children[start[v]] .. children[start[v + 1] - 1] (link indices).
struct ChildLists {
  std::vector<int> start;
  std::vector<int> children;
};

ChildLists childLists(const Model& model);

// Calls push(link) when the walk goes down the arc to `link` and pop(link) when it comes back up from it, children in
// link order. No recursion: a 100,000-link chain is fine. Each link is pushed once and popped once, a parent pushed
// before and popped after each of its descendants.
template <typename Push, typename Pop>
void depthFirstTraversal(const Model& model, Push&& push, Pop&& pop) {
  const ChildLists lists = childLists(model);
  // The path from the root to the current node: each node with the position of its next child to visit.
  struct Visit {
    int node;
    int nextChild;
  };
  std::vector<Visit> path{{0, lists.start[0]}};
  while (true) {
    Visit& top = path.back();
    if (top.nextChild == lists.start[top.node + 1]) {
      if (top.node == 0) break;  // the root's children are all explored: done
      pop(top.node - 1);
      path.pop_back();
      continue;
    }
    const int link = lists.children[top.nextChild++];
    push(link);
    path.push_back({link + 1, lists.start[link + 1]});
  }
}

enum class TraversalStep { Push, Pop };

// Their names for interfaces (enum_names.hpp).
constexpr std::pair<TraversalStep, const char*> kTraversalStepNames[] = {
    {TraversalStep::Push, "push"},
    {TraversalStep::Pop, "pop"},
};

struct TraversalEvent {
  TraversalStep step;
  int link;
};

// The walk as a list: 2 * links.size() events, what the step-through shows.
std::vector<TraversalEvent> traversalEvents(const Model& model);

}  // namespace ikplay
