#pragma once
// The subcommands of demcrete, one function each; they return the exit status.
#include <cstdint>
#include <string>

namespace demcrete {

int runLaw(const std::string& config, const std::string& out);

// config "" for the defaults; exportText and importText "" when not asked for
int runPack(const std::string& config, const std::string& out, const std::string& exportText,
            const std::string& importText);

// out "" for out/run; threads 0 for OpenMP's default; plot: make the plots at the end
int runRun(const std::string& config, const std::string& out, int threads, bool plot);

// the plots of a run folder (DIR/plots/), by scripts/plot_run.py
int plotRun(const std::string& dir);

// out "" for out/campaign; jobs 0 for one per core
int runCampaign(const std::string& file, const std::string& out, int jobs);
// DIR/report.html of a campaign folder, by scripts/report.py
void makeReport(const std::string& dir);

// out "" for out/calibration; jobs 0 for one per core
int runCalibrate(const std::string& file, const std::string& out, int jobs);
// DIR/report.html of a calibration folder, by scripts/calibration_report.py
void makeCalibrationReport(const std::string& dir);
// target values and curves from the model itself (the calibration config's [material])
int runTargets(const std::string& file, const std::string& out, int jobs);

struct BenchOptions {
  std::int64_t steps = 1000;
  int threads = 0;                 // 0: OpenMP's default
  std::string sample;              // a demcrete sample file; "" with importText "": generate
  std::string importText;          // an `x y z r` text (or YADE's SpherePack text)
  std::int64_t particles = 10000;  // for a generated sample
  std::uint64_t seed = 1;
  double meanLinks = 12;  // gamma solved for it, unless interactionRange > 0
  double interactionRange = 0;
  double strainRate = 10.0;     // affine axial compression [1/s]
  bool densityScaling = false;  // per-sphere mass scaling to the median stable step
};
int runBench(const BenchOptions& options);

}  // namespace demcrete
