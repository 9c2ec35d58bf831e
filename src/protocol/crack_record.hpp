#pragma once
// The links of a run as they break, each once, with the step and where (its midpoint): what
// a crack pattern is drawn from (record/broken_link_csv.hpp). Observed after every step: a
// broken link stays in the list at least to the start of the next step (compaction comes
// with the next detection), so none is missed. Saved with a checkpoint's outputs, so that a
// resumed run writes the record of a run never stopped.
// On several ranks (sim/domain.hpp) each rank records the links of its own spheres a, every
// rank knows every link seen (a link whose sphere changes owner is not recorded twice), and
// whole() gives rank 0 the record of one rank: by step, and in gid order within a step.
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "record/broken_link_csv.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

class CrackRecord {
 public:
  // the links broken since the last call (none when the count of broken links is the same);
  // a collective
  void observe(const Simulation& sim);
  // back to a saved record of `sim` (whole), restored from the same checkpoint
  void restore(std::vector<BrokenLink> links, const Simulation& sim);
  // the whole record on rank 0, in the order of one rank; the other ranks' empty (a
  // collective)
  std::vector<BrokenLink> whole(const Ranks& ranks) const;

 private:
  std::size_t counted_ = 0;                                 // sim.brokenLinks() at the last call
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen_;  // sample indices, every rank's
  std::vector<BrokenLink> links_;                           // this rank's, by step
};

}  // namespace demcrete
