#pragma once
// The checkpoint's records of the pairs (sim/simulation_state.cpp, its only user): a link's
// or contact's law state field by field, the links and the pair lists in their order, and
// their readers, which check every pair (in range, sorted, a below b for two spheres)
// before it is used and free the list they replace before they build the new one.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

#include "detect/body_detection.hpp"
#include "detect/cell_grid.hpp"
#include "detect/incidence.hpp"
#include "model/interactions.hpp"
#include "record/binary_sections.hpp"

namespace demcrete::records {

inline constexpr std::size_t vec3Bytes = 24;
inline constexpr std::size_t tangentialBytes = 3 * vec3Bytes + 8;
inline constexpr std::size_t linkStateBytes = 6 * 8 + tangentialBytes + 1;
inline constexpr std::size_t resultBytes = 3 * vec3Bytes + 8 + 1;

inline void write(ByteWriter& w, const TangentialState& t) {
  w.vec3(t.shear);
  w.vec3(t.bending);
  w.f64(t.twisting);
  w.vec3(t.normal);
}

inline void read(ByteReader& r, TangentialState& t) {
  t.shear = r.vec3();
  t.bending = r.vec3();
  t.twisting = r.f64();
  t.normal = r.vec3();
}

inline void write(ByteWriter& w, const LinkState& s) {
  w.f64(s.normal.dEq);
  w.f64(s.normal.dMin);
  w.f64(s.normal.dRef);
  w.f64(s.normal.unloadRatio);
  w.f64(s.normal.maxOpening);
  w.f64(s.normal.peakOpening);
  write(w, s.tangential);
  w.flag(s.broken);
}

inline void read(ByteReader& r, LinkState& s) {
  s.normal.dEq = r.f64();
  s.normal.dMin = r.f64();
  s.normal.dRef = r.f64();
  s.normal.unloadRatio = r.f64();
  s.normal.maxOpening = r.f64();
  s.normal.peakOpening = r.f64();
  read(r, s.tangential);
  s.broken = r.flag();
}

// a pair list in its order: each pair (and its feature, for body contacts), its law state
// and its last result
// (pair k's record, its spheres a and b written as `a`, `b`: their gids on several ranks)
template <class State>
inline void writePairRecord(ByteWriter& w, const PairList<State>& list, std::size_t k,
                            std::uint32_t a, std::uint32_t b,
                            const std::vector<std::uint64_t>* feature = nullptr) {
  const InteractionResults& out = list.results;
  w.u32(a);
  w.u32(b);
  if (feature) w.u64((*feature)[k]);
  write(w, list.state[k]);
  w.vec3(out.forceOnB[k]);
  w.vec3(out.torqueOnA[k]);
  w.vec3(out.torqueOnB[k]);
  w.f64(out.normalForce[k]);
  w.u8(std::uint8_t(out.state[k]));
}

// the links in their order: each pair, its law state and what its last step kept (Fn and
// the state; its forces went to the spheres)
// (link k's record, its spheres written as `a`, `b`: their gids on several ranks)
inline void writeLinkRecord(ByteWriter& w, const Links& links, std::size_t k, std::uint32_t a,
                            std::uint32_t b) {
  w.u32(a);
  w.u32(b);
  write(w, links.state.get(k));
  w.f64(links.results.normalForce[k]);
  w.u8(std::uint8_t(links.results.state[k]));
}

// an interaction's last state, checked
inline InteractionState readInteractionState(ByteReader& r) {
  return InteractionState(r.below(std::uint8_t(allInteractionStates.size()), "state"));
}

// a pair (a, b) of a sorted list, checked: below the limits (and a below b for two
// spheres), after the pair before it
inline IndexPair readPair(ByteReader& r, std::size_t k, const IndexPair* before, std::size_t aLimit,
                          std::size_t bLimit, bool spherePairs) {
  const Index a = r.u32(), b = r.u32();
  if (a >= aLimit || b >= bLimit || (spherePairs && a >= b))
    r.fail(fmt::format("pair {} is ({}, {}): out of range", k, a, b));
  if (before && !(*before < IndexPair{a, b}))
    r.fail(fmt::format("pair {} is ({}, {}): not after the pair before it", k, a, b));
  return {a, b};
}

// the pairs a rank keeps of a list in the file: those whose sphere a is in [from, to) (a
// resume on several ranks reads its run of gids: sim/simulation_state.cpp); every pair is
// checked all the same
struct KeptRun {
  std::uint32_t from = 0, to = ~std::uint32_t(0);
  bool all() const { return from == 0 && to == ~std::uint32_t(0); }
  bool keeps(std::uint32_t a) const { return a >= from && a < to; }
};

// the links must be sorted by (a, b), a < b below `spheres`; the link loop's partition is
// derived from them at the next step
inline void readLinks(ByteReader& r, Links& links, std::size_t spheres, KeptRun kept = {}) {
  const std::size_t n = r.count(8 + linkStateBytes + 8 + 1);
  // the links they replace go first, so that a resume never holds two sets (a restore that
  // fails leaves the simulation to another restore or to nothing, as with the spheres)
  links = Links{};
  Links next;
  if (kept.all()) {
    next.a.reserve(n);
    next.b.reserve(n);
    next.state.reserve(n);
    next.results.normalForce.reserve(n);
    next.results.state.reserve(n);
  }
  IndexPair before{};
  for (std::size_t k = 0; k < n; ++k) {
    const IndexPair ab = readPair(r, k, k > 0 ? &before : nullptr, spheres, spheres, true);
    before = ab;
    LinkState state;
    read(r, state);
    const double normalForce = r.f64();
    const InteractionState result = readInteractionState(r);
    if (!kept.keeps(ab.a)) continue;
    next.a.push_back(ab.a);
    next.b.push_back(ab.b);
    next.state.push_back(state);
    next.results.normalForce.push_back(normalForce);
    next.results.state.push_back(result);
  }
  r.finish();
  links = std::move(next);
}

// the pairs must be sorted by (a, b), a below `aLimit` and b below `bLimit` (and above a
// for two spheres); the incidence is rebuilt from them, unless only a run is kept (its
// reader renumbers the pairs first). With `feature` (body contacts), each pair's feature
// follows it, and the list is sorted by (a, b, feature): `validFeature` says whether a
// feature fits body b
template <class List, class FeatureCheck>
inline void readPairs(ByteReader& r, List& list, std::size_t aLimit, std::size_t bLimit,
                      bool spherePairs, std::size_t stateBytes, std::vector<std::uint64_t>* feature,
                      const FeatureCheck& validFeature, KeptRun kept = {}) {
  const std::size_t n = r.count(8 + (feature ? 8 : 0) + stateBytes + resultBytes);
  list = List{};
  List next;
  std::vector<std::uint64_t> features;
  const std::size_t reserved = kept.all() ? n : 0;
  features.reserve(feature ? reserved : 0);
  next.a.reserve(reserved);
  next.b.reserve(reserved);
  next.state.reserve(reserved);
  InteractionResults& out = next.results;
  for (auto* v : {&out.forceOnB, &out.torqueOnA, &out.torqueOnB}) v->reserve(reserved);
  out.normalForce.reserve(reserved);
  out.state.reserve(reserved);
  IndexPair before{};
  std::uint64_t featureBefore = 0;
  for (std::size_t k = 0; k < n; ++k) {
    IndexPair ab;
    if (feature) {  // one pair for several features: checked with the features below
      ab = {r.u32(), r.u32()};
      if (ab.a >= aLimit || ab.b >= bLimit)
        r.fail(fmt::format("pair {} is ({}, {}): out of range", k, ab.a, ab.b));
      if (k > 0 && ab < before)
        r.fail(fmt::format("pair {} is ({}, {}): not after the pair before it", k, ab.a, ab.b));
    } else {
      ab = readPair(r, k, k > 0 ? &before : nullptr, aLimit, bLimit, spherePairs);
    }
    std::uint64_t f = 0;
    if (feature) {
      f = r.u64();
      if (!validFeature(ab.b, f))
        r.fail(fmt::format("pair {} is ({}, {}) with feature {:#x}: no such feature of the body", k,
                           ab.a, ab.b, f));
      if (k > 0 && before == ab && !(featureBefore < f))
        r.fail(fmt::format("pair {} is ({}, {}) with feature {:#x}: not after the one before it", k,
                           ab.a, ab.b, f));
    }
    before = ab;
    featureBefore = f;
    typename decltype(next.state)::value_type state;
    read(r, state);
    const Vec3 forceOnB = r.vec3(), torqueOnA = r.vec3(), torqueOnB = r.vec3();
    const double normalForce = r.f64();
    const InteractionState result = readInteractionState(r);
    if (!kept.keeps(ab.a)) continue;
    next.a.push_back(ab.a);
    next.b.push_back(ab.b);
    if (feature) features.push_back(f);
    next.state.push_back(state);
    out.forceOnB.push_back(forceOnB);
    out.torqueOnA.push_back(torqueOnA);
    out.torqueOnB.push_back(torqueOnB);
    out.normalForce.push_back(normalForce);
    out.state.push_back(result);
  }
  r.finish();
  if (kept.all())
    next.incidence =
        spherePairs ? buildIncidence(aLimit, next.a, next.b) : bodyIncidence(aLimit, next.a);
  list = std::move(next);
  if (feature) *feature = std::move(features);
}

}  // namespace demcrete::records
