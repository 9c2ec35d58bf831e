#pragma once
// Held layers: the end layers of spheres glued to a platen (SPEC section 7, uniaxial
// tension). A held sphere moves with its body and does not spin (sim/integrator.hpp); the
// body then carries the force the rest of the sample exerts on its layer.
#include <cstddef>
#include <vector>

#include "model/body.hpp"
#include "model/particles.hpp"

namespace demcrete {

// glue to body `n` every sphere whose surface lies within `thickness` of it; returns how
// many it glued
inline std::size_t holdLayer(Particles& p, const std::vector<Body>& bodies, int n,
                             double thickness) {
  std::size_t held = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (surfaceOf(bodies[n], p.position[i]).distance - p.radius[i] <= thickness) {
      p.heldBy[i] = static_cast<std::int8_t>(n);
      ++held;
    }
  return held;
}

// adds to each body the force on its held spheres (gathered this step, body contacts
// included): the body reads the force of the rest of the sample on its layer
inline void addHeldLayerForces(std::vector<Body>& bodies, const Particles& p) {
  for (std::size_t i = 0; i < p.heldBy.size(); ++i) {
    if (p.heldBy[i] < 0) continue;
    Body& body = bodies[p.heldBy[i]];
    body.force += p.force[i];
    body.torque += cross(p.position[i] - body.position, p.force[i]);
    body.normalForce += dot(p.force[i], surfaceOf(body, p.position[i]).normal);
  }
}

}  // namespace demcrete
