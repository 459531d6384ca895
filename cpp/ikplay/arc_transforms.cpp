// Per-arc attachment and articulation, from the joint types' own motion functions.
#include "ikplay/arc_transforms.hpp"

#include "ikplay/joints/joint_type.hpp"

namespace ikplay {

void arcTransforms(const Model& model, const std::vector<double>& pose, ArcData& data) {
  data.arcs.resize(model.links.size());
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    ArcTransform& arc = data.arcs[i];
    arc.attachment = link.origin;
    double coupled;
    arc.articulation =
        link.moves() ? jointMotion(link.joint, model.jointValues(link, pose.data(), coupled)) : Transform{};
    arc.arc = arc.attachment * arc.articulation;
  }
  forwardKinematics(model, pose, data.frames);
}

}  // namespace ikplay
