#pragma once
// CompactionEnvelope: the link's compressive loading curve (SPEC section 4.1), in units of
// Kn D_eq so that it depends on the local strain only. With x = eps - eps_max:
//   F_env / (Kn D_eq) = eps                                    for x <= 0
//                     = eps_max + (zeta1 exp(zeta2 x) + zeta3) x  for x > 0
// and its tangent over Kn: 1, then zeta1 exp(zeta2 x)(1 + zeta2 x) + zeta3.
#include <cmath>

namespace demcrete {

struct CompactionEnvelope {
  double epsMax = 0;                       // [-]
  double zeta1 = 0, zeta2 = 0, zeta3 = 0;  // [-]

  struct Point {
    double force;    // F_env / (Kn D_eq) [-]
    double tangent;  // dF_env/d(D_eq - D) / Kn [-]
  };

  Point at(double eps) const {
    const double x = eps - epsMax;
    if (x <= 0) return {eps, 1.0};
    const double e = zeta1 * std::exp(zeta2 * x);
    return {epsMax + (e + zeta3) * x, e * (1.0 + zeta2 * x) + zeta3};
  }
};

}  // namespace demcrete
