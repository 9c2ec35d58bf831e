#pragma once
// One lab test from its config, what `demcrete run` does: the sample (read or generated),
// gamma, the simulation inside six plates, the protocol's stages (protocol/runner.hpp),
// the analysis, and the outputs in a folder: curve.csv streamed a row at a time as the test
// runs, the ParaView snapshots as it runs, summary.json and config.resolved.toml (and
// sample.sample when generated) once it has finished, each to a temporary file first, then
// renamed; the plots at the end when asked. Checkpoints (docs/RELIABILITY.md,
// protocol/run_checkpoint.hpp) go to DIR/checkpoint every [output] checkpoint_interval of
// wall time, and at the end of the step where a SIGINT or SIGTERM arrived (then the test
// stops); `resume` continues from one, to the same bits as a run never stopped. Front ends
// (the CLI, the Python module) call it and print or return what it gives. While it runs it
// holds DIR's lock (record/folder_lock.hpp): a second run into the same folder is refused.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/message_log.hpp"
#include "core/ranks.hpp"
#include "protocol/analysis.hpp"
#include "protocol/run_checkpoint.hpp"
#include "protocol/runner.hpp"
#include "setup/run_config.hpp"

namespace demcrete {

struct LabTestOptions {
  std::filesystem::path out = "out/run";          // the results' folder
  int threads = 0;                                // OpenMP threads; 0: OpenMP's default
  bool plot = true;                               // DIR/plots/ at the end (scripts/plot_run.py)
  std::function<void(const Progress&)> progress;  // told at each record (optional)
  bool resume = false;          // continue from DIR/checkpoint (or DIR/checkpoint.previous)
  std::int64_t stopAtStep = 0;  // a checkpoint at the end of this step, then stop (0: never)
  bool handleSignals = true;    // SIGINT, SIGTERM: a checkpoint at the end of the step, stop
  MessageLog log;  // a line per checkpoint written or resumed from, and each warning (optional)
  // the ranks the run is split among (docs/CLUSTER.md); null: MPI's world (one rank unless
  // started by mpirun or srun). The Python module runs one: Ranks::self()
  const Ranks* ranks = nullptr;
};

struct LabTest {
  Protocol protocol;
  RunLog log;
  std::vector<Body> bodies;  // at the end: their names and shapes name the curve's columns
  TestResults results;
  nlohmann::ordered_json summary;     // what summary.json holds
  std::vector<std::string> warnings;  // what went wrong without spoiling the results (each
                                      // also told to options.log as it came)
  // stopped by SIGINT, SIGTERM (`signal`) or stopAtStep, a checkpoint written: no results
  // yet, `resume` continues
  bool interrupted = false;
  int signal = 0;
  std::filesystem::path checkpoint;  // the last checkpoint written or resumed from ("": none)
  std::int64_t checkpointStep = 0;
  // false when a stage ended at max_steps (the results so far are written all the same) or
  // the test was interrupted
  bool finished() const { return !log.maxStepsReached && !interrupted; }
};

LabTest runLabTest(const RunConfig& config, const LabTestOptions& options);

// what a checkpoint of this config and sample written by the program `build` (buildHash,
// or programHash of the demcrete that will run it) belongs to
RunIdentity labTestIdentity(const RunConfig& config, const Sample& sample, std::uint64_t build);

// the exit status of `demcrete run` when a stage ended at max_steps (its results written)
constexpr int exitMaxSteps = 3;
// ... and when it was interrupted, its checkpoint written
constexpr int exitInterrupted = 4;

// where it stopped and how to go on, in one line
std::string interruptedMessage(const LabTest& test);

// which stage ended at max_steps, in one line
std::string maxStepsMessage(const LabTest& test);

}  // namespace demcrete
