#include "protocol/crack_record.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "sim/sphere_record.hpp"

namespace demcrete {

void CrackRecord::observe(const Simulation& sim) {
  const std::size_t count = sim.brokenLinks();
  if (count == counted_) return;
  counted_ = count;
  const Particles& p = sim.particles;
  const Links& l = sim.links;
  const Domain& d = sim.domain();
  std::string seen;  // the pairs this rank saw break, for the others
  for (std::size_t k = 0; k < l.size(); ++k) {
    if (!l.state.broken(k) || !d.owned(l.a[k])) continue;
    std::uint32_t a = p.sampleIndex[l.a[k]], b = p.sampleIndex[l.b[k]];
    if (a > b) std::swap(a, b);
    if (!seen_.insert({a, b}).second) continue;
    links_.push_back({sim.steps(), a, b, 0.5 * (p.position[l.a[k]] + p.position[l.b[k]])});
    putRaw(seen, a);
    putRaw(seen, b);
  }
  if (!d.several()) return;
  const std::vector<std::string> received =
      d.ranks->exchange(std::vector<std::string>(std::size_t(d.ranks->size()), seen));
  for (const std::string& pairs : received)
    for (std::size_t at = 0; at < pairs.size();) {
      const auto a = takeRaw<std::uint32_t>(pairs, at);
      seen_.insert({a, takeRaw<std::uint32_t>(pairs, at)});
    }
}

void CrackRecord::restore(std::vector<BrokenLink> links, const Simulation& sim) {
  seen_.clear();
  for (const BrokenLink& l : links) seen_.insert({l.a, l.b});
  // (rank 0 holds the record so far: all of it came before the links this run breaks)
  links_ = sim.domain().ranks->root() ? std::move(links) : std::vector<BrokenLink>{};
  counted_ = sim.brokenLinks();
}

std::vector<BrokenLink> CrackRecord::whole(const Ranks& ranks) const {
  if (ranks.size() == 1) return links_;
  std::string mine, all;
  for (const BrokenLink& l : links_) putRaw(mine, l);
  ranks.gatherToRoot(mine, [&](std::string_view piece) { all.append(piece); });
  std::vector<BrokenLink> out;
  for (std::size_t at = 0; at < all.size();) out.push_back(takeRaw<BrokenLink>(all, at));
  // (rank after rank, each by step: by step, and within a step in rank order, which is gid
  // order)
  std::stable_sort(out.begin(), out.end(),
                   [](const BrokenLink& x, const BrokenLink& y) { return x.step < y.step; });
  return out;
}

}  // namespace demcrete
