#pragma once
// Servo: sets each plate's velocity along its normal, from a prescribed velocity or from a
// stress target. A stress servo moves the plate by the displacement that would remove a
// fraction `gain` of the force error against the stiffness it pushes on (the summed Kn of
// its touching spheres), as PFC's and YADE's servos do, within +- `maxSpeed`.
// Stress = normal force / current area, the area from the other plates' positions.
#include <algorithm>
#include <vector>

#include "model/plates.hpp"

namespace demcrete {

struct PlateControl {
  enum class Mode { fixed, velocity, stress };
  Mode mode = Mode::fixed;
  double target = 0;  // inward velocity [m/s] or compressive stress [Pa]
};

struct ServoSettings {
  double gain = 0.2;      // fraction of the force error corrected per step [-]
  double maxSpeed = 1.0;  // [m/s]
};

// the area of plate n of the six (x-, x+, y-, y+, z-, z+) from the others' positions [m^2]
inline double plateArea(const std::vector<Plate>& plates, int n) {
  const int axis = plateAxis(n);
  double area = 1;
  for (int other = 0; other < 3; ++other)
    if (other != axis) area *= plates[2 * other + 1].position - plates[2 * other].position;
  return area;
}

inline double plateStress(const std::vector<Plate>& plates, int n) {
  return plates[n].normalForce / plateArea(plates, n);
}

inline void updateServo(std::vector<Plate>& plates, const std::vector<PlateControl>& controls,
                        const ServoSettings& s, double dt) {
  for (std::size_t n = 0; n < plates.size(); ++n) {
    Plate& plate = plates[n];
    double inward = 0;  // speed toward the sample [m/s]
    switch (controls[n].mode) {
      case PlateControl::Mode::fixed: inward = 0; break;
      case PlateControl::Mode::velocity: inward = controls[n].target; break;
      case PlateControl::Mode::stress: {
        const double forceError =
            (controls[n].target - plateStress(plates, int(n))) * plateArea(plates, int(n));
        // touching nothing, it moves at full speed the way the error asks (or rests)
        if (plate.stiffness > 0)
          inward = s.gain * forceError / (plate.stiffness * dt);
        else
          inward = forceError > 0 ? s.maxSpeed : (forceError < 0 ? -s.maxSpeed : 0.0);
        inward = std::clamp(inward, -s.maxSpeed, s.maxSpeed);
        break;
      }
    }
    plate.velocity = -plate.side * inward;
  }
}

}  // namespace demcrete
