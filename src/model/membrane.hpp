#pragma once
// Membrane (M1): node spheres on a triangulated surface around a specimen, linked along the
// surface's edges by elastic links that never break; the fluid pressure acts on its
// triangles (boundary/membrane_pressure.hpp), its links follow laws/membrane_law.hpp, and its
// two end rings are tied to the platens. Built by setup/membrane_mesh.hpp. Data only.
//
// The surface is open: its two end rings bound it. The enclosed volume closes it with the
// two end caps, which are never stored here: each is the fan of triangles from its ring's
// centroid to the ring's consecutive nodes, recomputed from the current positions
// (boundary/membrane_pressure.hpp, `endCapTriangles`).
#include <array>
#include <vector>

#include "core/vec3.hpp"
#include "model/interactions.hpp"

namespace demcrete {

struct Membrane {
  std::vector<Vec3> node;                      // reference positions [m]
  std::vector<std::array<Index, 3>> triangle;  // node ids, counter-clockwise about the
                                               // outward normal (right-hand rule)
  // the links: unique node pairs (a < b), sorted by (a, b), each one an edge of the
  // triangles, and its length in the reference positions
  std::vector<std::array<Index, 2>> edge;
  std::vector<double> edgeRestLength;  // [m]
  double nodeRadius = 0;               // the node spheres' radius [m]
  double stiffness = 0;                // E_m t: the sheet's Young's modulus times its
                                       // thickness [N/m] (Poisson's ratio: the lattice's,
                                       // laws/membrane_law.hpp)
  // the two end rings (0: the low end along the axis, 1: the high end), tied to the
  // platens; each ring's nodes in the order that turns counter-clockwise about its cap's
  // outward normal, so that (centroid, ring[k], ring[k + 1]) is an outward cap triangle
  std::array<std::vector<Index>, 2> endRing;

  std::size_t size() const { return node.size(); }
};

}  // namespace demcrete
