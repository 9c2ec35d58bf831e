#pragma once
// Particles: the spheres, as structure-of-arrays; index i is sphere i of the sample. Data
// only. Mass and inertia include any density scaling (its factor is kept to report it).
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace demcrete {

struct Particles {
  std::vector<Vec3> position;              // [m]
  std::vector<Vec3> velocity;              // [m/s], leapfrog: at the last half step
  std::vector<Vec3> spin;                  // angular velocity [rad/s], at the last half step
  std::vector<Vec3> force;                 // [N], of the current step
  std::vector<Vec3> torque;                // [N m], of the current step
  std::vector<double> radius;              // [m]
  std::vector<double> mass;                // [kg]
  std::vector<double> inertia;             // 2/5 m R^2 [kg m^2]
  std::vector<double> densityScale;        // factor on the true mass and inertia (1: none)
  std::vector<std::uint32_t> sampleIndex;  // the sphere's index in the sample it came from
  std::vector<std::int8_t> heldBy;         // the plate a sphere is glued to (moves with it), or -1

  std::size_t size() const { return radius.size(); }
};

}  // namespace demcrete
