// The kinematic tree: links hanging from their parents by arcs (attachment transform + joint articulation), and
// named effectors. A Model is a description only; what algorithms compute lives in their own data structs.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ikplay/flags.hpp"
#include "ikplay/transform.hpp"

namespace ikplay {

// Invalid input anywhere in the library: the message starts with the path of the offending field,
// e.g. "links[3].joint.axis: must be a non-zero 3-vector".
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The joint types; what each one does lives in joints/ (joint_type.hpp), in this order.
enum class JointType { Revolute, Prismatic, Helical, Fixed };

struct JointLimits {
  double min = 0.0;
  double max = 0.0;
};

// The articulation of an arc: motion about (revolute), along (prismatic) or about and along (helical) `axis`, in the
// link's frame after origin.
struct Joint {
  JointType type = JointType::Fixed;
  glm::dvec3 axis{0.0, 0.0, 1.0};     // unit length (normalised when built)
  std::optional<JointLimits> limits;  // applies to each of its values; a revolute joint without limits is continuous
  double value = 0.0;                 // the joint's (first) value in the scene's default pose
  double pitch = 0.0;                 // helical: translation along the axis per radian turned
};

// A joint coupled to another (URDF's mimic): it takes no pose value of its own; its value is
// multiplier * (the source joint's value) + offset. Its Jacobian column is the source's, times the multiplier.
struct Mimic {
  int source = -1;  // index of the link whose (1-value, uncoupled) joint it follows
  double multiplier = 1.0;
  double offset = 0.0;
};

struct Link {
  std::string name;
  int parent = -1;   // index into Model::links, -1 for a link attached to the root
  Transform origin;  // the fixed transform to the attachment point on the parent
  Joint joint;
  int poseIndex = -1;  // index of this joint's first value in the pose vector, -1 for a fixed joint
  int poseCount = 0;   // how many pose values the joint takes (its type's `values`): poseIndex .. poseIndex + count - 1
  std::optional<Mimic> mimic;  // a coupled joint: poseIndex -1, poseCount 0, yet it moves

  bool moves() const { return poseCount > 0 || mimic.has_value(); }
};

// A complex (multi-DOF) joint built as the lecture builds it, a sequence of 1-DOF revolute joints on zero-length
// links; recorded so that nothing has to guess the group back from the links.
struct ComplexJoint {
  std::string name;        // the last link's name; the others are "<name>.1", "<name>.2"
  std::string kind;        // "spherical" or "universal"
  std::vector<int> links;  // link indices, parent first
};

// A named point on a link: where IK goals act and what FK reports.
struct Effector {
  std::string name;
  int link = 0;
  glm::dvec3 offset{0.0};  // in the link's frame
};

// Links are kept parent-before-child, so forward kinematics is one loop. `links` and `effectors` are public for
// reading; add to them only through the builders, which keep the name indices and the pose numbering. The pose vector
// holds one value per non-fixed joint, in the order the joints were added (the scene's order), independent of the link
// order.
class Model {
 public:
  Transform root;  // pose of the root in world coordinates
  std::vector<Link> links;
  std::vector<Effector> effectors;
  std::vector<ComplexJoint> complexJoints;

  // Builders validate their arguments and throw InvalidInput naming `field` (e.g. "links[2]") on error.
  // `parent` is a link index or -1; a child must be added after its parent.
  int addLink(const std::string& name, int parent, const Transform& origin, const Joint& joint,
              const std::string& field = "link");
  // Multi-DOF joints as sequences of 1-DOF revolute joints with zero-length links between them (the lecture's
  // "complex" joints). The last link created carries `name`; intermediate ones are "<name>.1", "<name>.2".
  // Spherical: R = Rx(q1) Ry(q2) Rz(q3), each about the frame the previous one left (intrinsic x-y-z, as
  // glm::eulerAngleXYZ). Universal: about axis1, then about axis2 as carried by the first rotation.
  // `limits` apply to each of the joint's angles.
  int addSphericalJoint(const std::string& name, int parent, const Transform& origin,
                        std::optional<JointLimits> limits = std::nullopt, const std::string& field = "link");
  int addUniversalJoint(const std::string& name, int parent, const Transform& origin, const glm::dvec3& axis1,
                        const glm::dvec3& axis2, std::optional<JointLimits> limits = std::nullopt,
                        const std::string& field = "link");
  int addEffector(const std::string& name, int link, const glm::dvec3& offset, const std::string& field = "effector");
  // Makes the joint of `link` follow the joint of `source` (value = multiplier * source + offset), removing its value
  // from the pose (the others keep their order). Both must be 1-value moving joints; a coupled joint is nobody's
  // source. Errors name "<field>.link", "<field>.multiplier", "<field>.offset" or `field`.
  void coupleJoint(int link, int source, double multiplier, double offset, const std::string& field = "mimic");

  int dof() const { return static_cast<int>(poseLinks_.size()); }
  int findLink(const std::string& name) const;      // -1 when absent
  int findEffector(const std::string& name) const;  // -1 when absent
  // Link index of the joint that owns each pose value.
  const std::vector<int>& poseLinks() const { return poseLinks_; }
  // The values the joint of `link` takes at `pose`: its own pose values, or for a coupled joint its value computed
  // into `coupled`. Only for a link that moves().
  const double* jointValues(const Link& link, const double* pose, double& coupled) const {
    if (!link.mimic) return pose + link.poseIndex;
    coupled = link.mimic->multiplier * pose[links[link.mimic->source].poseIndex] + link.mimic->offset;
    return &coupled;
  }
  bool hasMimics() const { return mimics_ > 0; }
  // Per pose value: whether a coupled joint follows the joint that owns it. Such a joint at q and at q plus a whole
  // turn are not one configuration (its follower moves by the multiplier times that turn), so it is not wrapped.
  Flags mimicSources() const;
  // The joints' `value`s as a pose.
  std::vector<double> defaultPose() const;
  // Renumbers the pose so joints come in the order of `links` (link indices, e.g. the scene's order when it listed
  // children before parents); links not named keep their relative order after those named.
  void orderPose(const std::vector<int>& links);
  // Throws InvalidInput ("pose: ...") unless `pose` has dof() finite values. Algorithms do not check (they run per
  // iteration): callers check once, where a pose enters the library. The field's text is made only for an error.
  void checkPose(const std::vector<double>& pose, std::string_view field = "pose") const;

 private:
  std::vector<int> poseLinks_;
  int mimics_ = 0;
  // Name lookups, so building a 100,000-link chain stays linear.
  std::unordered_map<std::string, int> linkNames_;
  std::unordered_map<std::string, int> effectorNames_;
};

// Largest magnitude accepted for any length or angle: bigger values are almost always unit mistakes and make
// double arithmetic lose all precision in FK.
constexpr double kMaxMagnitude = 1e9;

}  // namespace ikplay
