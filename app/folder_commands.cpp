// The subcommands of the shape CONFIG --out DIR --jobs N: demcrete campaign
// (campaign/campaign.hpp), calibrate and targets (calibrate/calibration.hpp), and demcrete
// plot DIR. Each prints the path of its main result on stdout.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "calibrate/calibration.hpp"
#include "campaign/campaign.hpp"
#include "launch/python_scripts.hpp"

namespace demcrete {

int campaignCommand(const std::string& file, const std::string& out, int jobs) {
  CampaignOptions options;
  if (!out.empty()) options.out = out;
  options.jobs = jobs;
  const CampaignOutcome outcome = runCampaign(file, options);
  fmt::print("{}\n", outcome.report.string());
  if (outcome.failed == 0) return 0;
  std::fprintf(stderr, "demcrete: error: %zu of %zu tests failed; the report lists them\n",
               outcome.failed, outcome.tests);
  return 1;
}

int calibrateCommand(const std::string& file, const std::string& out, int jobs) {
  fmt::print("{}\n", runCalibration(file, {out, jobs}).string());
  return 0;
}

int targetsCommand(const std::string& file, const std::string& out, int jobs) {
  fmt::print("{}\n", makeModelTargets(file, {out, jobs}).string());
  return 0;
}

int plotCommand(const std::string& dir) {
  plotRun(dir);
  return 0;
}

}  // namespace demcrete
