// The child lists the depth-first walk follows, and the walk recorded as events.
#include "ikplay/depth_first_traversal.hpp"

namespace ikplay {

ChildLists childLists(const Model& model) {
  const int n = static_cast<int>(model.links.size());
  ChildLists lists;
  // Count each node's children (link i's parent is node parent + 1), then prefix sums give where each list starts.
  lists.start.assign(n + 2, 0);
  for (const Link& link : model.links) ++lists.start[link.parent + 2];
  for (int v = 0; v <= n; ++v) lists.start[v + 1] += lists.start[v];
  lists.children.resize(n);
  std::vector<int> fill(lists.start.begin(), lists.start.end() - 1);
  for (int i = 0; i < n; ++i) lists.children[fill[model.links[i].parent + 1]++] = i;
  return lists;
}

std::vector<TraversalEvent> traversalEvents(const Model& model) {
  std::vector<TraversalEvent> events;
  events.reserve(2 * model.links.size());
  depthFirstTraversal(
      model,
      [&](int link) {
        events.push_back({TraversalStep::Push, link});
      },
      [&](int link) {
        events.push_back({TraversalStep::Pop, link});
      });
  return events;
}

}  // namespace ikplay
