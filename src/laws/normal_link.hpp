#pragma once
// LinkNormal: the normal force of a cohesive link (SPEC section 4.1): linear compression,
// the compaction envelope with irreversible unloading (or the reversible `elastic`
// reading), tension up to -T A_int, linear softening with secant unloading, rupture.
// Sign: Fn > 0 in compression. Distances in m, forces in N.
#include "laws/compaction_envelope.hpp"
#include "model/material.hpp"

namespace demcrete {

struct LinkNormalState {
  double dEq = 0;          // D_eq: distance at creation [m]
  double epsPm = 0;        // largest compressive strain reached [-]
  double dRef = 0;         // D_ref: zero-force distance of the unloading line [m]
  double unloadRatio = 1;  // K_u / Kn [-]
  double maxOpening = 0;   // largest D - D_ref reached in tension [m]
  // dRef and unloadRatio are functions of epsPm, cached so that an unloaded link costs
  // no exp per step.
};

struct LinkNormal {
  CompactionEnvelope envelope;
  double tensileStrength = 0;  // T [Pa]
  double softening = 0;        // zeta [-]
  CompactionUnloading unloading = CompactionUnloading::plastic;

  struct Result {
    double force;  // Fn [N]
    bool ruptured;
  };

  static LinkNormalState newState(double dEq) { return {dEq, 0.0, dEq, 1.0, 0.0}; }

  // distance D_ab, stiffness Kn, surface A_int; updates the history in s
  Result operator()(double distance, double kn, double area, LinkNormalState& s) const {
    const double eps = (s.dEq - distance) / s.dEq;
    if (unloading == CompactionUnloading::elastic) {
      if (eps >= 0) return {envelopeForce(eps, distance, kn, s.dEq), false};
      return tension(distance - s.dEq, kn, area, s);
    }
    // loading on the envelope: the history follows eps
    if (eps >= s.epsPm) {
      s.epsPm = eps;
      if (eps <= envelope.epsMax) return {kn * (s.dEq - distance), false};
      const CompactionEnvelope::Point p = envelope.at(eps);
      s.unloadRatio = p.tangent > 1.0 ? p.tangent : 1.0;
      s.dRef = s.dEq * (1.0 - eps + p.force / s.unloadRatio);
      return {kn * s.dEq * p.force, false};
    }
    // below the envelope: the straight unloading line through (eps_pm, F_env(eps_pm))
    if (distance <= s.dRef) return {kn * s.unloadRatio * (s.dRef - distance), false};
    return tension(distance - s.dRef, kn, area, s);
  }

 private:
  double envelopeForce(double eps, double distance, double kn, double dEq) const {
    if (eps <= envelope.epsMax) return kn * (dEq - distance);
    return kn * dEq * envelope.at(eps).force;
  }

  // opening u = D - D_ref > 0: linear to the peak, softening line, secant back to D_ref
  Result tension(double u, double kn, double area, LinkNormalState& s) const {
    const double uPeak = tensileStrength * area / kn;
    const double uRupture = uPeak * (1.0 + softening);
    if (u > uRupture) return {0.0, true};
    if (u > s.maxOpening) s.maxOpening = u;
    if (s.maxOpening <= uPeak) return {-kn * u, false};
    const double atMaxOpening = (s.maxOpening - uRupture) * kn / softening;
    return {atMaxOpening * (u / s.maxOpening), false};
  }
};

}  // namespace demcrete
