#pragma once
// Quaternion: a rotation as a unit quaternion (w, x, y, z), for the orientation of a rigid
// body (model/body.hpp). Composed by the Hamilton product, made from a rotation vector (the
// angle |theta| about theta / |theta|), turned into the rows of its rotation matrix. Fixed
// evaluation order, like Vec3.
#include <array>
#include <cmath>

#include "core/vec3.hpp"

namespace demcrete {

struct Quaternion {
  double w = 1, x = 0, y = 0, z = 0;
  constexpr bool operator==(const Quaternion&) const = default;
};

// the rotation by b, then by a
constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

constexpr Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

inline Quaternion normalized(const Quaternion& q) {
  const double s = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

// the rotation by the angle |theta| [rad] about theta / |theta|
inline Quaternion rotationQuaternion(const Vec3& theta) {
  const double angle = norm(theta);
  if (!(angle > 0)) return {};
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), s * theta.x, s * theta.y, s * theta.z};
}

// the rows of the rotation matrix of the unit quaternion q: v' = (rows[0].v, rows[1].v, ...)
constexpr std::array<Vec3, 3> rotationRows(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {Vec3{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          Vec3{2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          Vec3{2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
}

// how far a point at distance 1 from the centre moves between the orientations a and b:
// 2 sin(angle / 2) of the rotation from a to b [-]
inline double chordOfTurn(const Quaternion& a, const Quaternion& b) {
  const Quaternion d = b * conjugate(a);
  return 2.0 * std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

}  // namespace demcrete
