#pragma once
// LaneVec3<V>: widthOf<V> 3-vectors, one per lane, with the operations of Vec3 in the same
// evaluation order (so each lane has the bits of the Vec3 computation); loads of scattered
// Vec3s into lanes. Compiled per instruction set, like core/lanes.hpp.
#include <cstdint>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace demcrete::DEMCRETE_SIMD_NS {

template <class V>
struct LaneVec3 {
  V x, y, z;
};

#define DEMCRETE_LANE_INLINE [[gnu::always_inline]] inline

// v[index[0 .. W)]: x and y of each in one 16-byte load, then put in lanes
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> gatherLanes(const Vec3* v, const std::uint32_t* index) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  constexpr int W = widthOf<V>;
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  using Four = Lanes<4>;
  Pair xy[W];
  for (int l = 0; l < W; ++l) __builtin_memcpy(&xy[l], &v[index[l]], sizeof(Pair));
  const V z = lanesOf<W>([&](int l) { return v[index[l]].z; });
  // quads of two pairs: x0 y0 x1 y1 | x2 y2 x3 y3 | ...
  auto quad = [&](int q) {
    return Four(__builtin_shufflevector(xy[2 * q], xy[2 * q + 1], 0, 1, 2, 3));
  };
  if constexpr (W == 4) {
    const Four q0 = quad(0), q1 = quad(1);
    return {__builtin_shufflevector(q0, q1, 0, 2, 4, 6),
            __builtin_shufflevector(q0, q1, 1, 3, 5, 7), z};
  } else {
    static_assert(W == 8);
    const V lo = __builtin_shufflevector(quad(0), quad(1), 0, 1, 2, 3, 4, 5, 6, 7);
    const V hi = __builtin_shufflevector(quad(2), quad(3), 0, 1, 2, 3, 4, 5, 6, 7);
    return {__builtin_shufflevector(lo, hi, 0, 2, 4, 6, 8, 10, 12, 14),
            __builtin_shufflevector(lo, hi, 1, 3, 5, 7, 9, 11, 13, 15), z};
  }
}

// eight indices within 4 of the first (the sides a of eight consecutive links, sorted by
// a): where `valid`, the values of v[index[l]] are two loads and a permute away (AVX-512
// only: V = Lanes<8>)
template <class V>
struct RunIndex {
  bool valid;
  std::uint32_t first;
  __m512i offset;  // index[l] - first
};

template <class V>
DEMCRETE_LANE_INLINE RunIndex<V> runIndex(const std::uint32_t* index, std::size_t size) {
  static_assert(widthOf<V> == 8);
  RunIndex<V> run{false, index[0], {}};
  if (std::size_t(run.first) + 8 > size) return run;  // the loads below stay inside v
  __m256i i;
  __builtin_memcpy(&i, index, sizeof i);
  const __m256i d = _mm256_sub_epi32(i, _mm256_set1_epi32(int(run.first)));
  run.valid = _mm256_cmple_epu32_mask(d, _mm256_set1_epi32(4)) == 0xFF;
  run.offset = _mm512_cvtepu32_epi64(d);
  return run;
}

// v[index[l]] for a valid run
template <class V>
DEMCRETE_LANE_INLINE V gatherRun(const double* v, const RunIndex<V>& run) {
  return _mm512_permutexvar_pd(run.offset, _mm512_loadu_pd(v + run.first));
}
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> gatherRun(const Vec3* v, const RunIndex<V>& run) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  const double* from = &v[run.first].x;  // 16 doubles, within v[first .. first + 8)
  const __m512d lo = _mm512_loadu_pd(from), hi = _mm512_loadu_pd(from + 8);
  const __m512i x = _mm512_add_epi64(run.offset, _mm512_add_epi64(run.offset, run.offset));
  const __m512i one = _mm512_set1_epi64(1);
  const __m512i y = _mm512_add_epi64(x, one), z = _mm512_add_epi64(y, one);
  return {_mm512_permutex2var_pd(lo, x, hi), _mm512_permutex2var_pd(lo, y, hi),
          _mm512_permutex2var_pd(lo, z, hi)};
}

template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> operator+(const LaneVec3<V>& a, const LaneVec3<V>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> operator-(const LaneVec3<V>& a, const LaneVec3<V>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> operator*(V s, const LaneVec3<V>& a) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> operator*(const LaneVec3<V>& a, V s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> operator*(const LaneVec3<V>& a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class V>
DEMCRETE_LANE_INLINE V dot(const LaneVec3<V>& a, const LaneVec3<V>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> cross(const LaneVec3<V>& a, const LaneVec3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class V>
DEMCRETE_LANE_INLINE LaneVec3<V> select(MaskOf<V> m, const LaneVec3<V>& a, const LaneVec3<V>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// Quad: one 3-vector as (x, y, z, 0) in four lanes, to move one lane of a LaneVec3 to or
// from a Vec3 in memory
using Quad = Lanes<4>;

// q[l] = lane l of v
template <class V>
DEMCRETE_LANE_INLINE void toQuads(const LaneVec3<V>& v, Quad* q) {
  constexpr int W = widthOf<V>;
  const Quad zero{};
  for (int h = 0; h < W / 4; ++h) {
    auto half = [&](V w) {
      if constexpr (W == 4)
        return w;
      else
        return h == 0 ? Quad(__builtin_shufflevector(w, w, 0, 1, 2, 3))
                      : Quad(__builtin_shufflevector(w, w, 4, 5, 6, 7));
    };
    const Quad x = half(v.x), y = half(v.y), z = half(v.z);
    const Quad xy02 = __builtin_shufflevector(x, y, 0, 4, 2, 6);  // x0 y0 x2 y2
    const Quad xy13 = __builtin_shufflevector(x, y, 1, 5, 3, 7);  // x1 y1 x3 y3
    const Quad z02 = __builtin_shufflevector(z, zero, 0, 4, 2, 6);
    const Quad z13 = __builtin_shufflevector(z, zero, 1, 5, 3, 7);
    q[4 * h + 0] = __builtin_shufflevector(xy02, z02, 0, 1, 4, 5);
    q[4 * h + 1] = __builtin_shufflevector(xy13, z13, 0, 1, 4, 5);
    q[4 * h + 2] = __builtin_shufflevector(xy02, z02, 2, 3, 6, 7);
    q[4 * h + 3] = __builtin_shufflevector(xy13, z13, 2, 3, 6, 7);
  }
}

DEMCRETE_LANE_INLINE Quad loadQuad(const Vec3& v) {
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  Pair xy;
  __builtin_memcpy(&xy, &v.x, sizeof xy);
  return __builtin_shufflevector(xy, Pair{v.z, 0.0}, 0, 1, 2, 3);
}

DEMCRETE_LANE_INLINE void storeQuad(Vec3& v, Quad q) {
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  const Pair xy = __builtin_shufflevector(q, q, 0, 1);
  __builtin_memcpy(&v.x, &xy, sizeof xy);
  v.z = q[2];
}

#undef DEMCRETE_LANE_INLINE

}  // namespace demcrete::DEMCRETE_SIMD_NS
