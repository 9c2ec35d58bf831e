#include "calibrate/evaluator.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "launch/child_runs.hpp"
#include "protocol/lab_test.hpp"
#include "protocol/run_checkpoint.hpp"
#include "record/atomic_file.hpp"
#include "record/durable_file.hpp"
#include "setup/material_config.hpp"
#include "setup/run_config.hpp"
#include "setup/sample_file.hpp"

namespace demcrete {

namespace {

namespace fs = std::filesystem;

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

toml::table runMaterialTable(const Material& m, bool interactionRangeGiven) {
  toml::table t = materialTable(m);
  if (!interactionRangeGiven) t.erase("interaction_range");
  return t;
}

Evaluator::Evaluator(const CalibrationConfig& c, fs::path dir, int jobs, LauncherSettings launcher,
                     MessageLog log)
    : c_(c),
      dir_(std::move(dir)),
      jobs_(jobs),
      cores_(jobs > 0 ? jobs : usableCores()),
      launcher_(std::move(launcher)),
      log_(std::move(log)),
      program_(demcreteProgram()) {
  // a rebuilt demcrete runs every simulation again
  programHash_ = fnv1a(fileText(program_));
}

void Evaluator::useSample(const fs::path& file, double meanLinks) {
  sampleFile_ = fs::absolute(file);
  sampleHash_ = fnv1a(fileText(sampleFile_));
  sample_ = readSample(sampleFile_);
  meanLinks_ = meanLinks;
}

std::vector<TestOutcome> Evaluator::run(const std::vector<Job>& jobs, std::vector<bool>& cached,
                                        std::vector<std::string>& folders, double& wall) {
  std::vector<ChildRun> children;
  std::vector<std::size_t> childJob;
  std::vector<bool> resume;
  cached.assign(jobs.size(), false);
  folders.assign(jobs.size(), "");
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::string name = fmt::format("{}-{:016x}", jobs[i].test, key(jobs[i]));
    const fs::path folder = dir_ / "evaluations" / name;
    folders[i] = fs::path("evaluations") / name;
    if (fs::exists(folder / "summary.json")) {
      cached[i] = true;
      continue;
    }
    // the same simulation twice in one batch runs once
    if (std::any_of(childJob.begin(), childJob.end(),
                    [&](std::size_t j) { return folders[j] == folders[i]; }))
      continue;
    const std::string text = configText(jobs[i]);
    fs::create_directories(folder);
    writeFileAtomically(folder / "config.toml", text);
    ChildRun child;
    child.stdoutFile = folder / "run.json";
    child.stderrFile = folder / "run.log";
    children.push_back(child);
    childJob.push_back(i);
    resume.push_back(resumable(folder, text));
    if (resume.back() && log_) log_(fmt::format("{} resumes from its checkpoint", name));
  }
  const bool slurm = launcher_.kind == LauncherKind::slurm;
  const LaunchPlan plan = planRuns(launcher_, children.size(), slurm ? jobs_ : cores_, cores_);
  for (std::size_t k = 0; k < children.size(); ++k) {
    const fs::path folder = dir_ / folders[childJob[k]];
    children[k].args = {
        program_,        "run",       (folder / "config.toml").string(), "--out",
        folder.string(), "--threads", std::to_string(plan.threads),      "--no-plot"};
    if (resume[k]) children[k].args.push_back("--resume");
  }
  wall = 0;
  ChildEvents events;
  events.log = log_;
  events.finished = [&](std::size_t k) { wall = std::max(wall, children[k].wall); };
  launchChildren(launcher_, children, plan, dir_ / "slurm", events);
  std::vector<TestOutcome> out(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const fs::path folder = dir_ / folders[i];
    TestOutcome& o = out[i];
    if (fs::exists(folder / "summary.json")) {
      o.ok = true;
      std::ifstream in(folder / "summary.json");
      o.summary = nlohmann::json::parse(in);
      o.curveFile = (folder / "curve.csv").string();
    }
    // the run behind this job's folder (the job itself, or the same simulation in the batch)
    for (std::size_t k = 0; k < children.size(); ++k) {
      if (folders[childJob[k]] != folders[i]) continue;
      if (!children[k].job.empty()) o.job = children[k].job + " " + children[k].jobState;
      if (!o.ok) o.error = fmt::format("{} failed: {}", folders[i], failureText(children[k]));
    }
    if (!o.ok && o.error.empty())
      o.error = fmt::format("{} failed: {}", folders[i], lastLineOf(folder / "run.log"));
  }
  return out;
}

// what a run reads, but the sample's path
toml::table Evaluator::runTable(const Job& job) const {
  toml::table root{{"sample", toml::table{{"mean_links", meanLinks_}}},
                   {"material", runMaterialTable(job.material, interactionRangeGiven())},
                   {"protocol", testProtocol(job.test, c_)},
                   {"output", toml::table{{"snapshots", false}}}};
  if (!c_.simulationTable.empty()) root.insert("simulation", c_.simulationTable);
  return root;
}

// the cache key: the run's tables, the sample's bytes and the program's bytes, not where
// any of them lie
std::uint64_t Evaluator::key(const Job& job) const {
  std::ostringstream s;
  s << runTable(job);
  return fnv1a(s.str(), sampleHash_ ^ programHash_);
}

std::string Evaluator::configText(const Job& job) const {
  toml::table root = runTable(job);
  root["sample"].as_table()->insert("file", sampleFile_.string());
  std::ostringstream s;
  s << "# a simulation of demcrete calibrate " << c_.file.string() << "\n" << root << "\n";
  return s.str();
}

bool Evaluator::resumable(const fs::path& folder, const std::string& config) const {
  if (!fs::exists(checkpointFile(folder)) && !fs::exists(previousOf(checkpointFile(folder))))
    return false;
  try {
    const RunConfig c = readRunTable(toml::parse(config), folder);
    return inspectCheckpoint(folder, labTestIdentity(c, sample_, programHash_)).usable;
  } catch (const std::exception&) {  // the run itself will say what is wrong
    return false;
  }
}

bool Evaluator::interactionRangeGiven() const {
  return c_.materialTable.contains("interaction_range");
}

}  // namespace demcrete
