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

inline std::uint64_t stateHash(const Simulation& sim) {
  SectionHash hash;
  SectionWriter sections(hash);
  sim.writeState(sections);
  sections.finish();
  return hash.hash();
}

}  // namespace demcrete
