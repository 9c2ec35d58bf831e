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
};

// the cores this process may run on (its affinity), at least 1
int usableCores();

// the demcrete executable that child runs start: $DEMCRETE_PROGRAM when set (a front end
// that is not the demcrete binary itself, such as the Python module, sets it), else this
// process's own executable
std::string demcreteProgram();

// runs every child, `parallel` at a time; `started(i)` and `finished(i)` are told of each
// (finished alone, status 127, for one that could not be started). What started or finished
// throws passes unchanged, once the children still running are stopped (SIGTERM) and waited
void runChildren(std::vector<ChildRun>& runs, int parallel,
                 const std::function<void(std::size_t)>& started,
                 const std::function<void(std::size_t)>& finished);

}  // namespace demcrete
