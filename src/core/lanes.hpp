#pragma once
// Lanes<W>: W doubles that one instruction processes together (SIMD) as a GCC/Clang vector
// type, LaneMask<W> the result of a lane-wise comparison, and the few operations a kernel
// needs beyond + - * /: comparisons, select, any/all, sqrt, min/max. W = 4 is one AVX2
// register (masks are vectors of all-ones or zero lanes), W = 8 one AVX-512 register
// (masks are k-register bits). Every operation is the IEEE operation of its scalar form
// (no FMA: -ffp-contract=off, and no fma in the target), so a kernel written on Lanes in
// the scalar code's order gives its bits lane by lane, for any W.
//
// Compiled once per instruction set, inside the target region of the translation unit
// that includes it (sim/lanes_avx2.cpp, sim/lanes_avx512.cpp), in the namespace
// DEMCRETE_SIMD_NS that it defines: nothing here is compiled for the baseline, and no
// inline function of one target can stand in for another's at link time.
#include <immintrin.h>

#include <cstdint>
#include <utility>

#ifndef DEMCRETE_SIMD_NS
#error "core/lanes.hpp is compiled per instruction set: define DEMCRETE_SIMD_NS first"
#endif

namespace demcrete::DEMCRETE_SIMD_NS {

// k-register mask of eight lanes, with the operators of a vector mask
struct Mask8 {
  __mmask8 bits;
};
[[gnu::always_inline]] inline Mask8 operator&(Mask8 a, Mask8 b) {
  return {__mmask8(a.bits & b.bits)};
}
[[gnu::always_inline]] inline Mask8 operator|(Mask8 a, Mask8 b) {
  return {__mmask8(a.bits | b.bits)};
}
[[gnu::always_inline]] inline Mask8 operator~(Mask8 a) { return {__mmask8(~a.bits)}; }

template <int W>
struct LaneTypes;
template <>
struct LaneTypes<4> {
  typedef double Value __attribute__((vector_size(4 * sizeof(double))));
  typedef std::int64_t Bits __attribute__((vector_size(4 * sizeof(double))));
  using Mask = Bits;
};
template <>
struct LaneTypes<8> {
  typedef double Value __attribute__((vector_size(8 * sizeof(double))));
  typedef std::int64_t Bits __attribute__((vector_size(8 * sizeof(double))));
  using Mask = Mask8;
};

template <int W>
using Lanes = typename LaneTypes<W>::Value;
template <int W>
using LaneMask = typename LaneTypes<W>::Mask;
template <class V>
inline constexpr int widthOf = int(sizeof(V) / sizeof(double));
template <class V>
using MaskOf = LaneMask<widthOf<V>>;

#define DEMCRETE_LANE_INLINE [[gnu::always_inline]] inline

// a lane-wise value from a function of the lane number (loads from scattered places)
template <int W, class F>
DEMCRETE_LANE_INLINE Lanes<W> lanesOf(F&& f) {
  return [&]<int... l>(std::integer_sequence<int, l...>) { return Lanes<W>{f(l)...}; }
  (std::make_integer_sequence<int, W>{});
}

template <class V>
DEMCRETE_LANE_INLINE V broadcast(double v) {
  return lanesOf<widthOf<V>>([v](int) { return v; });
}

// W consecutive doubles, from or to any address
template <class V>
DEMCRETE_LANE_INLINE V loadLanes(const double* from) {
  V v;
  __builtin_memcpy(&v, from, sizeof v);
  return v;
}
template <class V>
DEMCRETE_LANE_INLINE void storeLanes(double* to, V v) {
  __builtin_memcpy(to, &v, sizeof v);
}

// comparisons, lane-wise, true where the scalar comparison is (false for NaN)
#define DEMCRETE_LANE_COMPARISON(NAME, OP, PREDICATE) \
  template <class V>                                  \
  DEMCRETE_LANE_INLINE MaskOf<V> NAME(V a, V b) {     \
    if constexpr (widthOf<V> == 8)                    \
      return {_mm512_cmp_pd_mask(a, b, PREDICATE)};   \
    else                                              \
      return (MaskOf<V>)(a OP b);                     \
  }
DEMCRETE_LANE_COMPARISON(equal, ==, _CMP_EQ_OQ)
DEMCRETE_LANE_COMPARISON(lessThan, <, _CMP_LT_OQ)
DEMCRETE_LANE_COMPARISON(lessEqual, <=, _CMP_LE_OQ)
DEMCRETE_LANE_COMPARISON(greaterThan, >, _CMP_GT_OQ)
DEMCRETE_LANE_COMPARISON(greaterEqual, >=, _CMP_GE_OQ)
#undef DEMCRETE_LANE_COMPARISON

// where m: a, elsewhere: b
template <class V>
DEMCRETE_LANE_INLINE V select(MaskOf<V> m, V a, V b) {
  if constexpr (widthOf<V> == 8)
    return _mm512_mask_blend_pd(m.bits, b, a);
  else
    return _mm256_blendv_pd(b, a, (V)m);
}

// bit l set where lane l of m is
DEMCRETE_LANE_INLINE unsigned bitsOf(Mask8 m) { return m.bits; }
DEMCRETE_LANE_INLINE unsigned bitsOf(LaneMask<4> m) {
  return unsigned(_mm256_movemask_pd((Lanes<4>)m));
}

// the mask whose lane l is set where bit l of `bits` is
template <class V>
DEMCRETE_LANE_INLINE MaskOf<V> maskOfBits(unsigned bits) {
  if constexpr (widthOf<V> == 8) {
    return {__mmask8(bits)};
  } else {
    const MaskOf<V> bit = {1, 2, 4, 8};
    return (MaskOf<V>)((bit & std::int64_t(bits)) != 0);
  }
}

template <class M>
DEMCRETE_LANE_INLINE bool any(M m) {
  return bitsOf(m) != 0;
}
template <class M>
DEMCRETE_LANE_INLINE bool all(M m) {
  return bitsOf(~m) == 0;
}

template <class V>
DEMCRETE_LANE_INLINE V sqrt(V v) {
  if constexpr (widthOf<V> == 8)
    return _mm512_sqrt_pd(v);
  else
    return _mm256_sqrt_pd(v);
}

// std::abs, lane-wise: the sign bit cleared
template <class V>
DEMCRETE_LANE_INLINE V abs(V v) {
  using Bits = typename LaneTypes<widthOf<V>>::Bits;
  return (V)((Bits)v & ~(Bits)broadcast<V>(-0.0));
}

// std::min and std::max, lane-wise, with their rule for ties and NaN
template <class V>
DEMCRETE_LANE_INLINE V min(V a, V b) {
  return select(lessThan(b, a), b, a);
}
template <class V>
DEMCRETE_LANE_INLINE V max(V a, V b) {
  return select(lessThan(a, b), b, a);
}

#undef DEMCRETE_LANE_INLINE

}  // namespace demcrete::DEMCRETE_SIMD_NS
