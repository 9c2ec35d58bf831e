#pragma once
// The [launcher] table of a campaign or a calibration config (launch/launcher.hpp), with the
// command line's keys over it:
//   type           "local" (default: processes on this machine) or "slurm" (Slurm jobs)
//   partition      sbatch --partition (default: the cluster's)
//   account        sbatch --account (default: the user's)
//   time_limit     sbatch --time of each run, in Slurm's format: "MINUTES", "MM:SS",
//                  "HH:MM:SS", "DAYS-HH", "DAYS-HH:MM", "DAYS-HH:MM:SS" (default: the
//                  partition's)
//   cpus_per_run   sbatch --cpus-per-task, and the run's --threads (1)
//   ranks          the MPI ranks of each run (1): sbatch --ntasks, each run started by
//                  srun --mpi=pmix (docs/CLUSTER.md); the bits do not depend on it
//   sbatch_args    more sbatch arguments, each a string ("--qos=short", "--mem=4G")
//   poll_interval  time between two looks at the controller (2 s; at least 0.1 s)
// The Slurm keys are errors with type = "local" (a table of type "slurm" that the command
// line's --launcher local overrides is checked all the same, and not used).
#include <toml++/toml.h>

#include "launch/launcher.hpp"

namespace demcrete {

// `config`: the config's [launcher] table (nullptr: none); `commandLine`: the keys the
// command line gave (--launcher is `type`), which win key by key
LauncherSettings readLauncherTable(const toml::table* config, const toml::table& commandLine);

// whether text is a time limit in one of Slurm's formats above
bool slurmTimeLimit(const std::string& text);

}  // namespace demcrete
