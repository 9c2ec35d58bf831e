#pragma once
// The links of a run as they break, each once, with the step and where (its midpoint): what
// a crack pattern is drawn from (record/broken_link_csv.hpp). Observed after every step: a
// broken link stays in the list at least to the start of the next step (compaction comes
// with the next detection), so none is missed. Saved with a checkpoint's outputs, so that a
// resumed run writes the record of a run never stopped.
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "record/broken_link_csv.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

class CrackRecord {
 public:
  // the links broken since the last call (none when the count of broken links is the same)
  void observe(const Simulation& sim);
  // back to a saved record of `sim`, restored from the same checkpoint
  void restore(std::vector<BrokenLink> links, const Simulation& sim);
  const std::vector<BrokenLink>& links() const { return links_; }

 private:
  std::size_t counted_ = 0;                                 // sim.brokenLinks() at the last call
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen_;  // sample indices
  std::vector<BrokenLink> links_;
};

}  // namespace demcrete
