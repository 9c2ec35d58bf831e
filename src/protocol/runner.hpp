#pragma once
// The runner: carries out a protocol's stages on a simulation with six plates, step by
// step, records the macroscopic state every `recordInterval` steps (and at each stage's
// start and end), and keeps the loading quasi-static when asked: every record it scales
// all loading rates by a factor within [rate_factor_min, rate_factor_max], down by 10 %
// when the unbalanced-force ratio is over unbalanced_max, up by 5 % when under half of it.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "protocol/macro_state.hpp"
#include "protocol/protocol.hpp"
#include "protocol/snapshots.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

struct RunSettings {
  std::int64_t recordInterval = 100;  // steps between recorded rows
  double interiorMargin = 0;          // [m]: the interior strain's spheres lie farther in
  double heldLayer = 0;               // [m]: glued end layers (with protocol.glueEnds)
  Snapshots* snapshots = nullptr;     // when given: at the start, at each stage's end and
  std::int64_t snapshotInterval = 0;  // every this many steps (0: no others)
};

struct Progress {
  std::size_t stage = 0, stages = 0;
  const std::string* stageName = nullptr;
  const MacroState* state = nullptr;
  bool stageDone = false;
  double fraction = 0;  // of the stage done, as far as its stop tests tell (0 .. 1)
};

struct StageLog {
  std::string name;
  std::int64_t firstStep = 0, steps = 0;
  // "stress reached", "axial strain limit", "volumetric strain limit", "p reached",
  // "q reached", "steps", "past the peak" or "max_steps"
  std::string stoppedBy;
  std::size_t firstRow = 0, rows = 0;  // its rows in RunLog::rows (its start is the row before
                                       // the first unless it is the test's first stage)
  PlateReading start;                  // the plates at its start
  double sense = 1;                    // +1: its platens load in compression, -1 in extension
};

struct RunLog {
  MacroReference reference;
  std::vector<MacroState> rows;
  std::vector<std::size_t> rowStage;  // the stage of each row
  std::vector<double> rowRateFactor;  // the rate factor in force at each row
  std::vector<StageLog> stages;
  std::size_t heldSpheres = 0;
  double rateFactorLowest = 1;
  bool maxStepsReached = false;
};

// the six plates must be in place (Simulation::addBoxPlates)
RunLog runProtocol(Simulation& sim, const Protocol& protocol, const RunSettings& settings,
                   const std::function<void(const Progress&)>& progress = {});

}  // namespace demcrete
