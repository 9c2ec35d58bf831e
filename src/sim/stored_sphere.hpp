#pragma once
// A sphere's record in the checkpoint's section "particles" (sim/simulation_state.cpp, its
// only user): read and checked, then put in its place among the spheres a rank holds (all of
// them on one rank; its run and its partners at a resume on several).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

#include "model/particles.hpp"
#include "record/binary_sections.hpp"

namespace demcrete::records {

// a sphere's record in the section "particles", checked: held by no body or one of `bodies`
struct StoredSphere {
  Vec3 position, velocity, spin, force, torque;
  double radius, mass, inertia, densityScale;
  std::uint32_t sampleIndex, removed;
  std::int8_t heldBy;
};

inline StoredSphere readSphere(ByteReader& s, std::size_t g, std::size_t bodies) {
  StoredSphere r;
  for (Vec3* v : {&r.position, &r.velocity, &r.spin, &r.force, &r.torque}) *v = s.vec3();
  r.radius = s.f64();
  r.mass = s.f64();
  r.inertia = s.f64();
  r.densityScale = s.f64();
  r.sampleIndex = s.u32();
  r.heldBy = std::int8_t(s.u8());
  if (r.heldBy < -1 || int(r.heldBy) >= int(bodies))
    s.fail(fmt::format("sphere {} held by body {}: no such body", g, r.heldBy));
  r.removed = s.u32();
  return r;
}

inline void put(Particles& p, std::vector<std::uint32_t>& removedPerSphere, std::size_t i,
                const StoredSphere& r) {
  p.position[i] = r.position;
  p.velocity[i] = r.velocity;
  p.spin[i] = r.spin;
  p.force[i] = r.force;
  p.torque[i] = r.torque;
  p.radius[i] = r.radius;
  p.mass[i] = r.mass;
  p.inertia[i] = r.inertia;
  p.densityScale[i] = r.densityScale;
  p.sampleIndex[i] = r.sampleIndex;
  p.heldBy[i] = r.heldBy;
  removedPerSphere[i] = r.removed;
}

// room for `n` spheres (and their removed links' ends): those held before are kept, the others
// are to be put
inline void holdSpheres(Particles& p, std::vector<std::uint32_t>& removedPerSphere, std::size_t n) {
  for (auto* v : {&p.position, &p.velocity, &p.spin, &p.force, &p.torque}) v->resize(n);
  for (auto* v : {&p.radius, &p.mass, &p.inertia, &p.densityScale}) v->resize(n);
  p.sampleIndex.resize(n);
  p.heldBy.resize(n, -1);
  removedPerSphere.resize(n);
}

}  // namespace demcrete::records
