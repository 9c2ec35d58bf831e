#pragma once
// The topology of a triangle mesh, built once from its triangles: edges, each triangle's
// edges, the triangles on each edge and around each vertex (model/triangle_mesh.hpp). The
// mesh contact rule (detect/mesh_contact.hpp) names its edge features by these edge ids.
#include <optional>

#include "model/triangle_mesh.hpp"

namespace demcrete {

// every triangle's vertex ids must be below mesh.vertex.size()
MeshTopology meshTopology(const TriangleMesh& mesh);

// the first edge (lowest id) that a closed, consistently oriented surface could not have:
// one not shared by exactly two triangles, or whose two triangles run along it in the same
// direction (their normals then disagree about which side is out); none for a closed mesh
std::optional<Index> firstOpenEdge(const TriangleMesh& mesh, const MeshTopology& topology);

// every edge shared by exactly two triangles, which run along it in opposite directions
bool isClosed(const TriangleMesh& mesh, const MeshTopology& topology);
bool isClosed(const TriangleMesh& mesh);

}  // namespace demcrete
