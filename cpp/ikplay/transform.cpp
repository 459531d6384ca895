// Rigid transforms: composition, inversion and the conversions between rotation matrices, RPY and quaternions.
#include "ikplay/transform.hpp"

#include <cmath>

namespace ikplay {

Transform operator*(const Transform& a, const Transform& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

glm::dvec3 transformPoint(const Transform& t, const glm::dvec3& point) { return t.rotation * point + t.translation; }

Transform inverse(const Transform& t) {
  const glm::dmat3 inverseRotation = glm::transpose(t.rotation);
  return {inverseRotation, -(inverseRotation * t.translation)};
}

Transform fromXyzRpy(const glm::dvec3& xyz, const glm::dvec3& rpy) { return {rotationFromRpy(rpy), xyz}; }

glm::dmat3 rotationFromRpy(const glm::dvec3& rpy) {
  const double sr = std::sin(rpy.x), cr = std::cos(rpy.x);
  const double sp = std::sin(rpy.y), cp = std::cos(rpy.y);
  const double sy = std::sin(rpy.z), cy = std::cos(rpy.z);
  // Rz(yaw) * Ry(pitch) * Rx(roll), written out; GLM matrices are built column by column.
  return glm::dmat3(glm::dvec3(cy * cp, sy * cp, -sp),
                    glm::dvec3(cy * sp * sr - sy * cr, sy * sp * sr + cy * cr, cp * sr),
                    glm::dvec3(cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr));
}

glm::dvec3 rpyFromRotation(const glm::dmat3& r) {
  // r[column][row]. Pitch from the full column norm rather than asin, which loses precision near +-pi/2.
  const double pitch = std::atan2(-r[0][2], std::hypot(r[0][0], r[0][1]));
  if (std::hypot(r[0][0], r[0][1]) < 1e-12) {
    // Gimbal lock: only yaw - roll (or yaw + roll) is defined; put it all in yaw.
    return {0.0, pitch, std::atan2(-r[1][0], r[1][1])};
  }
  return {std::atan2(r[1][2], r[2][2]), pitch, std::atan2(r[0][1], r[0][0])};
}

Transform fromPositionQuaternion(const glm::dvec3& position, const glm::dquat& q) {
  return {glm::mat3_cast(glm::normalize(q)), position};
}

glm::dquat quaternionFromRotation(const glm::dmat3& rotation) {
  // glm::quat_cast branches on the largest component (Shepperd), so it stays accurate near 180-degree turns.
  glm::dquat q = glm::normalize(glm::quat_cast(rotation));
  return q.w < 0.0 ? -q : q;
}

glm::dmat3 axisAngleRotation(const glm::dvec3& axis, double angle) {
  return axisAngleRotation(axis, std::cos(angle), std::sin(angle));
}

glm::dmat3 axisAngleRotation(const glm::dvec3& axis, double c, double s) {
  const double t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return glm::dmat3(glm::dvec3(c + t * x * x, t * x * y + s * z, t * x * z - s * y),
                    glm::dvec3(t * x * y - s * z, c + t * y * y, t * y * z + s * x),
                    glm::dvec3(t * x * z + s * y, t * y * z - s * x, c + t * z * z));
}

Transform translation(const glm::dvec3& offset) { return {glm::dmat3(1.0), offset}; }

Transform rotationX(double angle) { return {axisAngleRotation({1.0, 0.0, 0.0}, angle), glm::dvec3(0.0)}; }

Transform rotationZ(double angle) { return {axisAngleRotation({0.0, 0.0, 1.0}, angle), glm::dvec3(0.0)}; }

}  // namespace ikplay
