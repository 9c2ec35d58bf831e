// Mesh topology (edges, incidences, closedness) and the binned sphere-triangle candidates,
// which must equal an all-pairs search exactly, in order.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "detect/mesh_contact.hpp"
#include "detect/mesh_grid.hpp"
#include "detect/mesh_topology.hpp"
#include "mesh_shapes.hpp"

namespace demcrete {
namespace {

TEST(MeshTopology, TheCubesEdgesAndIncidences) {
  const TriangleMesh cube = test::unitCube();
  const MeshTopology t = meshTopology(cube);
  // 12 cube edges and a diagonal per face
  ASSERT_EQ(t.edge.size(), 18u);
  for (std::size_t e = 0; e + 1 < t.edge.size(); ++e) {
    EXPECT_LT(t.edge[e][0], t.edge[e][1]);
    EXPECT_LT(t.edge[e], t.edge[e + 1]);
  }
  for (std::size_t e = 0; e < t.edge.size(); ++e)
    EXPECT_EQ(t.edgeTriangles.offsets[e + 1] - t.edgeTriangles.offsets[e], 2u);
  // each triangle's edge k joins its vertices k and k + 1
  for (std::size_t tri = 0; tri < cube.triangle.size(); ++tri)
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = t.edge[t.triangleEdge[tri][k]];
      const Index u = cube.triangle[tri][k], v = cube.triangle[tri][(k + 1) % 3];
      EXPECT_EQ(a, std::min(u, v));
      EXPECT_EQ(b, std::max(u, v));
    }
  // every face is split along a diagonal from its first corner: vertex 0 (the origin) is on
  // both triangles of each of its 3 faces, vertex 1 on 1 + 1 + 2; 36 corners in all
  EXPECT_EQ(t.vertexTriangles.offsets.back(), 36u);
  const std::vector<Index> atOrigin(
      t.vertexTriangles.entries.begin(),
      t.vertexTriangles.entries.begin() + t.vertexTriangles.offsets[1]);
  EXPECT_EQ(atOrigin, (std::vector<Index>{0, 1, 4, 5, 8, 9}));
  EXPECT_EQ(t.vertexTriangles.offsets[2] - t.vertexTriangles.offsets[1], 4u);
}

TEST(MeshTopology, ClosedOnlyWithEveryEdgeOnTwoOppositeTriangles) {
  TriangleMesh cube = test::unitCube();
  EXPECT_TRUE(isClosed(cube));
  EXPECT_TRUE(isClosed(test::uvSphere(1, 20, 26)));
  EXPECT_FALSE(isClosed(test::flatSquare()));
  // a flipped triangle: every edge on two, but one pair runs the same way
  TriangleMesh flipped = cube;
  std::swap(flipped.triangle[3][0], flipped.triangle[3][1]);
  EXPECT_FALSE(isClosed(flipped));
  // a triangle removed
  cube.triangle.pop_back();
  EXPECT_FALSE(isClosed(cube));
  EXPECT_FALSE(isClosed(TriangleMesh{}));
}

// every (sphere, triangle) with a gap at most skin, by testing all pairs
std::vector<SphereTriangle> allPairs(const std::vector<Vec3>& position,
                                     const std::vector<double>& radius, const TriangleMesh& mesh,
                                     double skin) {
  std::vector<SphereTriangle> found;
  for (std::size_t s = 0; s < position.size(); ++s)
    for (std::size_t t = 0; t < mesh.triangle.size(); ++t)
      if (distanceToTriangle(position[s], mesh, Index(t)) - radius[s] <= skin)
        found.push_back({Index(s), Index(t)});
  return found;
}

TEST(MeshGrid, CandidatesEqualAnAllPairsSearch) {
  // a sphere of 988 triangles and 2000 spheres around and inside its surface
  constexpr int rings = 20, sectors = 26, spheres = 2000;
  constexpr double meshRadius = 1.0, skin = 0.05;
  const TriangleMesh mesh = test::uvSphere(meshRadius, rings, sectors);
  ASSERT_EQ(mesh.triangle.size(), 988u);
  Random random(3);
  std::vector<Vec3> position;
  std::vector<double> radius;
  for (int i = 0; i < spheres; ++i) {
    position.push_back(
        {random.uniform(-1.3, 1.3), random.uniform(-1.3, 1.3), random.uniform(-1.3, 1.3)});
    radius.push_back(random.uniform(0.02, 0.08));
  }
  const std::vector<SphereTriangle> expected = allPairs(position, radius, mesh, skin);
  ASSERT_GT(expected.size(), 1000u);  // not a vacuous comparison
  EXPECT_EQ(sphereTriangleCandidates(position, radius, mesh, skin), expected);
  // a grid built with more reach than needed finds the same
  const MeshGrid wide(mesh, 0.5);
  EXPECT_EQ(wide.candidates(position, radius, skin), expected);
  // and a mesh moved as a rigid body: its candidates follow it
  const double a = 0.3;
  const std::array<Vec3, 3> turn{Vec3{std::cos(a), -std::sin(a), 0},
                                 Vec3{std::sin(a), std::cos(a), 0}, Vec3{0, 0, 1}};
  TriangleMesh moved = mesh;
  moved.vertex = placedVertices(mesh.vertex, turn, {0.2, -0.1, 0.05});
  EXPECT_EQ(sphereTriangleCandidates(position, radius, moved, skin),
            allPairs(position, radius, moved, skin));
}

TEST(MeshGrid, AFlatWallAndSpheresOnItsPlane) {
  // a wall of 2 x 50 x 50 triangles in z = 0, spheres on and near it and beyond its border
  constexpr int n = 50;
  TriangleMesh wall;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) wall.vertex.push_back({double(i) / n, double(j) / n, 0});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Index v = Index(i * (n + 1) + j);
      wall.triangle.push_back({v, v + n + 1, v + n + 2});
      wall.triangle.push_back({v, v + n + 2, v + 1});
    }
  Random random(5);
  std::vector<Vec3> position;
  std::vector<double> radius;
  for (int k = 0; k < 1000; ++k) {
    position.push_back(
        {random.uniform(-0.1, 1.1), random.uniform(-0.1, 1.1), random.uniform(-0.05, 0.05)});
    radius.push_back(0.01);
  }
  constexpr double skin = 0.005;
  const std::vector<SphereTriangle> expected = allPairs(position, radius, wall, skin);
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_EQ(sphereTriangleCandidates(position, radius, wall, skin), expected);
}

TEST(MeshGrid, RefusesSpheresBeyondItsReach) {
  const TriangleMesh cube = test::unitCube();
  const MeshGrid grid(cube, 0.1);
  EXPECT_NO_THROW(grid.candidates({{0.5, 0.5, 1.05}}, {0.05}, 0.05));
  EXPECT_THROW(grid.candidates({{0.5, 0.5, 1.05}}, {0.06}, 0.05), std::invalid_argument);
  EXPECT_THROW(grid.candidates({{NAN, 0.5, 1.05}}, {0.05}, 0.05), std::runtime_error);
}

TEST(MeshGrid, PlacedVerticesTurnThenShift) {
  // a quarter turn about z takes x to y
  const std::array<Vec3, 3> quarter{Vec3{0, -1, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}};
  const std::vector<Vec3> v = placedVertices({{1, 0, 0}, {0, 2, 3}}, quarter, {10, 20, 30});
  EXPECT_EQ(v[0], (Vec3{10, 21, 30}));
  EXPECT_EQ(v[1], (Vec3{8, 20, 33}));
}

}  // namespace
}  // namespace demcrete
