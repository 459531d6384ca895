// Rigid transforms in double precision: the arc transforms, world frames and conversions the scene format uses.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace ikplay {

// A rotation matrix and a translation: cheaper to compose than 4x4 matrices and exact for rigid motion.
struct Transform {
  glm::dmat3 rotation{1.0};
  glm::dvec3 translation{0.0};
};

Transform operator*(const Transform& a, const Transform& b);
glm::dvec3 transformPoint(const Transform& t, const glm::dvec3& point);
Transform inverse(const Transform& t);

// URDF origin: translate by xyz, then rotate by R = Rz(yaw) * Ry(pitch) * Rx(roll).
Transform fromXyzRpy(const glm::dvec3& xyz, const glm::dvec3& rpy);
glm::dmat3 rotationFromRpy(const glm::dvec3& rpy);
glm::dvec3 rpyFromRotation(const glm::dmat3& rotation);

// Quaternions are stored by GLM as (w, x, y, z); the scene and JS use [x, y, z, w] as three.js does.
Transform fromPositionQuaternion(const glm::dvec3& position, const glm::dquat& q);
glm::dquat quaternionFromRotation(const glm::dmat3& rotation);

// Rotation by `angle` about the unit vector `axis` (Rodrigues).
glm::dmat3 axisAngleRotation(const glm::dvec3& axis, double angle);
// The same from the angle's cosine and sine.
glm::dmat3 axisAngleRotation(const glm::dvec3& axis, double cosine, double sine);
// rotation <- rotation * axisAngleRotation(axis, cosine, sine): a revolute joint's motion applied to its frame (inline:
// forward kinematics' inner loop). About a coordinate axis (every DH joint turns about z; chains built from links often
// alternate x and y) it only mixes two columns: a third of the work of composing two full rotations, and no Rodrigues
// matrix to build.
inline void turnAboutAxis(glm::dmat3& rotation, const glm::dvec3& axis, double cosine, double sine) {
  const auto mix = [&](int a, int b, double s) {  // columns a' = c a + s b, b' = c b - s a
    const glm::dvec3 u = rotation[a];
    const glm::dvec3 v = rotation[b];
    rotation[a] = cosine * u + s * v;
    rotation[b] = cosine * v - s * u;
  };
  // The axis is normalised, so a coordinate axis has its one non-zero component at +-1.
  if (axis.x == 0.0 && axis.y == 0.0) {
    mix(0, 1, axis.z * sine);  // Rz: x' = c x + s y
  } else if (axis.y == 0.0 && axis.z == 0.0) {
    mix(1, 2, axis.x * sine);  // Rx: y' = c y + s z
  } else if (axis.x == 0.0 && axis.z == 0.0) {
    mix(2, 0, axis.y * sine);  // Ry: z' = c z + s x
  } else {
    rotation = rotation * axisAngleRotation(axis, cosine, sine);
  }
}

Transform translation(const glm::dvec3& offset);
Transform rotationX(double angle);
Transform rotationZ(double angle);

}  // namespace ikplay
