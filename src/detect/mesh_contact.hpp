#pragma once
// Sphere-mesh contact geometry: the point of a triangle mesh nearest a sphere's centre, per
// touching feature, with the rule that gives a flat or smooth surface one contact however
// many triangles meet under the sphere.
//
// Each candidate triangle's closest point lies on a feature of it: its face (the open
// interior), one of its edges, or one of its vertices. A point within
// `featureTolerance` x (the triangle's longest edge) of an edge counts as on the edge, and
// within that of a vertex as on the vertex, so that a sphere centred over a shared edge or
// vertex finds the same feature from every triangle there, whatever the rounding.
//
// The rule, on the features found for one sphere among its candidates within `maxGap`:
//   - every face contact is kept;
//   - an edge contact is kept once per edge, and only if no triangle on that edge has a
//     face contact with the sphere;
//   - a vertex contact is kept once per vertex, and only if no triangle around that vertex
//     has a face contact, nor an edge contact on an edge through that vertex.
//   - an edge or vertex contact is kept only when the centre lies in that feature's own
//     region: c - point points into none of the triangles on the edge (their in-plane
//     directions away from it), or along none of the edges from the vertex (within the
//     tolerance): a flat mesh's edge beside the face under a sphere, reached from the side,
//     is not where the surface is nearest, and would push the sphere sideways.
// So a sphere over the shared edge of two coplanar triangles gets one contact (an edge
// contact with the plane's normal, not two face contacts), one over a vertex of a flat fan
// gets one, one beyond a convex ridge gets one edge contact along the bisector, and one in a
// concave corner gets a face contact per wall. Without the rule (facet walls in YADE,
// LIGGGHTS' early meshes) the sphere would be pushed two or three times at a seam.
//
// History (shear, moment) is kept per feature: a contact's key is its MeshFeature (kind and
// the face's triangle id, the edge id of detect/mesh_topology.hpp, or the vertex id), the
// same from step to step while the sphere touches that feature. A sphere sliding from a
// face across an edge onto the next face changes key, and its history starts again.
#include <compare>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "model/triangle_mesh.hpp"

namespace demcrete {

// a point within this fraction of a triangle's longest edge from an edge (or a vertex) is on
// that edge (or vertex) [-]: far above the rounding of the region tests (~1e-15), far below
// any contact geometry that matters
constexpr double featureTolerance = 1e-9;

enum class MeshFeatureKind : std::uint8_t { face, edge, vertex };

struct MeshFeature {
  MeshFeatureKind kind = MeshFeatureKind::face;
  Index id = 0;  // triangle id (face), edge id (edge), vertex id (vertex)
  auto operator<=>(const MeshFeature&) const = default;
};

// where a triangle's closest point lies, in the triangle's own numbering: its face, its
// edge k (from its vertex k to vertex k + 1 mod 3), or its vertex k
struct TriangleClosestPoint {
  Vec3 point;
  MeshFeatureKind kind = MeshFeatureKind::face;
  int local = 0;  // k for an edge or a vertex, 0 for the face
};

// the point of triangle (v0, v1, v2) nearest p and its feature; the triangle must not be
// degenerate
TriangleClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& v0, const Vec3& v1,
                                            const Vec3& v2);

// the distance from p to triangle t of the mesh
double distanceToTriangle(const Vec3& p, const TriangleMesh& mesh, Index t);

struct MeshContact {
  MeshFeature feature;  // the history key
  Index triangle = 0;   // the lowest-id candidate triangle on which the feature was found
  Vec3 point;           // on the mesh [m]
  Vec3 normal;          // unit, from the sphere's centre toward `point`; for a centre on the
                        // surface (distance at most featureTolerance x radius), minus the
                        // triangle's normal (into the mesh, for a sphere on its front side)
  double distance = 0;  // |point - centre| [m]: the gap is distance - radius
};

// The contacts of one sphere with a mesh, after the rule above, sorted by feature.
// `candidates`: the triangle ids to test (each at most once, e.g. from detect/mesh_grid.hpp);
// a feature is found only when its gap, distance - radius, is at most maxGap [m].
std::vector<MeshContact> sphereMeshContacts(const TriangleMesh& mesh, const MeshTopology& topology,
                                            const Vec3& centre, double radius,
                                            std::span<const Index> candidates, double maxGap);

// the same into `contacts`, with the working lists in `scratch`: no allocation once both
// have grown to the largest size they need (the time loop's form)
struct MeshContactScratch {
  std::vector<MeshContact> found, kept;
};
void sphereMeshContacts(const TriangleMesh& mesh, const MeshTopology& topology, const Vec3& centre,
                        double radius, std::span<const Index> candidates, double maxGap,
                        MeshContactScratch& scratch, std::vector<MeshContact>& contacts);

}  // namespace demcrete
