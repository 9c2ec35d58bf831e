#pragma once
// The energy balance's running sums (docs/LAW.md, "Energy"): what the boundaries did on
// the spheres and what the law and the damping dissipated, step by step, each an ExactSum
// so that the sums, like the motion, have the same bits for any thread count and SIMD
// path. What is stored (kinetic, elastic) and what the normal law dissipated are functions
// of the state, evaluated when asked (sim/energy.hpp); the ledger keeps the part of them
// that left the state: links compacted away.
#include <cstddef>
#include <cstdint>

#include "core/exact_sum.hpp"
#include "laws/pair_kinematics.hpp"

namespace demcrete {

// a step's (or a thread's) dissipation, as the law reports it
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

// the dissipation of a run of consecutive interactions, summed per block of BlockSize of
// them in a double, in their order, then exactly: one exact addition per block and kind
// instead of one per interaction, with the same bits for any thread count and SIMD path as
// long as every block is summed whole, by one thread, its interactions in increasing order
// (adding a zero changes no double sum, so a path may skip them)
template <std::size_t BlockSize>
class BlockSums {
 public:
  void add(std::size_t item, const Dissipation& d) {
    if (d.friction == 0 && d.rolling == 0 && d.softening == 0) return;
    const std::size_t block = item / BlockSize;
    if (block != block_) {
      flush();
      block_ = block;
    }
    partial_.friction += d.friction;
    partial_.rolling += d.rolling;
    partial_.softening += d.softening;
  }
  // the block under way into `sums` (at the end of a run)
  void flush() {
    sums.add(partial_);
    partial_ = {};
  }

  DissipationSums sums;

 private:
  std::size_t block_ = std::size_t(-1);
  Dissipation partial_;
};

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
};

}  // namespace demcrete
