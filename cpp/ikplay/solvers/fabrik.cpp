// FABRIK's forward and backward reaching over the goals' tree of joint points, O(n) per iteration.
#include "ikplay/solvers/fabrik.hpp"

#include <cmath>
#include <vector>

#include "ikplay/joints/joint_type.hpp"
#include "ikplay/solvers/cyclic_coordinate_descent.hpp"
#include "ikplay/solvers/sweep_step.hpp"

namespace ikplay {
namespace {

// Moves `point` to distance `length` from `anchor`, along the line between them.
glm::dvec3 placeAt(const glm::dvec3& anchor, const glm::dvec3& point, double length) {
  const glm::dvec3 direction = point - anchor;
  const double distance = glm::length(direction);
  return distance > 0.0 ? anchor + direction * (length / distance) : anchor;
}

// A point of FABRIK's tree: a moving joint on a goal's path, or a goal's effector (a leaf). Nodes are stored parent
// before child.
struct Node {
  int link = -1;  // the joint's link; for an effector, -1
  int goal = -1;  // the effector's goal; for a joint, -1
  int parent = -1;
  // From the parent node's world frame after its motion (the model's root frame for parent -1) to this joint's frame
  // before its motion; for an effector, to its point.
  Transform offset;
  // The distance from the parent node's point when the parent's joint only turns about an axis through its point (a
  // hinge): the offset's length, the same every sweep; else -1, measured each sweep.
  double bone = -1.0;
  double weight = 0.0;  // the goals' weights below
  int firstChild = -1;
  int nextSibling = -1;
};

// Links whose children lie within this fraction of their distance of the axis (or within kOnAxis scene units) do not
// decide the joint's angle: turning it barely moves them.
constexpr double kOnAxisFraction = 1e-9;
constexpr double kOnAxis = 1e-12;

// Whether a point whose offset from the joint is `from`, `across` of it perpendicular to the axis, lies off the axis.
// The squares decide first, without the two square roots (nearly every point of a chain is far off): since
// (f |from| + k)^2 <= 2 (f^2 |from|^2 + k^2), above twice that bound the lengths' comparison is true by a margin no
// rounding reaches; below it they are compared.
bool offAxis(const glm::dvec3& across, const glm::dvec3& from) {
  const double bound = kOnAxisFraction * kOnAxisFraction * glm::dot(from, from) + kOnAxis * kOnAxis;
  if (glm::dot(across, across) > 4.0 * bound) return true;
  return glm::length(across) > kOnAxisFraction * glm::length(from) + kOnAxis;
}
// How many levels of such points a joint looks through (a spherical joint is three zero-length links).
constexpr int kLookThrough = 3;
// A joint turns its next two bones toward the forward pass's points: its child alone would leave the rest of the chain
// where its own hinges cannot follow (aligning one bone, FABRIK crawled on 40-joint hinge chains at about 1/k).
constexpr int kBones = 2;
// And it turns the effectors it carries toward their targets, weighted as this many bones' points: with the bones
// alone a branch that needed its sub-base moved was outvoted by the branches content where they were (on the
// 4-effector tree from nearby starts 14 of 40 targets converged; with the effectors at weight 1, 40; at 3, chains also
// converged in fewer iterations than at 1: the 40-joint snake's median 11 against 16, and 40 with the bones alone).
constexpr double kEffectorWeight = 3.0;

class FabrikStep final : public SweepStep {
 public:
  explicit FabrikStep(const SolverContext& c) {
    const Model& model = c.model;
    std::vector<int> nodeOf(model.links.size(), -1);
    for (const Goal& goal : c.goals) {
      if (!goal.enabled || !goal.position) continue;
      for (int link = model.effectors[goal.effector].link; link >= 0; link = model.links[link].parent) {
        if (model.links[link].poseCount > 0) nodeOf[link] = 0;
      }
    }
    // Joints in link order (parents first), then the effectors.
    for (int link = 0; link < static_cast<int>(model.links.size()); ++link) {
      if (nodeOf[link] < 0) continue;
      nodeOf[link] = static_cast<int>(nodes_.size());
      Node node;
      node.link = link;
      node.parent = nearestNode(model, model.links[link].parent, nodeOf);
      nodes_.push_back(node);
    }
    joints_ = static_cast<int>(nodes_.size());
    for (size_t g = 0; g < c.goals.size(); ++g) {
      const Goal& goal = c.goals[g];
      if (!goal.enabled || !goal.position) continue;
      Node node;
      node.goal = static_cast<int>(g);
      node.parent = nearestNode(model, model.effectors[goal.effector].link, nodeOf);
      node.weight = goal.weight;
      nodes_.push_back(node);
    }
    for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
      Node& node = nodes_[i];
      if (node.parent < 0) continue;
      nodes_[node.parent].weight += node.weight;
      node.nextSibling = nodes_[node.parent].firstChild;
      nodes_[node.parent].firstChild = i;
    }
    effectorsBelow_.resize(joints_);
    for (int k = joints_; k < static_cast<int>(nodes_.size()); ++k) {
      for (int p = nodes_[k].parent; p >= 0; p = nodes_[p].parent) effectorsBelow_[p].push_back(k);
    }
    points_.resize(nodes_.size());
    reached_.resize(nodes_.size());
    frames_.resize(joints_);
    relative_.resize(joints_);
    onParent_.resize(nodes_.size());
    measureOffsets(c);
  }

 private:
  // The joint node at `link` or above it, -1 for none.
  static int nearestNode(const Model& model, int link, const std::vector<int>& nodeOf) {
    for (; link >= 0; link = model.links[link].parent) {
      if (nodeOf[link] >= 0) return nodeOf[link];
    }
    return -1;
  }

  // The offsets from the kinematics in c.point.data. Between two nodes there are only fixed joints and coupled ones
  // (mimics, whose motion is then taken at its value at the start of the sweep), so without coupled joints the
  // offsets are constant and measured once.
  void measureOffsets(const SolverContext& c) {
    const Model& model = c.model;
    const KinematicsData& data = c.point.data;
    for (Node& node : nodes_) {
      Transform here;
      if (node.link >= 0) {
        const Link& arc = model.links[node.link];
        here = (arc.parent < 0 ? model.root : data.links[arc.parent]) * arc.origin;
      } else {
        const Effector& effector = model.effectors[c.goals[node.goal].effector];
        here = data.links[effector.link] * translation(effector.offset);
      }
      node.offset = node.parent < 0 ? here : ikplay::inverse(data.links[nodes_[node.parent].link]) * here;
      if (node.parent >= 0) {
        const Joint& joint = model.links[nodes_[node.parent].link].joint;
        const bool hinge = jointTypeInfo(joint.type).angular && joint.pitch == 0.0;
        node.bone = hinge ? glm::length(node.offset.translation) : -1.0;
      }
    }
  }

  const Transform& parentFrame(const Node& node, const std::vector<Transform>& frames) const {
    static const Transform kIdentity;
    return node.parent < 0 ? kIdentity : frames[node.parent];
  }

  void sweep(SolverContext& c) override {
    const KinematicsData& data = c.point.data;
    if (c.model.hasMimics()) measureOffsets(c);
    // The joint frames after their motion, as forward kinematics gave them, each relative to its parent node's (which
    // the joints below keep while the pass turns those above: a child's frame is then one product, without the
    // trigonometry of its joint's motion), and every point.
    for (int i = 0; i < joints_; ++i) {
      frames_[i] = data.links[nodes_[i].link];
      relative_[i] = nodes_[i].parent < 0 ? frames_[i] : ikplay::inverse(frames_[nodes_[i].parent]) * frames_[i];
    }
    for (size_t i = 0; i < nodes_.size(); ++i) {
      const Node& node = nodes_[i];
      points_[i] = transformPoint(parentFrame(node, frames_), node.offset.translation);
      if (node.parent >= 0) onParent_[i] = transformPoint(relative_[node.parent], node.offset.translation);
    }
    forwardReaching(c);
    backwardReaching(c);
  }

  // Leaf to root: each point on the line from where its children were put, at its distance from them; a sub-base at
  // the weighted centroid of what its children ask.
  void forwardReaching(const SolverContext& c) {
    for (size_t i = joints_; i < nodes_.size(); ++i) reached_[i] = *c.goals[nodes_[i].goal].position;
    for (int i = joints_ - 1; i >= 0; --i) {
      glm::dvec3 sum(0.0);
      for (int child = nodes_[i].firstChild; child >= 0; child = nodes_[child].nextSibling) {
        const double bone = nodes_[child].bone;
        const double length = bone >= 0.0 ? bone : glm::length(points_[child] - points_[i]);
        sum += nodes_[child].weight * placeAt(reached_[child], points_[i], length);
      }
      reached_[i] = nodes_[i].weight > 0.0 ? sum / nodes_[i].weight : points_[i];
    }
  }

  // Root to leaf: each joint's value from its frame (its parent's new frame and its relative frame), the points below
  // it and its effectors, which turn (or slide) with it; each change carried to those effectors. A joint's motion by
  // `change` after its motion to q is its motion to q + change (rotations and screws about one axis compose), so the
  // new frame is the frame moved by the change.
  void backwardReaching(SolverContext& c) {
    effectors_.assign(points_.begin() + joints_, points_.end());
    for (int i = 0; i < joints_; ++i) {
      const Node& node = nodes_[i];
      const Link& arc = c.model.links[node.link];
      const JointTypeInfo& type = jointTypeInfo(arc.joint.type);
      double& q = c.point.pose[arc.poseIndex];
      const Transform frame = node.parent < 0 ? relative_[i] : frames_[node.parent] * relative_[i];
      const glm::dvec3 axis = frame.rotation * arc.joint.axis;
      const bool turns = type.angular;
      AxisAlignment alignment;
      for (int child = node.firstChild; child >= 0; child = nodes_[child].nextSibling) {
        align(frame, axis, child, frame, -1, turns, kBones, kLookThrough, alignment);
      }
      for (int k : effectorsBelow_[i]) {
        const glm::dvec3 from = effectors_[k - joints_] - frame.translation;
        const glm::dvec3 to = reached_[k] - frame.translation;
        alignment.add(axis, from, to, kEffectorWeight * nodes_[k].weight);
        alignment.addAxial(glm::dot(to - from, axis), kEffectorWeight * nodes_[k].weight);
      }
      const double before = q;
      bool optimum = false;  // a hinge turned by the alignment's optimum
      if (turns) {
        const double lower = c.bounds.lower[arc.poseIndex];
        const double upper = c.bounds.upper[arc.poseIndex];
        q = alignment.bestWithin(q, lower, upper, arc.joint.pitch, &optimum);
      } else if (alignment.axialWeight > 0.0) {
        // A slide moves every point alike: by their weighted mean gap along the axis.
        q = clampToBounds(c.bounds, arc.poseIndex, q + alignment.axialGap / alignment.axialWeight);
      }
      frames_[i] = frame;
      if (q == before) continue;
      if (optimum) {
        // Its cosine and sine are the alignment's own (most joints of a sweep within their limits).
        double cosine, sine;
        alignment.optimumTurn(cosine, sine);
        turnAboutAxis(frames_[i].rotation, arc.joint.axis, cosine, sine);
      } else {
        const double change = q - before;
        type.moveFrame(frames_[i], arc.joint, &change);
      }
      // Each effector keeps its place in the joint's frame: from the old frame into the new one.
      const glm::dmat3 back = glm::transpose(frame.rotation);
      for (int k : effectorsBelow_[i]) {
        glm::dvec3& effector = effectors_[k - joints_];
        effector = transformPoint(frames_[i], back * (effector - frame.translation));
      }
    }
  }

  // Adds the pair of node `child` (where it is, where the forward pass put it) to the alignment of the joint with frame
  // `joint` and world `axis`, and while `bones` last, the pairs of the points below it. `child` hangs from the world
  // frame `carrier` (via < 0) or from the frame of node `via`, which hangs from `carrier` (onParent_ places `child`
  // there): a node's frame is composed only when the points below it are needed. For a joint that `turns`, a point on
  // the axis does not count as a bone (it adds only its gap along the axis, for a screw): up to `passes` of them hand
  // the turn on to the points below.
  void align(const Transform& joint, const glm::dvec3& axis, int child, const Transform& carrier, int via, bool turns,
             int bones, int passes, AxisAlignment& alignment) const {
    const Node& node = nodes_[child];
    const glm::dvec3 point = transformPoint(carrier, via < 0 ? node.offset.translation : onParent_[child]);
    const glm::dvec3 from = point - joint.translation;
    const glm::dvec3 to = reached_[child] - joint.translation;
    const glm::dvec3 across = from - glm::dot(from, axis) * axis;
    alignment.addAxial(glm::dot(to - from, axis), node.weight);
    if (!turns || offAxis(across, from)) {
      alignment.add(axis, from, to, node.weight);
      --bones;
    } else if (passes-- == 0) {
      return;
    }
    if (bones == 0 || node.link < 0 || node.firstChild < 0) return;
    const Transform own = via < 0 ? carrier : carrier * relative_[via];  // the frame `child` hangs from
    for (int below = node.firstChild; below >= 0; below = nodes_[below].nextSibling) {
      align(joint, axis, below, own, child, turns, bones, passes, alignment);
    }
  }

  std::vector<Node> nodes_;
  std::vector<std::vector<int>> effectorsBelow_;  // per joint node: the effector nodes it carries
  int joints_ = 0;                                // nodes_[0, joints_) are joints, the rest effectors
  std::vector<glm::dvec3> points_;                // where each point is at the start of the iteration
  std::vector<glm::dvec3> reached_;               // where the forward pass put it
  std::vector<Transform> frames_;  // each joint's world frame after its motion (new ones during backward reaching)
  // At the iteration's start: each joint's frame after its motion in its parent node's, and each point in the frame
  // its parent node hangs from.
  std::vector<Transform> relative_;
  std::vector<glm::dvec3> onParent_;
  std::vector<glm::dvec3> effectors_;  // each effector node's position during backward reaching
};

}  // namespace

extern const SolverMethodInfo kFabrikMethod{
    "fabrik",
    "FABRIK",
    "Forward and backward reaching over the joint points: effectors onto their targets and back from the base, "
    "sub-bases at their branches' centroid, each joint turned in its own plane within its limits; position goals.",
    {},
    {false, false, true, true, false, false},
    {"limits"},
    // Stalled once ten iterations remove less than 1 % of the error (with a time budget a restart then does better:
    // the 4-effector tree in 5 ms went from 60 % to 73 %; no chain lost a target).
    {{"stallTolerance", 0.01}},
    [](const SolverContext& c) -> std::unique_ptr<MethodStep> { return std::make_unique<FabrikStep>(c); }};

}  // namespace ikplay
