#pragma once
// BodyMesh: the triangle mesh of a mesh body (model/body.hpp, BodyShape::mesh) as the time
// loop uses it: its triangles in the body's frame, their topology, the vertices placed in
// the world at the body's pose (refreshed only when the pose changed), and the triangles
// binned in a MeshGrid at the pose of the last contact detection that saw the body move.
//
// A mesh body's contacts are keyed by (sphere, body, feature): every face, edge and vertex
// of the triangles within the skin of the sphere at the last detection is a slot, faces
// first (kind, then id: meshFeatureKey keeps MeshFeature's order), so that the candidate
// triangles of a sphere are the ids of its face slots. Each step the seam rule
// (detect/mesh_contact.hpp) picks the features that touch; the other slots carry nothing.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/quaternion.hpp"
#include "detect/mesh_contact.hpp"
#include "detect/mesh_grid.hpp"
#include "model/body.hpp"
#include "model/triangle_mesh.hpp"

namespace demcrete {

class BodyMesh {
 public:
  explicit BodyMesh(TriangleMesh local);
  BodyMesh(const BodyMesh& other);
  BodyMesh(BodyMesh&& other) noexcept;
  BodyMesh& operator=(const BodyMesh& other);
  BodyMesh& operator=(BodyMesh&& other) noexcept;
  ~BodyMesh() = default;

  const TriangleMesh& local() const { return local_; }
  const MeshTopology& topology() const { return topology_; }
  // the vertices at the pose of the last place() (the triangles are local's)
  const TriangleMesh& placed() const { return placed_; }

  // the vertices at the body's pose: x = position + R(orientation) x_local, recomputed only
  // when the pose differs from the last one placed (a function of the pose alone: the same
  // bits whatever the history)
  void place(const Body& body);
  // the binning for candidates within `reach` of a centre, at the pose last placed: binned
  // again only when that pose or the reach changed since the last binning
  const MeshGrid& grid(double reach);

 private:
  TriangleMesh local_;
  MeshTopology topology_;
  TriangleMesh placed_;
  bool isPlaced_ = false;
  Vec3 placedPosition_;
  Quaternion placedOrientation_;
  std::optional<MeshGrid> grid_;
  bool binnedHere_ = false;  // the grid was binned at the pose last placed
};

// a mesh feature as the third field of a body contact's key, in MeshFeature's order
constexpr std::uint64_t meshFeatureKey(const MeshFeature& f) {
  return (std::uint64_t(f.kind) << 32) | f.id;
}
constexpr MeshFeature meshFeatureOf(std::uint64_t key) {
  return {MeshFeatureKind(key >> 32), Index(key & 0xffffffffu)};
}
// whether the key names a face, edge or vertex of this mesh
bool validFeature(const BodyMesh& mesh, std::uint64_t key);

// the triangle that a feature's force is drawn on: a face's own, an edge's or a vertex's
// lowest-id triangle
Index featureTriangle(const BodyMesh& mesh, const MeshFeature& f);

// the slots of one sphere with one mesh, sorted: every face, edge and vertex of the
// candidate triangles (sorted, each once), into `keys` (cleared first)
void featureSlots(const BodyMesh& mesh, std::span<const Index> triangles,
                  std::vector<std::uint64_t>& keys);

}  // namespace demcrete
