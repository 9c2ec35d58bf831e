#include "launch/slurm_jobs.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "launch/captured_command.hpp"

namespace demcrete {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t caughtSignal = 0;

extern "C" void noteSignal(int signal) { caughtSignal = signal; }

// while jobs are out: SIGINT and SIGTERM noted (not fatal), and the jobs cancelled when the
// wait ends early, by a signal or an exception
class JobGuard {
 public:
  JobGuard() {
    caughtSignal = 0;
    struct sigaction note {};
    note.sa_handler = noteSignal;
    sigemptyset(&note.sa_mask);
    sigaction(SIGINT, &note, &oldInt_);
    sigaction(SIGTERM, &note, &oldTerm_);
  }
  ~JobGuard() {
    try {
      cancel();
    } catch (...) {
    }
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  JobGuard(const JobGuard&) = delete;
  JobGuard& operator=(const JobGuard&) = delete;

  void cancel() {
    if (!job.empty()) captureCommand({"scancel", job});
    job.clear();
  }
  std::string job;  // "" once every task has ended

 private:
  struct sigaction oldInt_ {
  }, oldTerm_{};
};

// sleeps in short slices; false as soon as a signal was noted
bool pause(double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (!caughtSignal && Clock::now() < end) {
    const timespec slice{0, 50'000'000};
    nanosleep(&slice, nullptr);
  }
  return !caughtSignal;
}

[[noreturn]] void interrupted(JobGuard& guard, const ChildEvents& events) {
  const int signal = caughtSignal;
  const std::string name = signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
  const std::string job = guard.job;
  guard.cancel();
  const std::string what = job.empty() ? fmt::format("interrupted by {}", name)
                                       : fmt::format(
                                             "interrupted by {}: Slurm job {} cancelled "
                                             "(scancel {})",
                                             name, job, job);
  events.log(what);
  throw Interrupted(signal, what);
}

std::string field(const std::string& line, const std::string& key) {
  const std::string tag = key + "=";
  std::size_t at = 0;
  while ((at = line.find(tag, at)) != std::string::npos) {
    if (at == 0 || line[at - 1] == ' ') {
      const std::size_t start = at + tag.size();
      return line.substr(start, line.find(' ', start) - start);
    }
    at += tag.size();
  }
  return "";
}

// the script of one array: task i execs run i with its stdout and stderr (on several ranks,
// through srun with PMIx: one run on the job's tasks, docs/CLUSTER.md)
std::string jobScript(const std::vector<ChildRun>& runs, const SlurmSettings& settings) {
  std::string s =
      "#!/bin/bash\n"
      "# written by demcrete: array task i runs child run i, whose stdout and stderr go\n"
      "# where a local run's go\n"
      "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  const std::string srun = settings.ranksPerRun > 1
                               ? fmt::format("srun --mpi=pmix --ntasks={} --cpus-per-task={} ",
                                             settings.ranksPerRun, settings.cpusPerRun)
                               : "";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::string command = srun;
    for (const std::string& a : runs[i].args) command += shellQuoted(a) + " ";
    s += fmt::format("  {}) exec {}>{} 2>{} ;;\n", i, command,
                     shellQuoted(fs::absolute(runs[i].stdoutFile).string()),
                     shellQuoted(fs::absolute(runs[i].stderrFile).string()));
  }
  s += "esac\necho \"demcrete: no run for array task $SLURM_ARRAY_TASK_ID\" >&2\nexit 2\n";
  return s;
}

// the exit status a local run would have had
int exitStatus(const SlurmTaskRecord& r) {
  if (r.state == "COMPLETED") return r.exitCode;
  if (r.exitCode != 0) return r.exitCode;
  return r.signal != 0 ? 128 + r.signal : 1;
}

// pending reasons that say nothing more than "waiting its turn"
bool ordinaryReason(const std::string& reason) {
  static const std::set<std::string> ordinary{
      "", "None", "Priority", "Resources", "BeginTime", "JobArrayTaskLimit", "Dependency"};
  return ordinary.contains(reason);
}

}  // namespace

std::vector<std::string> sbatchCommand(const SlurmSettings& s) {
  std::vector<std::string> args{"sbatch",
                                "--parsable",
                                "--job-name=" + s.jobName,
                                fmt::format("--ntasks={}", s.ranksPerRun),
                                fmt::format("--cpus-per-task={}", s.cpusPerRun),
                                "--chdir=" + fs::current_path().string()};
  if (!s.partition.empty()) args.push_back("--partition=" + s.partition);
  if (!s.account.empty()) args.push_back("--account=" + s.account);
  if (!s.timeLimit.empty()) args.push_back("--time=" + s.timeLimit);
  args.insert(args.end(), s.sbatchArgs.begin(), s.sbatchArgs.end());
  return args;
}

void checkSlurm(const SlurmSettings& s) {
  for (const char* tool : {"sbatch", "scontrol", "scancel"})
    if (!onPath(tool))
      throw LaunchError(fmt::format(
          "launcher.type = \"slurm\": {} is not on PATH; allowed: \"local\", or \"slurm\" where "
          "Slurm's sbatch, scontrol and scancel are (e.g. after `module load slurm`)",
          tool));
  const CapturedOutput ping = captureCommand({"scontrol", "ping"});
  if (ping.status != 0)
    throw LaunchError(fmt::format(
        "launcher.type = \"slurm\": the Slurm controller does not answer (scontrol ping: {}); "
        "allowed: \"local\", or \"slurm\" with a controller that answers",
        firstLine(ping)));
  std::vector<std::string> test = sbatchCommand(s);
  test.insert(test.begin() + 1, "--test-only");
  test.insert(test.end(), {"--output=/dev/null", "--wrap=true"});
  const CapturedOutput r = captureCommand(test);
  if (r.status != 0) {
    std::string given;
    for (std::size_t i = 3; i + 2 < test.size(); ++i)
      if (!test[i].starts_with("--chdir=")) given += (given.empty() ? "" : " ") + test[i];
    throw LaunchError(fmt::format(
        "launcher: Slurm refuses a job with {} (sbatch --test-only: {}); allowed: a partition, "
        "account, time limit, CPUs and sbatch arguments the cluster takes (sinfo lists them)",
        given, firstLine(r)));
  }
}

void runSlurmJobs(const SlurmSettings& s, std::vector<ChildRun>& runs, int parallel,
                  const fs::path& jobFolder, const ChildEvents& events) {
  if (runs.empty()) return;
  const fs::path folder = fs::absolute(jobFolder);
  fs::create_directories(folder);
  const fs::path draft = folder / fmt::format("batch-{}.sh", getpid());
  std::ofstream(draft) << jobScript(runs, s);
  const std::size_t n = runs.size();
  std::vector<std::string> submit = sbatchCommand(s);
  submit.push_back(parallel > 0 && std::size_t(parallel) < n
                       ? fmt::format("--array=0-{}%{}", n - 1, parallel)
                       : fmt::format("--array=0-{}", n - 1));
  submit.push_back("--output=" + (folder / "%A_%a.log").string());
  submit.push_back(draft.string());

  JobGuard guard;
  const CapturedOutput r = captureCommand(submit);
  const std::string job = r.out.substr(0, r.out.find_first_of(";\n"));
  if (r.status == 0 && !job.empty()) guard.job = job;
  if (caughtSignal) interrupted(guard, events);
  if (r.status != 0 || job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    fs::remove(draft);
    throw LaunchError(fmt::format("sbatch failed: {}", firstLine(r)));
  }
  fs::rename(draft, folder / (job + ".sh"));
  events.log(fmt::format("{} run(s) submitted as Slurm job {} (array 0-{}{}), {}{} CPU(s) each{}",
                         n, job, n - 1, parallel > 0 ? fmt::format(", {} at a time", parallel) : "",
                         s.ranksPerRun > 1 ? fmt::format("{} ranks x ", s.ranksPerRun) : "",
                         s.cpusPerRun, s.partition.empty() ? "" : ", partition " + s.partition));
  for (std::size_t i = 0; i < n; ++i) {
    runs[i].job = fmt::format("{}_{}", job, i);
    runs[i].jobState = "PENDING";
    runs[i].jobLog = folder / fmt::format("{}_{}.log", job, i);
  }

  // ask the controller until every task has ended
  std::vector<bool> started(n, false), ended(n, false);
  std::size_t left = n;
  std::set<std::string> reasonsSaid;
  auto lastComplaint = Clock::now() - std::chrono::hours(1);
  while (left > 0) {
    if (!pause(s.pollInterval)) interrupted(guard, events);
    const CapturedOutput q = captureCommand({"scontrol", "show", "job", "-o", job});
    if (caughtSignal) interrupted(guard, events);
    if (q.status != 0 && firstLine(q).find("Invalid job id") != std::string::npos) {
      // the controller forgot the job (MinJobAge passed): what had not ended is unknown
      events.log(fmt::format("Slurm job {} is no longer in the controller", job));
      for (std::size_t i = 0; i < n; ++i) {
        if (ended[i]) continue;
        runs[i].jobState = "UNKNOWN";
        runs[i].status = 1;
        if (!started[i]) events.started(i);
        events.finished(i);
      }
      break;
    }
    if (q.status != 0) {  // the controller busy or restarting: said once a minute
      if (Clock::now() - lastComplaint > std::chrono::seconds(60)) {
        events.log(fmt::format("scontrol show job {}: {}; asking again", job, firstLine(q)));
        lastComplaint = Clock::now();
      }
      continue;
    }
    for (const SlurmTaskRecord& record : parseJobRecords(q.out)) {
      if (record.state == "PENDING" && !ordinaryReason(record.reason) &&
          reasonsSaid.insert(record.reason).second)
        events.log(fmt::format("Slurm job {} pending: {}", job, record.reason));
      for (std::size_t i : record.tasks) {
        if (i >= n || ended[i]) continue;
        ChildRun& run = runs[i];
        run.jobState = record.state;
        const bool ends = jobEnded(record.state);
        if (!started[i] && (ends || record.state == "RUNNING" || record.state == "COMPLETING")) {
          started[i] = true;
          events.started(i);
        }
        if (!ends) continue;
        run.status = exitStatus(record);
        run.wall = record.runTime;
        ended[i] = true;
        --left;
        events.finished(i);
      }
    }
  }
  guard.job.clear();  // every task has ended: nothing to cancel
}

std::vector<SlurmTaskRecord> parseJobRecords(const std::string& text) {
  std::vector<SlurmTaskRecord> records;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::string tasks = field(line, "ArrayTaskId");
    const std::string state = field(line, "JobState");
    if (tasks.empty() || state.empty()) continue;
    SlurmTaskRecord r;
    r.tasks = parseTaskList(tasks);
    r.state = state;
    r.reason = field(line, "Reason");
    const std::string code = field(line, "ExitCode");
    if (const std::size_t colon = code.find(':'); colon != std::string::npos) {
      r.exitCode = std::atoi(code.substr(0, colon).c_str());
      r.signal = std::atoi(code.substr(colon + 1).c_str());
    }
    r.runTime = parseSlurmDuration(field(line, "RunTime"));
    records.push_back(r);
  }
  return records;
}

std::vector<std::size_t> parseTaskList(const std::string& text) {
  std::vector<std::size_t> tasks;
  std::istringstream parts(text.substr(0, text.find('%')));
  for (std::string part; std::getline(parts, part, ',');) {
    try {
      std::size_t step = 1;
      if (const std::size_t colon = part.find(':'); colon != std::string::npos) {
        step = std::max<std::size_t>(1, std::stoul(part.substr(colon + 1)));
        part.resize(colon);
      }
      if (part.find_first_not_of("0123456789-") != std::string::npos) continue;
      const std::size_t dash = part.find('-');
      const std::size_t first = std::stoul(part.substr(0, dash));
      const std::size_t last =
          dash == std::string::npos ? first : std::stoul(part.substr(dash + 1));
      for (std::size_t i = first; i <= last; i += step) tasks.push_back(i);
    } catch (const std::logic_error&) {  // not a number: not a task list Slurm writes
    }
  }
  return tasks;
}

double parseSlurmDuration(const std::string& text) {
  double days = 0;
  std::string rest = text;
  if (const std::size_t dash = rest.find('-'); dash != std::string::npos) {
    days = std::atof(rest.substr(0, dash).c_str());
    rest = rest.substr(dash + 1);
  }
  double seconds = 0;
  std::istringstream parts(rest);
  for (std::string part; std::getline(parts, part, ':');)
    seconds = 60 * seconds + std::atof(part.c_str());
  return 86400 * days + seconds;
}

bool jobEnded(const std::string& state) {
  static const std::set<std::string> ends{"COMPLETED", "FAILED",      "CANCELLED", "TIMEOUT",
                                          "NODE_FAIL", "PREEMPTED",   "BOOT_FAIL", "OUT_OF_MEMORY",
                                          "DEADLINE",  "SPECIAL_EXIT"};
  return ends.contains(state);
}

std::string shellQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace demcrete
