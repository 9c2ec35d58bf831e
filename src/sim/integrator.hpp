#pragma once
// Leapfrog (velocities at half steps) for spheres, with Cundall's non-viscous local
// damping on each degree of freedom: F_damped = F - d |F| sign(v) (SPEC section 5).
// A sphere glued to a plate (particles.heldBy) moves with the plate and does not spin.
#include <cmath>
#include <vector>

#include "core/parallel.hpp"
#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

// one component of Cundall's damping: the force less d |F| in the direction of motion
inline double damped(double f, double v, double d) {
  return f - d * std::abs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0));
}

inline Vec3 damped(const Vec3& f, const Vec3& v, double d) {
  return {damped(f.x, v.x, d), damped(f.y, v.y, d), damped(f.z, v.z, d)};
}

inline void integrate(Particles& p, const std::vector<Plate>& plates, double damping, double dt) {
  const long n = long(p.size());
  const bool anyHeld = !p.heldBy.empty();
#pragma omp parallel for schedule(static) if (n >= minParallelItems)
  for (long i = 0; i < n; ++i) {
    if (anyHeld && p.heldBy[i] >= 0) {
      p.velocity[i] = plateVelocity(plates[p.heldBy[i]]);
      p.spin[i] = {};
    } else {
      p.velocity[i] += (dt / p.mass[i]) * damped(p.force[i], p.velocity[i], damping);
      p.spin[i] += (dt / p.inertia[i]) * damped(p.torque[i], p.spin[i], damping);
    }
    p.position[i] += dt * p.velocity[i];
  }
}

}  // namespace demcrete
