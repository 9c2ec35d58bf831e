#pragma once
// Leapfrog (velocities at half steps) for spheres, with Cundall's non-viscous local
// damping on each degree of freedom: F_damped = F - d |F| sign(v) (SPEC section 5).
#include <cmath>

#include "core/parallel.hpp"
#include "model/particles.hpp"

namespace demcrete {

// one component of Cundall's damping: the force less d |F| in the direction of motion
inline double damped(double f, double v, double d) {
  return f - d * std::abs(f) * (v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0));
}

inline Vec3 damped(const Vec3& f, const Vec3& v, double d) {
  return {damped(f.x, v.x, d), damped(f.y, v.y, d), damped(f.z, v.z, d)};
}

inline void integrate(Particles& p, double damping, double dt) {
  const long n = long(p.size());
#pragma omp parallel for schedule(static) if (n >= minParallelItems)
  for (long i = 0; i < n; ++i) {
    p.velocity[i] += (dt / p.mass[i]) * damped(p.force[i], p.velocity[i], damping);
    p.spin[i] += (dt / p.inertia[i]) * damped(p.torque[i], p.spin[i], damping);
    p.position[i] += dt * p.velocity[i];
  }
}

}  // namespace demcrete
