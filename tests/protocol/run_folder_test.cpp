// What guards a run's folder and its stop (docs/RELIABILITY.md): one run at a time in a
// folder (FolderLock), the temporaries of a live process kept, the first of SIGTERM and
// SIGINT kept and a second of either fatal, campaign and calibrate told that a checkpoint
// whose curve.csv went or changed cannot be resumed, and a checkpoint write that fails
// between its renames naming what is left.
#include <gtest/gtest.h>

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "checkpoint_fixture.hpp"
#include "protocol/stop_request.hpp"
#include "record/durable_file.hpp"
#include "record/folder_lock.hpp"

namespace demcrete::test {
namespace {

namespace fs = std::filesystem;

class RunFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("demcrete-run-folder-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(RunFolder, OneLockAtATime) {
  {
    const FolderLock first(dir);
    try {
      const FolderLock second(dir);
      ADD_FAILURE() << "a second lock of the folder taken";
    } catch (const FolderBusy& e) {
      EXPECT_EQ(std::string(e.what()), dir.string() +
                                           ": another demcrete run is writing there (pid " +
                                           std::to_string(::getpid()) + ")");
    }
  }
  EXPECT_NO_THROW(FolderLock{dir});  // the first one gone
}

TEST_F(RunFolder, TheTemporariesOfALiveProcessStay) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a process that has ended
  const fs::path live = dir / ("curve.csv.tmp" + std::to_string(::getppid()));
  const fs::path dead = dir / ("checkpoint.tmp" + std::to_string(child));
  const fs::path own = dir / ("summary.json.tmp" + std::to_string(::getpid()));
  for (const fs::path& f : {live, dead, own}) std::ofstream(f) << "x";
  removeStaleTemporaries(dir);
  EXPECT_TRUE(fs::exists(live));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(own));
}

// in a child: a StopRequest, `first`, then `second`; how the child ended
int afterTwoSignals(int first, int second) {
  const pid_t child = ::fork();
  if (child == 0) {
    const StopRequest stop;
    ::raise(first);
    if (!stop.requested() || stop.signal() != first) ::_exit(10);
    ::raise(second);
    ::_exit(stop.signal() == first ? 11 : 12);  // the second did not kill
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

TEST(StopRequestSignals, TheFirstIsKeptAndASecondOfEitherKills) {
  for (const auto& [first, second] :
       {std::pair{SIGTERM, SIGINT}, std::pair{SIGINT, SIGTERM}, std::pair{SIGTERM, SIGTERM}}) {
    const int status = afterTwoSignals(first, second);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == second)
        << first << " then " << second << ": "
        << (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                              : "signal " + std::to_string(WTERMSIG(status)));
  }
}

TEST_F(RunFolder, ACheckpointWhoseCurveWentOrChangedIsOfNoUse) {
  const RunIdentity identity{1, 2, 3};  // the fixture's
  LabInMemory lab(tensionTest(), Material{}, tinyPack());
  lab.start();
  lab.runTo(50);
  const std::string curve = "step,a\n0,1\n20,2\n";
  lab.outputs().curveLength = curve.size();
  lab.outputs().curveHash = fnv1a(curve);
  replaceKeepingPrevious(checkpointFile(dir), lab.checkpoint());
  std::ofstream(dir / "curve.csv") << curve << "40,";  // a torn row after it: usable
  EXPECT_TRUE(inspectCheckpoint(dir, identity).usable) << inspectCheckpoint(dir, identity).problem;
  fs::remove(dir / "curve.csv");
  CheckpointInfo info = inspectCheckpoint(dir, identity);
  EXPECT_TRUE(info.found);
  EXPECT_FALSE(info.usable);
  EXPECT_NE(info.problem.find("curve.csv: cannot open it"), std::string::npos) << info.problem;
  std::ofstream(dir / "curve.csv") << "step,a\n0,1\n20,3\n";
  info = inspectCheckpoint(dir, identity);
  EXPECT_FALSE(info.usable);
  EXPECT_NE(info.problem.find("it was changed since"), std::string::npos) << info.problem;
}

TEST_F(RunFolder, AFailureBetweenTheRenamesNamesThePreviousOne) {
  const fs::path target = dir / "checkpoint";
  replaceKeepingPrevious(target, "first");
  ::setenv("DEMCRETE_CHECKPOINT_FAULT", "rename-fails", 1);
  try {
    replaceKeepingPrevious(target, "second");
    ADD_FAILURE() << "the injected failure did not come";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("; the one before is now checkpoint.previous"),
              std::string::npos)
        << e.what();
  }
  ::unsetenv("DEMCRETE_CHECKPOINT_FAULT");
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(readWholeFile(previousOf(target)), "first");
}

}  // namespace
}  // namespace demcrete::test
