#include "protocol/runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "boundary/axis_control.hpp"

namespace demcrete {

namespace {

using Drive = AxisGoal::Drive;

// a stress goal's target, ramped at its rate from the stage's start value to its final one
// (a held stress: the start value throughout)
struct Ramp {
  double target = 0, final = 0, amplitude = 0;

  void start(const AxisGoal& g, double now) {
    target = now;
    final = g.drive == Drive::hold ? now : g.stress;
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

// the controls of the two plates normal to `axis` (boundary/axis_control.hpp)
void control(Simulation& sim, const AxisGoal& goal, double servoTarget, int axis, double length0,
             double factor) {
  controlAxis(sim.plates, sim.plateControls, goal, servoTarget, axis, length0, factor);
}

double lateralStress(const PlateReading& r) { return 0.5 * (r.stress[1] + r.stress[2]); }

// 1 - V / V0 of the plates' box
double volumetricStrain(const PlateReading& r) {
  return 1.0 - (1.0 - r.strain[0]) * (1.0 - r.strain[1]) * (1.0 - r.strain[2]);
}

// one stage under way: its goals' ramps (direction 0 axial, 1 and 2 lateral; a shared
// lateral goal keeps one ramp, in slot 1), its start, and its stop tests' memory
class StageRun {
 public:
  StageRun(const Stage& stage, const PlateReading& start, std::int64_t firstStep)
      : stage_(stage), start_(start), last_(start), firstStep_(firstStep) {
    ramps_[0].start(stage.axial, start.stress[0]);
    if (stage.lateralShared) {
      ramps_[1].start(stage.lateral[0], lateralStress(start));
    } else {
      for (int d = 1; d < 3; ++d) ramps_[d].start(stage.lateral[d - 1], start.stress[d]);
    }
    // the axial load whose peak ends a loading stage: q, signed along the loading
    const AxisGoal& a = stage.axial;
    sense_ = (a.drive == Drive::strainRate && a.strainRate < 0) ||
                     (a.drive == Drive::stress && a.stress < start.stress[0])
                 ? -1.0
                 : 1.0;
    pUp_ = stage.stop.p && start.p < *stage.stop.p;
    qUp_ = stage.stop.q && start.q < *stage.stop.q;
  }

  const AxisGoal& goal(int d) const { return d == 0 ? stage_.axial : stage_.lateral[d - 1]; }
  const Ramp& ramp(int d) const { return ramps_[stage_.lateralShared && d == 2 ? 1 : d]; }

  // the plates' controls for the next step
  void control(Simulation& sim, const MacroReference& ref, double factor) {
    const double dt = sim.timeStep();
    for (int d = 0; d < 3; ++d)
      if (goal(d).drive == Drive::stress && !(stage_.lateralShared && d == 2))
        ramps_[d].advance(goal(d), factor, dt);
    for (int d = 0; d < 3; ++d) {
      const AxisGoal& g = goal(d);
      // a ratio follows the axial stress measured at the last step
      const double target = g.drive == Drive::ratio ? g.ratio * last_.stress[0] : ramp(d).target;
      demcrete::control(sim, g, target, ref.axes[d], ref.length0[d], factor);
    }
  }

  // after a step: what stops the stage now ("" while none does)
  std::string stop(const PlateReading& now, std::int64_t step, double tolerance) {
    last_ = now;
    const StopTest& t = stage_.stop;
    // the load from the stage's start; its peak counts once the stage has strained past
    // the start-up transient
    const double strained = std::abs(now.strain[0] - start_.strain[0]);
    const double load = sense_ * (now.q - start_.q);
    if (strained >= t.peakMinStrain) peak_ = std::max(peak_, load);
    std::string stop;
    if (t.stressReached) {
      bool reached = true;
      for (int d = 0; d < 3; ++d)
        if (goal(d).drive == Drive::stress)
          reached = reached && ramp(d).reached(now.stress[d], tolerance);
      if (reached) stop = "stress reached";
    }
    if (strained >= t.axialStrain) stop = "axial strain limit";
    if (std::abs(volumetricStrain(now) - volumetricStrain(start_)) >= t.volumetricStrain)
      stop = "volumetric strain limit";
    if (t.p && (pUp_ ? now.p >= *t.p : now.p <= *t.p)) stop = "p reached";
    if (t.q && (qUp_ ? now.q >= *t.q : now.q <= *t.q)) stop = "q reached";
    if (t.steps > 0 && step - firstStep_ >= t.steps) stop = "steps";
    if (t.peakFraction > 0 && peak_ > 0 && load < t.peakFraction * peak_) stop = "past the peak";
    return stop;
  }

  // how far the stage has come, as far as its stop tests tell (0 .. 1)
  double fraction(const PlateReading& now, std::int64_t step) const {
    const StopTest& t = stage_.stop;
    double f = 0;
    auto toward = [&](double from, double to, double at) {
      if (to != from) f = std::max(f, (at - from) / (to - from));
    };
    // a ramp measures progress only where reaching it ends the stage (not a held confinement)
    if (t.stressReached)
      for (int d = 0; d < 3; ++d) {
        const Ramp& r = ramp(d);
        if (goal(d).drive == Drive::stress && r.amplitude > 0 &&
            goal(d).stress < std::numeric_limits<double>::max())
          f = std::max(f, 1.0 - std::abs(r.final - r.target) / r.amplitude);
      }
    if (std::isfinite(t.axialStrain))
      f = std::max(f, std::abs(now.strain[0] - start_.strain[0]) / t.axialStrain);
    if (std::isfinite(t.volumetricStrain))
      f = std::max(f,
                   std::abs(volumetricStrain(now) - volumetricStrain(start_)) / t.volumetricStrain);
    if (t.p) toward(start_.p, *t.p, now.p);
    if (t.q) toward(start_.q, *t.q, now.q);
    if (t.steps > 0) f = std::max(f, double(step - firstStep_) / double(t.steps));
    return std::clamp(f, 0.0, 1.0);
  }

 private:
  const Stage& stage_;
  PlateReading start_, last_;
  std::int64_t firstStep_;
  std::array<Ramp, 3> ramps_;
  double sense_ = 1, peak_ = 0;
  bool pUp_ = false, qUp_ = false;
};

}  // namespace

RunLog runProtocol(Simulation& sim, const Protocol& protocol, const RunSettings& settings,
                   const std::function<void(const Progress&)>& progress) {
  if (sim.plates.size() != 6) throw std::runtime_error("a lab test needs the six plates");
  const ProtocolConfig& c = protocol.config;
  const int loading = sim.loadingAxis();
  RunLog log;
  // removed plates are out of the sample's way before the reference is taken
  if (!protocol.stages.empty()) {
    const Stage& first = protocol.stages.front();
    const MacroReference box = referenceOf(sim, settings.interiorMargin);
    control(sim, first.axial, 0.0, loading, box.length0[0], 1.0);
    for (int d = 1; d < 3; ++d)
      control(sim, first.lateral[d - 1], 0.0, box.axes[d], box.length0[d], 1.0);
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
    StageRun run(stage, readPlates(sim, ref), sim.steps());
    if (log.rows.empty() || log.rows.back().step != sim.steps()) record(s);
    if (progress) progress({s, protocol.stages.size(), &stage.name, &log.rows.back(), false});

    while (true) {
      run.control(sim, ref, factor);
      sim.step();
      ++totalSteps;

      const PlateReading now = readPlates(sim, ref);
      std::string stop = run.stop(now, sim.steps(), c.stress_tolerance);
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
                    stop.empty() ? run.fraction(now, sim.steps()) : 1.0});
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
