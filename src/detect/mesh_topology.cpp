#include "detect/mesh_topology.hpp"

#include <algorithm>
#include <tuple>

namespace demcrete {

namespace {

// counting sort of (owner, item) entries into CSR, items kept in increasing order
MeshAdjacency adjacency(std::size_t owners, const std::vector<std::array<Index, 2>>& ownerItem) {
  MeshAdjacency a;
  a.offsets.assign(owners + 1, 0);
  for (const auto& [owner, item] : ownerItem) ++a.offsets[owner + 1];
  for (std::size_t i = 1; i < a.offsets.size(); ++i) a.offsets[i] += a.offsets[i - 1];
  a.entries.resize(ownerItem.size());
  std::vector<Index> fill(a.offsets.begin(), a.offsets.end() - 1);
  // the pairs come in increasing item order, so each owner's items stay sorted
  for (const auto& [owner, item] : ownerItem) a.entries[fill[owner]++] = item;
  return a;
}

// whether triangle t runs from vertex `from` to vertex `to` along one of its edges
bool runsAlong(const std::array<Index, 3>& t, Index from, Index to) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == from && t[(k + 1) % 3] == to) return true;
  return false;
}

}  // namespace

MeshTopology meshTopology(const TriangleMesh& mesh) {
  MeshTopology topology;
  const std::size_t n = mesh.triangle.size();

  // every triangle side as (low vertex, high vertex, triangle, side), sorted: runs of equal
  // vertex pairs are the edges, numbered in (a, b) order
  std::vector<std::tuple<Index, Index, Index, int>> sides;
  sides.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const Index u = mesh.triangle[t][k], v = mesh.triangle[t][(k + 1) % 3];
      sides.emplace_back(std::min(u, v), std::max(u, v), Index(t), k);
    }
  std::sort(sides.begin(), sides.end());
  topology.triangleEdge.resize(n);
  std::vector<std::array<Index, 2>> edgeTriangle;
  edgeTriangle.reserve(sides.size());
  for (const auto& [a, b, t, k] : sides) {
    if (topology.edge.empty() || topology.edge.back() != std::array<Index, 2>{a, b})
      topology.edge.push_back({a, b});
    const Index e = Index(topology.edge.size() - 1);
    topology.triangleEdge[t][k] = e;
    edgeTriangle.push_back({e, t});
  }
  topology.edgeTriangles = adjacency(topology.edge.size(), edgeTriangle);

  // vertex -> triangles, visited in triangle order
  std::vector<std::array<Index, 2>> vertexTriangle;
  vertexTriangle.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) vertexTriangle.push_back({mesh.triangle[t][k], Index(t)});
  topology.vertexTriangles = adjacency(mesh.vertex.size(), vertexTriangle);
  return topology;
}

std::optional<Index> firstOpenEdge(const TriangleMesh& mesh, const MeshTopology& topology) {
  const MeshAdjacency& on = topology.edgeTriangles;
  for (std::size_t e = 0; e < topology.edge.size(); ++e) {
    if (on.offsets[e + 1] - on.offsets[e] != 2) return Index(e);
    const auto [a, b] = topology.edge[e];
    const auto& first = mesh.triangle[on.entries[on.offsets[e]]];
    const auto& second = mesh.triangle[on.entries[on.offsets[e] + 1]];
    if (runsAlong(first, a, b) == runsAlong(second, a, b)) return Index(e);
  }
  return std::nullopt;
}

bool isClosed(const TriangleMesh& mesh, const MeshTopology& topology) {
  return !mesh.triangle.empty() && !firstOpenEdge(mesh, topology);
}

bool isClosed(const TriangleMesh& mesh) { return isClosed(mesh, meshTopology(mesh)); }

}  // namespace demcrete
