#pragma once
// A triangle mesh for ParaView: its vertices as points, its triangles as polygon cells, and
// per triangle the force the spheres exert on it (cell array "force" [N]) and its unit
// normal ("normal", from the vertex order). The caller writes it (VtkPolyData::write), beside
// the spheres' file of the same snapshot.
#include <vector>

#include "model/triangle_mesh.hpp"
#include "record/vtk_polydata.hpp"

namespace demcrete {

// triangleForce: one per triangle (throws std::invalid_argument otherwise)
VtkPolyData meshPolyData(const TriangleMesh& mesh, const std::vector<Vec3>& triangleForce);

}  // namespace demcrete
