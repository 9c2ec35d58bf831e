#pragma once
// Leapfrog (velocities at half steps) for spheres, with Cundall's non-viscous local
// damping on each degree of freedom: F_damped = F - d |F| sign(v) (SPEC section 5).
// A sphere glued to a body (particles.heldBy) moves with the body and does not spin.
// With AVX2 or AVX-512, W spheres at a time (sim/integrator_lanes.hpp), the same bits.
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/simd_path.hpp"
#include "model/body.hpp"
#include "model/particles.hpp"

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

// sphere i: half-step velocities from the step's force and torque, then the position
inline void integrateSphere(Particles& p, const std::vector<Body>& bodies, double damping,
                            double dt, std::size_t i) {
  if (!p.heldBy.empty() && p.heldBy[i] >= 0) {
    p.velocity[i] = bodyVelocityAt(bodies[p.heldBy[i]], p.position[i]);
    p.spin[i] = {};
  } else {
    p.velocity[i] += (dt / p.mass[i]) * damped(p.force[i], p.velocity[i], damping);
    p.spin[i] += (dt / p.inertia[i]) * damped(p.torque[i], p.spin[i], damping);
  }
  p.position[i] += dt * p.velocity[i];
}

// spheres [begin, end) of one thread, by integrateSphere or in lanes (sim/integrator_lanes.hpp)
struct IntegratorChunk {
  Particles& p;
  const std::vector<Body>& bodies;
  double damping, dt;
  std::size_t begin, end;
};
void integrateChunkAvx2(IntegratorChunk& c);
void integrateChunkAvx512(IntegratorChunk& c);

// every sphere, on the given build (the same bits on each)
void integrate(Particles& p, const std::vector<Body>& bodies, double damping, double dt,
               SimdPath path = activeSimdPath());

}  // namespace demcrete
