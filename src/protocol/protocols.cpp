// The lab tests of SPEC section 7 as stage lists (protocol/protocol.hpp).
#include <limits>

#include "protocol/protocol.hpp"

namespace demcrete {

namespace {

constexpr double peakMinStrainFraction = 0.2;

AxisGoal removed() { return {AxisGoal::Drive::removed}; }

AxisGoal strainRate(double rate) {
  AxisGoal g;
  g.drive = AxisGoal::Drive::strainRate;
  g.strainRate = rate;
  return g;
}

AxisGoal stress(double target, double rate) {
  AxisGoal g;
  g.drive = AxisGoal::Drive::stress;
  g.stress = target;
  g.stressRate = rate;
  return g;
}

StopTest whenStressReached() {
  StopTest s;
  s.stressReached = true;
  return s;
}

StopTest pastPeakOrStrain(double peakFraction, double strainLimit, double peakMinStrain) {
  StopTest s;
  s.peakFraction = peakFraction;
  s.peakMinStrain = peakMinStrain;
  s.axialStrain = strainLimit;
  return s;
}

}  // namespace

Protocol buildProtocol(const ProtocolConfig& c) {
  Protocol p;
  p.config = c;
  // a peak within the first fifth of the modulus window is the start-up transient
  const StopTest loadingStop = pastPeakOrStrain(c.peak_fraction, c.axial_strain_limit,
                                                peakMinStrainFraction * c.modulus_strain);
  if (c.type == "uniaxial-compression") {
    p.stages.push_back({"compression", strainRate(c.strain_rate), removed(), loadingStop});
  } else if (c.type == "uniaxial-tension") {
    p.glueEnds = true;
    p.stages.push_back({"tension", strainRate(-c.strain_rate), removed(), loadingStop});
  } else if (c.type == "hydrostatic") {
    const AxisGoal up = stress(c.p_max, c.pressure_rate);
    p.stages.push_back({"hydrostatic", up, up, whenStressReached()});
    if (c.unload) {
      const AxisGoal down = stress(0, c.pressure_rate);
      p.stages.push_back({"unloading", down, down, whenStressReached()});
    }
  } else {  // triaxial
    const AxisGoal confining = stress(c.confinement, c.pressure_rate);
    if (c.confinement > 0)
      p.stages.push_back({"hydrostatic", confining, confining, whenStressReached()});
    const AxisGoal axial = c.loading == "strain"
                               ? strainRate(c.strain_rate)
                               : stress(std::numeric_limits<double>::max(), c.axial_stress_rate);
    p.stages.push_back({"deviatoric", axial, confining, loadingStop});
    if (c.unload) {
      p.stages.push_back({"axial unloading", confining, confining, whenStressReached()});
      const AxisGoal zero = stress(0, c.pressure_rate);
      p.stages.push_back({"confinement unloading", zero, zero, whenStressReached()});
    }
  }
  return p;
}

}  // namespace demcrete
