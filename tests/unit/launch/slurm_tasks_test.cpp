// Slurm's tasks against the run's ranks (launch/slurm_tasks.hpp): outside srun, or one task
// of a step of one, nothing to say; a task of a step of several in a one-rank process, one
// line naming the variable, the task and what to do instead; a count that is not a count is
// taken as no srun.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "launch/slurm_tasks.hpp"

namespace demcrete {
namespace {

struct SlurmEnvironment {
  SlurmEnvironment(const char* tasks, const char* task) {
    set("SLURM_STEP_NUM_TASKS", tasks);
    set("SLURM_PROCID", task);
  }
  ~SlurmEnvironment() {
    ::unsetenv("SLURM_STEP_NUM_TASKS");
    ::unsetenv("SLURM_PROCID");
  }
  static void set(const char* name, const char* value) {
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
};

TEST(SlurmTasks, OutsideSrunOrOneTaskOfOneNothingIsSaid) {
  {
    const SlurmEnvironment none(nullptr, nullptr);
    EXPECT_EQ(slurmTaskMismatch(1), "");
  }
  {
    const SlurmEnvironment one("1", "0");
    EXPECT_EQ(slurmTaskMismatch(1), "");
  }
  {
    const SlurmEnvironment four("4", "2");
    EXPECT_EQ(slurmTaskMismatch(4), "");  // four tasks, four ranks
  }
  for (const char* bad : {"", "x", "2x", "-3"}) {
    const SlurmEnvironment odd(bad, "0");
    EXPECT_EQ(slurmTaskMismatch(1), "") << bad;
  }
}

TEST(SlurmTasks, ATaskOfSeveralInOneRankIsRefusedInOneLine) {
  const SlurmEnvironment two("2", "1");
  const std::string why = slurmTaskMismatch(1);
  EXPECT_NE(why.find("task 1 of 2"), std::string::npos) << why;
  EXPECT_NE(why.find("SLURM_STEP_NUM_TASKS=2"), std::string::npos) << why;
  EXPECT_NE(why.find("srun -n 1"), std::string::npos) << why;
  EXPECT_EQ(why.find('\n'), std::string::npos);
  {
    const SlurmEnvironment noId("3", nullptr);
    EXPECT_NE(slurmTaskMismatch(1).find("one of 3 tasks"), std::string::npos);
  }
  const SlurmEnvironment more("8", "0");
  EXPECT_NE(slurmTaskMismatch(4).find("one of 4 MPI ranks"), std::string::npos);
}

}  // namespace
}  // namespace demcrete
