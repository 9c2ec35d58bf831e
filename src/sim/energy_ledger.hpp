#pragma once
// The energy balance's running sums (docs/LAW.md, "Energy"): what the boundaries did on
// the spheres and what the law and the damping dissipated, step by step, each an ExactSum
// so that the sums, like the motion, have the same bits for any thread count and SIMD
// path. What is stored (kinetic, elastic) and what the normal law dissipated are functions
// of the state, evaluated when asked (sim/energy.hpp); the ledger keeps the part of them
// that left the state: links compacted away.
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/exact_sum.hpp"
#include "core/ranks.hpp"
#include "laws/pair_kinematics.hpp"

namespace demcrete {

// a step's (or a thread's, or a rank's) dissipation, as the law reports it: each
// interaction's terms added exactly, so that the sums do not depend on which thread, SIMD
// path or rank evaluated which interaction, nor in which order
struct DissipationSums {
  ExactSum friction, rolling, softening;

  void add(const Dissipation& d) {
    if (d.friction != 0) friction.add(d.friction);
    if (d.rolling != 0) rolling.add(d.rolling);
    if (d.softening != 0) softening.add(d.softening);
  }
  void add(const DissipationSums& o) {
    friction.add(o.friction);
    rolling.add(o.rolling);
    softening.add(o.softening);
  }
};

// On several ranks (sim/domain.hpp) the boundaries' work is the same on every rank (their
// loads are summed over the ranks first), while each rank's ledger holds its own part of
// what the law and the damping dissipated and of the links compacted away: `total` adds
// the ranks' parts, exactly, when the ledger is read, so that no step waits for the others
// to count its dissipation.
struct EnergyLedger {
  bool started = false;  // `initial` is set (after the first step's forces)
  double initial = 0;    // kinetic + elastic when the run started [J]
  ExactSum work;         // by the bodies and the membrane on the spheres [J], over the
                         // steps' motions to the last half step
  double workAhead = 0;  // the part of it past the last step's positions [J]
  ExactSum workIn;       // its steps that put energy in (the balance's scale) [J]
  DissipationSums law;   // friction, rolling, softening as the law counted them [J]
  ExactSum damping;      // by the local damping [J]
  // what the state functions held for links compacted away [J]
  ExactSum compactionRemoved, softeningRemoved;

  // the whole ledger from the ranks' parts (a collective: every rank calls it)
  EnergyLedger total(const Ranks& ranks) const {
    EnergyLedger t = *this;
    if (ranks.size() == 1) return t;
    std::array<ExactSum, 6> parts{law.friction, law.rolling,       law.softening,
                                  damping,      compactionRemoved, softeningRemoved};
    ranks.sum(parts);
    t.law = {parts[0], parts[1], parts[2]};
    t.damping = parts[3];
    t.compactionRemoved = parts[4];
    t.softeningRemoved = parts[5];
    return t;
  }
};

}  // namespace demcrete
