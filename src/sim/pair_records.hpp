#pragma once
// The checkpoint's records of the pairs (sim/simulation_state.cpp, its only user): a link's
// or contact's law state field by field, the links and the pair lists in their order, and
// their readers, which check every pair (in range, sorted, a below b for two spheres)
// before it is used and free the list they replace before they build the new one.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <fmt/format.h>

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

// the links must be sorted by (a, b), a < b below `spheres`; the link loop's partition is
// derived from them at the next step
inline void readLinks(ByteReader& r, Links& links, std::size_t spheres) {
  const std::size_t n = r.count(8 + linkStateBytes + 8 + 1);
  // the links they replace go first, so that a resume never holds two sets (a restore that
  // fails leaves the simulation to another restore or to nothing, as with the spheres)
  links = Links{};
  Links next;
  next.a.resize(n);
  next.b.resize(n);
  next.state.resize(n);
  next.results.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const IndexPair before{k > 0 ? next.a[k - 1] : 0, k > 0 ? next.b[k - 1] : 0};
    const IndexPair ab = readPair(r, k, k > 0 ? &before : nullptr, spheres, spheres, true);
    next.a[k] = ab.a;
    next.b[k] = ab.b;
    LinkState state;
    read(r, state);
    next.state.set(k, state);
    next.results.normalForce[k] = r.f64();
    next.results.state[k] =
        InteractionState(r.below(std::uint8_t(allInteractionStates.size()), "state"));
  }
  r.finish();
  links = std::move(next);
}

// the pairs must be sorted by (a, b), a below `aLimit` and b below `bLimit` (and above a
// for two spheres); the incidence is rebuilt from them. With `feature` (body contacts), each
// pair's feature follows it, and the list is sorted by (a, b, feature): `validFeature` says
// whether a feature fits body b
template <class List, class FeatureCheck>
inline void readPairs(ByteReader& r, List& list, std::size_t aLimit, std::size_t bLimit,
                      bool spherePairs, std::size_t stateBytes, std::vector<std::uint64_t>* feature,
                      const FeatureCheck& validFeature) {
  const std::size_t n = r.count(8 + (feature ? 8 : 0) + stateBytes + resultBytes);
  list = List{};
  List next;
  std::vector<std::uint64_t> features(feature ? n : 0);
  next.a.resize(n);
  next.b.resize(n);
  next.state.resize(n);
  next.results.resize(n);
  InteractionResults& out = next.results;
  for (std::size_t k = 0; k < n; ++k) {
    const IndexPair before{k > 0 ? next.a[k - 1] : 0, k > 0 ? next.b[k - 1] : 0};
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
    next.a[k] = ab.a;
    next.b[k] = ab.b;
    if (feature) {
      features[k] = r.u64();
      if (!validFeature(ab.b, features[k]))
        r.fail(fmt::format("pair {} is ({}, {}) with feature {:#x}: no such feature of the body", k,
                           ab.a, ab.b, features[k]));
      if (k > 0 && before == ab && !(features[k - 1] < features[k]))
        r.fail(fmt::format("pair {} is ({}, {}) with feature {:#x}: not after the one before it", k,
                           ab.a, ab.b, features[k]));
    }
    read(r, next.state[k]);
    out.forceOnB[k] = r.vec3();
    out.torqueOnA[k] = r.vec3();
    out.torqueOnB[k] = r.vec3();
    out.normalForce[k] = r.f64();
    out.state[k] = InteractionState(r.below(std::uint8_t(allInteractionStates.size()), "state"));
  }
  r.finish();
  next.incidence =
      spherePairs ? buildIncidence(aLimit, next.a, next.b) : bodyIncidence(aLimit, next.a);
  list = std::move(next);
  if (feature) *feature = std::move(features);
}

}  // namespace demcrete::records
