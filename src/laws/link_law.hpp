#pragma once
// LinkLaw: a cohesive link (SPEC section 4): the normal law of LinkNormal, incremental
// shear capped by the modified Mohr-Coulomb criterion with the lambda cap
//   Fs_max = Fn tan(phi_i) + C A_int   if Fn tan(phi_i) < (lambda - 1) C A_int
//          = lambda C A_int            otherwise            (never below 0),
// and rolling/twisting moments capped at eta Fn R_avg. On shear failure the link slides
// (`slide`) or breaks (`break`). A broken link is a contact from the same step on, keeping
// its shear force and moment capped at the contact's limits, at rest at
// min(R_a + R_b, D_ref); beyond that it is `broken` and carries nothing. [SI]
#include <algorithm>

#include "laws/contact_law.hpp"
#include "laws/law_energy.hpp"
#include "laws/normal_link.hpp"

namespace demcrete {

struct LinkLaw {
  StiffnessCoefficients stiffness;
  LinkNormal normalLaw;
  double cohesion = 0;           // C [Pa]
  double tanPhi = 0;             // tan(phi_i) [-]
  double lambda = 1;             // [-]
  double rollingPlasticity = 0;  // eta [-]
  LinkShearFailure shearFailure = LinkShearFailure::slide;
  ContactLaw afterBreak;  // the contact law a broken link follows

  static LinkState newState(double dEq) { return {LinkNormal::newState(dEq), {}, false}; }

  // the link's shear strength at normal force fn [N]
  double shearLimit(double fn, double area) const {
    const double friction = fn * tanPhi, ca = cohesion * area;
    const double limit = friction < (lambda - 1.0) * ca ? friction + ca : lambda * ca;
    return std::max(limit, 0.0);
  }

  [[gnu::always_inline]] LawResult operator()(const PairKinematics& k, LinkState& s) const {
    const PairConstants c = pairConstants(stiffness, k.radiusA, k.radiusB);
    advanceTangential(k, c, s.tangential);
    if (s.broken) return brokenResult(k, c, s, false);

    const LinkNormal::Result fn = normalLaw(k.distance, c.kn, c.area, s.normal, k.openingSpeed);
    // a rupture releases the rest of the fracture energy (laws/law_energy.hpp)
    if (fn.ruptured)
      return brokenResult(k, c, s, true,
                          TensionCurve(normalLaw, c.kn, c.area, s.normal).fracture(c.kn) -
                              softeningDissipated(normalLaw, c, s.normal));
    Dissipation d;
    const Vec3 trialShear = s.tangential.shear;
    if (capShear(s.tangential, shearLimit(fn.force, c.area), k, c, d.friction) &&
        shearFailure == LinkShearFailure::breakLink)
      return brokenResult(k, c, s, true, linkNormalStored(normalLaw, c, s.normal, fn.force),
                          &trialShear);
    capMoment(s.tangential, rollingPlasticity * std::max(fn.force, 0.0) * c.rAvg, k, c, d.rolling);
    return {fn.force,
            s.tangential.shear,
            momentOf(s.tangential),
            intactState(fn.force, k.distance, c, s.normal),
            false,
            d};
  }

  // a broken link is a contact at rest at min(R_a + R_b, D_ref) [choice]: after compaction
  // (D_ref < D_eq) or when created with an overlap, R_a + R_b would make the force jump
  // from the rupture's zero to Kn times the overlap in one step
  static double restDistanceAfterBreak(const PairKinematics& k, const LinkState& s) {
    return std::min(k.radiusA + k.radiusB, s.normal.dRef);
  }

 private:
  InteractionState intactState(double fn, double distance, const PairConstants& c,
                               const LinkNormalState& s) const {
    if (fn < 0) {
      const double uPeak = normalLaw.peakOpening(c.kn, c.area, s);
      return s.maxOpening > uPeak ? InteractionState::softening : InteractionState::tension;
    }
    return distance < normalLaw.linearEnd(s) ? InteractionState::compressionHardening
                                             : InteractionState::compressionLinear;
  }

  // the contact a link is once broken; one that breaks now (`now`) releases what its normal
  // spring held (`normalReleased`) beyond what the contact holds, to softening, and the
  // contact's caps count what its shear and moments let go (to friction and rolling). A
  // link that breaks in shear was capped at its own strength first: `trialShear` is its
  // shear before that cap, and the step's slip is weighed from it to what the contact keeps
  // (laws/tangential.hpp: capDissipation)
  LawResult brokenResult(const PairKinematics& k, const PairConstants& c, LinkState& s, bool now,
                         double normalReleased = 0, const Vec3* trialShear = nullptr) const {
    s.broken = true;
    LawResult r = afterBreak.settle(k, c, s.tangential, restDistanceAfterBreak(k, s));
    if (r.state == InteractionState::none) r.state = InteractionState::broken;
    r.broke = now;
    if (now) r.dissipated.softening = normalReleased - 0.5 * r.normalForce * r.normalForce / c.kn;
    if (trialShear)
      r.dissipated.friction = capDissipation(*trialShear, s.tangential.shear,
                                             *trialShear + c.ks * k.shearIncrement, c.ks);
    return r;
  }
};

}  // namespace demcrete
