#pragma once
// ContactLaw: a frictional contact (SPEC sections 4.2-4.4): repulsive linear normal
// spring Fn = Kn (R_a + R_b - D_ab), Coulomb friction Fs_max = Fn tan(phi_c), rolling and
// twisting moments capped at eta Fn R_avg. A pair apart carries nothing and forgets its
// history. Also the law of a link once it broke, with the link's rest distance (see
// LinkLaw). [SI]
#include "laws/tangential.hpp"

namespace demcrete {

struct ContactLaw {
  StiffnessCoefficients stiffness;
  double tanPhi = 0;             // tan(phi_c) [-]
  double rollingPlasticity = 0;  // eta [-]

  [[gnu::always_inline]] LawResult operator()(const PairKinematics& k, TangentialState& t) const {
    const PairConstants c = pairConstants(stiffness, k.radiusA, k.radiusB);
    advanceTangential(k, c, t);
    return settle(k, c, t);
  }

  // normal force and caps on an already advanced history; the spring is at rest at
  // `restDistance` (R_a + R_b for a contact, less for a broken link that was compacted)
  LawResult settle(const PairKinematics& k, const PairConstants& c, TangentialState& t) const {
    return settle(k, c, t, k.radiusA + k.radiusB);
  }
  [[gnu::always_inline]] LawResult settle(const PairKinematics& k, const PairConstants& c,
                                          TangentialState& t, double restDistance) const {
    const double overlap = restDistance - k.distance;
    LawResult r;
    if (overlap < 0) {
      r.dissipated = releasedOnOpening(c, t, historyBefore(k, c, t));
      t = TangentialState{};
      return r;
    }
    const double fn = c.kn * overlap;
    capShear(t, fn * tanPhi, k, c, r.dissipated.friction);
    capMoment(t, rollingPlasticity * fn * c.rAvg, k, c, r.dissipated.rolling);
    r.normalForce = fn;
    r.shearForce = t.shear;
    r.moment = momentOf(t);
    r.state = InteractionState::contact;
    return r;
  }
};

}  // namespace demcrete
