#pragma once
// The calibration's simulations (calibrate/calibration.hpp): each a `demcrete run` process
// in DIR/evaluations/TEST-HASH/, HASH of its config, its sample's bytes and the program's
// bytes; a folder with a summary.json is done, so a calibration run again (after an
// interruption) takes those from disk and goes on from where it stopped; a folder with a
// checkpoint and no summary.json is a run killed on the way: it resumes from the checkpoint
// (`demcrete run --resume`) when that belongs to the same config, sample and build. The runs of one
// batch go in parallel, the cores shared among them, or through Slurm as one job array
// (launch/launcher.hpp; its script and logs in DIR/slurm/), each on its own CPUs.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "calibrate/calibration_config.hpp"
#include "calibrate/calibration_stages.hpp"
#include "core/hash.hpp"
#include "core/message_log.hpp"
#include "launch/launcher.hpp"
#include "model/material.hpp"
#include "model/sample.hpp"

namespace demcrete {

// the [material] a run reads: gamma left out unless the calibration's start gives it, so
// that every sample solves it for its own mean link count
toml::table runMaterialTable(const Material& m, bool interactionRangeGiven);

struct Job {
  std::string test;  // calibrationTestNames
  Material material;
};

// runs the jobs of one batch as parallel `demcrete run` processes, from the cache when a
// job was run before
class Evaluator {
 public:
  // jobs: simulations at a time (locally the cores they share; 0: the usable cores; through
  // Slurm 0 is no limit); `log` hears of each Slurm submission
  Evaluator(const CalibrationConfig& c, std::filesystem::path dir, int jobs,
            LauncherSettings launcher, MessageLog log);

  // a sample for the runs: its file, the hash of its bytes, and the links per sphere gamma
  // is solved for
  void useSample(const std::filesystem::path& file, double meanLinks);

  // outcome per job, in order; `cached[i]` when job i was on disk; `folders[i]` its folder
  // relative to DIR; `wall` the batch's time (the longest run)
  std::vector<TestOutcome> run(const std::vector<Job>& jobs, std::vector<bool>& cached,
                               std::vector<std::string>& folders, double& wall);

 private:
  toml::table runTable(const Job& job) const;
  std::uint64_t key(const Job& job) const;
  std::string configText(const Job& job) const;
  // a killed run's folder whose checkpoint the run can resume from
  bool resumable(const std::filesystem::path& folder, const std::string& config) const;
  bool interactionRangeGiven() const;

  const CalibrationConfig& c_;
  std::filesystem::path dir_;
  int jobs_, cores_;
  LauncherSettings launcher_;
  MessageLog log_;
  std::string program_;
  std::uint64_t programHash_ = 0;
  std::filesystem::path sampleFile_;
  Sample sample_;
  std::uint64_t sampleHash_ = 0;
  double meanLinks_ = defaultMeanLinks;
};

}  // namespace demcrete
