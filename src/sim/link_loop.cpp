#include "sim/link_loop.hpp"

#include "core/parallel.hpp"
#include "laws/link_law_lanes.hpp"
#include "sim/interaction_loop.hpp"

// 32-byte vectors in a build without AVX: no call passes one (everything is inlined)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace demcrete {

namespace {

// the group at k0 in lanes; false (nothing written) when a lane is not in the common case
[[gnu::always_inline]] inline bool evaluateGroup(Links& links, const LinkLaw& law,
                                                 const Particles& p, double dt, std::size_t k0) {
  LinkState* state = &links.state[k0];
  for (int l = 0; l < laneCount; ++l)
    if (state[l].broken || state[l].tangential.normal == Vec3{}) return false;

  const Index* a = &links.a[k0];
  const Index* b = &links.b[k0];
  auto ofA = [&](const std::vector<Vec3>& v) {
    return laneVec3Of([&](int l) -> const Vec3& { return v[a[l]]; });
  };
  auto ofB = [&](const std::vector<Vec3>& v) {
    return laneVec3Of([&](int l) -> const Vec3& { return v[b[l]]; });
  };
  const LaneKinematics k = laneKinematics(ofA(p.position), ofA(p.velocity), ofA(p.spin),
                                          lanesOf([&](int l) { return p.radius[a[l]]; }),
                                          ofB(p.position), ofB(p.velocity), ofB(p.spin),
                                          lanesOf([&](int l) { return p.radius[b[l]]; }), dt);

  auto field = [&](auto get) { return lanesOf([&](int l) { return get(state[l]); }); };
  auto vectorField = [&](auto get) {
    return laneVec3Of([&](int l) -> const Vec3& { return get(state[l]); });
  };
  LaneLinkState s;
  s.dEq = field([](const LinkState& x) { return x.normal.dEq; });
  s.dMin = field([](const LinkState& x) { return x.normal.dMin; });
  s.dRef = field([](const LinkState& x) { return x.normal.dRef; });
  s.unloadRatio = field([](const LinkState& x) { return x.normal.unloadRatio; });
  s.maxOpening = field([](const LinkState& x) { return x.normal.maxOpening; });
  s.shear = vectorField([](const LinkState& x) -> const Vec3& { return x.tangential.shear; });
  s.bending = vectorField([](const LinkState& x) -> const Vec3& { return x.tangential.bending; });
  s.twisting = field([](const LinkState& x) { return x.tangential.twisting; });
  s.normal = vectorField([](const LinkState& x) -> const Vec3& { return x.tangential.normal; });

  LaneLinkResult r;
  if (!linkLawLanes(law, k, s, r)) return false;

  InteractionResults& out = links.results;
  for (int l = 0; l < laneCount; ++l) {
    const std::size_t j = k0 + std::size_t(l);
    LinkNormalState& normal = state[l].normal;
    normal.dMin = s.dMin[l];
    normal.dRef = s.dRef[l];
    normal.unloadRatio = s.unloadRatio[l];
    normal.maxOpening = s.maxOpening[l];
    TangentialState& t = state[l].tangential;
    t.shear = lane(s.shear, l);
    t.bending = lane(s.bending, l);
    t.twisting = s.twisting[l];
    t.normal = lane(s.normal, l);
    out.forceOnB[j] = lane(r.forceOnB, l);
    out.torqueOnA[j] = lane(r.torqueOnA, l);
    out.torqueOnB[j] = lane(r.torqueOnB, l);
    out.normalForce[j] = r.normalForce[l];
    out.state[j] = r.state[l];
  }
  return true;
}

}  // namespace

LinkLoopCounts evaluateLinks(Links& links, const LinkLaw& law, const Particles& p, double dt) {
  const long n = long(links.size()), groups = n / laneCount;
  const bool lanes = law.normalLaw.unloading == CompactionUnloading::plastic;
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
