#pragma once
// LaneVec3: laneCount 3-vectors, one per lane, with the operations of Vec3 in the same
// evaluation order (so each lane has the bits of the Vec3 computation).
#include <cstdint>
#include <cstring>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace demcrete {

struct LaneVec3 {
  Lanes x, y, z;
};

#define DEMCRETE_LANE_INLINE [[gnu::always_inline]] inline

// loads v[index[0..3]] (four scattered vectors): x and y of each in one 16-byte load
DEMCRETE_LANE_INLINE LaneVec3 gatherLanes(const Vec3* v, const std::uint32_t* index) {
  static_assert(laneCount == 4 && sizeof(Vec3) == 3 * sizeof(double));
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  Pair xy[laneCount];
  for (int l = 0; l < laneCount; ++l) std::memcpy(&xy[l], &v[index[l]], sizeof(Pair));
  const Lanes even = __builtin_shufflevector(xy[0], xy[2], 0, 1, 2, 3);  // x0 y0 x2 y2
  const Lanes odd = __builtin_shufflevector(xy[1], xy[3], 0, 1, 2, 3);   // x1 y1 x3 y3
  return {__builtin_shufflevector(even, odd, 0, 4, 2, 6),
          __builtin_shufflevector(even, odd, 1, 5, 3, 7),
          lanesOf([&](int l) { return v[index[l]].z; })};
}

// stores the four vectors of v at out[0..3] (twelve consecutive doubles)
DEMCRETE_LANE_INLINE void storeLanes(const LaneVec3& v, Vec3* out) {
  static_assert(laneCount == 4 && sizeof(Vec3) == 3 * sizeof(double));
  const Lanes xy = __builtin_shufflevector(v.x, v.y, 0, 4, 1, 5);   // x0 y0 x1 y1
  const Lanes yz = __builtin_shufflevector(v.y, v.z, 1, 5, 2, 6);   // y1 z1 y2 z2
  const Lanes xy3 = __builtin_shufflevector(v.x, v.y, 3, 7, 3, 7);  // x3 y3 x3 y3
  const Lanes w0 = __builtin_shufflevector(xy, v.z, 0, 1, 4, 2);    // x0 y0 z0 x1
  const Lanes w1 = __builtin_shufflevector(yz, v.x, 0, 1, 6, 2);    // y1 z1 x2 y2
  const Lanes w2 = __builtin_shufflevector(xy3, v.z, 6, 0, 1, 7);   // z2 x3 y3 z3
  char* bytes = reinterpret_cast<char*>(out);
  std::memcpy(bytes, &w0, sizeof w0);
  std::memcpy(bytes + sizeof w0, &w1, sizeof w1);
  std::memcpy(bytes + 2 * sizeof w0, &w2, sizeof w2);
}

DEMCRETE_LANE_INLINE LaneVec3 operator+(const LaneVec3& a, const LaneVec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
DEMCRETE_LANE_INLINE LaneVec3 operator-(const LaneVec3& a, const LaneVec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
DEMCRETE_LANE_INLINE LaneVec3 operator*(Lanes s, const LaneVec3& a) {
  return {a.x * s, a.y * s, a.z * s};
}
DEMCRETE_LANE_INLINE LaneVec3 operator*(const LaneVec3& a, Lanes s) {
  return {a.x * s, a.y * s, a.z * s};
}
DEMCRETE_LANE_INLINE LaneVec3 operator*(const LaneVec3& a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
DEMCRETE_LANE_INLINE Lanes dot(const LaneVec3& a, const LaneVec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
DEMCRETE_LANE_INLINE LaneVec3 cross(const LaneVec3& a, const LaneVec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
DEMCRETE_LANE_INLINE LaneVec3 select(LaneMask m, const LaneVec3& a, const LaneVec3& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

#undef DEMCRETE_LANE_INLINE

}  // namespace demcrete
