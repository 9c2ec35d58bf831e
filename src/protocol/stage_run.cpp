#include "protocol/stage_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "boundary/axis_control.hpp"
#include "record/binary_sections.hpp"

namespace demcrete {

namespace {

using Drive = AxisGoal::Drive;

double lateralStress(const PlateReading& r) { return 0.5 * (r.stress[1] + r.stress[2]); }

// 1 - V / V0 of the plates' box
double volumetricStrain(const PlateReading& r) {
  return 1.0 - (1.0 - r.strain[0]) * (1.0 - r.strain[1]) * (1.0 - r.strain[2]);
}

}  // namespace

void writeReading(ByteWriter& w, const PlateReading& r) {
  for (double v : r.strain) w.f64(v);
  for (double v : r.stress) w.f64(v);
  w.f64(r.p);
  w.f64(r.q);
}

PlateReading readReading(ByteReader& in) {
  PlateReading r;
  for (double& v : r.strain) v = in.f64();
  for (double& v : r.stress) v = in.f64();
  r.p = in.f64();
  r.q = in.f64();
  return r;
}

void Ramp::start(const AxisGoal& g, double now) {
  target = now;
  final = g.drive == Drive::hold ? now : g.stress;
  amplitude = std::abs(final - now);
}

void Ramp::advance(const AxisGoal& g, double factor, double dt) {
  const double step = g.stressRate * factor * dt;
  target = final > target ? std::min(final, target + step) : std::max(final, target - step);
}

bool Ramp::reached(double measured, double tolerance) const {
  return done() && std::abs(measured - final) <= tolerance * std::max(std::abs(final), amplitude);
}

void controlBodies(Simulation& sim, const AxisGoal& goal, double servoTarget, int axis,
                   double length0, double factor, double servoRate) {
  controlAxis(sim.bodies, sim.bodyControls, goal, servoTarget, axis, sim.loadingAxis(), length0,
              factor, servoRate);
}

StageRun::StageRun(const Stage& stage, const PlateReading& start, std::int64_t firstStep,
                   double speedRamp, double startTime)
    : stage_(stage),
      start_(start),
      last_(start),
      previousAxial_(start.stress[0]),
      firstStep_(firstStep),
      speedRamp_(speedRamp),
      shared_(stage.lateralShared && stage.lateral[0].drive != Drive::hold) {
  ramps_[0].start(stage.axial, start.stress[0]);
  if (shared_) {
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
  startTime_ = startTime;
}

void StageRun::control(Simulation& sim, const MacroReference& ref, double factor) {
  const double dt = sim.timeStep();
  std::array<double, 3> before{};
  for (int d = 0; d < 3; ++d) {
    before[d] = ramps_[d].target;
    if (goal(d).drive == Drive::stress && !(shared_ && d == 2))
      ramps_[d].advance(goal(d), factor, dt);
  }
  // the speed ramp: the fraction of full speed for the coming step, by the time elapsed at
  // its end (a shortened dt counts from then on)
  const double elapsed = double(sim.steps() - firstStep_ + 1) * dt;
  const double speed = speedRamp_ > 0 ? std::min(1.0, elapsed / speedRamp_) : 1.0;
  for (int d = 0; d < 3; ++d) {
    const AxisGoal& g = goal(d);
    // a ratio follows the axial stress measured at the last step, and moves as it moved
    // over that step; a ramp moves by its advance over this step (none once it is done)
    const bool ratio = g.drive == Drive::ratio;
    const double target = ratio ? g.ratio * last_.stress[0] : ramp(d).target;
    const int slot = shared_ && d == 2 ? 1 : d;
    const double rate = ratio ? g.ratio * (last_.stress[0] - previousAxial_) / dt
                              : (ramps_[slot].target - before[slot]) / dt;
    controlBodies(sim, g, target, ref.axes[d], ref.length0[d],
                  g.drive == Drive::strainRate ? factor * speed : factor, rate);
  }
}

std::string StageRun::stop(const PlateReading& now, std::int64_t step, double tolerance,
                           const StopReading& reading) {
  previousAxial_ = last_.stress[0];
  last_ = now;
  const StopTest& t = stage_.stop;
  // the load from the stage's start; its peak counts once the stage has strained past the
  // start-up transient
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
  if (reading.time - startTime_ >= t.time) stop = "time";
  // once through the target it flies on: it stops nowhere
  if (t.projectileStopped && exitSince_ < 0) {
    if (!reading.slow)
      slowSince_ = -1;
    else if (slowSince_ < 0)
      slowSince_ = reading.time;
    if (slowSince_ >= 0 && reading.time - slowSince_ >= reading.stoppedTime)
      stop = "projectile stopped";
  }
  if (t.projectileExit || t.projectileStopped) {
    if (reading.beyondRear && exitSince_ < 0) exitSince_ = reading.time;
  }
  if (t.projectileExit) {
    if (exitSince_ >= 0 && reading.time - exitSince_ >= reading.exitTime) stop = "projectile exit";
  }
  return stop;
}

double StageRun::fraction(const PlateReading& now, std::int64_t step, double time) const {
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
  if (std::isfinite(t.time)) f = std::max(f, (time - startTime_) / t.time);
  return std::clamp(f, 0.0, 1.0);
}

void StageRun::write(ByteWriter& out) const {
  writeReading(out, start_);
  writeReading(out, last_);
  out.f64(previousAxial_);
  out.i64(firstStep_);
  for (const Ramp& r : ramps_) {
    out.f64(r.target);
    out.f64(r.final);
    out.f64(r.amplitude);
  }
  out.f64(sense_);
  out.f64(peak_);
  out.flag(pUp_);
  out.flag(qUp_);
  out.f64(startTime_);
  out.f64(slowSince_);
  out.f64(exitSince_);
}

void StageRun::read(ByteReader& in) {
  start_ = readReading(in);
  last_ = readReading(in);
  previousAxial_ = in.f64();
  firstStep_ = in.i64();
  for (Ramp& r : ramps_) {
    r.target = in.f64();
    r.final = in.f64();
    r.amplitude = in.f64();
  }
  sense_ = in.f64();
  peak_ = in.f64();
  pUp_ = in.flag();
  qUp_ = in.flag();
  startTime_ = in.f64();
  slowSince_ = in.f64();
  exitSince_ = in.f64();
}

}  // namespace demcrete
