#pragma once
// Held layers: the end layers of spheres glued to a platen (SPEC section 7, uniaxial
// tension). A held sphere moves with its plate and does not spin (sim/integrator.hpp); the
// plate then carries the force the rest of the sample exerts on its layer.
#include <cstddef>
#include <vector>

#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

// glue to plate `n` every sphere whose surface lies within `thickness` of it; returns how
// many it glued
inline std::size_t holdLayer(Particles& p, const std::vector<Plate>& plates, int n,
                             double thickness) {
  std::size_t held = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (distanceToPlate(p.position[i], plates[n]) - p.radius[i] <= thickness) {
      p.heldBy[i] = static_cast<std::int8_t>(n);
      ++held;
    }
  return held;
}

// adds to each plate the force on its held spheres (gathered this step, plate contacts
// included): the plate reads the force of the rest of the sample on its layer
inline void addHeldLayerForces(std::vector<Plate>& plates, const Particles& p) {
  for (std::size_t i = 0; i < p.heldBy.size(); ++i) {
    if (p.heldBy[i] < 0) continue;
    Plate& plate = plates[p.heldBy[i]];
    plate.force += p.force[i];
    plate.normalForce += dot(p.force[i], outwardNormal(plate));
  }
}

}  // namespace demcrete
