#pragma once
// LaneVec3: laneCount 3-vectors, one per lane, with the operations of Vec3 in the same
// evaluation order (so each lane has the bits of the Vec3 computation).
#include "core/lanes.hpp"
#include "core/vec3.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace demcrete {

struct LaneVec3 {
  Lanes x, y, z;
};

#define DEMCRETE_LANE_INLINE [[gnu::always_inline]] inline

// lane l holds v(l)
template <class F>
DEMCRETE_LANE_INLINE LaneVec3 laneVec3Of(F&& v) {
  return {lanesOf([&](int l) { return v(l).x; }), lanesOf([&](int l) { return v(l).y; }),
          lanesOf([&](int l) { return v(l).z; })};
}
DEMCRETE_LANE_INLINE Vec3 lane(const LaneVec3& v, int l) { return {v.x[l], v.y[l], v.z[l]}; }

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

#pragma GCC diagnostic pop
