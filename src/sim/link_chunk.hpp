#pragma once
// One chunk of the link loop (sim/link_loop.hpp, model/interactions.hpp LinkPartition):
// links [begin, end), evaluated in order, each adding its forces to its two spheres at
// once. A sphere the chunk does not own (its links are split among chunks) gets its
// contributions queued instead, in link order, and the loop adds them after every chunk
// is done; so each sphere sums its links in the order of their indices, starting from
// zero, whatever the thread count: the order of a gather over the incidence, bit for bit. Baseline
// code, also called from the lanes builds (sim/link_kernel.hpp) for the links they leave to the
// scalar law.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "laws/link_law.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"
#include "sim/energy_ledger.hpp"

namespace demcrete {

struct LinkLoopCounts {
  std::size_t laneLinks = 0;    // links evaluated in lanes
  std::size_t scalarLinks = 0;  // links evaluated by the scalar law
};

// the chunks start at multiples of this many links: whole batches of the lanes' groups
inline constexpr std::size_t linkChunkAlignment = 64;
static_assert(linkChunkAlignment % linkBlockSize == 0);

struct LinkChunk {
  Links& links;
  const LinkLaw& law;
  Particles& p;
  double dt;
  std::size_t begin, end;     // begin is a multiple of linkChunkAlignment
  std::uint8_t index;         // the chunk's number
  const std::uint8_t* owner;  // per sphere: the chunk that owns it (LinkPartition)
  const std::uint8_t* blockShared;
  std::vector<QueuedForce>* queue;
  LinkLoopCounts counts;
  // a link whose sphere a is below this one is another rank's to count (sim/domain.hpp)
  Index countedFrom;
  bool prefetchPartners;       // ask for the spheres b ahead (partnerPrefetchSpheres)
  DissipationSums dissipated;  // what the chunk's links dissipated this step
};

// The states of the links this many ahead of the one evaluated are asked for before their
// turn: a block of states is 16 cache lines, and once the states outgrow the caches (10^5
// spheres and more) the hardware's prefetcher leaves most of them to miss, each a stall the
// law's long chains cannot hide (docs/PERFORMANCE.md, "A rank's own speed").
inline constexpr std::size_t linkPrefetchDistance = 32;

// the lines of the block that holds link k's state, if k is in the chunk (always inlined: GCC
// 12 finds a function of prefetches alone free of side effects and drops its calls)
[[gnu::always_inline]] inline void prefetchLinkStates(const LinkChunk& c, std::size_t k) {
  if (k >= c.end) return;
  const char* block = reinterpret_cast<const char*>(&c.links.state.blocks()[k / linkBlockSize]);
  for (std::size_t line = 0; line < sizeof(LinkStateBlock); line += 64)
    __builtin_prefetch(block + line, 1, 3);
}

// From this many spheres on (ghosts included), the partners b of the links linkPrefetchDistance
// ahead are asked for too: their position, velocity, spin and radius (stage 1 of the lanes) and
// force and torque (stage 3), each Vec3 by its first and last byte (one in four straddles two
// lines). At 10^6 spheres the partners' misses were the next stall once the states came
// early; below the caches' size the prefetches are pure cost (docs/PERFORMANCE.md, "A rank's
// own speed": 10^4 spheres 7 % slower with them, 10^5 18 % and 10^6 27 % faster).
inline constexpr std::size_t partnerPrefetchSpheres = 50000;

// the lines of the spheres b of links [from, to) (always inlined, as prefetchLinkStates)
[[gnu::always_inline]] inline void prefetchLinkPartners(const LinkChunk& c, std::size_t from,
                                                        std::size_t to) {
  to = std::min(to, c.end);
  const Particles& p = c.p;
  auto bytes = [](const Vec3& v) { return reinterpret_cast<const char*>(&v); };
  constexpr std::size_t last = sizeof(Vec3) - 1;
  for (std::size_t k = from; k < to; ++k) {
    const Index j = c.links.b[k];
    __builtin_prefetch(bytes(p.position[j]), 0, 3);
    __builtin_prefetch(bytes(p.position[j]) + last, 0, 3);
    __builtin_prefetch(bytes(p.velocity[j]), 0, 3);
    __builtin_prefetch(bytes(p.velocity[j]) + last, 0, 3);
    __builtin_prefetch(bytes(p.spin[j]), 0, 3);
    __builtin_prefetch(bytes(p.spin[j]) + last, 0, 3);
    __builtin_prefetch(&p.radius[j], 0, 3);
    __builtin_prefetch(bytes(p.force[j]), 1, 3);
    __builtin_prefetch(bytes(p.force[j]) + last, 1, 3);
    __builtin_prefetch(bytes(p.torque[j]), 1, 3);
    __builtin_prefetch(bytes(p.torque[j]) + last, 1, 3);
  }
}

// what the gather did for one entry: force -= forceOnB (side a) or += (side b), torque +=
inline void addLinkForce(LinkChunk& c, Index i, bool sideB, const Vec3& force, const Vec3& torque) {
  if (c.owner[i] != c.index) {
    c.queue->push_back({i, sideB, force, torque});
    return;
  }
  if (sideB)
    c.p.force[i] += force;
  else
    c.p.force[i] -= force;
  c.p.torque[i] += torque;
}

// link k by the scalar law (laws/link_law.hpp), as sim/interaction_loop.hpp evaluates a pair
inline void evaluateLinkScalar(LinkChunk& c, std::size_t k) {
  const Particles& p = c.p;
  const Index i = c.links.a[k], j = c.links.b[k];
  const PairKinematics kin =
      pairKinematics(p.position[i], p.velocity[i], p.spin[i], p.radius[i], p.position[j],
                     p.velocity[j], p.spin[j], p.radius[j], c.dt);
  LinkState s = c.links.state.get(k);
  const LawResult r = c.law(kin, s);
  c.links.state.set(k, s);
  const PairForces f = pairForces(kin, r);
  c.links.results.normalForce[k] = r.normalForce;
  c.links.results.state[k] = r.state;
  if (i >= c.countedFrom) c.dissipated.add(r.dissipated);
  addLinkForce(c, i, false, f.forceOnB, f.torqueOnA);
  addLinkForce(c, j, true, f.forceOnB, f.torqueOnB);
}

// the chunk by the scalar law, and by the lanes builds (declared for x86-64 only)
void evaluateLinkChunkScalar(LinkChunk& c);
void evaluateLinkChunkAvx2(LinkChunk& c);
void evaluateLinkChunkAvx512(LinkChunk& c);

}  // namespace demcrete
