#pragma once
// A sphere as it moves between ranks (sim/domain.cpp's halo, sim/migration.cpp): everything
// of it that is not an interaction's, as the raw bytes of one build (the ranks of a run run
// one program), its padding zeroed so that the same sphere has the same bytes.
#include <cstdint>
#include <cstring>
#include <string>

#include "model/interactions.hpp"
#include "model/particles.hpp"

namespace demcrete {

struct SphereRecord {
  std::uint32_t gid, sampleIndex;
  std::int8_t heldBy;
  Vec3 position, velocity, spin;
  double radius, mass, inertia, densityScale;
};

inline SphereRecord recordOf(const Particles& p, std::uint32_t gid, Index i) {
  SphereRecord s;
  std::memset(static_cast<void*>(&s), 0, sizeof s);
  s.gid = gid;
  s.sampleIndex = p.sampleIndex[i];
  s.heldBy = p.heldBy[i];
  s.position = p.position[i];
  s.velocity = p.velocity[i];
  s.spin = p.spin[i];
  s.radius = p.radius[i];
  s.mass = p.mass[i];
  s.inertia = p.inertia[i];
  s.densityScale = p.densityScale[i];
  return s;
}

// the sphere appended to `p`, with no force or torque yet
inline void append(Particles& p, const SphereRecord& s) {
  p.sampleIndex.push_back(s.sampleIndex);
  p.heldBy.push_back(s.heldBy);
  p.position.push_back(s.position);
  p.velocity.push_back(s.velocity);
  p.spin.push_back(s.spin);
  p.force.push_back({});
  p.torque.push_back({});
  p.radius.push_back(s.radius);
  p.mass.push_back(s.mass);
  p.inertia.push_back(s.inertia);
  p.densityScale.push_back(s.densityScale);
}

// a value's bytes appended to `out`, and taken back from `in` at `at`
template <class T>
void putRaw(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
T takeRaw(const std::string& in, std::size_t& at) {
  T v;
  std::memcpy(static_cast<void*>(&v), in.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

}  // namespace demcrete
