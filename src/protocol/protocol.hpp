#pragma once
// A protocol is data: an ordered list of stages, each with a goal for the axial platens
// and one for the four lateral plates, and a stop test. The lab tests of SPEC section 7
// are built from a ProtocolConfig by `buildProtocol` (protocol/protocols.cpp); the runner
// (protocol/runner.hpp) carries them out.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "setup/protocol_config.hpp"

namespace demcrete {

struct AxisGoal {
  enum class Drive {
    fixed,       // the plates stay put
    removed,     // no plates (uniaxial tests): nothing touches the sample's sides
    strainRate,  // the plates close (or open) at a strain rate of the initial size
    stress,      // a stress servo on each plate, its target ramped from the stage's start
  };
  Drive drive = Drive::fixed;
  double strainRate = 0;  // [1/s], compression positive
  double stress = 0;      // final target [Pa]
  double stressRate = 0;  // ramp [Pa/s], > 0; the target moves from the stage's start value
};

struct StopTest {
  bool stressReached = false;  // every stress goal reached its final target (within tolerance)
  double axialStrain = std::numeric_limits<double>::infinity();  // |eps1 increment| in stage
  double peakFraction = 0;   // past the peak of the axial load, once under this fraction of it
  double peakMinStrain = 0;  // the peak counts from this axial strain increment on [-]
};

struct Stage {
  std::string name;
  AxisGoal axial;    // the two platens
  AxisGoal lateral;  // the four lateral plates
  StopTest stop;
};

struct Protocol {
  ProtocolConfig config;      // what it was built from
  std::vector<Stage> stages;  // in order
  bool glueEnds = false;      // the end layers are glued to the platens (config.held_layer)
};

Protocol buildProtocol(const ProtocolConfig& config);

}  // namespace demcrete
