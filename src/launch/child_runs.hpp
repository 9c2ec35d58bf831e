#pragma once
// Child processes of demcrete (`demcrete run ...`), run up to N at a time: what campaign and
// calibrate use to run independent simulations in parallel.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace demcrete {

struct ChildRun {
  std::vector<std::string> args;  // args[0]: the program
  std::filesystem::path stdoutFile, stderrFile;
  int status = -1;  // its exit status (128 + signal; 127: not started)
  double wall = 0;  // [s]
  // through Slurm (launch/slurm_jobs.hpp): its job ("12_3": array job 12, task 3), the job's
  // last state in the controller (COMPLETED, FAILED, CANCELLED, TIMEOUT, ...) and the file
  // where Slurm itself writes about the job (a time limit, a cancellation); empty locally
  std::string job, jobState;
  std::filesystem::path jobLog;
  int threads = 1;   // the cores it uses (locally: what its --threads says)
  int segments = 1;  // how many times it was started (more when it grew, below)
};

// Threads follow the free cores: once no run waits to start, the cores of the runs that
// ended go to those still running. A run that gets more is stopped (SIGTERM: it writes its
// checkpoint and exits with `stoppedStatus`) and started again on more threads, from that
// checkpoint (a run's bits do not depend on its thread count: docs/RELIABILITY.md).
struct GrowOnFreeCores {
  int cores = 0;          // the cores the runs share (0: off)
  int stoppedStatus = 4;  // a run's exit status once a signal stopped it at a checkpoint
  // the args that start run i again on `threads` threads (it was stopped, or killed by the
  // signal before it could write a checkpoint); none: it had finished (status 0)
  std::function<std::vector<std::string>(std::size_t i, int threads)> restartArgs;
  std::function<void(std::size_t i, int threads)> grows;  // told as it starts again
};

// the cores this process may run on (its affinity), at least 1
int usableCores();

// the demcrete executable that child runs start: $DEMCRETE_PROGRAM when set, else this
// process's own executable, else (in a module loaded by another program, such as the Python
// module) PREFIX/bin/demcrete beside it (launch/installed_files.hpp); throws
// std::runtime_error when there is none
std::string demcreteProgram();

// runs every child, `parallel` at a time; `started(i)` and `finished(i)` are told of each
// (finished alone, status 127, for one that could not be started; a run started again to
// grow is told of once, its wall time the sum of its segments'). What started or finished
// throws passes unchanged, once the children still running are stopped (SIGTERM) and waited
void runChildren(std::vector<ChildRun>& runs, int parallel,
                 const std::function<void(std::size_t)>& started,
                 const std::function<void(std::size_t)>& finished,
                 const GrowOnFreeCores& grow = {});

}  // namespace demcrete
