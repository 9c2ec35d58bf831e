#pragma once
// Sphere-body contact candidates: every sphere whose gap to an active body's surface is
// under the skin, sorted by (sphere, body), history carried across rebuilds by a merge.
#include <vector>

#include "model/body.hpp"
#include "model/particles.hpp"

namespace demcrete {

// the one-sided incidence of sphere-body contacts: entry 2 k, the sphere is side a of
// contact k (`spheres` sorted)
Incidence bodyIncidence(std::size_t particles, const std::vector<Index>& spheres);

void rebuildBodyContacts(const Particles& particles, const std::vector<Body>& bodies, double skin,
                         BodyContacts& contacts);

}  // namespace demcrete
