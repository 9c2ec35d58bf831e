#pragma once
// The link loop in lanes, for any width W: a chunk's links in groups of W consecutive
// links, each group in lanes (laws/link_law_lanes.hpp), its lanes that are not in the
// common case (broken, first step, rupture or shear break during the step) by the scalar
// law in their place, and the tail by the scalar law. Both give the same bits, so the
// split changes no result. States load and store a word of W links with one
// instruction (model/link_states.hpp); the forces go to the spheres lane by lane, in link
// order (sim/link_chunk.hpp). Compiled per instruction set, like core/lanes.hpp, by
// sim/lanes_avx2.cpp (W = 4) and sim/lanes_avx512.cpp (W = 8).
//
// A group goes through three stages (kinematics, law, forces), each run over a batch of
// groups before the next: a group's work is one long chain of square roots and divisions,
// and two independent chains side by side let the processor overlap them (4-6 % faster
// than one group at a time, medians; docs/PERFORMANCE.md). The forces still go in link
// order. Each batch asks for the states of the batch linkPrefetchDistance links ahead
// (sim/link_chunk.hpp): at 10^5 and 10^6 spheres their misses were most of the cost. In a
// large sample it asks for those links' partner spheres too (prefetchLinkPartners).
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "laws/link_law_lanes.hpp"
#include "sim/link_chunk.hpp"

namespace demcrete::DEMCRETE_SIMD_NS {

// bits -> bytes: byte l of the result is bit l of `bits` (l < 8)
[[gnu::always_inline]] inline std::uint64_t byteLanes(unsigned bits) {
  const std::uint64_t spread =
      (std::uint64_t(bits) * 0x0101010101010101ull) & 0x8040201008040201ull;
  return ((spread + 0x7F7F7F7F7F7F7F7Full) >> 7) & 0x0101010101010101ull;
}

// One group of W links between the three stages of a batch (evaluateChunk)
template <int W>
struct GroupWork {
  unsigned scalar;  // lanes left to the scalar law; all W: the whole group
  LaneKinematics<Lanes<W>> k;
  Quad force[W], torqueA[W], torqueB[W];
  unsigned dissipating;            // the lanes that slid or rolled and dissipated something
  double friction[W], rolling[W];  // Dissipation::friction and ::rolling of each lane
};

// stage 1, for the group of W links at k0: the lanes for the scalar law (broken links, and
// links in their first step), and the kinematics of the others
template <int W>
[[gnu::always_inline]] inline void groupKinematics(const LinkChunk& c, std::size_t k0,
                                                   GroupWork<W>& g) {
  using V = Lanes<W>;
  static_assert(linkBlockSize % W == 0);
  constexpr unsigned all = (1u << W) - 1;
  const std::size_t lane0 = k0 % linkBlockSize;
  g.scalar = (c.links.state.brokenBits()[k0 / linkBlockSize] >> lane0) & all;
  if (g.scalar == all) return;
  const LinkStateBlock& block = c.links.state.blocks()[k0 / linkBlockSize];
  auto load = [&](LinkWord w) { return loadLanes<V>(&block.word[w][lane0]); };
  // a link's first step: no previous frame (a zero normal) to carry the history from
  const V zero = broadcast<V>(0.0);
  g.scalar |= bitsOf(equal(load(wordNormalX), zero) & equal(load(wordNormalY), zero) &
                     equal(load(wordNormalZ), zero));
  if (g.scalar == all) return;

  const Particles& p = c.p;
  const Index* a = &c.links.a[k0];
  const Index* b = &c.links.b[k0];
  auto ofB = [&](const std::vector<Vec3>& v) { return gatherLanes<V>(v.data(), b); };
  const V radiusB = lanesOf<W>([&](int l) { return p.radius[b[l]]; });
  // side a: with eight lanes, most groups hold the links of two or three spheres a
  LaneVec3<V> positionA, velocityA, spinA;
  V radiusA;
  bool inRun = false;
  if constexpr (W == 8) {
    const RunIndex<V> run = runIndex<V>(a, p.size());
    if (run.valid) {
      positionA = gatherRun(p.position.data(), run);
      velocityA = gatherRun(p.velocity.data(), run);
      spinA = gatherRun(p.spin.data(), run);
      radiusA = gatherRun(p.radius.data(), run);
      inRun = true;
    }
  }
  if (!inRun) {
    positionA = gatherLanes<V>(p.position.data(), a);
    velocityA = gatherLanes<V>(p.velocity.data(), a);
    spinA = gatherLanes<V>(p.spin.data(), a);
    radiusA = lanesOf<W>([&](int l) { return p.radius[a[l]]; });
  }
  g.k = laneKinematics(positionA, velocityA, spinA, radiusA, ofB(p.position), ofB(p.velocity),
                       ofB(p.spin), radiusB, c.dt);
}

// stage 2: the law in lanes; the states of the lanes it keeps, the results of all W (the
// scalar law overwrites its lanes' in stage 3), and the forces (the lanes that rupture or
// break in shear join those of the scalar law)
template <int W>
[[gnu::always_inline]] inline void groupLaw(LinkChunk& c, std::size_t k0, GroupWork<W>& g) {
  using V = Lanes<W>;
  constexpr unsigned all = (1u << W) - 1;
  if (g.scalar == all) return;
  const std::size_t lane0 = k0 % linkBlockSize;
  LinkStateBlock& block = c.links.state.blocks()[k0 / linkBlockSize];
  auto load = [&](LinkWord w) { return loadLanes<V>(&block.word[w][lane0]); };
  LaneLinkState<V> s;
  s.normal = {load(wordNormalX), load(wordNormalY), load(wordNormalZ)};
  s.dEq = load(wordDEq);
  s.dMin = load(wordDMin);
  s.dRef = load(wordDRef);
  s.unloadRatio = load(wordUnloadRatio);
  s.maxOpening = load(wordMaxOpening);
  s.shear = {load(wordShearX), load(wordShearY), load(wordShearZ)};
  s.bending = {load(wordBendingX), load(wordBendingY), load(wordBendingZ)};
  s.twisting = load(wordTwisting);

  LaneLinkResult<V> r;
  g.scalar |= bitsOf(linkLawLanes(c.law, g.k, s, r, maskOfBits<V>(~g.scalar & all)));
  if (g.scalar == all) return;

  // the state back: the words that may have changed (never D_eq), in the lanes of the
  // group's own law (the scalar law finds its lanes' words as they were)
  const unsigned scalar = g.scalar;
  const MaskOf<V> inLanes = maskOfBits<V>(~scalar & all);
  auto store = [&](LinkWord w, V v) {
    storeLanes(&block.word[w][lane0], scalar ? select(inLanes, v, load(w)) : v);
  };
  if (r.loaded) store(wordDMin, s.dMin);
  if (r.enveloped) {
    store(wordDRef, s.dRef);
    store(wordUnloadRatio, s.unloadRatio);
  }
  if (r.opened) store(wordMaxOpening, s.maxOpening);
  store(wordShearX, s.shear.x);
  store(wordShearY, s.shear.y);
  store(wordShearZ, s.shear.z);
  store(wordBendingX, s.bending.x);
  store(wordBendingY, s.bending.y);
  store(wordBendingZ, s.bending.z);
  store(wordTwisting, s.twisting);
  store(wordNormalX, s.normal.x);
  store(wordNormalY, s.normal.y);
  store(wordNormalZ, s.normal.z);
  // the slip and rolling of the lanes, added in link order in stage 3
  g.dissipating = 0;
  if (r.slid || r.rolled) {
    const V zero = broadcast<V>(0.0);
    g.dissipating = bitsOf(inLanes & ~(equal(r.friction, zero) & equal(r.rolling, zero)));
    storeLanes(g.friction, r.friction);
    storeLanes(g.rolling, r.rolling);
  }

  // Fn and the InteractionState of each lane, as LinkLaw::intactState decides it (the
  // scalar law overwrites its lanes')
  LinkResults& out = c.links.results;
  storeLanes(&out.normalForce[k0], r.normalForce);
  static_assert(int(InteractionState::tension) == 0 && int(InteractionState::softening) == 1 &&
                int(InteractionState::compressionLinear) == 2 &&
                int(InteractionState::compressionHardening) == 3);
  const std::uint64_t pulled = byteLanes(bitsOf(r.pulled)) * 0xFF;
  const std::uint64_t state = (pulled & byteLanes(bitsOf(r.softened))) |
                              (~pulled & (0x0202020202020202ull + byteLanes(bitsOf(r.hardened))));
  __builtin_memcpy(&out.state[k0], &state, W);

  toQuads(r.forceOnB, g.force);
  toQuads(r.torqueOnA, g.torqueA);
  toQuads(r.torqueOnB, g.torqueB);
}

// stage 3, in link order: the forces on the spheres, and the scalar law's lanes in their
// turn; returns the links evaluated in lanes
template <int W>
[[gnu::always_inline]] inline int groupForces(LinkChunk& c, std::size_t k0, const GroupWork<W>& g) {
  constexpr unsigned all = (1u << W) - 1;
  const unsigned scalar = g.scalar;
  if (scalar == all) {
    for (std::size_t k = k0; k < k0 + W; ++k) evaluateLinkScalar(c, k);
    return 0;
  }
  const Index* a = &c.links.a[k0];
  const Index* b = &c.links.b[k0];
  if (scalar || c.blockShared[k0 / linkBlockSize]) {
    for (int l = 0; l < W; ++l) {
      if (scalar & (1u << l)) {
        evaluateLinkScalar(c, k0 + std::size_t(l));
        continue;
      }
      if ((g.dissipating & (1u << l)) && a[l] >= c.countedFrom)
        c.dissipated.add(Dissipation{g.friction[l], g.rolling[l], 0.0});
      auto vec = [](Quad q) { return Vec3{q[0], q[1], q[2]}; };
      addLinkForce(c, a[l], false, vec(g.force[l]), vec(g.torqueA[l]));
      addLinkForce(c, b[l], true, vec(g.force[l]), vec(g.torqueB[l]));
    }
    return W - __builtin_popcount(scalar);
  }
  // the chunk owns every sphere of the group: lane by lane, the links of one sphere a (which are
  // consecutive) summed in registers; no side b of the group is any of its spheres a
  // before that sphere's own links (b > a, and a grows with the lane)
  for (unsigned bits = g.dissipating; bits != 0; bits &= bits - 1) {
    const int l = __builtin_ctz(bits);
    if (a[l] >= c.countedFrom) c.dissipated.add(Dissipation{g.friction[l], g.rolling[l], 0.0});
  }
  Particles& q = c.p;
  Index current = a[0];
  Quad sumForce = loadQuad(q.force[current]), sumTorque = loadQuad(q.torque[current]);
  for (int l = 0; l < W; ++l) {
    if (a[l] != current) {
      storeQuad(q.force[current], sumForce);
      storeQuad(q.torque[current], sumTorque);
      current = a[l];
      sumForce = loadQuad(q.force[current]);
      sumTorque = loadQuad(q.torque[current]);
    }
    sumForce -= g.force[l];
    sumTorque += g.torqueA[l];
    Vec3 &forceB = q.force[b[l]], &torqueOnB = q.torque[b[l]];
    storeQuad(forceB, loadQuad(forceB) + g.force[l]);
    storeQuad(torqueOnB, loadQuad(torqueOnB) + g.torqueB[l]);
  }
  storeQuad(q.force[current], sumForce);
  storeQuad(q.torque[current], sumTorque);
  return W;
}

// the groups of a batch (measured: 2 faster than 1, 4 and 8; docs/PERFORMANCE.md)
inline constexpr int groupsPerBatch = 2;

template <int W>
void evaluateChunk(LinkChunk& c) {
  // a batch is whole blocks of states (a chunk begins at a multiple of linkChunkAlignment)
  constexpr std::size_t batch = groupsPerBatch * W;
  static_assert(batch % linkBlockSize == 0 && linkChunkAlignment % batch == 0);
  const std::size_t groupsEnd = c.begin + (c.end - c.begin) / W * W;
  GroupWork<W> work[groupsPerBatch];
  for (std::size_t k0 = c.begin; k0 < groupsEnd; k0 += batch) {
    const int groups = int(std::min<std::size_t>(groupsPerBatch, (groupsEnd - k0) / W));
    // the states of the batch linkPrefetchDistance links ahead
    for (std::size_t k = k0 + linkPrefetchDistance; k < k0 + linkPrefetchDistance + batch;
         k += linkBlockSize)
      prefetchLinkStates(c, k);
    if (c.prefetchPartners)
      prefetchLinkPartners(c, k0 + linkPrefetchDistance, k0 + linkPrefetchDistance + batch);
    for (int g = 0; g < groups; ++g) groupKinematics<W>(c, k0 + std::size_t(g * W), work[g]);
    for (int g = 0; g < groups; ++g) groupLaw<W>(c, k0 + std::size_t(g * W), work[g]);
    for (int g = 0; g < groups; ++g) {
      const int inLanes = groupForces<W>(c, k0 + std::size_t(g * W), work[g]);
      c.counts.laneLinks += std::size_t(inLanes);
      c.counts.scalarLinks += std::size_t(W - inLanes);
    }
  }
  for (std::size_t k = groupsEnd; k < c.end; ++k) evaluateLinkScalar(c, k);
  c.counts.scalarLinks += c.end - groupsEnd;
}

}  // namespace demcrete::DEMCRETE_SIMD_NS
