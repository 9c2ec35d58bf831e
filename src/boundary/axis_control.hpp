#pragma once
// A goal of a loading path (model/stage.hpp) as the controls of the two plates normal to
// one axis: what the runner sets before every step (protocol/runner.cpp), and what a front
// end that drives a simulation itself (the Python module) sets, so that both give the same
// bits for the same goal. fixed and removed: the plates stay put (removed ones touch no
// sphere); a strain rate R: each plate moves inward at 0.5 R factor length0, so that the
// pair closes at R times the reference size; a servo goal (stress, hold, ratio): a stress
// servo on each plate aiming at `servoTarget`, the stress it aims at now.
#include <vector>

#include "boundary/servo.hpp"
#include "model/plates.hpp"
#include "model/stage.hpp"

namespace demcrete {

// plates and controls: the six of a box (x-, x+, y-, y+, z-, z+); `axis` 0, 1, 2 for x, y,
// z; `length0` the pair's reference distance [m]; `factor` the rate factor of the
// quasi-static control (1: none)
inline void controlAxis(std::vector<Plate>& plates, std::vector<PlateControl>& controls,
                        const AxisGoal& goal, double servoTarget, int axis, double length0,
                        double factor) {
  using Drive = AxisGoal::Drive;
  for (int n : {2 * axis, 2 * axis + 1}) {
    PlateControl& c = controls[n];
    plates[n].active = goal.drive != Drive::removed;
    switch (goal.drive) {
      case Drive::fixed:
      case Drive::removed: c = {PlateControl::Mode::fixed, 0}; break;
      case Drive::strainRate:
        c = {PlateControl::Mode::velocity, 0.5 * goal.strainRate * factor * length0};
        break;
      case Drive::stress:
      case Drive::hold:
      case Drive::ratio: c = {PlateControl::Mode::stress, servoTarget}; break;
    }
  }
}

}  // namespace demcrete
