#pragma once
// Sphere-body contact candidates: every sphere whose gap to an active body's surface is
// under the skin, sorted by (sphere, body, feature), history carried across rebuilds by a
// merge on that key. An analytic shape gives a sphere one candidate (feature 0); a mesh
// gives it a slot per face, edge and vertex of its triangles within the skin
// (detect/body_mesh.hpp), from the mesh's binned triangles; a mesh that moved since its
// last binning is binned again here, at its pose now.
#include <limits>
#include <vector>

#include "detect/body_mesh.hpp"
#include "model/body.hpp"
#include "model/particles.hpp"

namespace demcrete {

// the one-sided incidence of sphere-body contacts: entry 2 k, the sphere is side a of
// contact k (`spheres` sorted)
Incidence bodyIncidence(std::size_t particles, const std::vector<Index>& spheres);

// meshes: those the mesh bodies refer to (placed at their bodies' poses here); only the
// spheres [ownedBegin, ownedEnd) get contacts (a rank's own: sim/domain.hpp)
void rebuildBodyContacts(const Particles& particles, const std::vector<Body>& bodies,
                         std::vector<BodyMesh>& meshes, double skin, BodyContacts& contacts,
                         Index ownedBegin = 0, Index ownedEnd = std::numeric_limits<Index>::max());

}  // namespace demcrete
