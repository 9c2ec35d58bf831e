#include "launch/launcher.hpp"

#include <algorithm>
#include <fstream>

#include <fmt/format.h>

#include "launch/slurm_jobs.hpp"

namespace demcrete {

const char* launcherName(LauncherKind k) { return k == LauncherKind::slurm ? "slurm" : "local"; }

LaunchPlan planRuns(const LauncherSettings& l, std::size_t runs, int jobs, int cores) {
  if (l.kind == LauncherKind::slurm) return {std::max(0, jobs), l.slurm.cpusPerRun};
  const int parallel = std::max(1, std::min<int>(jobs > 0 ? jobs : cores, int(runs)));
  return {parallel, std::max(1, cores / parallel)};
}

void checkLauncher(const LauncherSettings& l) {
  if (l.kind == LauncherKind::slurm) checkSlurm(l.slurm);
}

void launchChildren(const LauncherSettings& l, std::vector<ChildRun>& runs, const LaunchPlan& plan,
                    const std::filesystem::path& jobFolder, const ChildEvents& given,
                    const GrowOnFreeCores& grow) {
  // an event nobody listens to is a no-op
  ChildEvents events = given;
  if (!events.log) events.log = [](const std::string&) {};
  if (!events.started) events.started = [](std::size_t) {};
  if (!events.finished) events.finished = [](std::size_t) {};
  if (l.kind == LauncherKind::slurm)
    runSlurmJobs(l.slurm, runs, plan.parallel, jobFolder, events);
  else
    runChildren(runs, plan.parallel, events.started, events.finished, grow);
}

std::string failureText(const ChildRun& r) {
  std::string text = r.job.empty()
                         ? fmt::format("exit status {}", r.status)
                         : fmt::format("job {} {}, exit status {}", r.job, r.jobState, r.status);
  if (r.status == 127 && r.job.empty()) text = "not started";
  if (const std::string line = lastLineOf(r.stderrFile); !line.empty())
    text += fmt::format("; {}: {}", r.stderrFile.filename().string(), line);
  if (!r.jobLog.empty())
    if (const std::string line = lastLineOf(r.jobLog); !line.empty())
      text += fmt::format("; {}: {}", r.jobLog.string(), line);
  return text;
}

std::string lastLineOf(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

}  // namespace demcrete
