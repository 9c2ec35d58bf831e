#pragma once
// Leapfrog (velocities at half steps) for spheres, with Cundall's non-viscous local
// damping on each degree of freedom: F_damped = F - d |F| sign(v) (SPEC section 5).
// A sphere glued to a body (particles.heldBy) moves with the body and does not spin.
// With AVX2 or AVX-512, W spheres at a time (sim/integrator_lanes.hpp), the same bits.
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/exact_sum.hpp"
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

// one component of the damping's power over the step, per dt: the force it took, d |f|
// sign(v), times the mean of the velocities before and after [W]
inline double dampingPower(double resisted, double before, double after) {
  return resisted * (0.5 * (before + after));
}

// one velocity component's update; its damping power into `power` when given
inline double dampedUpdate(double v, double f, double byMass, double d, double* power) {
  const double resisted = d * std::abs(f) * signOf(v);
  const double after = v + byMass * (f - resisted);
  if (power) *power = dampingPower(resisted, v, after);
  return after;
}

// sphere i: half-step velocities from the step's force and torque, then the position;
// `power`, when given, gets the damping's power of its six components (translation x, y, z,
// rotation x, y, z; zeros for a glued sphere)
inline void integrateSphere(Particles& p, const std::vector<Body>& bodies, double damping,
                            double dt, std::size_t i, double* translationPower = nullptr,
                            double* rotationPower = nullptr) {
  if (!p.heldBy.empty() && p.heldBy[i] >= 0) {
    p.velocity[i] = bodyVelocityAt(bodies[p.heldBy[i]], p.position[i]);
    p.spin[i] = {};
    if (translationPower)
      for (int k = 0; k < 3; ++k) translationPower[k] = rotationPower[k] = 0;
  } else {
    const double byMass = dt / p.mass[i], byInertia = dt / p.inertia[i];
    Vec3 &v = p.velocity[i], &w = p.spin[i];
    const Vec3 &f = p.force[i], &t = p.torque[i];
    double* tp = translationPower;
    double* rp = rotationPower;
    v = {dampedUpdate(v.x, f.x, byMass, damping, tp),
         dampedUpdate(v.y, f.y, byMass, damping, tp ? tp + 1 : nullptr),
         dampedUpdate(v.z, f.z, byMass, damping, tp ? tp + 2 : nullptr)};
    w = {dampedUpdate(w.x, t.x, byInertia, damping, rp),
         dampedUpdate(w.y, t.y, byInertia, damping, rp ? rp + 1 : nullptr),
         dampedUpdate(w.z, t.z, byInertia, damping, rp ? rp + 2 : nullptr)};
  }
  p.position[i] += dt * p.velocity[i];
}

// the damping's work over the step of a block of `spheres` consecutive spheres (at most
// linkBlockSize) from their components' power (3 per sphere), summed sphere after sphere in
// a double, then added exactly: one exact addition per block. The blocks are runs of
// linkBlockSize gids from a multiple of it, whole on one rank (sim/domain.hpp: evenSplit)
// and on one thread, so that the sum has the same bits for any thread count, rank count and
// build [J]
inline void addDampingWork(ExactSum& work, const double* translation, const double* rotation,
                           std::size_t spheres, double dt) {
  double power = 0;
  for (std::size_t j = 0; j < spheres; ++j) {
    const double* t = translation + 3 * j;
    const double* r = rotation + 3 * j;
    power += ((t[0] + t[1]) + t[2]) + ((r[0] + r[1]) + r[2]);
  }
  if (power != 0) work.add(power * dt);
}

// spheres [begin, end) of one thread, by integrateSphere or in lanes (sim/integrator_lanes.hpp),
// in blocks of linkBlockSize spheres (from the first of the rank's own, whose gid is a
// multiple of it); `dampingWork`, when given, gets each block's damping work, exactly
// (sim/energy.hpp)
struct IntegratorChunk {
  Particles& p;
  const std::vector<Body>& bodies;
  double damping, dt;
  std::size_t begin, end;
  ExactSum* dampingWork = nullptr;
};
void integrateChunkScalar(IntegratorChunk& c);
void integrateChunkAvx2(IntegratorChunk& c);
void integrateChunkAvx512(IntegratorChunk& c);

// the spheres [begin, end) (by default all of them; a rank's own spheres, sim/domain.hpp), on
// the given build (the same bits on each); what the damping dissipated over the step is
// added to `dampingWork`, when given [J]
void integrate(Particles& p, const std::vector<Body>& bodies, double damping, double dt,
               SimdPath path = activeSimdPath(), ExactSum* dampingWork = nullptr,
               std::size_t begin = 0, std::size_t end = std::size_t(-1));

}  // namespace demcrete
