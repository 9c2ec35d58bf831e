#pragma once
// TensileRate: the optional rate law of a link's tension (docs/DYNAMIC.md, "The rate law";
// off by default: the paper's law has none). A link that reaches its tension peak while it
// opens at the strain rate r (its opening speed over D_eq) has the tensile strength
// T DIF(r) / DIF(r_ref), where DIF is fib Model Code 2010's for tension (eq. 5.1-106 and
// 107) and r_ref the rate at which T holds (MC2010's static rate, 1e-6 1/s, unless the
// material says otherwise); at or below r_ref it has T. The whole tension curve scales with
// it: the peak opening and, through zeta, the rupture opening (laws/normal_link.hpp).
#include <cmath>

namespace demcrete {

// fib MC2010's tension DIF: (r / r0)^a up to r1, then b (r / r0)^(1/3) [-]
inline constexpr double mc2010TensionRate0 = 1e-6;          // r0, the static rate [1/s]
inline constexpr double mc2010TensionTransition = 10.0;     // r1 [1/s]
inline constexpr double mc2010TensionExponent = 0.018;      // a [-]
inline constexpr double mc2010TensionSteepFactor = 0.0062;  // b [-]

inline double mc2010TensionDif(double rate) {
  const double x = rate / mc2010TensionRate0;
  return rate <= mc2010TensionTransition ? std::pow(x, mc2010TensionExponent)
                                         : mc2010TensionSteepFactor * std::cbrt(x);
}

struct TensileRate {
  bool on = false;
  double referenceRate = mc2010TensionRate0;  // r_ref [1/s]

  // the strength factor at the strain rate `rate` [-], >= 1
  double factor(double rate) const {
    if (!(rate > referenceRate)) return 1.0;
    return mc2010TensionDif(rate) / mc2010TensionDif(referenceRate);
  }
  bool operator==(const TensileRate&) const = default;
};

}  // namespace demcrete
