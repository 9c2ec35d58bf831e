#pragma once
// Tangential history shared by links and contacts (SPEC sections 4.3, 4.4): the incremental
// shear force and the rolling (bending) and twisting moments, carried into each step's frame
// by an exact rotation, incremented by the step's relative motion, then capped.
#include <cmath>

#include "core/rotation.hpp"
#include "laws/pair_constants.hpp"
#include "laws/pair_kinematics.hpp"
#include "model/pair_state.hpp"

namespace demcrete {

// rotate the stored history into the current frame, then add dFs = -Ks dUs and
// dM = -Kr dtheta (bending and twisting parts of the relative rotation). Shear and bending
// stay tangent: the rotation maps tangent vectors to tangent vectors and the increments are
// tangential, so no projection is needed (rounding leaves a normal part of order 1e-16
// relative, which does not grow: the next rotation carries it as it is).
[[gnu::always_inline]] inline void advanceTangential(const PairKinematics& k,
                                                     const PairConstants& c, TangentialState& t) {
  const Vec3& n = k.normal;
  if (t.normal != Vec3{}) {
    const TangentRotation carry(t.normal, n, k.twistAngle);
    t.shear = carry(t.shear);
    t.bending = carry(t.bending);
  }
  t.normal = n;
  t.shear -= c.ks * k.shearIncrement;
  const double twist = dot(k.rotationIncrement, n);
  t.bending -= c.kr * (k.rotationIncrement - twist * n);
  t.twisting -= c.kr * twist;
}

// scale the shear force back to `limit` [N] (>= 0); true when it had to
inline bool capShear(TangentialState& t, double limit) {
  const double s2 = squaredNorm(t.shear);
  if (s2 <= limit * limit) return false;
  t.shear *= s2 > 0 ? limit / std::sqrt(s2) : 0.0;
  return true;
}

// scale the moment (bending and twisting together) back to `limit` [N m] (>= 0)
inline void capMoment(TangentialState& t, double limit) {
  const double m2 = squaredNorm(t.bending) + t.twisting * t.twisting;
  if (m2 <= limit * limit) return;
  const double scale = m2 > 0 ? limit / std::sqrt(m2) : 0.0;
  t.bending *= scale;
  t.twisting *= scale;
}

inline Vec3 momentOf(const TangentialState& t) { return t.bending + t.twisting * t.normal; }

}  // namespace demcrete
