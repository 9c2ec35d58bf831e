#pragma once
// The law's energies (docs/LAW.md, "Energy"): what an interaction stores, and what the
// irreversible branches of the normal law have dissipated, as functions of its state. The
// path-dependent parts (friction slip, rolling plasticity, what a break releases) are
// counted by the law as they happen (LawResult::dissipated). [J]
//
// Stored (recoverable) energy: what the spheres would get back if the interaction unloaded
// to zero force along the law's own unloading path:
//   - compression of a link: 1/2 Fn^2 / K_u (K_u = Kn unloadRatio; Kn on the linear part,
//     which has unloadRatio 1), the unloading line through the current force;
//   - tension before the peak: 1/2 Fn^2 / Kn; past it, 1/2 Fn^2 / K_sec, the secant
//     stiffness |F(u_max)| / u_max back to D_ref;
//   - a contact (and a broken link): 1/2 Fn^2 / Kn;
//   - shear 1/2 |Fs|^2 / Ks, moments 1/2 (|M_b|^2 + M_t^2) / Kr.
// With `elastic` unloading the envelope is a nonlinear spring: its stored energy is its
// integral at the current strain.
//
// Dissipated by the normal law, as functions of the history:
//   - compaction: the envelope's integral to eps_pm less what the unloading line returns,
//     W_env(eps_pm) - 1/2 F_env^2 / K_u (zero on the linear part and with `elastic`
//     unloading);
//   - softening: the tension curve's area to u_max less what the secant returns, up to the
//     whole 1/2 F_peak u_rupture at rupture (LinkLaw counts the rest of it at the break).
#include <cmath>

#include "laws/compaction_envelope.hpp"
#include "laws/normal_link.hpp"
#include "laws/pair_constants.hpp"
#include "model/pair_state.hpp"

namespace demcrete {

// the integral of the envelope F_env / (Kn D_eq) over eps from 0 to `eps` [-]
inline double envelopeWork(const CompactionEnvelope& e, double eps) {
  if (eps <= e.epsMax) return 0.5 * eps * eps;
  const double x = eps - e.epsMax;
  // int_0^x (zeta1 exp(zeta2 s) + zeta3) s ds
  const double z2x = e.zeta2 * x;
  const double exponential =
      std::abs(z2x) < 1e-8 ? e.zeta1 * x * x * (0.5 + z2x / 3.0)
                           : e.zeta1 * (std::exp(z2x) * (z2x - 1.0) + 1.0) / (e.zeta2 * e.zeta2);
  return 0.5 * e.epsMax * e.epsMax + e.epsMax * x + exponential + 0.5 * e.zeta3 * x * x;
}

// the tension curve of a link of stiffness kn and surface area, with the history s (a rate
// law's peak: LinkNormal::peakOpening): its peak and rupture openings [m]
struct TensionCurve {
  double uPeak, uRupture;
  TensionCurve(const LinkNormal& law, double kn, double area, const LinkNormalState& s)
      : uPeak(law.peakOpening(kn, area, s)), uRupture(uPeak * (1.0 + law.softening)) {}
  // the curve's area from 0 to u (<= uRupture) [J]
  double work(double kn, double u) const {
    if (u <= uPeak) return 0.5 * kn * u * u;
    const double peak = kn * uPeak;
    const double span = uRupture - uPeak, left = uRupture - u;
    return 0.5 * peak * uPeak + 0.5 * peak * (span * span - left * left) / span;
  }
  // the force's size at the largest opening u (past the peak) [N]
  double softenedForce(const LinkNormal& law, double kn, double u) const {
    return (uRupture - u) * kn / law.softening;
  }
  double fracture(double kn) const { return 0.5 * kn * uPeak * uRupture; }
};

// the strain at which the envelope reaches `force` = F / (Kn D_eq) > eps_max [-]: the
// envelope rises (zeta1 + zeta3 > 0), so bisection finds it, to the last bit
inline double envelopeStrainAt(const CompactionEnvelope& e, double force) {
  double lo = e.epsMax, hi = e.epsMax + 1.0;
  while (e.at(hi).force < force && hi < 1e6) hi = e.epsMax + 2.0 * (hi - e.epsMax);
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (e.at(mid).force < force ? lo : hi) = mid;
  }
  return hi;
}

// the stored energy of an intact link's normal spring at force fn, from its state alone
// (so that it is the energy of the step's positions, whatever the spheres did since) [J]
inline double linkNormalStored(const LinkNormal& law, const PairConstants& c,
                               const LinkNormalState& s, double fn) {
  if (fn >= 0) {
    if (law.unloading == CompactionUnloading::elastic) {
      // the envelope is the spring: its integral at the strain of fn
      const double scale = c.kn * s.dEq;
      if (fn <= scale * law.envelope.epsMax) return 0.5 * fn * fn / c.kn;
      return scale * s.dEq * envelopeWork(law.envelope, envelopeStrainAt(law.envelope, fn / scale));
    }
    return 0.5 * fn * fn / (c.kn * s.unloadRatio);
  }
  const TensionCurve t(law, c.kn, c.area, s);
  if (s.maxOpening <= t.uPeak) return 0.5 * fn * fn / c.kn;
  // on the secant back to D_ref; at u_rupture itself it holds nothing
  const double secant = t.softenedForce(law, c.kn, s.maxOpening) / s.maxOpening;
  return secant > 0 ? 0.5 * fn * fn / secant : 0.0;
}

// what the link's compaction has dissipated so far [J]
inline double compactionDissipated(const LinkNormal& law, const PairConstants& c,
                                   const LinkNormalState& s) {
  if (law.unloading == CompactionUnloading::elastic || s.dMin >= law.linearEnd(s)) return 0.0;
  const double eps = (s.dEq - s.dMin) / s.dEq;
  const double scale = c.kn * s.dEq;
  const double force = scale * law.envelope.at(eps).force;
  return scale * s.dEq * envelopeWork(law.envelope, eps) -
         0.5 * force * force / (c.kn * s.unloadRatio);
}

// what the link's softening has dissipated so far, short of a rupture [J]
inline double softeningDissipated(const LinkNormal& law, const PairConstants& c,
                                  const LinkNormalState& s) {
  const TensionCurve t(law, c.kn, c.area, s);
  if (s.maxOpening <= t.uPeak) return 0.0;
  const double f = t.softenedForce(law, c.kn, s.maxOpening);
  return t.work(c.kn, s.maxOpening) - 0.5 * f * s.maxOpening;
}

// the stored energy of a tangential history: shear and moments [J]
inline double tangentialStored(const PairConstants& c, const TangentialState& t) {
  double e = c.ks > 0 ? 0.5 * squaredNorm(t.shear) / c.ks : 0.0;
  if (c.kr > 0) e += 0.5 * (squaredNorm(t.bending) + t.twisting * t.twisting) / c.kr;
  return e;
}

}  // namespace demcrete
