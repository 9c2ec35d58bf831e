#include "detect/body_mesh.hpp"

#include <algorithm>
#include <utility>

#include "detect/mesh_topology.hpp"

namespace demcrete {

BodyMesh::BodyMesh(TriangleMesh local)
    : local_(std::move(local)), topology_(meshTopology(local_)), placed_(local_) {}

// a copy's grid refers to the copy's vertices
BodyMesh::BodyMesh(const BodyMesh& other)
    : local_(other.local_),
      topology_(other.topology_),
      placed_(other.placed_),
      isPlaced_(other.isPlaced_),
      placedPosition_(other.placedPosition_),
      placedOrientation_(other.placedOrientation_),
      grid_(other.grid_),
      binnedHere_(other.binnedHere_) {
  if (grid_) grid_->refer(placed_);
}

BodyMesh::BodyMesh(BodyMesh&& other) noexcept
    : local_(std::move(other.local_)),
      topology_(std::move(other.topology_)),
      placed_(std::move(other.placed_)),
      isPlaced_(other.isPlaced_),
      placedPosition_(other.placedPosition_),
      placedOrientation_(other.placedOrientation_),
      grid_(std::move(other.grid_)),
      binnedHere_(other.binnedHere_) {
  if (grid_) grid_->refer(placed_);
}

BodyMesh& BodyMesh::operator=(const BodyMesh& other) {
  if (this != &other) *this = BodyMesh(other);
  return *this;
}

BodyMesh& BodyMesh::operator=(BodyMesh&& other) noexcept {
  local_ = std::move(other.local_);
  topology_ = std::move(other.topology_);
  placed_ = std::move(other.placed_);
  isPlaced_ = other.isPlaced_;
  placedPosition_ = other.placedPosition_;
  placedOrientation_ = other.placedOrientation_;
  grid_ = std::move(other.grid_);
  binnedHere_ = other.binnedHere_;
  if (grid_) grid_->refer(placed_);
  return *this;
}

void BodyMesh::place(const Body& body) {
  if (isPlaced_ && body.position == placedPosition_ && body.orientation == placedOrientation_)
    return;
  const std::array<Vec3, 3> rows = rotationRows(body.orientation);
  for (std::size_t v = 0; v < local_.vertex.size(); ++v) {
    const Vec3& x = local_.vertex[v];
    placed_.vertex[v] = Vec3{dot(rows[0], x), dot(rows[1], x), dot(rows[2], x)} + body.position;
  }
  isPlaced_ = true;
  placedPosition_ = body.position;
  placedOrientation_ = body.orientation;
  binnedHere_ = false;
}

const MeshGrid& BodyMesh::grid(double reach) {
  if (!grid_ || !binnedHere_ || grid_->reach() != reach) {
    grid_.emplace(placed_, reach);
    binnedHere_ = true;
  }
  return *grid_;
}

bool validFeature(const BodyMesh& mesh, std::uint64_t key) {
  const MeshFeature f = meshFeatureOf(key);
  switch (f.kind) {
    case MeshFeatureKind::face: return f.id < mesh.local().triangle.size();
    case MeshFeatureKind::edge: return f.id < mesh.topology().edge.size();
    case MeshFeatureKind::vertex: return f.id < mesh.local().vertex.size();
  }
  return false;
}

Index featureTriangle(const BodyMesh& mesh, const MeshFeature& f) {
  const MeshTopology& t = mesh.topology();
  switch (f.kind) {
    case MeshFeatureKind::face: return f.id;
    case MeshFeatureKind::edge: return t.edgeTriangles.entries[t.edgeTriangles.offsets[f.id]];
    case MeshFeatureKind::vertex: return t.vertexTriangles.entries[t.vertexTriangles.offsets[f.id]];
  }
  return 0;
}

void featureSlots(const BodyMesh& mesh, std::span<const Index> triangles,
                  std::vector<std::uint64_t>& keys) {
  keys.clear();
  for (Index t : triangles) {
    keys.push_back(meshFeatureKey({MeshFeatureKind::face, t}));
    for (int k = 0; k < 3; ++k) {
      keys.push_back(meshFeatureKey({MeshFeatureKind::edge, mesh.topology().triangleEdge[t][k]}));
      keys.push_back(meshFeatureKey({MeshFeatureKind::vertex, mesh.local().triangle[t][k]}));
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

}  // namespace demcrete
