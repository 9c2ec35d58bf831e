#pragma once
// The fluid's pressure on the membrane (model/membrane.hpp) and the volume it encloses,
// from the nodes' current positions. [SI]
//
// Pressure. p is the pressure of the fluid outside the membrane, positive in compression:
// p > 0 pushes the membrane inward, p < 0 stands for a pressure inside it. A triangle
// (x1, x2, x3), counter-clockwise about its outward unit normal n, of area A, takes
//   F = -p A n = -(p / 2) (x2 - x1) x (x3 - x1),
// a third of it on each of its three nodes (F (1 / 3), the same bits on each). Over a
// closed surface the triangles' A n sum to zero, so the resultant vanishes; on an interior
// node (a closed fan of triangles) the force is -p dV/dx of that node, the fan's
// x_i x (x_j - x_k) terms cancelling.
//
// Volume. The membrane is open; the two end caps close it: each cap is the fan of triangles
// (centroid, ring[k], ring[k + 1]) over its end ring (Membrane::endRing, in the cap's
// outward order), the centroid being the mean of the ring's current positions. The caps are
// computed here, on the fly, and never stored as membrane triangles. Over that closed,
// outward surface the divergence theorem gives
//   V = (1 / 6) sum over triangles of x1 . (x2 x x3),
// with the positions taken from the mean of the two caps' centroids (the sum does not
// depend on the origin; one near the surface keeps the rounding small).
//
// Every sum runs in a fixed order (triangles in the membrane's order, caps ring by ring), on
// one thread: the same positions give the same bits.
#include <array>
#include <span>
#include <vector>

#include "model/membrane.hpp"

namespace demcrete {

// the fluid's force on triangle (x1, x2, x3), counter-clockwise about its outward normal,
// at outside pressure p [Pa]: -p A n [N]
inline Vec3 trianglePressureForce(double p, const Vec3& x1, const Vec3& x2, const Vec3& x3) {
  return cross(x2 - x1, x3 - x1) * (-0.5 * p);
}

// adds to `force` (one per node) each triangle's third of its pressure force at outside
// pressure p [Pa], triangle after triangle
void addPressureForces(const Membrane& membrane, std::span<const Vec3> position, double p,
                       std::span<Vec3> force);

// the mean of an end ring's current positions [m]
Vec3 ringCentroid(const Membrane& membrane, int end, std::span<const Vec3> position);

// the caps' fan triangles as positions (centroid, ring[k], ring[k + 1]), outward, the low
// end's cap first
std::vector<std::array<Vec3, 3>> endCapTriangles(const Membrane& membrane,
                                                 std::span<const Vec3> position);

// the volume enclosed by the membrane and its two caps [m^3]
double enclosedVolume(const Membrane& membrane, std::span<const Vec3> position);

}  // namespace demcrete
