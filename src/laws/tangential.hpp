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

// the history before the step's increments, from the advanced one `trial` (to rounding: what
// advanceTangential carried into the frame); computed only where a cap needs it, the same
// way by the lanes (laws/link_law_lanes.hpp)
inline TangentialState historyBefore(const PairKinematics& k, const PairConstants& c,
                                     const TangentialState& trial) {
  TangentialState b = trial;
  b.shear = trial.shear + c.ks * k.shearIncrement;
  const double twist = dot(k.rotationIncrement, k.normal);
  b.bending = trial.bending + c.kr * (k.rotationIncrement - twist * k.normal);
  b.twisting = trial.twisting + c.kr * twist;
  return b;
}

// The energy a cap dissipates [J]: the spring's work over the step by the trapezoid rule,
// (F_before + F_after) / 2 . dU with dU = (F_trial - F_before) / K, less the change of its
// stored energy |F|^2 / 2K, which is (F_trial - F_after) . (F_after + F_before) / 2K: the slip
// times the mean force. It is the work the spheres do on the interaction as the time loop
// counts it (tests/laws/law_energy_test.cpp), so the balance closes: a cap at zero (a
// contact without rolling moment) dissipates nothing, a limit that falls with the normal
// force dissipates what the spring lets go. A spring of no stiffness stores nothing.
inline double capDissipation(const Vec3& trial, const Vec3& after, const Vec3& before, double k) {
  return k > 0 ? dot(trial - after, after + before) / (2.0 * k) : 0.0;
}
// the same for the moment: bending and twisting over one division (as the lanes have it)
inline double capDissipation(const Vec3& trialBending, double trialTwisting,
                             const TangentialState& after, const TangentialState& before,
                             double k) {
  return k > 0 ? (dot(trialBending - after.bending, after.bending + before.bending) +
                  (trialTwisting - after.twisting) * (after.twisting + before.twisting)) /
                     (2.0 * k)
               : 0.0;
}

// scale the shear force back to `limit` [N] (>= 0); true when it had to. The slip's energy
// (capDissipation, from the step's kinematics k) is added to `dissipated` [J].
inline bool capShear(TangentialState& t, double limit, const PairKinematics& k,
                     const PairConstants& c, double& dissipated) {
  const double s2 = squaredNorm(t.shear);
  if (s2 <= limit * limit) return false;
  const Vec3 trial = t.shear;
  t.shear *= s2 > 0 ? limit / std::sqrt(s2) : 0.0;
  dissipated += capDissipation(trial, t.shear, trial + c.ks * k.shearIncrement, c.ks);
  return true;
}

// scale the moment (bending and twisting together) back to `limit` [N m] (>= 0), its
// energy added to `dissipated` [J]
inline void capMoment(TangentialState& t, double limit, const PairKinematics& k,
                      const PairConstants& c, double& dissipated) {
  const double m2 = squaredNorm(t.bending) + t.twisting * t.twisting;
  if (m2 <= limit * limit) return;
  const TangentialState before = historyBefore(k, c, t);
  const Vec3 trialBending = t.bending;
  const double trialTwisting = t.twisting;
  const double scale = m2 > 0 ? limit / std::sqrt(m2) : 0.0;
  t.bending *= scale;
  t.twisting *= scale;
  dissipated += capDissipation(trialBending, trialTwisting, t, before, c.kr);
}

// the energy a history lets go when its pair opens (the caps at zero) [J]
inline Dissipation releasedOnOpening(const PairConstants& c, const TangentialState& trial,
                                     const TangentialState& before) {
  Dissipation d;
  d.friction = capDissipation(trial.shear, {}, before.shear, c.ks);
  d.rolling = capDissipation(trial.bending, trial.twisting, TangentialState{}, before, c.kr);
  return d;
}

inline Vec3 momentOf(const TangentialState& t) { return t.bending + t.twisting * t.normal; }

}  // namespace demcrete
