#pragma once
// A goal of a loading path (model/stage.hpp) as the controls of the bodies it drives along
// one coordinate axis: the two planes normal to it, and a cylinder wall with the radial goal
// for a lateral axis. What the runner sets before every step (protocol/runner.cpp), and what
// a front end that drives a simulation itself (the Python module) sets, so that both give
// the same bits for the same goal. fixed and removed: the bodies stay put (removed ones
// touch no sphere); a strain rate R: each moves inward at 0.5 R factor length0, so that the
// pair closes (the wall's diameter shrinks) at R times the reference size; a servo goal
// (stress, hold, ratio): a stress servo on each aiming at `servoTarget`, the stress it aims
// at now, moving at `servoRate` [Pa/s] (fed forward by the servo).
#include <vector>

#include "boundary/servo.hpp"
#include "model/body.hpp"
#include "model/stage.hpp"

namespace demcrete {

// whether the goal of coordinate axis `axis` drives body b; `loadingAxis` is the axial one
inline bool drivenAlong(const Body& b, int axis, int loadingAxis) {
  return int(b.goal) == axis || (b.goal == BodyGoal::radial && axis != loadingAxis);
}

// `axis` 0, 1, 2 for x, y, z; `length0` the specimen's reference extent along it [m];
// `factor` the rate factor of the quasi-static control (1: none)
inline void controlAxis(std::vector<Body>& bodies, std::vector<BodyControl>& controls,
                        const AxisGoal& goal, double servoTarget, int axis, int loadingAxis,
                        double length0, double factor, double servoRate = 0) {
  using Drive = AxisGoal::Drive;
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    if (!drivenAlong(bodies[n], axis, loadingAxis)) continue;
    BodyControl& c = controls[n];
    bodies[n].active = goal.drive != Drive::removed;
    switch (goal.drive) {
      case Drive::fixed:
      case Drive::removed: c = {BodyControl::Mode::fixed, 0}; break;
      case Drive::strainRate:
        c = {BodyControl::Mode::velocity, 0.5 * goal.strainRate * factor * length0};
        break;
      case Drive::stress:
      case Drive::hold:
      case Drive::ratio: c = {BodyControl::Mode::stress, servoTarget, servoRate}; break;
    }
  }
}

}  // namespace demcrete
