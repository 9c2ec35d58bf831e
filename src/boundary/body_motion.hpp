#pragma once
// Body motion: each body's pose advances by its velocities over a step, after the spheres
// (sim/simulation.cpp): its position by its velocity, its radius by its radius rate, its
// normal (axis) turned by its angular velocity about `position` (Rodrigues' formula for the
// rotation by the angle |w| dt about w / |w|), and its orientation by the same rotation.
// A free body first takes its velocities from the spheres' load on it, by the spheres'
// leapfrog: v(n+1/2) = v(n-1/2) + dt F_n / m along its normal only (freedom axial), or
// whole with its angular momentum L(n+1/2) = L(n-1/2) + dt T_n and w = I^-1 L for the
// inertia of a body symmetric about its normal (freedom all).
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

// a free body's angular velocity from its angular momentum: L / I_t across the normal n,
// (n . L) / I_a along it
inline Vec3 angularVelocityOf(const Body& b) {
  const double along = dot(b.normal, b.angularMomentum);
  return b.angularMomentum * (1.0 / b.transverseInertia) +
         (along * (1.0 / b.axialInertia - 1.0 / b.transverseInertia)) * b.normal;
}

inline void accelerateFreeBodies(std::vector<Body>& bodies, double dt) {
  for (Body& b : bodies) {
    if (b.freedom == BodyFreedom::prescribed) continue;
    if (b.freedom == BodyFreedom::axial) {
      b.velocity += (dt * dot(b.force, b.normal) / b.mass) * b.normal;
      continue;
    }
    b.velocity += (dt / b.mass) * b.force;
    b.angularMomentum += dt * b.torque;
    b.angularVelocity = angularVelocityOf(b);
  }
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
