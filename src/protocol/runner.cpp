#include "protocol/runner.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "boundary/axis_control.hpp"
#include "boundary/specimen_geometry.hpp"
#include "protocol/stage_run.hpp"
#include "setup/config_reader.hpp"
#include "sim/motion_check.hpp"

namespace demcrete {

ProtocolRunner::ProtocolRunner(Simulation& sim, const Protocol& protocol,
                               const RunSettings& settings,
                               std::function<void(const Progress&)> progress)
    : sim_(sim), protocol_(protocol), settings_(settings), progress_(std::move(progress)) {
  const bool wall = radialWall(sim.bodies) >= 0;
  const int loading = sim.loadingAxis();
  const std::array<int, 3> axes{loading, loading == 0 ? 1 : 0, loading == 2 ? 1 : 2};
  for (std::size_t s = 0; s < protocol.stages.size(); ++s) {
    const Stage& stage = protocol.stages[s];
    // every goal that moves something must have a body to move
    for (int d = 0; d < 3; ++d) {
      const AxisGoal& g = d == 0 ? stage.axial : stage.lateral[d - 1];
      if (g.drive == AxisGoal::Drive::fixed || g.drive == AxisGoal::Drive::removed) continue;
      bool taken = false;
      for (const Body& b : sim.bodies) taken = taken || drivenAlong(b, axes[d], loading);
      if (!taken)
        throw ConfigError(fmt::format(
            "protocol stage {} \"{}\": its {} goal drives no body of the specimen; allowed: "
            "goals for the axes its bodies take (fixed or removed elsewhere)",
            s + 1, stage.name, d == 0 ? "axial" : std::string(1, char('x' + axes[d]))));
    }
    if ((stage.lateralShared || wall) && !(stage.lateral[0] == stage.lateral[1]))
      throw std::invalid_argument(fmt::format(
          "stage {} \"{}\": x and z goals differ, but {} takes both; allowed: one lateral goal",
          s + 1, stage.name, wall ? "the cylinder wall" : "the lateral plates' shared goal"));
  }
  impact_ = impactWatch(sim, protocol);
}

ProtocolRunner::~ProtocolRunner() = default;

void ProtocolRunner::start() {
  const int loading = sim_.loadingAxis();
  // removed plates are out of the sample's way before the reference is taken
  if (!protocol_.stages.empty()) {
    const Stage& first = protocol_.stages.front();
    const MacroReference box = referenceOf(sim_, settings_.interiorMargin);
    controlBodies(sim_, first.axial, 0.0, loading, box.length0[0], 1.0);
    for (int d = 1; d < 3; ++d)
      controlBodies(sim_, first.lateral[d - 1], 0.0, box.axes[d], box.length0[d], 1.0);
  }
  if (protocol_.glueEnds) {
    const PlanePair platens = planePair(sim_.bodies, loading);
    for (int n : {platens.lo, platens.hi})
      if (n >= 0) log_.heldSpheres += sim_.holdEndLayer(n, settings_.heldLayer);
  }
  log_.reference = referenceOf(sim_, settings_.interiorMargin);
  if (settings_.snapshots) settings_.snapshots->take(sim_, log_.reference);
  stage_ = 0;
  if (!done()) startStage();
}

void ProtocolRunner::record() {
  log_.rows.push_back(measure(sim_, log_.reference));
  log_.rowStage.push_back(stage_);
  log_.rowRateFactor.push_back(factor_);
}

void ProtocolRunner::startStage() {
  const Stage& stage = protocol_.stages[stage_];
  stageLog_ = StageLog{};
  stageLog_.name = stage.name;
  stageLog_.firstStep = sim_.steps();
  stageLog_.firstRow = log_.rows.size();
  stageLog_.start = readPlates(sim_, log_.reference);
  run_ = std::make_unique<StageRun>(stage, stageLog_.start, sim_.steps(), settings_.speedRamp,
                                    sim_.time());
  stageLog_.sense = run_->sense();
  if (log_.rows.empty() || log_.rows.back().step != sim_.steps()) record();
  if (progress_)
    progress_({stage_, protocol_.stages.size(), &stage.name, &log_.rows.back(), false});
}

void ProtocolRunner::advance() {
  const ProtocolConfig& c = protocol_.config;
  const Stage& stage = protocol_.stages[stage_];
  run_->control(sim_, log_.reference, factor_);
  sim_.step();
  followCuts(log_.reference, sim_);
  ++totalSteps_;

  const PlateReading now = readPlates(sim_, log_.reference);
  StopReading reading;
  reading.time = sim_.time();
  if (impact_.projectile >= 0) {
    const ProjectileReading p = readProjectile(sim_, impact_);
    if (p.beyondRear && log_.exitTime < 0) log_.exitTime = sim_.time();
    if (log_.exitTime < 0) log_.penetration = std::max(log_.penetration, p.depth);
    reading.slow = p.speed < impact_.stoppedFraction * impact_.striking;
    reading.beyondRear = p.beyondRear;
    reading.stoppedTime = impact_.stoppedTime;
    reading.exitTime = impact_.exitTime;
  }
  std::string stop = run_->stop(now, sim_.steps(), c.stress_tolerance, reading);
  if (stop.empty() && totalSteps_ >= c.max_steps) {
    stop = "max_steps";
    log_.maxStepsReached = true;
  }

  if (!stop.empty() || sim_.steps() % settings_.recordInterval == 0) {
    record();
    if (c.unbalanced_max > 0) {
      const double u = log_.rows.back().unbalanced;
      if (u > c.unbalanced_max)
        factor_ = std::max(c.rate_factor_min, 0.9 * factor_);
      else if (u < 0.5 * c.unbalanced_max)
        factor_ = std::min(c.rate_factor_max, 1.05 * factor_);
      log_.rateFactorLowest = std::min(log_.rateFactorLowest, factor_);
    }
    if (progress_)
      progress_({stage_, protocol_.stages.size(), &stage.name, &log_.rows.back(), !stop.empty(),
                 stop.empty() || log_.maxStepsReached
                     ? run_->fraction(now, sim_.steps(), sim_.time())
                     : 1.0});
  }
  if (settings_.snapshots && (!stop.empty() || (settings_.snapshotInterval > 0 &&
                                                sim_.steps() % settings_.snapshotInterval == 0)))
    settings_.snapshots->take(sim_, log_.reference);
  // the blow-up guard reads the state, never writes it
  if (sim_.steps() % motionCheckInterval == 0)
    if (const auto problem = checkMotion(sim_)) throw BlowUpError(*problem);
  if (stop.empty()) return;

  // the stage ends; the next one starts at once
  stageLog_.stoppedBy = stop;
  stageLog_.steps = sim_.steps() - stageLog_.firstStep;
  stageLog_.rows = log_.rows.size() - stageLog_.firstRow;
  log_.stages.push_back(stageLog_);
  run_.reset();
  ++stage_;
  if (!done()) startStage();
}

RunLog runProtocol(Simulation& sim, const Protocol& protocol, const RunSettings& settings,
                   const std::function<void(const Progress&)>& progress) {
  ProtocolRunner runner(sim, protocol, settings, progress);
  runner.start();
  while (!runner.done()) runner.advance();
  return std::move(runner.log());
}

}  // namespace demcrete
