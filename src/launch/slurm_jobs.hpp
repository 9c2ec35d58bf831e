#pragma once
// Child runs as Slurm jobs (launch/launcher.hpp). A batch of runs is one job array, submitted
// with `sbatch --parsable --array=0-(N-1)` and a script written to the job folder (array task
// i execs run i, its stdout and stderr to the files a local run writes); Slurm's own lines
// about task i (a time limit, a cancellation) go to JOBFOLDER/JOB_i.log. The command then
// asks the controller for the array's state (`scontrol show job -o JOB`) every poll
// interval until every task has ended, and while it waits a SIGINT or SIGTERM cancels the
// array (`scancel JOB`). Nothing waits on files.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "launch/launcher.hpp"

namespace demcrete {

// throws LaunchError unless Slurm's tools are on PATH, the controller answers and it would
// take a job with these settings (sbatch --test-only); submits nothing
void checkSlurm(const SlurmSettings& s);

// runs `runs` as one job array, at most `parallel` tasks at once (0: no limit)
void runSlurmJobs(const SlurmSettings& s, std::vector<ChildRun>& runs, int parallel,
                  const std::filesystem::path& jobFolder, const ChildEvents& events);

// the sbatch command of the settings, without the script and the array
std::vector<std::string> sbatchCommand(const SlurmSettings& s);

// one record of `scontrol show job -o`: the array tasks it covers (a pending record covers
// a range), its state, its exit code and signal, and its run time [s]
struct SlurmTaskRecord {
  std::vector<std::size_t> tasks;
  std::string state, reason;
  int exitCode = 0, signal = 0;
  double runTime = 0;
};
std::vector<SlurmTaskRecord> parseJobRecords(const std::string& scontrolOutput);

// "3", "0-4%2", "1,3,5-7", "0-9:3" -> the task indices
std::vector<std::size_t> parseTaskList(const std::string& text);

// "00:01:05", "1-02:00:00" -> seconds
double parseSlurmDuration(const std::string& text);

// whether a job in this state has ended (COMPLETED, FAILED, CANCELLED, TIMEOUT, ...)
bool jobEnded(const std::string& state);

// text as one word of a POSIX shell command line
std::string shellQuoted(const std::string& text);

}  // namespace demcrete
