#include "protocol/crack_record.hpp"

#include <utility>

#include <algorithm>

namespace demcrete {

void CrackRecord::observe(const Simulation& sim) {
  const std::size_t count = sim.brokenLinks();
  if (count == counted_) return;
  counted_ = count;
  const Particles& p = sim.particles;
  const Links& l = sim.links;
  for (std::size_t k = 0; k < l.size(); ++k) {
    if (!l.state.broken(k)) continue;
    std::uint32_t a = p.sampleIndex[l.a[k]], b = p.sampleIndex[l.b[k]];
    if (a > b) std::swap(a, b);
    if (!seen_.insert({a, b}).second) continue;
    links_.push_back({sim.steps(), a, b, 0.5 * (p.position[l.a[k]] + p.position[l.b[k]])});
  }
}

void CrackRecord::restore(std::vector<BrokenLink> links, const Simulation& sim) {
  links_ = std::move(links);
  seen_.clear();
  for (const BrokenLink& l : links_) seen_.insert({l.a, l.b});
  counted_ = sim.brokenLinks();
}

}  // namespace demcrete
