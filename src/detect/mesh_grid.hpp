#pragma once
// MeshGrid: a mesh's triangles binned in a uniform cell grid, each into every cell its
// bounding box meets once grown by `reach`, so that the triangles within reach of a point
// all lie in the point's cell. Sphere-triangle candidates come from a sphere's one cell, with
// no duplicates and no all-pairs search. A mesh at rest is binned once; a moving one is
// binned again (from its vertices placed in the world, `placedVertices`) once it has moved
// so far that a candidate list built from the old binning could miss a triangle: the caller
// tracks that with its skin, like the sphere contacts of detect/contact_detection.hpp.
// Deterministic: candidates sorted by (sphere, triangle), the same on every run.
#include <array>
#include <compare>
#include <vector>

#include "core/vec3.hpp"
#include "model/triangle_mesh.hpp"

namespace demcrete {

struct SphereTriangle {
  Index sphere, triangle;
  auto operator<=>(const SphereTriangle&) const = default;
};

class MeshGrid {
 public:
  // reach [m]: the farthest a sphere's centre may be from a triangle it is to find, at least
  // the largest radius + the skin of any later `candidates` call. The grid refers to the
  // mesh, which must outlive it; once the vertices move, build a new grid.
  MeshGrid(const TriangleMesh& mesh, double reach);

  // every (sphere, triangle) whose gap, distance from the centre to the triangle minus the
  // radius, is at most skin [m], sorted; throws std::invalid_argument when a sphere's
  // radius + skin exceeds the reach, std::runtime_error for a non-finite position
  std::vector<SphereTriangle> candidates(const std::vector<Vec3>& position,
                                         const std::vector<double>& radius, double skin) const;

  // the grid of a copy of its mesh (the same vertices and triangles, at another address)
  void refer(const TriangleMesh& mesh) { mesh_ = &mesh; }

  double reach() const { return reach_; }
  std::size_t cellCount() const { return start_.size() - 1; }

 private:
  long cellAlong(double v, int axis) const;

  const TriangleMesh* mesh_;
  double reach_;
  Vec3 lo_, hi_;     // the grid's box: the mesh's bounding box grown by the reach
  double cell_ = 0;  // the cells' edge [m]
  std::array<long, 3> count_{};
  std::vector<Index> start_, triangles_;  // cell c holds triangles_[start_[c] .. start_[c+1])
};

// the same candidates as MeshGrid(mesh, skin + largest radius).candidates(...)
std::vector<SphereTriangle> sphereTriangleCandidates(const std::vector<Vec3>& position,
                                                     const std::vector<double>& radius,
                                                     const TriangleMesh& mesh, double skin);

// a body's vertices in the world: rotation (the matrix's rows: x' = R x) then translation
std::vector<Vec3> placedVertices(const std::vector<Vec3>& local,
                                 const std::array<Vec3, 3>& rotationRows, const Vec3& translation);

}  // namespace demcrete
