#pragma once
// The calibration (`demcrete calibrate`, SPEC section 8): the local parameters from
// macroscopic targets, stage by stage in the paper's order (calibrate/calibration_stages.hpp),
// each stage a bounded minimisation (calibrate/stage_search.hpp) over simulations of its
// own tests (calibrate/evaluator.hpp: cached, so that a calibration run again resumes),
// later stages keeping the earlier results; then the verification at the result, passes
// again while a target is missed, and a check on a bigger sample when asked. Writes
// DIR/calibrated.toml ([material], loadable by run and campaign), DIR/calibration.json
// and DIR/report.html. The simulations run where the config's [launcher] and the command
// line say: local processes, or Slurm jobs (one job array per batch, files in DIR/slurm/).
//
// The model's own targets (`demcrete targets`): the same tests run with the config's
// [material] as the truth; writes DIR/targets.toml, DIR/hydrostatic.csv,
// DIR/triaxial.csv and DIR/material.toml, the targets a calibration must then recover.
#include <filesystem>
#include <string>

#include <toml++/toml.h>

#include "core/message_log.hpp"

namespace demcrete {

struct CalibrationOptions {
  std::filesystem::path out;     // "": out/calibration (out/targets for the targets)
  int jobs = 0;                  // simulations at a time; 0: [calibration] jobs, else the cores
                                 // (through Slurm: else no limit)
  toml::table launcher;          // [launcher] keys from the command line; they win
  MessageLog log = logToStderr;  // what it is doing, a line at a time
};

// returns DIR/calibrated.toml
std::filesystem::path runCalibration(const std::filesystem::path& config,
                                     const CalibrationOptions& options);

// returns DIR/targets.toml
std::filesystem::path makeModelTargets(const std::filesystem::path& config,
                                       const CalibrationOptions& options);

// the same from a parsed table (a front end's own, e.g. a Python dict): relative paths are
// taken from `configDir`; `source` names the config in the files written
std::filesystem::path runCalibrationTable(const toml::table& root,
                                          const std::filesystem::path& configDir,
                                          const std::string& source,
                                          const CalibrationOptions& options);
std::filesystem::path makeModelTargetsTable(const toml::table& root,
                                            const std::filesystem::path& configDir,
                                            const std::string& source,
                                            const CalibrationOptions& options);

}  // namespace demcrete
