#include "launch/python_scripts.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "launch/installed_files.hpp"

extern char** environ;

namespace demcrete {

namespace {

std::string fromEnvironment(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

// runs SCRIPT ARG with the interpreter
void runScript(const std::string& name, const std::string& arg) {
  const std::string python = fromEnvironment("DEMCRETE_PYTHON", "/usr/bin/python3");
  const std::string script = (scriptsFolder() / name).string();
  std::vector<std::string> args = {python, script, arg};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // what the script prints is a message, not a result: it goes to stderr, after ours
  std::fflush(stdout);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}", python));
  int status = 0;
  // a signal noted meanwhile (a campaign's stop to grow, after this run had finished) does
  // not end the wait: the script finishes its plots
  pid_t waited = 0;
  do {
    waited = waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  if (waited < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(
        fmt::format("{} {} {} failed (is python3-matplotlib installed?)", python, script, arg));
}

}  // namespace

void plotRun(const std::string& dir) {
  if (!std::filesystem::exists(std::filesystem::path(dir) / "curve.csv"))
    throw std::runtime_error(
        fmt::format("plot {}: no curve.csv there; allowed: a folder written by demcrete run", dir));
  runScript("plot_run.py", dir);
}

void makeReport(const std::string& dir) { runScript("report.py", dir); }

void makeCalibrationReport(const std::string& dir) { runScript("calibration_report.py", dir); }

}  // namespace demcrete
