#pragma once
// Leapfrog (velocities at half steps) for spheres, with Cundall's non-viscous local
// damping on each degree of freedom: F_damped = F - d |F| sign(v) (SPEC section 5).
// A sphere glued to a plate (particles.heldBy) moves with the plate and does not spin.
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"
#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

// sign(v): 1, -1, or 0 (for 0 and NaN), from comparison masks rather than a branch (the
// signs of velocities are random, so a branch mispredicts half the time)
inline double signOf(double v) {
  const std::uint64_t positive = -std::uint64_t(v > 0), negative = -std::uint64_t(v < 0);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(1.0) & positive) |
                               (std::bit_cast<std::uint64_t>(-1.0) & negative));
}

// one component of Cundall's damping: the force less d |F| in the direction of motion
inline double damped(double f, double v, double d) { return f - d * std::abs(f) * signOf(v); }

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
