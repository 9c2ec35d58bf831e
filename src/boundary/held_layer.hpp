#pragma once
// Held layers: the end layers of spheres glued to a platen (SPEC section 7, uniaxial
// tension). A held sphere moves with its body and does not spin (sim/integrator.hpp); the
// body then carries the force the rest of the sample exerts on its layer.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "model/body.hpp"
#include "model/particles.hpp"

namespace demcrete {

// glue to body `n` every sphere whose surface lies within `thickness` of it; returns how
// many of those in [begin, end) it glued (a rank's own: sim/domain.hpp)
inline std::size_t holdLayer(Particles& p, const std::vector<Body>& bodies, int n, double thickness,
                             std::size_t begin = 0, std::size_t end = std::size_t(-1)) {
  std::size_t held = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (surfaceOf(bodies[n], p.position[i]).distance - p.radius[i] <= thickness) {
      p.heldBy[i] = static_cast<std::int8_t>(n);
      held += i >= begin && i < end;
    }
  return held;
}

// adds to each body's force, torque and normal force (its terms in `add(body, force, torque,
// normal)`) the force on its held spheres among [begin, end) (gathered this step, body
// contacts included): the body reads the force of the rest of the sample on its layer
template <class Add>
inline void addHeldLayerForces(const std::vector<Body>& bodies, const Particles& p,
                               std::size_t begin, std::size_t end, Add add) {
  for (std::size_t i = begin; i < std::min(end, p.heldBy.size()); ++i) {
    if (p.heldBy[i] < 0) continue;
    const Body& body = bodies[p.heldBy[i]];
    add(std::size_t(p.heldBy[i]), p.force[i], cross(p.position[i] - body.position, p.force[i]),
        dot(p.force[i], surfaceOf(body, p.position[i]).normal));
  }
}

}  // namespace demcrete
