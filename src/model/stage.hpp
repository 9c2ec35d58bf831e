#pragma once
// A stage of a loading path (SPEC section 7; docs/CONFIG.md): a goal for the two platens
// (the axial direction, y) and one for each lateral direction (x and z), and the stop
// tests that end it. A lab test is an ordered list of stages: the four paper tests are
// presets that expand into such lists (setup/protocol_presets.hpp), any other path is
// written as one (setup/stage_table.hpp). Compression positive throughout. Data only: the
// runner (protocol/runner.hpp) carries the stages out.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace demcrete {

// a stress ramp's rate unless given (the presets' pressure_rate too) [Pa/s]
inline constexpr double defaultStressRate = 100e9;
// a loading stage's peak counts from this fraction of modulus_strain on (before, the
// start-up transient of the loading can make a small peak)
inline constexpr double peakMinStrainFraction = 0.2;

struct AxisGoal {
  enum class Drive {
    fixed,       // the plates stay put
    removed,     // no plates (lateral only; uniaxial tests): nothing touches those sides
    strainRate,  // the plates close (or open) at a strain rate of the initial size
    stress,      // a stress servo on each plate, its target ramped from the stage's start
    hold,        // a stress servo holding the stress measured at the stage's start
    ratio,       // a stress servo whose target is `ratio` times the axial stress measured
                 // at the last step
  };
  Drive drive = Drive::fixed;
  double strainRate = 0;  // [1/s], compression positive
  double stress = 0;      // final target [Pa], >= 0
  double stressRate = 0;  // ramp [Pa/s], > 0; the target moves from the stage's start value
  double ratio = 0;       // [-], >= 0 (lateral only)

  bool servo() const {
    return drive == Drive::stress || drive == Drive::hold || drive == Drive::ratio;
  }
  bool operator==(const AxisGoal&) const = default;
};

// the stage ends at the first step where any one holds
struct StopTest {
  static constexpr double never = std::numeric_limits<double>::infinity();
  bool stressReached = false;       // every `stress` goal reached its final target
  double axialStrain = never;       // |eps1 increment| over the stage [-]
  double volumetricStrain = never;  // |ev increment| over the stage (the plates' box) [-]
  std::optional<double> p, q;       // reached, from the side the stage starts on [Pa]
  std::int64_t steps = 0;           // the stage's steps (0: off)
  double peakFraction = 0;          // past the peak of the axial load, under this fraction of it
  double peakMinStrain = 0;         // the peak counts from this axial strain increment on [-]
                                    // (0 unless peakFraction > 0)
  double time = never;              // the stage's simulated time [s]
  // an impact's projectile (protocol/impact.hpp): it has left the target's rear face; it has
  // stopped (its speed under a fraction of the striking speed for a while)
  bool projectileExit = false, projectileStopped = false;
  bool any() const {
    return stressReached || axialStrain < never || volumetricStrain < never || p || q ||
           steps > 0 || peakFraction > 0 || time < never || projectileExit || projectileStopped;
  }
  bool operator==(const StopTest&) const = default;
};

struct Stage {
  std::string name;
  AxisGoal axial;                   // the two platens (report direction 1)
  std::array<AxisGoal, 2> lateral;  // report directions 2 and 3 (x and z)
  // one goal for the four lateral plates (the `lateral` key): a single target for both
  // directions, started from the mean of their two stresses; false: `x` and `z` apart
  bool lateralShared = true;
  StopTest stop;
  int cycle = 0;  // its repetition in a repeated group (1, 2, ...); 0: not repeated
  bool operator==(const Stage&) const = default;
};

// a stage whose four lateral plates share one goal
inline Stage sharedStage(std::string name, AxisGoal axial, AxisGoal lateral, StopTest stop) {
  return {std::move(name), axial, {lateral, lateral}, true, stop, 0};
}

}  // namespace demcrete
