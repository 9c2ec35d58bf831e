#pragma once
// Sphere-plate contact candidates: every sphere whose gap to a plate is under the skin,
// sorted by (sphere, plate), history carried across rebuilds by a merge.
#include <vector>

#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

// signed distance from a sphere's centre to a plate, along the plate's outward normal
inline double distanceToPlate(const Vec3& x, const Plate& p) {
  const double c = p.axis == 0 ? x.x : (p.axis == 1 ? x.y : x.z);
  return p.side * (p.position - c);
}

void rebuildPlateContacts(const Particles& particles, const std::vector<Plate>& plates, double skin,
                          PlateContacts& contacts);

}  // namespace demcrete
