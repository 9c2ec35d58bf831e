// The subcommands of the shape CONFIG --out DIR --jobs N and the launcher's options:
// demcrete campaign (campaign/campaign.hpp), calibrate and targets
// (calibrate/calibration.hpp), and demcrete plot DIR. Each prints the path of its main
// result on stdout. The launcher's options become [launcher] keys, which the library reads
// and checks as it reads the config's (setup/launcher_config.hpp).
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "calibrate/calibration.hpp"
#include "campaign/campaign.hpp"
#include "launch/python_scripts.hpp"

namespace demcrete {

CLI::App* addFolderCommand(CLI::App& app, FolderArgs& a, const char* name, const char* description,
                           const char* configHelp, const char* outHelp, const char* jobsHelp) {
  CLI::App* c = app.add_subcommand(name, description);
  c->add_option("config", a.config, configHelp)->required();
  c->add_option("--out", a.out, outHelp);
  c->add_option("--jobs", a.jobs, jobsHelp);
  auto text = [&a](const char* key) {
    return [&a, key](const std::string& v) { a.launcher.insert_or_assign(key, v); };
  };
  c->add_option_function<std::string>("--launcher", text("type"),
                                      "where the runs go: local (default) or slurm");
  c->add_option_function<std::string>("--partition", text("partition"), "Slurm partition");
  c->add_option_function<std::string>("--account", text("account"), "Slurm account");
  c->add_option_function<std::string>("--time-limit", text("time_limit"),
                                      "Slurm time limit of each run (\"2:00:00\")");
  // an integer as an integer, anything else as text (the table's reader says what is allowed)
  auto count = [&a](const char* key) {
    return [&a, key](const std::string& v) {
      std::size_t used = 0;
      try {
        const long long n = std::stoll(v, &used);
        if (used == v.size()) return void(a.launcher.insert_or_assign(key, n));
      } catch (const std::logic_error&) {
      }
      a.launcher.insert_or_assign(key, v);
    };
  };
  c->add_option_function<std::string>("--cpus-per-run", count("cpus_per_run"),
                                      "CPUs of each Slurm task, and its run's threads (default 1)");
  c->add_option_function<std::string>(
      "--ranks", count("ranks"),
      "MPI ranks of each Slurm run, started by srun --mpi=pmix (default 1; docs/CLUSTER.md)");
  c->add_option_function<std::vector<std::string>>(
       "--sbatch-arg",
       [&a](const std::vector<std::string>& v) {
         toml::array args;
         for (const std::string& s : v) args.push_back(s);
         a.launcher.insert_or_assign("sbatch_args", args);
       },
       "one more sbatch argument, as --sbatch-arg=--qos=short (repeatable)")
      ->allow_extra_args(false);
  return c;
}

int campaignCommand(const FolderArgs& a) {
  CampaignOptions options;
  if (!a.out.empty()) options.out = a.out;
  options.jobs = a.jobs;
  options.launcher = a.launcher;
  options.only = a.only;
  const CampaignOutcome outcome = runCampaign(a.config, options);
  fmt::print("{}\n", outcome.report.string());
  if (outcome.failed == 0) return 0;
  std::fprintf(stderr, "demcrete: error: %zu of %zu tests failed; the report lists them\n",
               outcome.failed, outcome.tests);
  return 1;
}

namespace {

CalibrationOptions calibrationOptions(const FolderArgs& a) {
  CalibrationOptions options;
  options.out = a.out;
  options.jobs = a.jobs;
  options.launcher = a.launcher;
  return options;
}

}  // namespace

int calibrateCommand(const FolderArgs& a) {
  fmt::print("{}\n", runCalibration(a.config, calibrationOptions(a)).string());
  return 0;
}

int targetsCommand(const FolderArgs& a) {
  fmt::print("{}\n", makeModelTargets(a.config, calibrationOptions(a)).string());
  return 0;
}

int plotCommand(const std::string& dir) {
  plotRun(dir);
  return 0;
}

}  // namespace demcrete
