// The launcher's pieces that need no cluster: the plan of threads and runs at a time, what
// the controller's records say, the sbatch command of the settings, the job script's
// quoting, a failed child's line, and a captured command (tests/regression/slurm_cli.sh
// runs the rest on a one-node Slurm cluster).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "launch/captured_command.hpp"
#include "launch/launcher.hpp"
#include "launch/slurm_jobs.hpp"

namespace demcrete {
namespace {

using Tasks = std::vector<std::size_t>;

TEST(Launcher, PlansLocalRunsOnTheCoresAndSlurmRunsOnTheirOwnCpus) {
  LauncherSettings local;
  EXPECT_EQ(planRuns(local, 3, 0, 2).parallel, 2);
  EXPECT_EQ(planRuns(local, 3, 0, 2).threads, 1);
  EXPECT_EQ(planRuns(local, 1, 0, 4).threads, 4);  // fewer runs than cores
  EXPECT_EQ(planRuns(local, 8, 3, 6).parallel, 3);
  EXPECT_EQ(planRuns(local, 8, 3, 6).threads, 2);
  LauncherSettings slurm;
  slurm.kind = LauncherKind::slurm;
  slurm.slurm.cpusPerRun = 8;
  EXPECT_EQ(planRuns(slurm, 30, 0, 2).parallel, 0);  // no limit: the scheduler decides
  EXPECT_EQ(planRuns(slurm, 30, 0, 2).threads, 8);   // the job's CPUs, not this machine's
  EXPECT_EQ(planRuns(slurm, 30, 5, 2).parallel, 5);
}

TEST(SlurmJobs, ReadsTaskLists) {
  EXPECT_EQ(parseTaskList("3"), (Tasks{3}));
  EXPECT_EQ(parseTaskList("0-4%2"), (Tasks{0, 1, 2, 3, 4}));
  EXPECT_EQ(parseTaskList("1,3,5-7"), (Tasks{1, 3, 5, 6, 7}));
  EXPECT_EQ(parseTaskList("0-9:3"), (Tasks{0, 3, 6, 9}));
  EXPECT_EQ(parseTaskList("x"), Tasks{});
  EXPECT_EQ(parseTaskList("3-"), Tasks{});
}

TEST(SlurmJobs, ReadsDurations) {
  EXPECT_DOUBLE_EQ(parseSlurmDuration("00:01:05"), 65);
  EXPECT_DOUBLE_EQ(parseSlurmDuration("05:30"), 330);
  EXPECT_DOUBLE_EQ(parseSlurmDuration("1-02:00:00"), 93600);
}

TEST(SlurmJobs, ReadsTheControllersRecords) {
  // what `scontrol show job -o 2` says of an array of 5, two at a time (fields cut short)
  const std::string out =
      "JobId=2 ArrayJobId=2 ArrayTaskId=3-4%2 JobName=demcrete JobState=PENDING "
      "Reason=JobArrayTaskLimit Dependency=(null) ExitCode=0:0 RunTime=00:00:00 "
      "Command=/a b/2.sh\n"
      "JobId=5 ArrayJobId=2 ArrayTaskId=2 JobName=demcrete JobState=RUNNING Reason=None "
      "ExitCode=0:0 RunTime=00:00:07\n"
      "JobId=4 ArrayJobId=2 ArrayTaskId=1 JobName=demcrete JobState=FAILED "
      "Reason=NonZeroExitCode ExitCode=2:0 RunTime=00:00:02\n"
      "JobId=3 ArrayJobId=2 ArrayTaskId=0 JobName=demcrete JobState=CANCELLED Reason=None "
      "ExitCode=0:15 RunTime=00:01:03\n";
  const std::vector<SlurmTaskRecord> r = parseJobRecords(out);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].tasks, (Tasks{3, 4}));
  EXPECT_EQ(r[0].state, "PENDING");
  EXPECT_EQ(r[0].reason, "JobArrayTaskLimit");
  EXPECT_EQ(r[1].tasks, (Tasks{2}));
  EXPECT_DOUBLE_EQ(r[1].runTime, 7);
  EXPECT_EQ(r[2].exitCode, 2);
  EXPECT_EQ(r[3].signal, 15);
  EXPECT_DOUBLE_EQ(r[3].runTime, 63);
  for (const char* s : {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "OUT_OF_MEMORY"})
    EXPECT_TRUE(jobEnded(s)) << s;
  for (const char* s : {"PENDING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED"})
    EXPECT_FALSE(jobEnded(s)) << s;
}

TEST(SlurmJobs, PassesTheSettingsToSbatch) {
  SlurmSettings s;
  s.partition = "batch";
  s.account = "concrete";
  s.timeLimit = "2:00:00";
  s.cpusPerRun = 4;
  s.sbatchArgs = {"--qos=short"};
  const std::vector<std::string> a = sbatchCommand(s);
  ASSERT_GE(a.size(), 2u);
  EXPECT_EQ(a[0], "sbatch");
  EXPECT_EQ(a[1], "--parsable");
  for (const char* arg : {"--cpus-per-task=4", "--ntasks=1", "--partition=batch",
                          "--account=concrete", "--time=2:00:00", "--job-name=demcrete"})
    EXPECT_NE(std::find(a.begin(), a.end(), arg), a.end()) << arg;
  EXPECT_EQ(a.back(), "--qos=short");  // the user's arguments last: they win
  SlurmSettings plain;
  for (const std::string& arg : sbatchCommand(plain)) {
    EXPECT_FALSE(arg.starts_with("--partition")) << arg;
    EXPECT_FALSE(arg.starts_with("--time")) << arg;
  }
}

TEST(SlurmJobs, QuotesForTheShell) {
  EXPECT_EQ(shellQuoted("plain"), "'plain'");
  EXPECT_EQ(shellQuoted("it's a $HOME"), "'it'\\''s a $HOME'");
  const CapturedOutput o = captureCommand({"sh", "-c", "printf %s " + shellQuoted("it's $x")});
  EXPECT_EQ(o.out, "it's $x");
}

TEST(CapturedCommand, KeepsStatusStdoutAndStderr) {
  const CapturedOutput o = captureCommand({"sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_EQ(o.status, 3);
  EXPECT_EQ(o.out, "out\n");
  EXPECT_EQ(o.err, "err\n");
  EXPECT_EQ(firstLine(o), "err");
  const CapturedOutput missing = captureCommand({"demcrete-no-such-program"});
  EXPECT_EQ(missing.status, 127);
  EXPECT_TRUE(onPath("sh"));
  EXPECT_FALSE(onPath("demcrete-no-such-program"));
}

TEST(Launcher, SaysWhyAChildFailed) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("demcrete_launch_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.log") << "stage 1\ndemcrete: error: no sample\n\n";
  std::ofstream(dir / "7_0.log")
      << "slurmstepd: error: *** JOB 8 CANCELLED DUE TO TIME LIMIT ***\n";
  ChildRun r;
  r.stderrFile = dir / "run.log";
  r.status = 2;
  EXPECT_EQ(failureText(r), "exit status 2; run.log: demcrete: error: no sample");
  r.job = "7_0";
  r.jobState = "TIMEOUT";
  r.status = 143;
  r.jobLog = dir / "7_0.log";
  EXPECT_EQ(failureText(r),
            "job 7_0 TIMEOUT, exit status 143; run.log: demcrete: error: no "
            "sample; " +
                r.jobLog.string() +
                ": slurmstepd: error: *** JOB 8 CANCELLED DUE TO TIME LIMIT ***");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace demcrete
