// The [launcher] table: local by default; the Slurm keys with units and their defaults, the
// command line's keys over the config's; bad ones end with a one-line ConfigError naming
// the key, the value and what is allowed.
#include <gtest/gtest.h>

#include "config_errors.hpp"
#include "setup/launcher_config.hpp"

namespace demcrete {
namespace {

toml::table parse(const std::string& text) { return toml::parse(text); }

LauncherSettings read(const std::string& config, const std::string& commandLine = "") {
  const toml::table c = parse(config), l = parse(commandLine);
  return readLauncherTable(&c, l);
}

void expectError(const std::string& config, const std::string& commandLine,
                 const std::vector<std::string>& parts) {
  test::expectMessage(test::errorOf([&] { read(config, commandLine); }), config + commandLine,
                      parts);
}

TEST(LauncherConfig, LocalWithoutATable) {
  const LauncherSettings l = readLauncherTable(nullptr, toml::table{});
  EXPECT_EQ(l.kind, LauncherKind::local);
  EXPECT_EQ(read("type = \"local\"").kind, LauncherKind::local);
}

TEST(LauncherConfig, ReadsEverySlurmKey) {
  const LauncherSettings l = read(
      "type = \"slurm\"\npartition = \"batch\"\naccount = \"concrete\"\ntime_limit = "
      "\"1-02:00:00\"\ncpus_per_run = 8\nranks = 16\n"
      "sbatch_args = [\"--qos=short\", \"--mem=4G\", \"--nodes=4\"]\npoll_interval = \"500 ms\"\n");
  EXPECT_EQ(l.kind, LauncherKind::slurm);
  EXPECT_EQ(l.slurm.partition, "batch");
  EXPECT_EQ(l.slurm.account, "concrete");
  EXPECT_EQ(l.slurm.timeLimit, "1-02:00:00");
  EXPECT_EQ(l.slurm.cpusPerRun, 8);
  EXPECT_EQ(l.slurm.ranksPerRun, 16);
  EXPECT_EQ(l.slurm.sbatchArgs, (std::vector<std::string>{"--qos=short", "--mem=4G", "--nodes=4"}));
  EXPECT_DOUBLE_EQ(l.slurm.pollInterval, 0.5);
}

TEST(LauncherConfig, SlurmDefaults) {
  const LauncherSettings l = read("type = \"slurm\"");
  EXPECT_EQ(l.slurm.partition, "");
  EXPECT_EQ(l.slurm.timeLimit, "");
  EXPECT_EQ(l.slurm.cpusPerRun, 1);
  EXPECT_EQ(l.slurm.ranksPerRun, 1);
  EXPECT_TRUE(l.slurm.sbatchArgs.empty());
  EXPECT_DOUBLE_EQ(l.slurm.pollInterval, 2.0);
}

TEST(LauncherConfig, TheCommandLineWins) {
  const LauncherSettings l =
      read("type = \"local\"\n", "type = \"slurm\"\npartition = \"gpu\"\ncpus_per_run = 4\n");
  EXPECT_EQ(l.kind, LauncherKind::slurm);
  EXPECT_EQ(l.slurm.partition, "gpu");
  EXPECT_EQ(l.slurm.cpusPerRun, 4);
  EXPECT_EQ(read("type = \"slurm\"\npartition = \"a\"\n", "partition = \"b\"").slurm.partition,
            "b");
}

TEST(LauncherConfig, TheCommandLineRunsASlurmConfigLocally) {
  const std::string slurm = "type = \"slurm\"\npartition = \"batch\"\npoll_interval = 1\n";
  EXPECT_EQ(read(slurm, "type = \"local\"").kind, LauncherKind::local);
  // still checked
  expectError(slurm + "partiton = \"x\"", "type = \"local\"",
              {"launcher.partiton = \"x\": unknown key"});
  // a Slurm key of its own on the command line is not for a local run
  expectError(slurm, "type = \"local\"\naccount = \"a\"",
              {"launcher.account = \"a\": allowed only with launcher.type = \"slurm\""});
}

TEST(LauncherConfig, SlurmTimeLimits) {
  for (const char* t : {"30", "30:00", "2:00:00", "1-12", "1-12:30", "1-12:30:00"})
    EXPECT_TRUE(slurmTimeLimit(t)) << t;
  for (const char* t : {"", "1h", "2 h", "1:2:3:4", "-5", "1-", "1-2:3:4:5", "12:"})
    EXPECT_FALSE(slurmTimeLimit(t)) << t;
}

TEST(LauncherConfig, RefusesBadInput) {
  expectError("type = \"pbs\"", "", {"launcher.type = \"pbs\"", "\"local\", \"slurm\""});
  expectError("", "type = \"ssh\"", {"launcher.type = \"ssh\"", "\"local\", \"slurm\""});
  expectError("type = \"slurm\"\npartiton = \"x\"", "",
              {"launcher.partiton = \"x\": unknown key", "partition", "time_limit"});
  expectError("partition = \"x\"", "",
              {"launcher.partition = \"x\": allowed only with launcher.type = \"slurm\""});
  expectError("type = \"slurm\"\ntime_limit = \"2 h\"", "",
              {"launcher.time_limit = \"2 h\"", "Slurm time limit", "HH:MM:SS"});
  expectError("type = \"slurm\"\ncpus_per_run = 0", "",
              {"launcher.cpus_per_run = 0", "an integer > 0"});
  expectError("type = \"slurm\"", "cpus_per_run = \"two\"",
              {"launcher.cpus_per_run = \"two\"", "an integer > 0"});
  expectError("type = \"slurm\"\nsbatch_args = [\"--qos=x\", 3]", "",
              {"launcher.sbatch_args[1] = 3", "a non-empty string"});
  expectError("type = \"slurm\"\nsbatch_args = \"--qos=x\"", "",
              {"launcher.sbatch_args = \"--qos=x\"", "an array"});
  expectError("type = \"slurm\"\npoll_interval = \"10 ms\"", "",
              {"launcher.poll_interval = \"10 ms\"", ">= 0.1"});
  expectError("type = \"slurm\"\nranks = 0", "", {"launcher.ranks = 0", "an integer > 0"});
  expectError("ranks = 2", "", {"launcher.ranks = 2", "allowed only with launcher.type"});
  // the shape of each run's tasks is ranks' and cpus_per_run's: srun asks it of the job
  for (const char* shape : {"--ntasks=8", "-n8", "--cpus-per-task=2", "-c", "--ntasks-per-node=4"})
    expectError(
        "type = \"slurm\"\nranks = 4\nsbatch_args = [\"--qos=x\", \"" + std::string(shape) + "\"]",
        "",
        {"launcher.sbatch_args[1] = \"" + std::string(shape) + "\"", "ranks = 4",
         "no --ntasks or --cpus-per-task"});
  // (one rank a run: the job's own shape, as before)
  EXPECT_EQ(read("type = \"slurm\"\nsbatch_args = [\"--ntasks=2\"]\n").slurm.sbatchArgs,
            std::vector<std::string>{"--ntasks=2"});
}

}  // namespace
}  // namespace demcrete
