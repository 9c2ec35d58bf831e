#pragma once
// The subcommands of demcrete, one function each: they translate the arguments into a
// library call (src/), print what it gives and return the exit status.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "protocol/bench.hpp"

namespace CLI {
class App;
}

namespace demcrete {

int lawCommand(const std::string& config, const std::string& out);

// config "" for the defaults; exportText and importText "" when not asked for
int packCommand(const std::string& config, const std::string& out, const std::string& exportText,
                const std::string& importText);

// out "" for out/run; threads 0 for OpenMP's default; plot: make the plots at the end;
// resume: from DIR/checkpoint; stopAtStep: a checkpoint at the end of that step, then stop
// (0: never)
int runCommand(const std::string& config, const std::string& out, int threads, bool plot,
               bool resume, std::int64_t stopAtStep);

// the plots of a run folder (DIR/plots/)
int plotCommand(const std::string& dir);

// the arguments of a subcommand of the shape CONFIG --out DIR --jobs N plus the launcher's
// options (campaign, calibrate, targets): out "" for the command's default folder, jobs 0
// for one per core, launcher the [launcher] keys given (--launcher is `type`)
struct FolderArgs {
  std::string config, out;
  int jobs = 0;
  std::vector<std::string> only;  // campaign: the tests to run (empty: all)
  toml::table launcher;
};
CLI::App* addFolderCommand(CLI::App& app, FolderArgs& args, const char* name,
                           const char* description, const char* configHelp, const char* outHelp,
                           const char* jobsHelp);
int campaignCommand(const FolderArgs& args);
int calibrateCommand(const FolderArgs& args);
int targetsCommand(const FolderArgs& args);

int benchCommand(const BenchSettings& settings);

}  // namespace demcrete
