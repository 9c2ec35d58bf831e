#include "protocol/runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace demcrete {

namespace {

// a stress goal's target, ramped at its rate from the stage's start value to its final one
struct Ramp {
  double target = 0, final = 0, amplitude = 0;

  void start(const AxisGoal& g, double now) {
    target = now;
    final = g.stress;
    amplitude = std::abs(final - now);
  }
  void advance(const AxisGoal& g, double factor, double dt) {
    const double step = g.stressRate * factor * dt;
    target = final > target ? std::min(final, target + step) : std::max(final, target - step);
  }
  bool done() const { return target == final; }
  bool reached(double measured, double tolerance) const {
    return done() && std::abs(measured - final) <= tolerance * std::max(std::abs(final), amplitude);
  }
};

void control(Simulation& sim, const AxisGoal& goal, const Ramp& ramp, int axis, double length0,
             double factor) {
  for (int n : {2 * axis, 2 * axis + 1}) {
    PlateControl& c = sim.plateControls[n];
    sim.plates[n].active = goal.drive != AxisGoal::Drive::removed;
    switch (goal.drive) {
      case AxisGoal::Drive::fixed:
      case AxisGoal::Drive::removed: c = {PlateControl::Mode::fixed, 0}; break;
      case AxisGoal::Drive::strainRate:
        c = {PlateControl::Mode::velocity, 0.5 * goal.strainRate * factor * length0};
        break;
      case AxisGoal::Drive::stress: c = {PlateControl::Mode::stress, ramp.target}; break;
    }
  }
}

double lateralStress(const PlateReading& r) { return 0.5 * (r.stress[1] + r.stress[2]); }

// how far a stage has come: the larger of its ramps' and its strain limit's progress
double stageFraction(const Stage& stage, const Ramp& axial, const Ramp& lateral,
                     double strainIncrement) {
  double f = 0;
  // a ramp measures progress only where reaching it ends the stage (not a held confinement)
  if (stage.stop.stressReached)
    for (const auto& [goal, ramp] : {std::pair{&stage.axial, &axial}, {&stage.lateral, &lateral}})
      if (goal->drive == AxisGoal::Drive::stress && ramp->amplitude > 0 &&
          goal->stress < std::numeric_limits<double>::max())
        f = std::max(f, 1.0 - std::abs(ramp->final - ramp->target) / ramp->amplitude);
  if (std::isfinite(stage.stop.axialStrain))
    f = std::max(f, std::abs(strainIncrement) / stage.stop.axialStrain);
  return std::clamp(f, 0.0, 1.0);
}

}  // namespace

RunLog runProtocol(Simulation& sim, const Protocol& protocol, const RunSettings& settings,
                   const std::function<void(const Progress&)>& progress) {
  if (sim.plates.size() != 6) throw std::runtime_error("a lab test needs the six plates");
  const ProtocolConfig& c = protocol.config;
  const int loading = sim.loadingAxis();
  RunLog log;
  // removed plates are out of the sample's way before the reference is taken
  if (!protocol.stages.empty()) {
    const Ramp none;
    const MacroReference box = referenceOf(sim, settings.interiorMargin);
    control(sim, protocol.stages.front().axial, none, loading, box.length0[0], 1.0);
    for (int d = 1; d < 3; ++d)
      control(sim, protocol.stages.front().lateral, none, box.axes[d], box.length0[d], 1.0);
  }
  if (protocol.glueEnds)
    for (int n : {2 * loading, 2 * loading + 1})
      log.heldSpheres += sim.holdEndLayer(n, settings.heldLayer);
  log.reference = referenceOf(sim, settings.interiorMargin);
  const MacroReference& ref = log.reference;
  if (settings.snapshots) settings.snapshots->take(sim, ref);

  double factor = 1;
  std::int64_t totalSteps = 0;
  auto record = [&](std::size_t stage) {
    log.rows.push_back(measure(sim, ref));
    log.rowStage.push_back(stage);
    log.rowRateFactor.push_back(factor);
  };

  for (std::size_t s = 0; s < protocol.stages.size() && !log.maxStepsReached; ++s) {
    const Stage& stage = protocol.stages[s];
    StageLog stageLog{stage.name, sim.steps(), 0, "", log.rows.size(), 0};
    const PlateReading start = readPlates(sim, ref);
    Ramp axialRamp, lateralRamp;
    axialRamp.start(stage.axial, start.stress[0]);
    lateralRamp.start(stage.lateral, lateralStress(start));
    // the axial load whose peak ends a loading stage: q, signed along the loading
    const double sense =
        stage.axial.drive == AxisGoal::Drive::strainRate && stage.axial.strainRate < 0 ? -1.0 : 1.0;
    double peak = 0;
    if (log.rows.empty() || log.rows.back().step != sim.steps()) record(s);
    if (progress) progress({s, protocol.stages.size(), &stage.name, &log.rows.back(), false});

    while (true) {
      const double dt = sim.timeStep();
      if (stage.axial.drive == AxisGoal::Drive::stress) axialRamp.advance(stage.axial, factor, dt);
      if (stage.lateral.drive == AxisGoal::Drive::stress)
        lateralRamp.advance(stage.lateral, factor, dt);
      control(sim, stage.axial, axialRamp, loading, ref.length0[0], factor);
      for (int d = 1; d < 3; ++d)
        control(sim, stage.lateral, lateralRamp, ref.axes[d], ref.length0[d], factor);
      sim.step();
      ++totalSteps;

      const PlateReading now = readPlates(sim, ref);
      const StopTest& t = stage.stop;
      // the load from the stage's start; its peak counts once the stage has strained
      // past the start-up transient
      const double strained = std::abs(now.strain[0] - start.strain[0]);
      const double load = sense * (now.q - start.q);
      if (strained >= t.peakMinStrain) peak = std::max(peak, load);
      std::string stop;
      if (t.stressReached) {
        bool reached = true;
        if (stage.axial.drive == AxisGoal::Drive::stress)
          reached = reached && axialRamp.reached(now.stress[0], c.stress_tolerance);
        if (stage.lateral.drive == AxisGoal::Drive::stress)
          for (int d = 1; d < 3; ++d)
            reached = reached && lateralRamp.reached(now.stress[d], c.stress_tolerance);
        if (reached) stop = "stress reached";
      }
      if (strained >= t.axialStrain) stop = "axial strain limit";
      if (t.peakFraction > 0 && peak > 0 && load < t.peakFraction * peak) stop = "past the peak";
      if (stop.empty() && totalSteps >= c.max_steps) {
        stop = "max_steps";
        log.maxStepsReached = true;
      }

      if (!stop.empty() || sim.steps() % settings.recordInterval == 0) {
        record(s);
        if (c.unbalanced_max > 0) {
          const double u = log.rows.back().unbalanced;
          if (u > c.unbalanced_max)
            factor = std::max(c.rate_factor_min, 0.9 * factor);
          else if (u < 0.5 * c.unbalanced_max)
            factor = std::min(c.rate_factor_max, 1.05 * factor);
          log.rateFactorLowest = std::min(log.rateFactorLowest, factor);
        }
        if (progress)
          progress({s, protocol.stages.size(), &stage.name, &log.rows.back(), !stop.empty(),
                    stop.empty() ? stageFraction(stage, axialRamp, lateralRamp,
                                                 now.strain[0] - start.strain[0])
                                 : 1.0});
      }
      if (settings.snapshots && (!stop.empty() || (settings.snapshotInterval > 0 &&
                                                   sim.steps() % settings.snapshotInterval == 0)))
        settings.snapshots->take(sim, ref);
      if (!stop.empty()) {
        stageLog.stoppedBy = stop;
        break;
      }
    }
    stageLog.steps = sim.steps() - stageLog.firstStep;
    stageLog.rows = log.rows.size() - stageLog.firstRow;
    log.stages.push_back(stageLog);
  }
  return log;
}

}  // namespace demcrete
