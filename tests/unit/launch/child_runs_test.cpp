// Local child runs: a callback that throws (a front end's log raising) stops them all, and
// what it threw passes unchanged, with no child left running or unwaited.
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "launch/child_runs.hpp"

namespace demcrete {
namespace {

TEST(ChildRuns, ACallbackThatThrowsStopsTheChildrenAndPassesUnchanged) {
  std::vector<ChildRun> runs(3);
  for (ChildRun& r : runs) {
    r.args = {"/bin/sleep", "5"};
    r.stdoutFile = r.stderrFile = "/dev/null";
  }
  std::vector<std::size_t> finished;
  const auto start = std::chrono::steady_clock::now();
  try {
    runChildren(
        runs, 2,
        [](std::size_t i) {
          if (i == 1) throw std::runtime_error("the log raised");
        },
        [&](std::size_t i) { finished.push_back(i); });
    ADD_FAILURE() << "the callback's exception was swallowed";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the log raised");
  }
  EXPECT_TRUE(finished.empty());                 // not taken for a child that could not be started
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);  // every child waited for
  EXPECT_EQ(errno, ECHILD);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(4));  // stopped
}

// two runs on two cores: run 0 ends at once, run 1 runs `script` in sh
std::vector<ChildRun> twoRuns(const std::string& script) {
  std::vector<ChildRun> runs(2);
  runs[0].args = {"/bin/sh", "-c", "exit 0"};
  runs[1].args = {"/bin/sh", "-c", script};
  for (ChildRun& r : runs) r.stdoutFile = r.stderrFile = "/dev/null";
  return runs;
}

TEST(ChildRuns, OnceNoneWaitsTheFreedCoresGoToARunStillGoing) {
  // run 0 ends at once; run 1 stops at a SIGTERM as a lab test does (exit status 4) and is
  // started again on both cores, where it ends; each is told finished once
  std::vector<ChildRun> runs = twoRuns("trap 'kill $!; exit 4' TERM; sleep 20 & wait");
  GrowOnFreeCores grow;
  grow.cores = 2;
  std::vector<std::pair<std::size_t, int>> restarted, told;
  grow.restartArgs = [&](std::size_t i, int threads) {
    restarted.emplace_back(i, threads);
    return std::vector<std::string>{"/bin/sh", "-c", "exit 0"};
  };
  grow.grows = [&](std::size_t i, int threads) { told.emplace_back(i, threads); };
  std::vector<std::size_t> finished;
  const auto start = std::chrono::steady_clock::now();
  runChildren(
      runs, 2, [](std::size_t) {}, [&](std::size_t i) { finished.push_back(i); }, grow);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));  // not the sleep
  ASSERT_EQ(restarted.size(), 1u);
  EXPECT_EQ(restarted[0], std::make_pair(std::size_t(1), 2));
  EXPECT_EQ(told, restarted);
  EXPECT_EQ(runs[1].threads, 2);
  EXPECT_EQ(runs[1].segments, 2);
  EXPECT_EQ(runs[1].status, 0);
  EXPECT_EQ(runs[0].segments, 1);
  std::sort(finished.begin(), finished.end());
  EXPECT_EQ(finished, (std::vector<std::size_t>{0, 1}));
}

TEST(ChildRuns, ARunThatHadFinishedWhenSignalledIsNotStartedAgain) {
  // killed by the signal (status 143) once its results were written: restartArgs says so
  // with no args, and the run is done, status 0, started once
  std::vector<ChildRun> runs = twoRuns("trap 'kill $!; exit 143' TERM; sleep 20 & wait");
  GrowOnFreeCores grow;
  grow.cores = 2;
  int asked = 0;
  grow.restartArgs = [&](std::size_t, int) {
    ++asked;
    return std::vector<std::string>{};
  };
  std::vector<std::size_t> finished;
  runChildren(
      runs, 2, [](std::size_t) {}, [&](std::size_t i) { finished.push_back(i); }, grow);
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(runs[1].status, 0);
  EXPECT_EQ(runs[1].segments, 1);
  EXPECT_EQ(runs[1].threads, 1);
  EXPECT_EQ(finished.size(), 2u);
}

TEST(ChildRuns, WithoutGrowingARunKeepsItsThreads) {
  std::vector<ChildRun> runs = twoRuns("sleep 0.3");
  runChildren(
      runs, 2, [](std::size_t) {}, [](std::size_t) {});
  EXPECT_EQ(runs[1].segments, 1);
  EXPECT_EQ(runs[1].status, 0);
}

}  // namespace
}  // namespace demcrete
