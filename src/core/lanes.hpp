#pragma once
// Lanes: laneCount doubles that one instruction processes together (SIMD), as a GCC/Clang
// vector type; LaneMask: the result of a lane-wise comparison (all bits set where true).
// Every operation is the IEEE operation of its scalar form (+ - * / sqrt compare, no FMA:
// -ffp-contract=off), so a kernel written on Lanes in the scalar code's order gives its
// bits lane by lane. Four lanes: one AVX2 register, or two SSE2 registers in a build for
// the x86-64 baseline.
#include <cmath>
#include <cstdint>
#include <utility>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace demcrete {

inline constexpr int laneCount = 4;

using Lanes = double __attribute__((vector_size(laneCount * sizeof(double))));
using LaneMask = std::int64_t __attribute__((vector_size(laneCount * sizeof(double))));

// a lane-wise value from a function of the lane number (loads from scattered places)
template <class F>
[[gnu::always_inline]] inline Lanes lanesOf(F&& f) {
  return [&]<int... l>(std::integer_sequence<int, l...>) { return Lanes{f(l)...}; }
  (std::make_integer_sequence<int, laneCount>{});
}

[[gnu::always_inline]] inline Lanes broadcast(double v) {
  return lanesOf([v](int) { return v; });
}

// comparisons, lane-wise
[[gnu::always_inline]] inline LaneMask equal(Lanes a, Lanes b) { return (LaneMask)(a == b); }
[[gnu::always_inline]] inline LaneMask lessThan(Lanes a, Lanes b) { return (LaneMask)(a < b); }
[[gnu::always_inline]] inline LaneMask lessEqual(Lanes a, Lanes b) { return (LaneMask)(a <= b); }
[[gnu::always_inline]] inline LaneMask greaterThan(Lanes a, Lanes b) { return (LaneMask)(a > b); }
[[gnu::always_inline]] inline LaneMask greaterEqual(Lanes a, Lanes b) { return (LaneMask)(a >= b); }

// where m: a, elsewhere: b
[[gnu::always_inline]] inline Lanes select(LaneMask m, Lanes a, Lanes b) {
#if defined(__AVX__)
  return _mm256_blendv_pd(b, a, (Lanes)m);
#else
  return (Lanes)((m & (LaneMask)a) | (~m & (LaneMask)b));
#endif
}

[[gnu::always_inline]] inline bool any(LaneMask m) {
#if defined(__AVX__)
  return _mm256_movemask_pd((Lanes)m) != 0;
#else
  std::int64_t bits = 0;
  for (int l = 0; l < laneCount; ++l) bits |= m[l];
  return bits != 0;
#endif
}

[[gnu::always_inline]] inline bool all(LaneMask m) { return !any(~m); }

[[gnu::always_inline]] inline Lanes sqrt(Lanes v) {
#if defined(__AVX__)
  return _mm256_sqrt_pd(v);
#else
  Lanes r;
  for (int l = 0; l < laneCount; ++l) r[l] = std::sqrt(v[l]);
  return r;
#endif
}

// a 4 x 4 transpose: row l (four consecutive doubles of object l) becomes column l, so that
// r_j afterwards holds word j of the four objects, lane by lane
[[gnu::always_inline]] inline void transpose4(Lanes& r0, Lanes& r1, Lanes& r2, Lanes& r3) {
  static_assert(laneCount == 4);
  const Lanes t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6);
  const Lanes t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
  const Lanes t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6);
  const Lanes t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
  r0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  r1 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  r2 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  r3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

// std::min and std::max, lane-wise, with their rule for ties and NaN
[[gnu::always_inline]] inline Lanes min(Lanes a, Lanes b) { return select(lessThan(b, a), b, a); }
[[gnu::always_inline]] inline Lanes max(Lanes a, Lanes b) { return select(lessThan(a, b), b, a); }

}  // namespace demcrete
