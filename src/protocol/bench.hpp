#pragma once
// The bench, what `demcrete bench` does: full steps of the time loop timed on the paper's
// 10,000-sphere sample (or a given one) under an affine axial compression, so that links
// load; the link-updates per second, the processor time and the state hash of the end
// state (docs/PERFORMANCE.md). Front ends (the CLI, the Python module) call it and print or
// return its report.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "model/simulation_settings.hpp"

namespace demcrete {

struct BenchSettings {
  std::int64_t steps = 1000;
  int threads = 0;                 // OpenMP threads; 0: OpenMP's default
  std::string sample;              // a demcrete sample file; "" with importText "": generate
  std::string importText;          // an `x y z r` text (or YADE's SpherePack text)
  std::int64_t particles = 10000;  // for a generated sample
  std::uint64_t seed = 1;
  double meanLinks = 12;  // gamma solved for it, unless interactionRange > 0
  double interactionRange = 0;
  double strainRate = 10.0;     // affine axial compression [1/s]
  bool densityScaling = false;  // per-sphere mass scaling to the median stable step
  // a fixed mesh body of about this many triangles (0: none): a flat plate triangulated in
  // square cells of two triangles, over the whole sample's top (y) face and touching it, that
  // the compression pushes the spheres into (docs/PERFORMANCE.md)
  std::int64_t meshTriangles = 0;
  // on several ranks: the cuts move once the largest rank's work exceeds the mean by this
  // factor (model/simulation_settings.hpp; 1: at every rebuild, 0: never)
  double rebalanceThreshold = defaultRebalanceThreshold;
};

// the report (JSON): sizes (with the mesh's triangles and the body contacts), threads, simd_path,
// wall_s, cpu_s, link_updates_per_s, the time step, gamma, broken links, state_hash, ...; a
// ConfigError naming the option, its value and what is allowed for settings out of range
nlohmann::json runBench(const BenchSettings& settings);

}  // namespace demcrete
