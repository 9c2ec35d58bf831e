// Local child runs: a callback that throws (a front end's log raising) stops them all, and
// what it threw passes unchanged, with no child left running or unwaited.
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <stdexcept>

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

}  // namespace
}  // namespace demcrete
