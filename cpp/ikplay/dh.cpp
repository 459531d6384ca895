// Denavit-Hartenberg chains as ordinary trees: each row's joint turns about (or slides along) z of its link frame.
#include "ikplay/dh.hpp"

namespace ikplay {

Model modelFromDh(const DhChain& chain, const Transform& root, const std::string& field) {
  Model model;
  model.root = root;
  const bool standard = chain.convention == DhConvention::Standard;
  // What follows the previous row's joint motion and has not yet been placed in a link's origin.
  Transform tail;
  int parent = -1;
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    const DhJoint& row = chain.joints[i];
    Joint joint;
    joint.type = row.type;
    joint.limits = row.limits;
    // The row's variable enters as Rz(q) (revolute) or Tz(q) (prismatic) right before Rz(theta) Tz(d); both
    // commute with Rz(theta), so the joint moves about or along the link frame's z and theta, d join the tail.
    const Transform fixed = rotationZ(row.theta) * translation({0.0, 0.0, row.d});
    const Transform twist = rotationX(row.alpha) * translation({row.a, 0.0, 0.0});
    const Transform origin = standard ? tail : tail * twist;
    parent = model.addLink("link" + std::to_string(i + 1), parent, origin, joint,
                           field + ".joints[" + std::to_string(i) + "]");
    tail = standard ? fixed * twist : fixed;
  }
  const Transform tool = chain.tool ? tail * *chain.tool : tail;
  const int toolLink = model.addLink("tool", parent, tool, Joint{}, field + ".tool");
  model.addEffector("tool", toolLink, glm::dvec3(0.0));
  return model;
}

}  // namespace ikplay
