#include "record/mesh_polydata.hpp"

#include <stdexcept>

namespace demcrete {

VtkPolyData meshPolyData(const TriangleMesh& mesh, const std::vector<Vec3>& triangleForce) {
  if (triangleForce.size() != mesh.triangle.size())
    throw std::invalid_argument("meshPolyData: one force per triangle");
  VtkPolyData data(mesh.vertex);
  std::vector<std::array<std::int64_t, 3>> corners;
  std::vector<Vec3> normal;
  corners.reserve(mesh.triangle.size());
  normal.reserve(mesh.triangle.size());
  for (const auto& [a, b, c] : mesh.triangle) {
    corners.push_back({a, b, c});
    const Vec3 n = cross(mesh.vertex[b] - mesh.vertex[a], mesh.vertex[c] - mesh.vertex[a]);
    const double length = norm(n);
    normal.push_back(length > 0 ? n * (1.0 / length) : n);
  }
  data.triangles(corners);
  data.cellArray("force", triangleForce);
  data.cellArray("normal", std::move(normal));
  return data;
}

}  // namespace demcrete
