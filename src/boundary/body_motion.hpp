#pragma once
// Body motion: each body's pose advances by its velocities over a step, after the spheres
// (sim/simulation.cpp): its position by its velocity, its radius by its radius rate, its
// normal (axis) turned by its angular velocity about `position` (Rodrigues' formula for the
// rotation by the angle |w| dt about w / |w|), and its orientation by the same rotation.
#include <cmath>
#include <vector>

#include "model/body.hpp"

namespace demcrete {

// v turned by the rotation vector theta [rad]
inline Vec3 rotated(const Vec3& v, const Vec3& theta) {
  const double angle = norm(theta);
  if (!(angle > 0)) return v;
  const Vec3 k = theta * (1.0 / angle);
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * cross(k, v) + ((1.0 - c) * dot(k, v)) * k;
}

inline void moveBodies(std::vector<Body>& bodies, double dt) {
  for (Body& b : bodies) {
    b.position += dt * b.velocity;
    if (b.radialVelocity != 0) b.radius += dt * b.radialVelocity;
    if (!(b.angularVelocity == Vec3{})) {
      const Vec3 n = rotated(b.normal, dt * b.angularVelocity);
      b.normal = n * (1.0 / norm(n));  // unit to the last bit it can be
      b.orientation = normalized(rotationQuaternion(dt * b.angularVelocity) * b.orientation);
    }
  }
}

}  // namespace demcrete
