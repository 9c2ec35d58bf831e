#pragma once
// The config of `demcrete calibrate` and `demcrete targets` (one TOML file):
//   [sample] or [pack]   the sample, as for `demcrete run` (default: about 2,000 spheres)
//   [material]           the starting point; what no stage sets free stays as given
//   [simulation]         as for `demcrete run`, passed to every simulation
//   [targets]            file = a targets.toml-style file ([elastic] young, poisson;
//                        [strength] compressive, tensile), and/or young, poisson, sigma_c,
//                        sigma_t directly (they win); hydrostatic = "ev,p CSV";
//                        triaxial = "eps1,eps2,s1,confinement CSV" (paths relative to
//                        the config's folder)
//   [calibration]        tolerance (0.005: a stage stops once every target is this close),
//                        curve_tolerance (0.01: the hydrostatic RMS error, and the error of
//                        the transition's q, that stops their stages), check_tolerance
//                        (0.02: what "met" means), max_evaluations (30 per stage; 12 for
//                        lambda), passes (3: a later pass runs only when a target is
//                        missed), sensitivity_step (0.05, relative), jobs (the cores)
//   [stages.NAME]        NAME elastic | strength | compaction | lambda: free = [keys],
//                        max_evaluations, [stages.NAME.bounds] key = [lower, upper]
//   [tests.NAME]         NAME elastic | compression | tension | hydrostatic | triaxial:
//                        [protocol] keys that replace the calibration's defaults
//   [launcher]           where the simulations run: type = "local" or "slurm", and the
//                        Slurm options (setup/launcher_config.hpp)
//   [check]              n_particles (the same [pack] with this many spheres), a
//                        [check.pack] table, or file (a sample): the calibrated material
//                        is run there too (how the macro values move with sample size)
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "calibrate/target_curves.hpp"
#include "model/material.hpp"
#include "setup/pack_config.hpp"

namespace demcrete {

// joint: the elastic and strength stages as one, in the passes after the first
enum class StageKind { elastic, strength, compaction, lambda, joint };
inline constexpr std::array<StageKind, 4> stageOrder{StageKind::elastic, StageKind::strength,
                                                     StageKind::compaction, StageKind::lambda};
const char* stageName(StageKind k);

struct FreeParameter {
  std::string key;
  double lower = 0, upper = 0;  // in the key's base unit
  bool logScale = true;
};

struct StageSettings {
  std::vector<FreeParameter> free;
  bool freeGiven = false;  // free = [...] was in the config (else the stage's defaults)
  int maxEvaluations = 30;
};

// the macroscopic targets; absent ones are std::nullopt
struct Targets {
  std::optional<double> young, poisson, sigma_c, sigma_t;  // [Pa], [-]
  std::filesystem::path hydrostaticFile, triaxialFile;     // empty: none
  HydrostaticCurve hydrostatic;
  std::optional<Transition> transition;
  std::map<std::string, std::string> source;  // where each target came from
};

// the test names of [tests.NAME], in the order their simulations are listed
inline constexpr std::array<const char*, 5> calibrationTestNames{
    "elastic", "compression", "tension", "hydrostatic", "triaxial"};

struct CalibrationConfig {
  std::filesystem::path file;  // the config file, absolute (or what names a parsed table)
  std::optional<PackConfig> pack;
  std::filesystem::path sampleFile;  // [sample] file, absolute; empty with [pack]
  double meanLinks = defaultMeanLinks;
  toml::table materialTable;  // the starting [material], as given (after file = ...)
  Material start;
  toml::table simulationTable;
  toml::table launcherTable;  // [launcher], as given (read with the command line's keys)
  Targets targets;
  double tolerance = 0.005, curveTolerance = 0.01, checkTolerance = 0.02;
  int passes = 3;
  double sensitivityStep = 0.05;
  int jobs = 0;  // 0: the usable cores
  std::map<StageKind, StageSettings> stages;
  std::map<std::string, toml::table> testOverrides;  // [tests.NAME]
  std::optional<std::int64_t> checkParticles;
  std::optional<PackConfig> checkPack;
  std::filesystem::path checkFile;
};

CalibrationConfig readCalibrationConfig(const std::filesystem::path& file);

// the same from a parsed table (a front end's own, e.g. a Python dict): relative paths are
// taken from `configDir`; `source` names the config in the files written (its `file`)
CalibrationConfig readCalibrationTable(const toml::table& root,
                                       const std::filesystem::path& configDir,
                                       const std::string& source);

// the parameters a stage sets free when the config does not say
std::vector<std::string> defaultFreeParameters(StageKind k, const Targets& t);

}  // namespace demcrete
