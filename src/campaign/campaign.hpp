#pragma once
// A campaign (`demcrete campaign`): a list of lab tests from one sample, run as independent
// `demcrete run` processes (up to `jobs` at a time), then DIR/report.html
// (scripts/report.py). The campaign file holds the shared [sample] or [pack], [material],
// [simulation] and [output] tables of `run`, and one [[test]] per test: name, an optional
// reference curve (CSV, ../shared/reference format, relative to the campaign file), an
// optional role ("calibration": a test the parameters were fitted on, "prediction": one
// they were not; the report shows them apart) and its [test.protocol] table, or
// protocol_from = "run.toml" (relative to the campaign file) to take the [protocol] of a
// run config (the examples' paths, without a copy of their stages). Every test's
// config is checked before the sample is made or anything runs. The runs go through the
// launcher of the file's [launcher] table and the command line (setup/launcher_config.hpp):
// local processes, or Slurm jobs (one job array; their files go to DIR/slurm/). Run again
// after an interruption, a test whose run was killed resumes from its checkpoint when that
// belongs to the same config, sample and build (docs/RELIABILITY.md); the others run again.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/message_log.hpp"

namespace demcrete {

struct CampaignOptions {
  std::filesystem::path out = "out/campaign";
  int jobs = 0;                   // tests at a time; 0: one per usable core (Slurm: no limit)
  toml::table launcher;           // [launcher] keys from the command line; they win
  MessageLog log = logToStderr;   // a line as each test starts and ends
  std::vector<std::string> only;  // the names of the tests to run (empty: every test)
};

struct CampaignOutcome {
  std::filesystem::path report;  // DIR/report.html
  std::size_t tests = 0, failed = 0;
};

CampaignOutcome runCampaign(const std::filesystem::path& file, const CampaignOptions& options);

// the same from a parsed table (a front end's own, e.g. a Python dict): relative paths are
// taken from `configDir`; `source` names the config in the files written (campaign.json,
// each test's config.toml)
CampaignOutcome runCampaignTable(const toml::table& root, const std::filesystem::path& configDir,
                                 const std::string& source, const CampaignOptions& options);

}  // namespace demcrete
