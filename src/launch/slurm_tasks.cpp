#include "launch/slurm_tasks.hpp"

#include <charconv>
#include <cstdlib>
#include <string_view>

#include <fmt/format.h>

#include "core/ranks.hpp"

namespace demcrete {

namespace {

// a variable's value as a count, or -1 when it is not set or not a count
long countOf(const char* name) {
  const char* value = std::getenv(name);
  if (!value) return -1;
  const std::string_view s(value);
  long n = -1;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), n);
  return error == std::errc() && end == s.data() + s.size() && n >= 0 ? n : -1;
}

}  // namespace

std::string slurmTaskMismatch(int ranks) {
  const long tasks = countOf("SLURM_STEP_NUM_TASKS");
  if (tasks < 1 || tasks == ranks) return "";
  const long task = countOf("SLURM_PROCID");
  const std::string who =
      task >= 0 ? fmt::format("task {} of {}", task, tasks) : fmt::format("one of {} tasks", tasks);
  if (ranks == 1)
    return fmt::format(
        "srun started this run as {} (SLURM_STEP_NUM_TASKS={}), but it runs alone, one MPI "
        "rank: {}; or start one task (srun -n 1) and give it the cores with --cpus-per-task "
        "and --threads",
        who, tasks,
        buildHasMpi() ? "the tasks started as singletons, each unaware of the others: start "
                        "them with srun --mpi=pmix (docs/CLUSTER.md)"
                      : "this build of demcrete runs one rank (built without MPI)");
  return fmt::format(
      "srun started this run as {} (SLURM_STEP_NUM_TASKS={}), but it is one of {} MPI ranks; "
      "start as many tasks as ranks",
      who, tasks, ranks);
}

}  // namespace demcrete
