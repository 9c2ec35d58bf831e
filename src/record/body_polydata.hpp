#pragma once
// A body for ParaView (model/body.hpp): a mesh as its triangles (record/mesh_polydata.hpp:
// "force" per triangle, "normal"), an analytic shape tessellated for display: a plane as a
// rectangle spanning the specimen, a cylinder wall as a tube of `facets` facets (its length,
// or the specimen's extent along its axis when unbounded), a rigid sphere as a UV sphere;
// their cells carry the body's whole force ("force" [N], the same on every cell) and their
// normals. The caller writes it, one file per body and snapshot (protocol/snapshots.hpp).
#include <vector>

#include "model/body.hpp"
#include "model/sample.hpp"
#include "model/triangle_mesh.hpp"
#include "record/vtk_polydata.hpp"

namespace demcrete {

// the facets around a tube or a sphere's parallels; a sphere has half as many parallels
constexpr int bodyDisplayFacets = 32;

// the triangles that show an analytic body over `extent` (the specimen's box)
TriangleMesh analyticBodyTriangles(const Body& body, const Box& extent,
                                   int facets = bodyDisplayFacets);

// an analytic body's display: its triangles, each with the body's force
VtkPolyData analyticBodyPolyData(const Body& body, const Box& extent);

}  // namespace demcrete
