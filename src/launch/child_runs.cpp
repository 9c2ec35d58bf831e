#include "launch/child_runs.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "launch/installed_files.hpp"

extern char** environ;

namespace demcrete {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// `again`: a run started once more keeps what its earlier segments wrote to stderr
pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err,
            bool again = false) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(),
                                   O_WRONLY | O_CREAT | (again ? O_APPEND : O_TRUNC), 0644);
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  // a campaign started by mpirun or srun: its children are runs of their own, not ranks of
  // its job (core/ranks.cpp would join them to it)
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) {
    const std::string_view v(*e);
    if (v.starts_with("OMPI_COMM_WORLD") || v.starts_with("PMIX_") || v.starts_with("PMI_"))
      continue;
    env.push_back(*e);
  }
  env.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}", args[0]));
  return pid;
}

}  // namespace

int usableCores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

std::string demcreteProgram() {
  if (const char* program = std::getenv("DEMCRETE_PROGRAM"); program && *program) return program;
  if (codeIsExecutable()) return fs::read_symlink("/proc/self/exe").string();
  // a module (the Python one): the demcrete installed or built beside it
  if (const std::optional<fs::path> prefix = installPrefix())
    if (fs::exists(*prefix / "bin/demcrete"))
      return fs::canonical(*prefix / "bin/demcrete").string();
  throw std::runtime_error(fmt::format(
      "cannot find the demcrete program beside {}; allowed: an installed demcrete, a build "
      "tree, or DEMCRETE_PROGRAM naming the program",
      codeFile().string()));
}

namespace {

struct Running {
  std::size_t index;
  Clock::time_point since;
  int growTo = 0;  // > 0: stopped to start again on this many threads
  bool signalled = false;
};

// the free cores to the runs with the fewest threads (the one started last first), each
// stopped once to start again (GrowOnFreeCores)
void growRuns(std::map<pid_t, Running>& running, const std::vector<ChildRun>& runs, int cores) {
  auto threadsOf = [&](const Running& c) {
    return c.growTo > 0 ? c.growTo : runs[c.index].threads;
  };
  int free = cores;
  for (const auto& child : running) free -= threadsOf(child.second);
  for (; free > 0; --free) {
    Running* pick = nullptr;
    for (auto& child : running) {
      Running& c = child.second;
      if (!pick || threadsOf(c) < threadsOf(*pick) ||
          (threadsOf(c) == threadsOf(*pick) && c.since > pick->since))
        pick = &c;
    }
    if (!pick) return;
    pick->growTo = threadsOf(*pick) + 1;
  }
  for (auto& child : running)
    if (child.second.growTo > 0 && !child.second.signalled) {
      kill(child.first, SIGTERM);
      child.second.signalled = true;
    }
}

}  // namespace

void runChildren(std::vector<ChildRun>& runs, int parallel,
                 const std::function<void(std::size_t)>& started,
                 const std::function<void(std::size_t)>& finished, const GrowOnFreeCores& grow) {
  parallel = std::max(1, parallel);
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  try {
    while (next < runs.size() || !running.empty()) {
      while (next < runs.size() && int(running.size()) < parallel) {
        ChildRun& r = runs[next];
        pid_t pid = 0;
        try {
          pid = spawn(r.args, r.stdoutFile, r.stderrFile);
        } catch (const std::exception&) {  // this one fails; the others go on
          r.status = 127;
          finished(next++);
          continue;
        }
        running[pid] = {next, Clock::now()};
        started(next++);
      }
      if (grow.cores > 0 && next == runs.size()) growRuns(running, runs, grow.cores);
      if (running.empty()) continue;
      int status = 0;
      const pid_t done = waitpid(-1, &status, 0);
      if (done < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error("lost track of its child runs");
      }
      const auto it = running.find(done);
      if (it == running.end()) continue;
      const Running was = it->second;
      running.erase(it);
      ChildRun& r = runs[was.index];
      r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      r.wall += std::chrono::duration<double>(Clock::now() - was.since).count();
      // stopped to grow (or killed by that signal before it could stop): on more threads
      if (was.growTo > 0 && (r.status == grow.stoppedStatus || r.status == 128 + SIGTERM)) {
        std::vector<std::string> args = grow.restartArgs(was.index, was.growTo);
        if (args.empty()) {  // it had finished when the signal came: done as it is
          r.status = 0;
          finished(was.index);
          continue;
        }
        r.args = std::move(args);
        r.threads = was.growTo;
        ++r.segments;
        if (grow.grows) grow.grows(was.index, r.threads);
        try {
          running[spawn(r.args, r.stdoutFile, r.stderrFile, true)] = {was.index, Clock::now()};
          continue;
        } catch (const std::exception&) {
          r.status = 127;
        }
      }
      finished(was.index);
    }
  } catch (...) {
    // a callback (a front end's log) threw: what it threw passes unchanged, and the children
    // still running are stopped and waited for, not left behind (as Slurm jobs are cancelled)
    // (one signalled to grow already stops at its checkpoint: a second signal would kill it
    // while it writes one)
    for (const auto& child : running)
      if (!child.second.signalled) kill(child.first, SIGTERM);
    for (const auto& child : running)
      while (waitpid(child.first, nullptr, 0) < 0 && errno == EINTR) {
      }
    throw;
  }
}

}  // namespace demcrete
