#include "setup/protocol_presets.hpp"

#include <limits>

namespace demcrete {

namespace {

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
  s.peakMinStrain = peakFraction > 0 ? peakMinStrain : 0;
  s.axialStrain = strainLimit;
  return s;
}

}  // namespace

std::vector<Stage> presetStages(const ProtocolConfig& c) {
  std::vector<Stage> stages;
  const StopTest loadingStop = pastPeakOrStrain(c.peak_fraction, c.axial_strain_limit,
                                                peakMinStrainFraction * c.modulus_strain);
  if (c.type == "uniaxial-compression") {
    stages.push_back(sharedStage("compression", strainRate(c.strain_rate), removed(), loadingStop));
  } else if (c.type == "uniaxial-tension") {
    stages.push_back(sharedStage("tension", strainRate(-c.strain_rate), removed(), loadingStop));
  } else if (c.type == "brazilian") {
    // the disc's flat faces (z) and its sides (x) free: every lateral plate removed
    stages.push_back(sharedStage("splitting", strainRate(c.strain_rate), removed(), loadingStop));
  } else if (c.type == "impact") {
    // a free specimen (its faces' plates removed) until the projectile is through, has
    // stopped, or the duration has passed
    StopTest stop;
    stop.time = c.impact.duration;
    stop.projectileExit = stop.projectileStopped = true;
    stages.push_back(sharedStage("impact", removed(), removed(), stop));
  } else if (c.type == "hydrostatic") {
    const AxisGoal up = stress(c.p_max, c.pressure_rate);
    stages.push_back(sharedStage("hydrostatic", up, up, whenStressReached()));
    if (c.unload) {
      const AxisGoal down = stress(0, c.pressure_rate);
      stages.push_back(sharedStage("unloading", down, down, whenStressReached()));
    }
  } else if (c.type == "triaxial") {
    const AxisGoal confining = stress(c.confinement, c.pressure_rate);
    if (c.confinement > 0)
      stages.push_back(sharedStage("hydrostatic", confining, confining, whenStressReached()));
    // stress loading: toward the largest stress there is, until the stage's other stops
    const AxisGoal axial = c.loading == "strain"
                               ? strainRate(c.strain_rate)
                               : stress(std::numeric_limits<double>::max(), c.axial_stress_rate);
    stages.push_back(sharedStage("deviatoric", axial, confining, loadingStop));
    if (c.unload) {
      stages.push_back(sharedStage("axial unloading", confining, confining, whenStressReached()));
      const AxisGoal zero = stress(0, c.pressure_rate);
      stages.push_back(sharedStage("confinement unloading", zero, zero, whenStressReached()));
    }
  }
  return stages;
}

}  // namespace demcrete
