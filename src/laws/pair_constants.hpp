#pragma once
// PairConstants: the stiffnesses and surface of one pair, from its radii (SPEC section 4).
// Computed in the kernel from the radii rather than stored per interaction.
#include <algorithm>
#include <numbers>

namespace demcrete {

struct StiffnessCoefficients {
  double alphaYoung = 0;  // alpha E [Pa]: Kn = alpha E R_avg
  double beta = 0;        // Ks = beta Kn [-]
  double alphaR = 0;      // Kr = alpha_r Ks R_avg^2 [-]
};

struct PairConstants {
  double rAvg;  // (R_a + R_b) / 2 [m]
  double kn;    // normal stiffness [N/m]
  double ks;    // shear stiffness [N/m]
  double kr;    // rolling and twisting stiffness [N m/rad]
  double area;  // A_int = pi min(R_a, R_b)^2 [m^2]
};

constexpr PairConstants pairConstants(const StiffnessCoefficients& c, double radiusA,
                                      double radiusB) {
  const double rAvg = 0.5 * (radiusA + radiusB);
  const double kn = c.alphaYoung * rAvg;
  const double ks = c.beta * kn;
  const double rMin = std::min(radiusA, radiusB);
  return {rAvg, kn, ks, c.alphaR * ks * rAvg * rAvg, std::numbers::pi * rMin * rMin};
}

}  // namespace demcrete
