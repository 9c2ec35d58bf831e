#pragma once
// Servo: sets each driven body's velocity toward the spheres, along its normal (a plane) or
// its radius (a cylinder wall), from a prescribed speed or from a stress target. A stress
// servo moves the body by the displacement that would remove a fraction `gain` of the
// force error against the stiffness it pushes on (the summed Kn of its touching spheres),
// as PFC's and YADE's servos do, within +- `maxSpeed`. A target that moves (a ratio to the
// axial stress) is fed forward: the body also moves by the target's change over the step
// against the same stiffness, so that it follows the target instead of trailing it by its
// change over about 1 / gain steps (docs/PROTOCOLS.md, "Servo tracking"). Stress = normal
// force / current area, the area from the other bodies' positions
// (boundary/specimen_geometry.hpp).
#include <algorithm>
#include <vector>

#include "boundary/specimen_geometry.hpp"
#include "model/body.hpp"

namespace demcrete {

struct BodyControl {
  enum class Mode { fixed, velocity, stress };
  Mode mode = Mode::fixed;
  double target = 0;  // speed toward the spheres [m/s] or compressive stress [Pa]
  double rate = 0;    // how fast a stress target moves [Pa/s], fed forward (0: it holds)
};

struct ServoSettings {
  double gain = 0.2;      // fraction of the force error corrected per step [-]
  double maxSpeed = 1.0;  // [m/s]
};

// moves body b toward the spheres at `inward` [m/s]: a plane against its normal, a wall
// across its radius (inward: smaller for spheres inside, larger for spheres outside)
inline void setInwardSpeed(Body& b, double inward) {
  if (b.shape == BodyShape::plane)
    b.velocity = (-inward) * b.normal;
  else
    b.radialVelocity = b.inside ? -inward : inward;
}

inline void updateServo(std::vector<Body>& bodies, const std::vector<BodyControl>& controls,
                        const ServoSettings& s, double dt) {
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    Body& body = bodies[n];
    if (body.goal == BodyGoal::none) continue;        // it moves as prescribed
    if (body.shape == BodyShape::membrane) continue;  // its control sets the fluid pressure
    double inward = 0;
    switch (controls[n].mode) {
      case BodyControl::Mode::fixed: inward = 0; break;
      case BodyControl::Mode::velocity: inward = controls[n].target; break;
      case BodyControl::Mode::stress: {
        const double area = bodyArea(bodies, int(n));
        const double forceError = (controls[n].target - body.normalForce / area) * area;
        // touching nothing, it moves at full speed the way the error asks (or rests)
        if (body.stiffness > 0)
          inward = s.gain * forceError / (body.stiffness * dt);
        else
          inward = forceError > 0 ? s.maxSpeed : (forceError < 0 ? -s.maxSpeed : 0.0);
        // a held target adds nothing, so that its bits are those of the plain servo
        if (controls[n].rate != 0 && body.stiffness > 0)
          inward += controls[n].rate * area / body.stiffness;
        inward = std::clamp(inward, -s.maxSpeed, s.maxSpeed);
        break;
      }
    }
    setInwardSpeed(body, inward);
  }
}

}  // namespace demcrete
