#pragma once
// One lab test from its config, what `demcrete run` does: the sample (read or generated),
// gamma, the simulation inside six plates, the protocol's stages (protocol/runner.hpp),
// the analysis, and the outputs in a folder: curve.csv, summary.json,
// config.resolved.toml (and sample.sample when generated) written once the test has
// finished, each to a temporary file first, then renamed; the ParaView snapshots as it
// runs; the plots at the end when asked. Front ends (the CLI, the Python module) call it
// and print or return what it gives.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "protocol/analysis.hpp"
#include "protocol/runner.hpp"
#include "setup/run_config.hpp"

namespace demcrete {

struct LabTestOptions {
  std::filesystem::path out = "out/run";          // the results' folder
  int threads = 0;                                // OpenMP threads; 0: OpenMP's default
  bool plot = true;                               // DIR/plots/ at the end (scripts/plot_run.py)
  std::function<void(const Progress&)> progress;  // told at each record (optional)
};

struct LabTest {
  Protocol protocol;
  RunLog log;
  TestResults results;
  nlohmann::ordered_json summary;     // what summary.json holds
  std::vector<std::string> warnings;  // what went wrong without spoiling the results
  // false when a stage ended at max_steps (the results so far are written all the same)
  bool finished() const { return !log.maxStepsReached; }
};

LabTest runLabTest(const RunConfig& config, const LabTestOptions& options);

// the exit status of `demcrete run` when a stage ended at max_steps (its results written)
constexpr int exitMaxSteps = 3;

// which stage ended at max_steps, in one line
std::string maxStepsMessage(const LabTest& test);

}  // namespace demcrete
