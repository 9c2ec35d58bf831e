#pragma once
// Sphere-node contact candidates of a membrane (model/membrane_boundary.hpp): every pair of a
// specimen sphere and a membrane node whose gap is under the skin, found by binning the
// nodes on a grid of cubic cells, sorted by (sphere, node) whatever the thread count, the
// history carried across rebuilds by a merge. Rebuilt with the other contacts (the time
// loop counts the nodes' displacement toward staleness: sim/simulation.cpp).
#include <limits>
#include <vector>

#include "detect/cell_grid.hpp"
#include "model/membrane_boundary.hpp"
#include "model/particles.hpp"

namespace demcrete {

// the pairs (sphere i, node j) with |x_i - y_j| - R_i - r <= skin, sorted, of the spheres
// [begin, end) (a rank's own: sim/domain.hpp)
std::vector<IndexPair> sphereNodePairs(const Particles& particles, const std::vector<Vec3>& nodes,
                                       double nodeRadius, double skin, Index begin = 0,
                                       Index end = std::numeric_limits<Index>::max());

// the candidates from the current positions, each known pair keeping its history; the
// nodes' positions at this build are kept for staleness
void rebuildMembraneContacts(const Particles& particles, double skin, MembraneBoundary& m,
                             Index begin = 0, Index end = std::numeric_limits<Index>::max());

// the largest node displacement since the last build [m]
double membraneMoved(const MembraneBoundary& m);

}  // namespace demcrete
