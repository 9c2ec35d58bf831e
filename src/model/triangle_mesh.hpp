#pragma once
// TriangleMesh: a rigid surface made of triangles (read from an STL file, setup/stl_file.hpp),
// and its MeshTopology: the edges and who lies on what, derived once from the triangles
// (detect/mesh_topology.hpp) and unchanged when the mesh moves, since only the vertex
// positions do. Data only.
#include <array>
#include <vector>

#include "core/vec3.hpp"
#include "model/interactions.hpp"

namespace demcrete {

struct TriangleMesh {
  std::vector<Vec3> vertex;                    // positions [m]
  std::vector<std::array<Index, 3>> triangle;  // vertex ids, counter-clockwise about the
                                               // triangle's normal (outward for a closed
                                               // surface that is consistently oriented)
};

// ids of a set of items per owner: entries[offsets[i] .. offsets[i+1]) belong to owner i,
// in increasing id
struct MeshAdjacency {
  std::vector<Index> offsets;
  std::vector<Index> entries;
};

struct MeshTopology {
  // unique vertex pairs (a < b), sorted by (a, b): an edge's id is its place here
  std::vector<std::array<Index, 2>> edge;
  // triangleEdge[t][k]: the edge from triangle t's vertex k to its vertex k + 1 (mod 3)
  std::vector<std::array<Index, 3>> triangleEdge;
  MeshAdjacency edgeTriangles;    // edge -> the triangles on it
  MeshAdjacency vertexTriangles;  // vertex -> the triangles around it
};

}  // namespace demcrete
