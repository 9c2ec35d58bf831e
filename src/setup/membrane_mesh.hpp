#pragma once
// The membrane around a cylinder (model/membrane.hpp): a structured triangulation of the
// cylinder's lateral surface, its nodes on the cylinder.
//
// Lattice. m + 1 rings of n nodes around the axis, n = round(2 pi R / s) for a spacing s
// (at least 3), the rings h = H / m apart from one end of the height H to the other. Ring j
// is turned by j pi / n (half a node spacing from the ring below), so that each band between
// two rings is an antiprism band of 2 n triangles: "up" triangles (b_k, b_k+1, t_k) and
// "down" ones (t_k, b_k+1, t_k+1), b the lower ring, t the upper one. The hoop edges are the
// chords c = 2 R sin(pi / n); a diagonal edge joins two nodes pi / n apart in angle on
// adjacent rings, d^2 = 4 R^2 sin^2(pi / 2n) + h^2. The ideal ring spacing h0 makes every
// triangle equilateral (d = c): h0^2 = c^2 - 4 R^2 sin^2(pi / 2n), about (sqrt(3) / 2) c;
// m = round(H / h0) (at least 1), so that h / h0 - 1 lies within +-1 / (2 m): that is the
// lattice's departure from equilateral, whose effect on the stiffness
// laws/membrane_law.hpp states.
//
// Volume. The surface closed by its two planar end caps (regular n-gons) is a stack of m
// antiprism bands, each a prismatoid (all its vertices in two parallel planes), whose volume
// the prismatoid formula gives exactly: V_band = h / 6 (A_0 + 4 A_mid + A_1), with
// A_0 = A_1 = (n / 2) R^2 sin(2 pi / n) the rings' n-gons and A_mid the regular 2n-gon at
// mid-height through the diagonals' midpoints, circumradius R cos(pi / 2n):
// A_mid = n R^2 cos^2(pi / 2n) sin(pi / n). So
//   V = H n R^2 sin(pi / n) (1 + 2 cos(pi / n)) / 3 = pi R^2 H f(n),
//   f(n) = n sin(pi / n) (1 + 2 cos(pi / n)) / (3 pi) = 1 - pi^2 / (2 n^2) + O(n^-4),
// against (n / 2 pi) sin(2 pi / n) = 1 - 2 pi^2 / (3 n^2) for the prism on the same n-gon
// (unstaggered rings): the staggered bands bulge out between the rings, three quarters of
// the prism's deficit remain. The same f(n) scales the pressure's radial force on a ring
// (boundary/membrane_pressure.hpp): p 2 pi R h f(n) = p dV/dR over a ring's share.
#include "model/membrane.hpp"

namespace demcrete {

// the lattice that cylindricalMembrane lays on a cylinder
struct CylindricalLattice {
  int around = 0;           // n: nodes per ring
  int intervals = 0;        // m: ring intervals over the height (m + 1 rings)
  double ringSpacing = 0;   // h = H / m [m]
  double idealSpacing = 0;  // h0: the ring spacing of equilateral triangles [m]
  double chord = 0;         // c = 2 R sin(pi / n): the hoop edges' length [m]
};

// n, m and the lengths for a cylinder of `radius` and `height` at node `spacing` (all
// positive; throws std::invalid_argument otherwise)
CylindricalLattice cylindricalLattice(double radius, double height, double spacing);

// f(n) above: the staggered lattice's enclosed volume over pi R^2 H [-]
double staggeredVolumeFactor(int around);

// The membrane on the lateral surface of the cylinder of `radius` and `height` whose axis
// is coordinate axis `axis` (0, 1, 2) through `centre` (the cylinder's mid-height point), at
// node `spacing`, with sheet stiffness `stiffness` = E_m t [N/m]. Node ids run ring by ring
// from the low end (ring j, node k: j n + k, at angle (2 k + j) pi / n from the axis after
// `axis` in x, y, z order, counter-clockwise about the axis); triangles band by band,
// outward; the links are the triangles' edges, sorted; the node radius is half the shortest
// edge, so that no two node spheres overlap. Throws std::invalid_argument for a non-positive
// size or stiffness or an axis other than 0, 1, 2.
Membrane cylindricalMembrane(double radius, double height, int axis, Vec3 centre, double spacing,
                             double stiffness);

}  // namespace demcrete
