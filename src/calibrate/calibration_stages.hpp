#pragma once
// What each calibration stage simulates and how its result is scored (SPEC section 8):
//   elastic     uniaxial compression to 2 modulus_strain, strengths set high: E, nu
//   elastic+strength  (the passes after the first) the two as one stage: E, nu, sigma_c
//               from the real compression test, sigma_t from the tension test; they are
//               coupled once links soften before half the peak (docs/CALIBRATION.md)
//   strength    uniaxial tension (sigma_t) and compression (sigma_c), past their peaks
//   compaction  hydrostatic loading to 1.1 times the target curve's top pressure: the RMS
//               error of pressure over the target curve
//   lambda      the triaxial test at the target's confinement, 1.5 times as far as the
//               target goes: q at the contraction-dilatancy transition, read off both
//               curves the same way (triaxialTransition)
#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "calibrate/calibration_config.hpp"
#include "calibrate/target_curves.hpp"
#include "model/material.hpp"

namespace demcrete {

// the [protocol] table of a calibration test (calibrationTestNames), from the defaults
// above, the targets, and [tests.NAME]
toml::table testProtocol(const std::string& test, const CalibrationConfig& c);

// every test's protocol read as `run` will read it: a bad [tests.NAME] key is a ConfigError
// before anything runs
void checkTestProtocols(const CalibrationConfig& c);

// the tests a stage runs, given the targets it has; after the first pass the elastic stage
// reads E and nu from the full compression test, the one the verification reads
std::vector<std::string> stageTests(StageKind k, const Targets& t, int pass);

// the material a stage's tests run with: in the first pass, the elastic stage sets every
// strength high (purely elastic), as the paper does; later passes run it as calibrated
Material stageMaterial(StageKind k, Material m, int pass);

// one finished `demcrete run`
struct TestOutcome {
  bool ok = false;
  std::string error;       // why not ok
  nlohmann::json summary;  // its summary.json
  std::string curveFile;   // its curve.csv
  std::string job;         // its Slurm job and that job's last state ("12_3 COMPLETED"); "" else
};

// the transition of a run's curve.csv as of a target curve: eps2 and the confinement the
// means of the two lateral axes
Transition runTransition(const std::string& curveFile);

struct Score {
  std::vector<std::string> names;   // what the stage matches (and reads)
  std::vector<double> values;       // achieved
  std::vector<double> errors;       // relative to the target; the RMS error for curves
  std::vector<bool> matched;        // enters the objective
  std::vector<double> sensitivity;  // the scalars a sensitivity differentiates, by name:
  std::vector<std::string> sensitivityNames;
  std::vector<double> residuals;  // ln(value / target) of the matched scalars; a curve's
                                  // pressure errors, one per target point
  double objective = 0;           // sum of squared residuals
  bool met = false;     // every matched error within its tolerance: curveTolerance for the
                        // hydrostatic curve and the transition (read off a noisy curve)
  bool failed = false;  // a test did not finish or gave no value
};

Score scoreStage(StageKind k, const Targets& t, const std::map<std::string, TestOutcome>& runs,
                 double tolerance, double curveTolerance);

// the verification's achieved values against the targets: young, poisson, sigma_c,
// sigma_t, hydrostatic_rms, transition_q (those with a target and a run; `met` holds the
// matched ones), and transition_p, transition_eps1 as read
struct Achieved {
  std::map<std::string, double> values, errors, targets;
  std::map<std::string, bool> met;
};
Achieved achievedValues(const Targets& t, const std::map<std::string, TestOutcome>& runs,
                        double checkTolerance, double curveTolerance);

// each residual of a point whose test failed: above any a finished test gives (ln of the
// smallest ratio, 1e-3, is -6.9)
inline constexpr double failedResidual = 10.0;

}  // namespace demcrete
