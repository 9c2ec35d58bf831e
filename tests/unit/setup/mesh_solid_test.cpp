// A closed mesh as a uniform solid (setup/mesh_solid.hpp), by hand: a box of 2 x 3 x 4 m far
// from the origin has volume 24, its centre as centroid and the moments of a box about it
// (int x^2 dV = V a^2 / 12, no products); a box turned by a rotation has the turned
// moments; an inward mesh has the opposite volume; the winding number is 1 inside, 0
// outside.
#include <gtest/gtest.h>

#include "../detect/mesh_shapes.hpp"
#include "core/quaternion.hpp"
#include "setup/mesh_solid.hpp"

namespace demcrete {
namespace {

// the unit cube scaled to a x b x c and moved to `at` (its low corner)
TriangleMesh box(double a, double b, double c, const Vec3& at) {
  TriangleMesh m = test::unitCube();
  for (Vec3& v : m.vertex) v = Vec3{a * v.x, b * v.y, c * v.z} + at;
  return m;
}

TEST(MeshSolid, ABoxHasItsVolumeCentroidAndMomentsByHand) {
  const MeshSolid s = meshSolid(box(2, 3, 4, {100, -50, 7}));
  EXPECT_NEAR(s.volume, 24, 1e-12);
  EXPECT_NEAR(s.centroid.x, 101, 1e-12);
  EXPECT_NEAR(s.centroid.y, -48.5, 1e-12);
  EXPECT_NEAR(s.centroid.z, 9, 1e-12);
  // int x^2 dV = V a^2 / 12 about the centre
  EXPECT_NEAR(s.moment.xx, 24 * 4 / 12.0, 1e-9);
  EXPECT_NEAR(s.moment.yy, 24 * 9 / 12.0, 1e-9);
  EXPECT_NEAR(s.moment.zz, 24 * 16 / 12.0, 1e-9);
  EXPECT_NEAR(s.moment.xy, 0, 1e-9);
  EXPECT_NEAR(s.moment.yz, 0, 1e-9);
  EXPECT_NEAR(s.moment.zx, 0, 1e-9);
  // the inertia about z per unit density: V (a^2 + b^2) / 12 = 26
  EXPECT_NEAR(inertiaAbout(s.moment, {0, 0, 1}), 26, 1e-9);
  // about the body diagonal of a cube all axes are alike: V a^2 / 6
  const MeshSolid cube = meshSolid(box(2, 2, 2, {0, 0, 0}));
  const double r = 1 / std::sqrt(3.0);
  EXPECT_NEAR(inertiaAbout(cube.moment, {r, r, r}), 8 * 4 / 6.0, 1e-12);
}

TEST(MeshSolid, ATurnedBoxHasTheTurnedMoments) {
  TriangleMesh m = box(2, 3, 4, {-1, -1.5, -2});  // centred at the origin
  const Quaternion q = rotationQuaternion({0.3, -0.7, 0.2});
  const auto rows = rotationRows(q);
  for (Vec3& v : m.vertex) v = {dot(rows[0], v), dot(rows[1], v), dot(rows[2], v)};
  const MeshSolid s = meshSolid(m);
  EXPECT_NEAR(s.volume, 24, 1e-12);
  EXPECT_NEAR(norm(s.centroid), 0, 1e-12);
  // the box's own z axis, turned: the inertia about it is still 26, and about its x 50
  const Vec3 z{rows[0].z, rows[1].z, rows[2].z}, x{rows[0].x, rows[1].x, rows[2].x};
  EXPECT_NEAR(inertiaAbout(s.moment, z), 26, 1e-9);
  EXPECT_NEAR(inertiaAbout(s.moment, x), 24 * (9 + 16) / 12.0, 1e-9);
}

TEST(MeshSolid, AnInwardMeshHasTheOppositeVolume) {
  TriangleMesh m = box(1, 1, 1, {0, 0, 0});
  for (auto& t : m.triangle) std::swap(t[1], t[2]);
  EXPECT_NEAR(meshSolid(m).volume, -1, 1e-15);
}

TEST(MeshSolid, TheWindingNumberIsOneInsideAndZeroOutside) {
  const TriangleMesh m = box(2, 3, 4, {100, -50, 7});
  EXPECT_NEAR(windingNumber(m, {101, -48.5, 9}), 1, 1e-12);
  EXPECT_NEAR(windingNumber(m, {100.01, -49.99, 10.99}), 1, 1e-9);
  EXPECT_NEAR(windingNumber(m, {99.99, -48.5, 9}), 0, 1e-9);
  EXPECT_NEAR(windingNumber(m, {0, 0, 0}), 0, 1e-12);
}

}  // namespace
}  // namespace demcrete
