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

Transform translation(const glm::dvec3& offset);
Transform rotationX(double angle);
Transform rotationZ(double angle);

}  // namespace ikplay
