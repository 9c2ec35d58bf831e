#pragma once
// A closed triangle mesh (model/triangle_mesh.hpp, outward triangles) as a uniform solid:
// its volume, centre of mass and second moments, and whether a point lies inside it.
//
// The integrals come from the divergence theorem: the solid is the signed sum of the
// tetrahedra (o, a, b, c) from a reference point o to each triangle (a, b, c), each of
// volume V_t = (a - o) . ((b - o) x (c - o)) / 6, centroid (o + a + b + c) / 4 and, with
// p = a - o, q = b - o, r = c - o, second moments about o
//   int x_i x_j dV = V_t / 20 (p_i p_j + q_i q_j + r_i r_j + s_i s_j),  s = p + q + r
// (the exact integral of a quadratic over a tetrahedron with a vertex at o). The reference
// point is the centre of the vertices' bounding box, not the origin, so that a mesh far from
// the origin loses no digits to cancellation; the moments are then moved to the centroid by
// the parallel-axis rule. A mesh wound inward gives a negative volume.
#include "core/vec3.hpp"
#include "model/triangle_mesh.hpp"

namespace demcrete {

// the second moments int x_i x_j dV of a solid about a point [m^5]
struct SecondMoments {
  double xx = 0, yy = 0, zz = 0, xy = 0, yz = 0, zx = 0;
};

struct MeshSolid {
  double volume = 0;     // [m^3], negative for a mesh wound inward
  Vec3 centroid;         // [m]
  SecondMoments moment;  // about the centroid [m^5]
};
MeshSolid meshSolid(const TriangleMesh& mesh);

// a.M.a for a vector a
double alongMoment(const SecondMoments& m, const Vec3& a);
// the moment of inertia per unit density about the unit axis a through the point the
// moments are about: int (|x|^2 - (x . a)^2) dV [m^5]
double inertiaAbout(const SecondMoments& m, const Vec3& a);

// the generalised winding number of a closed mesh about p: the triangles' signed solid
// angles seen from p over 4 pi (Van Oosterom and Strackee's formula): 1 inside an outward
// mesh, 0 outside, 1/2 on the surface
double windingNumber(const TriangleMesh& mesh, const Vec3& p);

}  // namespace demcrete
