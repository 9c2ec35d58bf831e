#pragma once
// LinkNormal: the normal force of a cohesive link (SPEC section 4.1): linear compression,
// the compaction envelope with irreversible unloading (or the reversible `elastic`
// reading), tension up to -T A_int (T times the rate law's factor, when it has one:
// laws/tensile_rate.hpp), linear softening with secant unloading, rupture.
// Sign: Fn > 0 in compression. Distances in m, forces in N.
#include <algorithm>

#include "laws/compaction_envelope.hpp"
#include "laws/tensile_rate.hpp"
#include "model/material.hpp"
#include "model/pair_state.hpp"

namespace demcrete {

struct LinkNormal {
  CompactionEnvelope envelope;
  double tensileStrength = 0;  // T [Pa]
  double softening = 0;        // zeta [-]
  CompactionUnloading unloading = CompactionUnloading::plastic;
  TensileRate rate;  // off: the paper's law

  struct Result {
    double force;  // Fn [N]
    bool ruptured;
  };

  static LinkNormalState newState(double dEq) { return {dEq, dEq, dEq, 1.0, 0.0, 0.0}; }

  // D1 = D_eq (1 - eps_max): below it, compression is on the compaction envelope
  double linearEnd(const LinkNormalState& s) const { return s.dEq * (1.0 - envelope.epsMax); }

  // the current normal stiffness over Kn: the tangent of the branch the link is on (an
  // upper bound in tension, where softening and secants are softer), for time steps
  double stiffnessRatio(double distance, const LinkNormalState& s) const {
    const bool onEnvelope =
        unloading == CompactionUnloading::elastic ? distance <= s.dEq : distance <= s.dMin;
    if (onEnvelope)
      return distance >= linearEnd(s) ? 1.0 : envelope.at((s.dEq - distance) / s.dEq).tangent;
    if (distance <= s.dRef) return s.unloadRatio;
    return 1.0;
  }

  // the opening of the tension peak, as the history in s has it [m]: T A_int / Kn, or under
  // a rate law the peak the link passed, or before it at least the largest opening it held
  // (its strength is no less than what it has carried)
  double peakOpening(double kn, double area, const LinkNormalState& s) const {
    const double uStatic = tensileStrength * area / kn;
    if (!rate.on) return uStatic;
    if (s.peakOpening > 0) return s.peakOpening;
    return std::max(uStatic, s.maxOpening);
  }

  // distance D_ab, stiffness Kn, surface A_int, and the speed at which the spheres move apart
  // along the normal (the rate law's; none reads it without one); updates the history in s.
  // Comparisons are on distances, so that the common linear branch costs no division.
  Result operator()(double distance, double kn, double area, LinkNormalState& s,
                    double openingSpeed = 0) const {
    if (unloading == CompactionUnloading::elastic) {
      if (distance <= s.dEq) return {envelopeForce(distance, kn, s), false};
      return tension(distance - s.dEq, kn, area, openingSpeed, s);
    }
    // loading on the envelope: the history follows
    if (distance <= s.dMin) {
      s.dMin = distance;
      if (distance >= linearEnd(s)) return {kn * (s.dEq - distance), false};
      const double eps = (s.dEq - distance) / s.dEq;
      const CompactionEnvelope::Point p = envelope.at(eps);
      s.unloadRatio = p.tangent > 1.0 ? p.tangent : 1.0;
      s.dRef = s.dEq * (1.0 - eps + p.force / s.unloadRatio);
      return {kn * s.dEq * p.force, false};
    }
    // below the envelope: the straight unloading line through (eps_pm, F_env(eps_pm))
    if (distance <= s.dRef) return {kn * s.unloadRatio * (s.dRef - distance), false};
    return tension(distance - s.dRef, kn, area, openingSpeed, s);
  }

 private:
  double envelopeForce(double distance, double kn, const LinkNormalState& s) const {
    if (distance >= linearEnd(s)) return kn * (s.dEq - distance);
    return kn * s.dEq * envelope.at((s.dEq - distance) / s.dEq).force;
  }

  // opening u = D - D_ref > 0: linear to the peak, softening line, secant back to D_ref.
  // Under a rate law, a link before its peak has the strength of its strain rate now (and
  // at least what it has held); once u passes that, the peak is fixed there.
  Result tension(double u, double kn, double area, double openingSpeed, LinkNormalState& s) const {
    double uPeak = peakOpening(kn, area, s);
    if (rate.on && s.peakOpening == 0) {
      const double now =
          std::max(uPeak, tensileStrength * area / kn * rate.factor(openingSpeed / s.dEq));
      if (u > now) s.peakOpening = now;
      uPeak = now;
    }
    const double uRupture = uPeak * (1.0 + softening);
    if (u > uRupture) return {0.0, true};
    if (u > s.maxOpening) s.maxOpening = u;
    if (s.maxOpening <= uPeak) return {-kn * u, false};
    const double atMaxOpening = (s.maxOpening - uRupture) * kn / softening;
    return {atMaxOpening * (u / s.maxOpening), false};
  }
};

}  // namespace demcrete
