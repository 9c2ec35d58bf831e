#pragma once
// Where the child runs of campaign and calibrate go: `local`, processes on this machine, N
// at a time (launch/child_runs.hpp); or `slurm`, jobs of a Slurm cluster, one job array per
// batch (launch/slurm_jobs.hpp). Either way each run writes the same files in the same
// folders (a shared file system is assumed for Slurm: docs/CLUSTER.md), so what reads them
// does not know which launcher ran it. The settings are data; setup/launcher_config.hpp
// reads them from a [launcher] table and the command line.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/message_log.hpp"
#include "launch/child_runs.hpp"

namespace demcrete {

enum class LauncherKind { local, slurm };

struct SlurmSettings {
  std::string partition, account;       // sbatch --partition, --account; "": the default
  std::string timeLimit;                // sbatch --time, per run ("30", "2:00:00"); "": default
  int cpusPerRun = 1;                   // sbatch --cpus-per-task, and the run's --threads
  int ranksPerRun = 1;                  // sbatch --ntasks; above 1, srun --mpi=pmix starts it
  std::vector<std::string> sbatchArgs;  // more sbatch arguments ("--qos=short", "--mem=4G")
  double pollInterval = 2;              // [s] between two looks at the controller
  std::string jobName = "demcrete";     // sbatch --job-name
};

struct LauncherSettings {
  LauncherKind kind = LauncherKind::local;
  SlurmSettings slurm;
};

const char* launcherName(LauncherKind k);

// how many runs at a time, and the threads of each: locally at most `jobs` (0: `cores`) and
// at most one per run, sharing `cores`; through Slurm all at once (or `jobs` at a time,
// jobs 0: no limit), each on its own cpus_per_run
struct LaunchPlan {
  int parallel = 1;  // 0: no limit (Slurm only)
  int threads = 1;
};
LaunchPlan planRuns(const LauncherSettings& l, std::size_t runs, int jobs, int cores);

// the launcher cannot run here, or its settings are refused: one line, nothing submitted
class LaunchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a SIGINT or SIGTERM arrived while jobs ran: they were cancelled
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal(signal) {}
  int signal;
};

// checks before anything is made or run that the launcher can run here: for Slurm, that
// sbatch, scontrol and scancel are on PATH, that the controller answers (scontrol ping) and
// that it would take a job with these settings (sbatch --test-only: partition, account, time
// limit, CPUs, the extra arguments); throws LaunchError
void checkLauncher(const LauncherSettings& l);

struct ChildEvents {
  MessageLog log;                             // the launcher's own lines (submissions, cancels)
  std::function<void(std::size_t)> started;   // run i started (for Slurm: its job runs)
  std::function<void(std::size_t)> finished;  // run i ended: its status, wall and job are set
};

// runs every child with the launcher and the plan; for Slurm the job script and Slurm's own
// log of each job go to `jobFolder`. A SIGINT or SIGTERM while Slurm jobs run cancels them
// (scancel) and throws Interrupted; any other exception cancels them too. Locally, `grow`
// gives the cores of ended runs to those still running (launch/child_runs.hpp); a Slurm job
// keeps the CPUs it asked for.
void launchChildren(const LauncherSettings& l, std::vector<ChildRun>& runs, const LaunchPlan& plan,
                    const std::filesystem::path& jobFolder, const ChildEvents& events,
                    const GrowOnFreeCores& grow = {});

// why a child failed, in one line: its exit status, for a Slurm job its id and state, and
// the last line of its stderr and of Slurm's log of the job
std::string failureText(const ChildRun& r);

// the last non-empty line of a text file ("" when none)
std::string lastLineOf(const std::filesystem::path& file);

}  // namespace demcrete
