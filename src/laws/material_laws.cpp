#include "laws/material_laws.hpp"

#include <cmath>
#include <numbers>

namespace demcrete {

namespace {
double tanDegrees(double degrees) { return std::tan(degrees * std::numbers::pi / 180.0); }
}  // namespace

StiffnessCoefficients stiffnessOf(const Material& m) {
  return {m.alpha * m.young, m.beta, m.rolling_stiffness};
}

ContactLaw contactLawOf(const Material& m) {
  return {stiffnessOf(m), tanDegrees(m.friction_angle_contact), m.rolling_plasticity};
}

LinkLaw linkLawOf(const Material& m) {
  LinkLaw law;
  law.stiffness = stiffnessOf(m);
  law.normalLaw.envelope = {m.eps_max, m.zeta1, m.zeta2, m.zeta3};
  law.normalLaw.tensileStrength = m.tensile_strength;
  law.normalLaw.softening = m.softening;
  law.normalLaw.unloading = m.compaction_unloading;
  law.normalLaw.rate = {m.tensile_rate_law == TensileRateLaw::mc2010, m.tensile_rate_reference};
  law.cohesion = m.cohesion;
  law.tanPhi = tanDegrees(m.friction_angle_link);
  law.lambda = m.lambda;
  law.rollingPlasticity = m.rolling_plasticity;
  law.shearFailure = m.link_shear_failure;
  law.afterBreak = contactLawOf(m);
  return law;
}

}  // namespace demcrete
