#pragma once
// Sphere-plate contact candidates: every sphere whose gap to a plate is under the skin,
// sorted by (sphere, plate), history carried across rebuilds by a merge.
#include <vector>

#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

// the one-sided incidence of sphere-plate contacts: entry 2 k, the sphere is side a of
// contact k (`spheres` sorted)
Incidence plateIncidence(std::size_t particles, const std::vector<Index>& spheres);

void rebuildPlateContacts(const Particles& particles, const std::vector<Plate>& plates, double skin,
                          PlateContacts& contacts);

}  // namespace demcrete
