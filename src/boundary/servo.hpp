#pragma once
// Servo: sets each driven body's velocity toward the spheres, along its normal (a plane) or
// its radius (a cylinder wall), from a prescribed speed or from a stress target. A stress
// servo moves the body by the displacement that would remove a fraction `gain` of the
// force error against the stiffness it pushes on (the summed Kn of its touching spheres),
// as PFC's and YADE's servos do, within +- `maxSpeed`. A target that moves (a stress ramp,
// a ratio to the axial stress) is fed forward: the body also moves by the target's change
// over the step against the stiffness the specimen offers it, so that it follows the target
// instead of trailing it by its change over about 1 / gain steps. That stiffness is the
// contacts' times the share of it the body has measured while it fed forward: the normal
// force its moves gained over the stiffness times the distance (ServoResponse;
// docs/PROTOCOLS.md, "Servo tracking"). Stress = normal force / current area, the area from
// the other bodies' positions (boundary/specimen_geometry.hpp).
#include <algorithm>
#include <cstdint>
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

// what a body's servo has measured of the specimen it pushes on, over the steps it has fed a
// moving target forward without a break (cleared by a step that does not): the normal force
// its moves gained, against the stiffness it pushed on times the distance it moved
struct ServoResponse {
  double pushed = 0;          // summed K v dt of its commands [N]
  double gained = 0;          // summed normal force gained over them [N]
  double lastForce = 0;       // the normal force when it last commanded [N]
  double lastPush = 0;        // that command's K v dt [N]
  std::int64_t measured = 0;  // steps measured
  bool feeding = false;       // it fed forward at the last step

  // the share of the contacts' stiffness the specimen offers: between a floor, so that a
  // body whose moves gain next to nothing or lose (a crushing specimen, a measure dominated
  // by the other bodies' moves) is not sent off at full speed, and 1, where the specimen is
  // as stiff as the contacts (more would say the other bodies' moves, not its own, gained
  // the force); 1 until `warmUp` steps have been measured, so that no single step's noise
  // sets it
  static constexpr double shareFloor = 0.1;
  static constexpr std::int64_t warmUp = 5;  // the servo's own response at gain 0.2
  // the weight of a step's measure after the next: it fades over about 20 steps, a few times
  // the servo's own response, so that the share follows a specimen that stiffens as it
  // seats or softens as its links fail
  static constexpr double keep = 0.95;
  double share() const {
    if (measured < warmUp || !(pushed != 0)) return 1.0;
    return std::clamp(gained / pushed, shareFloor, 1.0);
  }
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

// `response`: one per body, kept from step to step
inline void updateServo(std::vector<Body>& bodies, const std::vector<BodyControl>& controls,
                        std::vector<ServoResponse>& response, const ServoSettings& s, double dt) {
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    Body& body = bodies[n];
    ServoResponse& seen = response[n];
    const bool feeding = controls[n].mode == BodyControl::Mode::stress && controls[n].rate != 0 &&
                         body.stiffness > 0 && body.goal != BodyGoal::none &&
                         body.shape != BodyShape::membrane;
    if (!feeding) {
      seen = ServoResponse{};
    } else if (seen.feeding) {  // what the last command gained, the older ones fading
      seen.pushed = ServoResponse::keep * seen.pushed + seen.lastPush;
      seen.gained = ServoResponse::keep * seen.gained + (body.normalForce - seen.lastForce);
      ++seen.measured;
    }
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
        if (feeding) inward += controls[n].rate * area / (seen.share() * body.stiffness);
        inward = std::clamp(inward, -s.maxSpeed, s.maxSpeed);
        if (feeding) {
          seen.lastForce = body.normalForce;
          seen.lastPush = body.stiffness * inward * dt;
          seen.feeding = true;
        }
        break;
      }
    }
    setInwardSpeed(body, inward);
  }
}

}  // namespace demcrete
