#pragma once
// State hashes, 64-bit FNV-1a: equal hashes mean bitwise equal states (used to show
// reproducibility across runs, thread counts and checkpoints).
//   stateHash(sim): the whole state of the time loop, every byte of its checkpoint sections
//     (Simulation::writeState: spheres, links, contacts, body contacts with their law states
//     and results, bodies, controls, servo, time step, counters, detection); what `demcrete
//     run` and `demcrete bench` print as `state_hash`; streamed, in pieces of
//     ByteWriter::flushBytes, so that it costs no memory beside the state.
//   stateHash(particles): the positions and spins only (what state_hash was before
//     checkpoints; docs/PERFORMANCE.md quotes values of both).
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/hash.hpp"
#include "model/particles.hpp"
#include "record/binary_sections.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

inline std::uint64_t stateHash(const Particles& p) {
  std::uint64_t h = fnvOffset;
  auto add = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const Vec3* v : {&p.position[i], &p.spin[i]}) {
      add(v->x);
      add(v->y);
      add(v->z);
    }
  }
  return h;
}

// the same hash over the spheres of every rank, in gid order (a collective; every rank gets
// rank 0's hash)
inline std::uint64_t particleHash(const Simulation& sim) {
  const Domain& d = sim.domain();
  if (!d.several()) return stateHash(sim.particles);
  std::string mine;
  const Particles& p = sim.particles;
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i)
    for (const Vec3* v : {&p.position[i], &p.spin[i]})
      mine.append(reinterpret_cast<const char*>(v), sizeof(Vec3));
  std::uint64_t h = fnvOffset;
  // (every piece is whole doubles: a rank's part is, and a piece of it a power of two)
  d.ranks->gatherToRoot(mine, [&](std::string_view bytes) {
    for (std::size_t at = 0; at + 8 <= bytes.size(); at += 8) {
      std::uint64_t bits;
      std::memcpy(&bits, bytes.data() + at, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
  });
  std::string out(reinterpret_cast<const char*>(&h), sizeof h);
  d.ranks->broadcast(out);
  std::memcpy(&h, out.data(), sizeof h);
  return h;
}

// each section's name, then its payload, hashed as they are written: never the whole state
// in memory a second time
class SectionHash final : public SectionSink {
 public:
  void begin(std::string_view name) override { hash_.write(name); }
  void payload(std::string_view bytes) override { hash_.write(bytes); }
  void end() override {}
  std::uint64_t hash() const { return hash_.hash(); }

 private:
  HashSink hash_;
};

// (on several ranks, a collective: every rank writes its part, rank 0 hashes the whole, and
// every rank gets rank 0's hash)
inline std::uint64_t stateHash(const Simulation& sim) {
  SectionHash hash;
  SectionWriter sections(hash);
  sim.writeState(sections);
  sections.finish();
  std::uint64_t h = hash.hash();
  const Ranks& ranks = *sim.domain().ranks;
  if (ranks.size() > 1) {
    std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
    ranks.broadcast(bytes);
    std::memcpy(&h, bytes.data(), sizeof h);
  }
  return h;
}

}  // namespace demcrete
