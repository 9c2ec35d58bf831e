#include "sim/link_loop.hpp"

#include <cstddef>
#include <cstring>

#include "core/parallel.hpp"
#include "laws/link_law_lanes.hpp"
#include "sim/interaction_loop.hpp"

namespace demcrete {

namespace {

// a LinkState is sixteen 8-byte words in this order (the last one holds `broken`)
static_assert(sizeof(LinkState) == 16 * sizeof(double));
static_assert(offsetof(LinkState, tangential) == 5 * sizeof(double) &&
              offsetof(LinkState, broken) == 15 * sizeof(double));
static_assert(offsetof(LinkNormalState, dEq) == 0 && offsetof(LinkNormalState, dMin) == 8 &&
              offsetof(LinkNormalState, dRef) == 16 &&
              offsetof(LinkNormalState, unloadRatio) == 24 &&
              offsetof(LinkNormalState, maxOpening) == 32);
static_assert(offsetof(TangentialState, shear) == 0 && offsetof(TangentialState, bending) == 24 &&
              offsetof(TangentialState, twisting) == 48 && offsetof(TangentialState, normal) == 56);

// the group at k0 in lanes; false (nothing written) when a lane is not in the common case
[[gnu::always_inline]] inline bool evaluateGroup(Links& links, const LinkLaw& law,
                                                 const Particles& p, double dt, std::size_t k0) {
  LinkState* state = &links.state[k0];
  for (int l = 0; l < laneCount; ++l)
    if (state[l].broken) return false;

  // the states as four quarters of four words each, transposed into one Lanes per word
  const char* bytes = reinterpret_cast<const char*>(state);
  auto quarter = [&](int q, Lanes& w0, Lanes& w1, Lanes& w2, Lanes& w3) {
    auto row = [&](int l, Lanes& w) {
      std::memcpy(&w, bytes + l * sizeof(LinkState) + q * sizeof(Lanes), sizeof(Lanes));
    };
    row(0, w0);
    row(1, w1);
    row(2, w2);
    row(3, w3);
    transpose4(w0, w1, w2, w3);
  };
  LaneLinkState s;
  Lanes brokenWord;
  quarter(0, s.dEq, s.dMin, s.dRef, s.unloadRatio);
  quarter(1, s.maxOpening, s.shear.x, s.shear.y, s.shear.z);
  quarter(2, s.bending.x, s.bending.y, s.bending.z, s.twisting);
  quarter(3, s.normal.x, s.normal.y, s.normal.z, brokenWord);
  // a link's first step: no previous frame (a zero normal) to carry the history from
  const Lanes zero = broadcast(0.0);
  if (any(equal(s.normal.x, zero) & equal(s.normal.y, zero) & equal(s.normal.z, zero)))
    return false;

  const Index* a = &links.a[k0];
  const Index* b = &links.b[k0];
  auto ofA = [&](const std::vector<Vec3>& v) { return gatherLanes(v.data(), a); };
  auto ofB = [&](const std::vector<Vec3>& v) { return gatherLanes(v.data(), b); };
  const LaneKinematics k = laneKinematics(ofA(p.position), ofA(p.velocity), ofA(p.spin),
                                          lanesOf([&](int l) { return p.radius[a[l]]; }),
                                          ofB(p.position), ofB(p.velocity), ofB(p.spin),
                                          lanesOf([&](int l) { return p.radius[b[l]]; }), dt);

  LaneLinkResult r;
  if (!linkLawLanes(law, k, s, r)) return false;

  // the same quarters back, the last one with the bits of `broken` as they were
  char* target = reinterpret_cast<char*>(state);
  auto storeQuarter = [&](int q, Lanes w0, Lanes w1, Lanes w2, Lanes w3) {
    transpose4(w0, w1, w2, w3);
    auto row = [&](int l, const Lanes& w) {
      std::memcpy(target + l * sizeof(LinkState) + q * sizeof(Lanes), &w, sizeof(Lanes));
    };
    row(0, w0);
    row(1, w1);
    row(2, w2);
    row(3, w3);
  };
  storeQuarter(0, s.dEq, s.dMin, s.dRef, s.unloadRatio);
  storeQuarter(1, s.maxOpening, s.shear.x, s.shear.y, s.shear.z);
  storeQuarter(2, s.bending.x, s.bending.y, s.bending.z, s.twisting);
  storeQuarter(3, s.normal.x, s.normal.y, s.normal.z, brokenWord);

  InteractionResults& out = links.results;
  storeLanes(r.forceOnB, &out.forceOnB[k0]);
  storeLanes(r.torqueOnA, &out.torqueOnA[k0]);
  storeLanes(r.torqueOnB, &out.torqueOnB[k0]);
  std::memcpy(&out.normalForce[k0], &r.normalForce, sizeof(Lanes));
  for (int l = 0; l < laneCount; ++l) out.state[k0 + std::size_t(l)] = InteractionState(r.state[l]);
  return true;
}

}  // namespace

LinkLoopCounts evaluateLinks(Links& links, const LinkLaw& law, const Particles& p, double dt,
                             bool inLanes) {
  const long n = long(links.size()), groups = n / laneCount;
  const bool lanes = inLanes && law.normalLaw.unloading == CompactionUnloading::plastic;
  std::size_t laneGroups = 0, scalarLinks = 0;
#pragma omp parallel for schedule(static) if (groups * laneCount >= minParallelItems) \
    reduction(+ : laneGroups, scalarLinks)
  for (long g = 0; g < groups; ++g) {
    const std::size_t k0 = std::size_t(g) * laneCount;
    if (lanes && evaluateGroup(links, law, p, dt, k0)) {
      ++laneGroups;
      continue;
    }
    for (std::size_t k = k0; k < k0 + laneCount; ++k) evaluatePair(links, law, p, dt, k);
    scalarLinks += laneCount;
  }
  for (long k = groups * laneCount; k < n; ++k) {
    evaluatePair(links, law, p, dt, std::size_t(k));
    ++scalarLinks;
  }
  return {laneGroups, scalarLinks};
}

}  // namespace demcrete
