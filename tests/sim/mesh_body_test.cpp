// Mesh bodies in the time loop: a sphere over the shared diagonal of a flat square, or over
// the centre of a flat fan, gets one contact with a plane's force; one in a concave corner of
// a box gets two; a turning mesh drags a sphere with its surface's velocity; a mesh body's
// force and torque are its contacts'; a lattice pressed by a moving mesh plate reads the
// same as under a plane, gives the same bits for 1 and 2 threads, and steps on with the same
// bits from a checkpoint.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "lattice.hpp"
#include "record/binary_sections.hpp"
#include "sim/simulation.hpp"
#include "sim/state_hash.hpp"

namespace demcrete::test {
namespace {

constexpr double r = 1e-3;

SimulationSettings settingsWith(double dt) {
  SimulationSettings s;
  s.spatialOrder = false;
  s.timeStep = dt;
  return s;
}

// a flat square of n x n cells of 2 triangles at height 0 in the body's frame, x and z in
// [-half, half], each cell cut along its diagonal from (x0, z0) to (x1, z1)
TriangleMesh flatSquare(int n, double half) {
  TriangleMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      m.vertex.push_back({-half + 2 * half * i / n, 0, -half + 2 * half * j / n});
  auto id = [&](int i, int j) { return Index(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangle.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangle.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// six triangles around a centre vertex (vertex 0) at the origin, in the plane y = 0
TriangleMesh flatFan(double size) {
  TriangleMesh m;
  m.vertex.push_back({0, 0, 0});
  for (int k = 0; k < 6; ++k) {
    const double a = 2 * std::numbers::pi * k / 6 + 0.1;
    m.vertex.push_back({size * std::cos(a), 0, size * std::sin(a)});
  }
  for (Index k = 0; k < 6; ++k) m.triangle.push_back({0, Index(1 + (k + 1) % 6), Index(1 + k)});
  return m;
}

// the closed cube [0, edge]^3, two triangles per face
TriangleMesh cube(double edge) {
  TriangleMesh m;
  for (int c = 0; c < 8; ++c)
    m.vertex.push_back({c & 1 ? edge : 0.0, c & 2 ? edge : 0.0, c & 4 ? edge : 0.0});
  const Index faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    m.triangle.push_back({f[0], f[1], f[2]});
    m.triangle.push_back({f[0], f[2], f[3]});
  }
  return m;
}

Body meshBody(Index mesh, const Vec3& position, double friction = 0.5) {
  Body b;
  b.name = "mesh";
  b.shape = BodyShape::mesh;
  b.mesh = mesh;
  b.position = position;
  b.friction = friction;
  return b;
}

Body planeBody(const Vec3& position, const Vec3& normal, double friction = 0.5) {
  Body b;
  b.name = "plane";
  b.position = position;
  b.normal = normal;
  b.friction = friction;
  return b;
}

Simulation oneSphere(const Vec3& x, const Vec3& velocity = {}) {
  Sample s;
  s.position = {x};
  s.radius = {r};
  Simulation sim(s, elasticMaterial(), settingsWith(1e-8));
  sim.particles.velocity[0] = velocity;
  return sim;
}

// the touching contacts of body 0
std::size_t touching(const Simulation& sim) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < sim.bodyContacts.size(); ++k)
    n += sim.bodyContacts.b[k] == 0 && sim.bodyContacts.results.normalForce[k] > 0;
  return n;
}

void expectClose(const Vec3& a, const Vec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// a sphere under a mesh and under a plane at the same height, stepped side by side: the same
// force on the sphere and on the body, step after step, and one touching contact
void expectAsAPlane(const TriangleMesh& mesh, const Vec3& centre, const Vec3& velocity,
                    MeshFeatureKind kind) {
  const double height = 0.999 * r;
  Simulation withMesh = oneSphere(centre, velocity), withPlane = oneSphere(centre, velocity);
  withMesh.addMesh(mesh);
  withMesh.setBodies({meshBody(0, {0, height, 0})});
  withPlane.setBodies({planeBody({0, height, 0}, {0, 1, 0})});
  for (int step = 0; step < 200; ++step) {
    // held at its overlap, sliding at `velocity` (x and z alike keep it on a diagonal)
    for (Simulation* sim : {&withMesh, &withPlane}) {
      sim->particles.position[0] = centre + (double(step) * sim->timeStep()) * velocity;
      sim->particles.velocity[0] = velocity;
      sim->particles.spin[0] = {};
    }
    withMesh.step();
    withPlane.step();
    ASSERT_EQ(touching(withMesh), 1u) << step;
    const Vec3 f = withPlane.particles.force[0];
    const double scale = norm(f);
    expectClose(withMesh.particles.force[0], f, 1e-12 * scale);
    expectClose(withMesh.bodies[0].force, withPlane.bodies[0].force, 1e-12 * scale);
    EXPECT_NEAR(withMesh.bodies[0].normalForce, withPlane.bodies[0].normalForce, 1e-12 * scale);
  }
  if (!(velocity == Vec3{})) {  // friction
    EXPECT_GT(norm(tangentialPart(withMesh.particles.force[0], {0, 1, 0})), 0.0);
  }
  for (std::size_t k = 0; k < withMesh.bodyContacts.size(); ++k)
    if (withMesh.bodyContacts.results.normalForce[k] > 0) {
      EXPECT_EQ(meshFeatureOf(withMesh.bodyContacts.feature[k]).kind, kind);
    }
}

TEST(MeshBodies, OverTheSharedDiagonalOneContactWithAPlanesForce) {
  // on the diagonal x = z of one square cell; x and z move alike, so it stays on it
  expectAsAPlane(flatSquare(1, 4 * r), {0.3 * r, 0, 0.3 * r}, {0.05, 0, 0.05},
                 MeshFeatureKind::edge);
}

TEST(MeshBodies, OverAFansCentreOneContactWithAPlanesForce) {
  expectAsAPlane(flatFan(4 * r), {0, 0, 0}, {0, 0, 0}, MeshFeatureKind::vertex);
}

TEST(MeshBodies, InAConcaveCornerTwoContacts) {
  const double overlap = 1e-3 * r;
  Simulation sim = oneSphere({r - overlap, r - overlap, 5 * r});
  sim.addMesh(cube(10 * r));
  sim.setBodies({meshBody(0, {0, 0, 0})});
  sim.step();
  ASSERT_EQ(touching(sim), 2u);
  const Material m = elasticMaterial();
  const double fn = m.alpha * m.young * r * overlap;
  expectClose(sim.particles.force[0], {fn, fn, 0}, 1e-9 * fn);
  for (std::size_t k = 0; k < sim.bodyContacts.size(); ++k)
    if (sim.bodyContacts.results.normalForce[k] > 0) {
      EXPECT_EQ(meshFeatureOf(sim.bodyContacts.feature[k]).kind, MeshFeatureKind::face);
    }
}

// a flat mesh turning about y through a point `lever` away along x drags a sphere at rest
// along z, with the velocity of its surface at the contact, w lever: Fs = Ks w lever dt
TEST(MeshBodies, ATurningMeshDragsASphereWithItsSurface) {
  const double w = 40, lever = 5e-3, dt = 1e-8, height = 0.999 * r;
  Simulation sim = oneSphere({0, 0, 0});
  sim.addMesh(flatSquare(4, 10 * r));
  Body b = meshBody(0, {lever, height, 0}, 0.5);
  b.angularVelocity = {0, w, 0};
  sim.setBodies({b});
  sim.step();
  const Material m = elasticMaterial();
  const double ks = m.beta * m.alpha * m.young * r;
  const double fs = ks * w * lever * dt;
  EXPECT_NEAR(sim.particles.force[0].z, fs, 1e-9 * fs);
  EXPECT_NEAR(sim.particles.force[0].x, 0.0, 1e-9 * fs);
  // the mesh turned by w dt: its vertices are its local ones turned about the body's position
  const double angle = w * dt;
  const Vec3 local = sim.meshes()[0].local().vertex[0];
  sim.step();  // places the mesh at the pose after the first step's motion
  const Vec3 expected = Vec3{std::cos(angle) * local.x + std::sin(angle) * local.z, local.y,
                             -std::sin(angle) * local.x + std::cos(angle) * local.z} +
                        b.position;
  expectClose(sim.meshes()[0].placed().vertex[0], expected, 1e-15);
}

// a lattice under a triangulated plate of n x n cells, its spheres on faces, edges and
// vertices alike, the plate pressing down at `speed`
Simulation pressedLattice(bool mesh, double friction = 0.5) {
  const double speed = 5.0;
  Sample s = lattice(6);
  double top = -1e300, bottom = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    top = std::max(top, s.position[i].y + s.radius[i]);
    bottom = std::min(bottom, s.position[i].y - s.radius[i]);
  }
  Material m = elasticMaterial();
  m.damping = 0.2;
  Simulation sim(s, m, settingsWith(2e-8));
  Body b = mesh ? meshBody(0, {5e-3, top, 5e-3}, friction)
                : planeBody({5e-3, top, 5e-3}, {0, 1, 0}, friction);
  b.velocity = {0, -speed, 0};
  if (mesh) sim.addMesh(flatSquare(8, 12e-3));
  sim.setBodies({b, planeBody({5e-3, bottom, 5e-3}, {0, -1, 0})});
  return sim;
}

// frictionless: with friction a sphere sliding from one triangle's face onto an edge starts
// a new history, which a plane never does
TEST(MeshBodies, ALatticePressedByAMeshPlateReadsAsUnderAPlane) {
  Simulation withMesh = pressedLattice(true, 0.0), withPlane = pressedLattice(false, 0.0);
  for (int i = 0; i < 1500; ++i) {
    withMesh.step();
    withPlane.step();
  }
  EXPECT_GT(withMesh.detection().rebuilds(), 3u);  // the plate moved past the skin
  const double fn = withPlane.bodies[0].normalForce;
  ASSERT_GT(fn, 0.0);
  EXPECT_NEAR(withMesh.bodies[0].normalForce, fn, 1e-9 * fn);
  expectClose(withMesh.bodies[0].force, withPlane.bodies[0].force, 1e-9 * fn);
}

// the body's force is its contacts' summed in list order, its torque about its position
// the contact points' moments, and the forces per triangle add up to it: three spheres under
// a flat plate on different triangles, sliding
TEST(MeshBodies, ForceAndTorqueAreTheContactsSums) {
  Sample s;
  const double h = 0.999 * r;
  s.position = {{0.3 * r, 0, -2.2 * r}, {-3.1 * r, 0, 1.4 * r}, {2.7 * r, -0.5e-3 * r, 2.9 * r}};
  s.radius = {r, r, r};
  Simulation sim(s, elasticMaterial(), settingsWith(1e-8));
  ASSERT_EQ(sim.links.size(), 0u);
  for (std::size_t i = 0; i < 3; ++i) sim.particles.velocity[i] = {0.1 * double(i), 0, -0.2};
  sim.addMesh(flatSquare(4, 8 * r));
  Body plate = meshBody(0, {0.4 * r, h, -0.3 * r});
  plate.angularVelocity = {0, 30, 0};
  sim.setBodies({plate});
  sim.step();
  const Body& b = sim.bodies[0];
  Vec3 force, torque;
  for (std::size_t k = 0; k < sim.bodyContacts.size(); ++k) {
    const Vec3 f = sim.bodyContacts.results.forceOnB[k];
    force += f;
    // the plate is flat: a touching feature's point is right above the sphere's centre
    const Vec3& x = s.position[sim.bodyContacts.a[k]];
    torque += cross(Vec3{x.x, h, x.z} - plate.position, f);
  }
  ASSERT_EQ(touching(sim), 3u);
  EXPECT_EQ(b.force, force);
  EXPECT_GT(norm(tangentialPart(force, {0, 1, 0})), 0.0);
  const double scale = norm(force) * r;
  expectClose(b.torque, torque, 1e-12 * scale);
  Vec3 perTriangle;
  std::size_t loaded = 0;
  for (const Vec3& f : sim.triangleForces(0)) {
    perTriangle += f;
    loaded += !(f == Vec3{});
  }
  EXPECT_EQ(loaded, 3u);
  expectClose(perTriangle, force, 1e-12 * norm(force));
}

std::uint64_t pressedHash(int threads) {
  omp_set_num_threads(threads);
  Sample s = lattice(11);  // past the size where loops take a second thread
  double top = -1e300, bottom = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    top = std::max(top, s.position[i].y + s.radius[i]);
    bottom = std::min(bottom, s.position[i].y - s.radius[i]);
  }
  Simulation sim(s, elasticMaterial(), settingsWith(2e-8));
  sim.addMesh(flatSquare(16, 15e-3));
  Body b = meshBody(0, {10e-3, top, 10e-3});
  b.velocity = {0, -10.0, 0};
  b.angularVelocity = {0, 5, 0};
  sim.setBodies({b, planeBody({10e-3, bottom, 10e-3}, {0, -1, 0})});
  for (int i = 0; i < 300; ++i) sim.step();
  EXPECT_GT(touching(sim), 10u);
  return stateHash(sim);
}

TEST(MeshBodies, SameBitsForOneAndTwoThreads) {
  const std::uint64_t one = pressedHash(1), two = pressedHash(2);
  EXPECT_EQ(one, two);
  omp_set_num_threads(omp_get_num_procs());
}

// saved halfway and restored onto a simulation built the same way, a pressed lattice under a
// turning mesh plate steps on with the same bits
TEST(MeshBodies, ARestoredMeshBodyStepsOnWithTheSameBits) {
  auto build = [] {
    Simulation sim = pressedLattice(true);
    sim.bodies[0].angularVelocity = {0, 20, 0};
    return sim;
  };
  Simulation whole = build(), first = build();
  for (int i = 0; i < 700; ++i) {
    whole.step();
    first.step();
  }
  SectionWriter out;
  first.writeState(out);
  const std::string file = out.file("TEST", 1);
  for (int i = 0; i < 700; ++i) whole.step();
  Simulation second = build();
  SectionReader in(file, "TEST", 1, Simulation::stateSections());
  second.readState(in);
  ASSERT_EQ(second.bodyContacts.feature, first.bodyContacts.feature);
  for (int i = 0; i < 700; ++i) second.step();
  EXPECT_GT(touching(second), 10u);
  EXPECT_EQ(stateHash(second), stateHash(whole));
  EXPECT_EQ(second.bodies[0].orientation, whole.bodies[0].orientation);
}

}  // namespace
}  // namespace demcrete::test
