#pragma once
// One stage under way (protocol/runner.hpp): its goals' ramps, the plates' controls it sets
// before each step, and its stop tests with their memory (the stage's start reading, the last
// reading, the peak of the axial load). Saved and restored with a checkpoint (write, read).
#include <array>
#include <cstdint>
#include <string>

#include "model/stage.hpp"
#include "protocol/macro_state.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

class ByteWriter;
class ByteReader;

// a stress goal's target, ramped at its rate from the stage's start value to its final one
// (a held stress: the start value throughout)
struct Ramp {
  double target = 0, final = 0, amplitude = 0;

  void start(const AxisGoal& g, double now);
  void advance(const AxisGoal& g, double factor, double dt);
  bool done() const { return target == final; }
  bool reached(double measured, double tolerance) const;
};

// the controls of the bodies driven along `axis` (boundary/axis_control.hpp); `servoTarget`
// is the stress a servo goal aims at now
void controlBodies(Simulation& sim, const AxisGoal& goal, double servoTarget, int axis,
                   double length0, double factor, double servoRate = 0);

// a plate reading in a checkpoint
void writeReading(ByteWriter& out, const PlateReading& r);
PlateReading readReading(ByteReader& in);
constexpr std::size_t readingBytes = 8 * 8;

// what the stop tests read beside the plates: the simulated time, and an impact's projectile
// (protocol/impact.hpp)
struct StopReading {
  double time = 0;          // since the run's start [s]
  bool slow = false;        // the projectile's speed is under the stopped fraction
  bool beyondRear = false;  // it has left the target's rear face
  double stoppedTime = 0;   // how long it must stay slow [s]
  double exitTime = 0;      // how long it flies on past the rear face (its residual velocity's
                            // window) [s]
};

// direction 0 axial, 1 and 2 lateral; a shared lateral goal keeps one ramp, in slot 1
class StageRun {
 public:
  // speedRamp [s]: strain-rate goals reach full speed this long after the stage's start
  // (from the run's settings, not saved: a restored stage must be given the same)
  StageRun(const Stage& stage, const PlateReading& start, std::int64_t firstStep, double speedRamp,
           double startTime = 0);

  const AxisGoal& goal(int d) const { return d == 0 ? stage_.axial : stage_.lateral[d - 1]; }
  const Ramp& ramp(int d) const { return ramps_[shared_ && d == 2 ? 1 : d]; }
  // the axial load whose peak ends a loading stage: q, signed along the loading (-1: the
  // platens open, or their stress target lies below where the stage starts)
  double sense() const { return sense_; }

  // the plates' controls for the next step
  void control(Simulation& sim, const MacroReference& ref, double factor);
  // after a step: what stops the stage now ("" while none does)
  std::string stop(const PlateReading& now, std::int64_t step, double tolerance,
                   const StopReading& reading = {});
  // how far the stage has come, as far as its stop tests tell (0 .. 1)
  double fraction(const PlateReading& now, std::int64_t step, double time = 0) const;

  // everything but the stage itself
  void write(ByteWriter& out) const;
  void read(ByteReader& in);

 private:
  const Stage& stage_;
  PlateReading start_, last_;
  double previousAxial_;  // the axial stress of the reading before last_ (a ratio's rate)
  std::int64_t firstStep_;
  double speedRamp_;
  // one ramp for the four lateral plates (a shared goal that is not a hold: a held stress
  // is each direction's own)
  bool shared_;
  std::array<Ramp, 3> ramps_;
  double sense_ = 1, peak_ = 0;
  bool pUp_ = false, qUp_ = false;
  double startTime_ = 0;
  double slowSince_ = -1;  // when the projectile became slow (-1: it is not)
  double exitSince_ = -1;  // when it first was past the rear face (-1: not yet)
};

}  // namespace demcrete
