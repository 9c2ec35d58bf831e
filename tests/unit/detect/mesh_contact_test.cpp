// Sphere-mesh contacts: the closest point of a triangle and its feature, and the rule that
// gives one contact at a seam (shared edge, vertex fan, convex ridge) and one per wall in a
// concave corner, hand-derived on small meshes and a cube.
#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "detect/mesh_contact.hpp"
#include "detect/mesh_topology.hpp"
#include "mesh_shapes.hpp"

namespace demcrete {
namespace {

using test::convexRidge;
using test::flatFan;
using test::flatSquare;
using test::innerCorner;
using test::unitCube;

// near equality of computed geometry [m]
constexpr double tight = 1e-12;

void expectNear(const Vec3& a, const Vec3& b, double tolerance = tight) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// the contacts of a sphere with every triangle of the mesh as candidates
std::vector<MeshContact> contactsWith(const TriangleMesh& mesh, const Vec3& centre, double radius,
                                      double maxGap = 0) {
  std::vector<Index> all(mesh.triangle.size());
  std::iota(all.begin(), all.end(), Index(0));
  return sphereMeshContacts(mesh, meshTopology(mesh), centre, radius, all, maxGap);
}

Index edgeId(const TriangleMesh& mesh, Index a, Index b) {
  const MeshTopology topology = meshTopology(mesh);
  for (std::size_t e = 0; e < topology.edge.size(); ++e)
    if (topology.edge[e] == std::array<Index, 2>{std::min(a, b), std::max(a, b)}) return Index(e);
  ADD_FAILURE() << "no edge " << a << "-" << b;
  return 0;
}

TEST(ClosestPoint, EachRegionOfATriangle) {
  const Vec3 a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  // above the face: the foot of the perpendicular
  TriangleClosestPoint q = closestPointOnTriangle({0.5, 0.5, 3}, a, b, c);
  EXPECT_EQ(q.kind, MeshFeatureKind::face);
  expectNear(q.point, {0.5, 0.5, 0});
  // beyond side 0 (a-b, y < 0): on that side
  q = closestPointOnTriangle({1, -1, 1}, a, b, c);
  EXPECT_EQ(q.kind, MeshFeatureKind::edge);
  EXPECT_EQ(q.local, 0);
  expectNear(q.point, {1, 0, 0});
  // beyond side 1 (b-c, x + y > 2): its middle
  q = closestPointOnTriangle({2, 2, -1}, a, b, c);
  EXPECT_EQ(q.kind, MeshFeatureKind::edge);
  EXPECT_EQ(q.local, 1);
  expectNear(q.point, {1, 1, 0});
  // beyond vertex b, in its region (x > 2, below the side b-c's normal band)
  q = closestPointOnTriangle({3, -0.5, 0.2}, a, b, c);
  EXPECT_EQ(q.kind, MeshFeatureKind::vertex);
  EXPECT_EQ(q.local, 1);
  expectNear(q.point, b);
  // beyond vertex a
  q = closestPointOnTriangle({-1, -2, 0}, a, b, c);
  EXPECT_EQ(q.kind, MeshFeatureKind::vertex);
  EXPECT_EQ(q.local, 0);
  expectNear(q.point, a);
}

TEST(ClosestPoint, NoPointOfTheTriangleIsNearer) {
  // random triangles and points against a dense barycentric sampling of the triangle
  constexpr int cases = 200, samples = 40;
  Random random(11);
  auto point = [&] {
    return Vec3{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
  };
  for (int n = 0; n < cases; ++n) {
    const Vec3 a = point(), b = point(), c = point(), p = 2.0 * point();
    const double found = norm(closestPointOnTriangle(p, a, b, c).point - p);
    double sampled = INFINITY;
    for (int i = 0; i <= samples; ++i)
      for (int j = 0; i + j <= samples; ++j) {
        const Vec3 s = a + (double(i) / samples) * (b - a) + (double(j) / samples) * (c - a);
        sampled = std::min(sampled, norm(s - p));
      }
    EXPECT_LE(found, sampled + tight);
    // and the sampling comes within its spacing of it
    EXPECT_LE(sampled, found + norm(b - a) / samples + norm(c - a) / samples);
  }
}

TEST(MeshContact, OverTheSharedDiagonalOfTwoCoplanarTrianglesIsOneContact) {
  const TriangleMesh square = flatSquare();
  constexpr double height = 0.3, radius = 0.35;
  // on the diagonal, and a hair beside it either way
  for (const Vec3 c : {Vec3{0.5, 0.5, height}, Vec3{0.25, 0.25, height},
                       Vec3{0.5 + 1e-13, 0.5, height}, Vec3{0.7, 0.7 + 1e-13, height}}) {
    const std::vector<MeshContact> contacts = contactsWith(square, c, radius);
    ASSERT_EQ(contacts.size(), 1u) << c.x << " " << c.y;
    expectNear(contacts[0].normal, {0, 0, -1});
    EXPECT_NEAR(contacts[0].distance, height, tight);
  }
  const std::vector<MeshContact> onIt = contactsWith(square, {0.5, 0.5, height}, radius);
  EXPECT_EQ(onIt[0].feature, (MeshFeature{MeshFeatureKind::edge, edgeId(square, 0, 2)}));
}

TEST(MeshContact, OverAFaceNearTheEdgeIsOneFaceContact) {
  const std::vector<MeshContact> contacts = contactsWith(flatSquare(), {0.6, 0.5, 0.3}, 0.35);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, (MeshFeature{MeshFeatureKind::face, 0}));
  expectNear(contacts[0].point, {0.6, 0.5, 0});
  expectNear(contacts[0].normal, {0, 0, -1});
  EXPECT_NEAR(contacts[0].distance, 0.3, tight);
}

TEST(MeshContact, OverTheCentreOfAFlatFanIsOneContact) {
  const TriangleMesh fan = flatFan();
  std::vector<MeshContact> contacts = contactsWith(fan, {0, 0, 0.2}, 0.25);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, (MeshFeature{MeshFeatureKind::vertex, 0}));
  expectNear(contacts[0].normal, {0, 0, -1});
  EXPECT_NEAR(contacts[0].distance, 0.2, tight);
  // over a spoke: one edge contact; between spokes: one face contact
  contacts = contactsWith(fan, {0.3, 0, 0.2}, 0.25);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, (MeshFeature{MeshFeatureKind::edge, edgeId(fan, 0, 1)}));
  expectNear(contacts[0].normal, {0, 0, -1});
  contacts = contactsWith(fan, {0.3, 0.1, 0.2}, 0.25);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, (MeshFeature{MeshFeatureKind::face, 0}));
}

TEST(MeshContact, BeyondAConvexRidgeIsOneEdgeContactAlongTheBisector) {
  const TriangleMesh ridge = convexRidge();
  constexpr double d = 0.2;
  const std::vector<MeshContact> contacts = contactsWith(ridge, {d, 0.5, d}, 0.3, 0.05);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, (MeshFeature{MeshFeatureKind::edge, edgeId(ridge, 1, 2)}));
  expectNear(contacts[0].point, {0, 0.5, 0});
  expectNear(contacts[0].normal, Vec3{-1, 0, -1} * (1 / std::sqrt(2.0)));
  EXPECT_NEAR(contacts[0].distance, d * std::sqrt(2.0), tight);
}

TEST(MeshContact, OverOneFaceOfARidgeTheOtherFacesEdgeYields) {
  // face B's closest point is the ridge, within reach, but face A has a face contact
  const std::vector<MeshContact> contacts = contactsWith(convexRidge(), {-0.1, 0.5, 0.2}, 0.3);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, (MeshFeature{MeshFeatureKind::face, 0}));
  expectNear(contacts[0].normal, {0, 0, -1});
  EXPECT_NEAR(contacts[0].distance, 0.2, tight);
}

TEST(MeshContact, InAConcaveCornerEachWallIsAFaceContact) {
  std::vector<MeshContact> contacts = contactsWith(innerCorner(false), {0.2, 0.5, 0.2}, 0.25);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(contacts[0].feature, (MeshFeature{MeshFeatureKind::face, 1}));  // the floor
  expectNear(contacts[0].normal, {0, 0, -1});
  EXPECT_EQ(contacts[1].feature, (MeshFeature{MeshFeatureKind::face, 2}));  // the wall x = 0
  expectNear(contacts[1].normal, {-1, 0, 0});
  EXPECT_NEAR(contacts[1].distance, 0.2, tight);

  contacts = contactsWith(innerCorner(true), {0.2, 0.3, 0.25}, 0.32);
  ASSERT_EQ(contacts.size(), 3u);
  expectNear(contacts[0].normal, {0, 0, -1});
  EXPECT_NEAR(contacts[0].distance, 0.25, tight);
  expectNear(contacts[1].normal, {-1, 0, 0});
  EXPECT_NEAR(contacts[1].distance, 0.2, tight);
  EXPECT_EQ(contacts[2].feature, (MeshFeature{MeshFeatureKind::face, 5}));  // the wall y = 0
  expectNear(contacts[2].normal, {0, -1, 0});
  EXPECT_NEAR(contacts[2].distance, 0.3, tight);
}

TEST(MeshContact, AroundAClosedCubeEachFeatureIsOneContact) {
  const TriangleMesh cube = unitCube();
  const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0);
  // above the top face, off its diagonal
  std::vector<MeshContact> c = contactsWith(cube, {0.3, 0.6, 1.2}, 0.25);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature.kind, MeshFeatureKind::face);
  expectNear(c[0].normal, {0, 0, -1});
  // over the top face's diagonal
  c = contactsWith(cube, {0.5, 0.5, 1.2}, 0.25);
  ASSERT_EQ(c.size(), 1u);
  expectNear(c[0].normal, {0, 0, -1});
  EXPECT_NEAR(c[0].distance, 0.2, tight);
  // beyond the edge between the top and x+ faces
  c = contactsWith(cube, {1.2, 0.5, 1.2}, 0.3);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, (MeshFeature{MeshFeatureKind::edge, edgeId(cube, 5, 7)}));
  expectNear(c[0].normal, Vec3{-1, 0, -1} * (1 / s2));
  EXPECT_NEAR(c[0].distance, 0.2 * s2, tight);
  // beyond the corner (1, 1, 1): vertex 7, whatever the 6 triangles around it say
  c = contactsWith(cube, {1.2, 1.2, 1.2}, 0.4);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, (MeshFeature{MeshFeatureKind::vertex, 7}));
  expectNear(c[0].normal, Vec3{-1, -1, -1} * (1 / s3));
  EXPECT_NEAR(c[0].distance, 0.2 * s3, tight);
  // inside, in the corner at the origin: the three faces (a concave corner from inside)
  c = contactsWith(cube, {0.1, 0.15, 0.2}, 0.25);
  ASSERT_EQ(c.size(), 3u);
  for (const MeshContact& k : c) EXPECT_EQ(k.feature.kind, MeshFeatureKind::face);
  expectNear(c[0].normal, {0, 0, -1});
  expectNear(c[1].normal, {0, -1, 0});
  expectNear(c[2].normal, {-1, 0, 0});
}

TEST(MeshContact, OnlyFeaturesWithinTheGapAreFound) {
  const TriangleMesh cube = unitCube();
  // 0.2 from the top face: a radius of 0.15 leaves a gap of 0.05
  EXPECT_TRUE(contactsWith(cube, {0.3, 0.6, 1.2}, 0.15, 0.04).empty());
  EXPECT_EQ(contactsWith(cube, {0.3, 0.6, 1.2}, 0.15, 0.06).size(), 1u);
}

TEST(MeshContact, ACentreOnTheSurfaceTakesTheFaceNormal) {
  const std::vector<MeshContact> c = contactsWith(flatSquare(), {0.6, 0.5, 0}, 0.1);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].distance, 0.0);
  expectNear(c[0].normal, {0, 0, -1});
}

TEST(MeshContact, TheSameContactsWhateverTheCandidateOrder) {
  const TriangleMesh cube = unitCube();
  const MeshTopology topology = meshTopology(cube);
  std::vector<Index> forward(cube.triangle.size()), backward;
  std::iota(forward.begin(), forward.end(), Index(0));
  backward.assign(forward.rbegin(), forward.rend());
  for (const Vec3 centre : {Vec3{1.2, 0.5, 1.2}, Vec3{1.2, 1.2, 1.2}, Vec3{0.1, 0.15, 0.2}}) {
    const auto a = sphereMeshContacts(cube, topology, centre, 0.4, forward, 0);
    const auto b = sphereMeshContacts(cube, topology, centre, 0.4, backward, 0);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].feature, b[k].feature);
      EXPECT_EQ(a[k].triangle, b[k].triangle);
      EXPECT_EQ(a[k].point, b[k].point);
      EXPECT_EQ(a[k].normal, b[k].normal);
    }
  }
}

}  // namespace
}  // namespace demcrete
