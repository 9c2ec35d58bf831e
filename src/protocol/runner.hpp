#pragma once
// The runner: carries out a protocol's stages on a simulation with six plates, step by
// step, records the macroscopic state every `recordInterval` steps (and at each stage's
// start and end), and keeps the loading quasi-static when asked: every record it scales
// all loading rates by a factor within [rate_factor_min, rate_factor_max], down by 10 %
// when the unbalanced-force ratio is over unbalanced_max, up by 5 % when under half of it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "protocol/impact.hpp"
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
  double speedRamp = 0;  // [s]: a strain-rate goal reaches full speed this long after its
                         // stage's start, linearly from 0 (0: at once)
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
  // "q reached", "steps", "past the peak", "time", "projectile stopped", "projectile exit"
  // or "max_steps"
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
  double penetration = 0;  // an impact: the deepest the projectile's tip went past the struck
                           // face before it left the rear face [m] (protocol/impact.hpp)
  double exitTime = -1;    // when all of it had first passed the rear face [s] (-1: never)
};

class ByteWriter;
class SectionWriter;
class SectionReader;
class StageRun;

// The runner, a step at a time: start() (or readState(), to resume), then advance() until
// done(). Every motionCheckInterval steps it runs the blow-up guard (sim/motion_check.hpp),
// which throws BlowUpError. The six plates must be in place (Simulation::addBoxPlates).
class ProtocolRunner {
 public:
  ProtocolRunner(Simulation& sim, const Protocol& protocol, const RunSettings& settings,
                 std::function<void(const Progress&)> progress = {});
  ~ProtocolRunner();

  // the first stage's controls (removed plates out of the way), the glued layers, the
  // reference, the first snapshot, and the first stage started
  void start();
  bool done() const { return stage_ >= protocol_.stages.size() || log_.maxStepsReached; }
  // one step, its stop tests, its row and snapshot where due; a stage that stops ends and
  // the next one starts
  void advance();

  const RunLog& log() const { return log_; }
  const ImpactWatch& impact() const { return impact_; }
  RunLog& log() { return log_; }
  std::int64_t totalSteps() const { return totalSteps_; }
  double rateFactor() const { return factor_; }
  std::size_t stage() const { return stage_; }

  // the runner's state as checkpoint sections: the stage under way with its ramps, stop-test
  // memory and log, the rate factor, the steps so far, and the run's log (reference, rows,
  // ended stages); readState instead of start(), on a simulation restored to the same step
  static const std::vector<std::string>& stateSections();
  void writeState(SectionWriter& out) const;
  void readState(SectionReader& in);

 private:
  void startStage();
  void record();
  Simulation& sim_;
  const Protocol& protocol_;
  RunSettings settings_;
  std::function<void(const Progress&)> progress_;
  RunLog log_;
  std::size_t stage_ = 0;
  std::unique_ptr<StageRun> run_;
  StageLog stageLog_;
  double factor_ = 1;
  std::int64_t totalSteps_ = 0;
  ImpactWatch impact_;
};

// the whole protocol at once: start(), advance() until done()
RunLog runProtocol(Simulation& sim, const Protocol& protocol, const RunSettings& settings,
                   const std::function<void(const Progress&)>& progress = {});

}  // namespace demcrete
