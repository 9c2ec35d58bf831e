// The fluid pressure on the membrane and its enclosed volume (boundary/membrane_pressure.hpp):
// the resultant on the closed, deformed surface vanishes; the open, undeformed membrane has
// no radial resultant; a ring's radial force and the volume are the staggered lattice's
// exact values, p 2 pi R h f(n) and pi R^2 H f(n) (setup/membrane_mesh.hpp), and within the
// discretisation error pi^2 / (2 n^2) of the cylinder's; the same positions give the same
// bits.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "boundary/membrane_pressure.hpp"
#include "core/random.hpp"
#include "setup/membrane_mesh.hpp"

namespace demcrete::test {
namespace {

constexpr double radius = 0.05, height = 0.1, spacing = 0.005, sheetStiffness = 2e5;
constexpr double pressure = 3e7;  // [Pa]
constexpr double pi = std::numbers::pi;
constexpr int axis = 2;
const Vec3 centre{0.3, -0.2, 0.7};

Membrane membrane() {
  return cylindricalMembrane(radius, height, axis, centre, spacing, sheetStiffness);
}

// the pressure force of a triangle of the undeformed membrane, a scale for the resultants
double triangleForce(const Membrane& m) {
  const auto& t = m.triangle[0];
  return norm(trianglePressureForce(pressure, m.node[t[0]], m.node[t[1]], m.node[t[2]]));
}

// the nodes moved by up to `amplitude` in each coordinate
std::vector<Vec3> displaced(const Membrane& m, double amplitude, std::uint64_t seed) {
  Random random(seed);
  std::vector<Vec3> x = m.node;
  for (Vec3& p : x)
    p += amplitude * Vec3{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
  return x;
}

TEST(MembranePressure, TriangleForcePushesAgainstItsOutwardNormal) {
  // counter-clockwise about +z: outward +z, area 1/2
  const Vec3 f = trianglePressureForce(2.0, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_EQ(f, (Vec3{0, 0, -1.0}));
  // a pressure inside (p < 0) pushes it outward
  EXPECT_EQ(trianglePressureForce(-2.0, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), (Vec3{0, 0, 1.0}));
}

TEST(MembranePressure, ClosedDeformedSurfaceHasNoResultant) {
  const Membrane m = membrane();
  const double scale = triangleForce(m);
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    // every node, end rings included, moved by up to a fifth of the spacing
    const std::vector<Vec3> x = displaced(m, 0.2 * spacing, seed);
    std::vector<Vec3> force(m.size());
    addPressureForces(m, x, pressure, force);
    Vec3 resultant;
    for (const Vec3& f : force) resultant += f;
    // the caps close the surface
    for (const auto& cap : endCapTriangles(m, x))
      resultant += trianglePressureForce(pressure, cap[0], cap[1], cap[2]);
    EXPECT_LT(norm(resultant), 1e-12 * scale) << "seed " << seed;
    RecordProperty("resultant_over_triangle_force_seed" + std::to_string(seed),
                   fmt::format("{:.6g}", norm(resultant) / scale));
  }
}

TEST(MembranePressure, OpenUndeformedMembraneHasNoRadialResultant) {
  const Membrane m = membrane();
  std::vector<Vec3> force(m.size());
  addPressureForces(m, m.node, pressure, force);
  Vec3 resultant;
  for (const Vec3& f : force) resultant += f;
  const double scale = triangleForce(m);
  EXPECT_LT(std::hypot(resultant.x, resultant.y), 1e-12 * scale);
  // equal end rings: the lateral surface has no axial resultant either
  EXPECT_LT(std::abs(resultant.z), 1e-12 * scale);
  // and it pushes every node toward the axis
  for (std::size_t i = 0; i < m.size(); ++i) {
    Vec3 r = m.node[i] - centre;
    r.z = 0;
    EXPECT_LT(dot(force[i], r), 0);
  }
  // tapered, the open membrane carries an axial resultant (what the caps cancel above)
  std::vector<Vec3> bent = m.node;
  for (Vec3& p : bent) {
    const double widening = 1 + 0.2 * (p.z - centre.z) / height;
    p.x = centre.x + widening * (p.x - centre.x);
    p.y = centre.y + widening * (p.y - centre.y);
  }
  std::vector<Vec3> bentForce(m.size());
  addPressureForces(m, bent, pressure, bentForce);
  Vec3 bentResultant;
  for (const Vec3& f : bentForce) bentResultant += f;
  EXPECT_GT(norm(bentResultant), 1.0 * scale);
}

TEST(MembranePressure, RingTakesTheLatticeShareOfTheCylinder) {
  const Membrane m = membrane();
  const CylindricalLattice l = cylindricalLattice(radius, height, spacing);
  std::vector<Vec3> force(m.size());
  addPressureForces(m, m.node, pressure, force);
  const double scale = triangleForce(m);
  // an interior ring: each node's force radial, inward, all of one size
  const int ring = l.intervals / 2;
  double radialSum = 0;
  for (int k = 0; k < l.around; ++k) {
    const Index i = ring * l.around + k;
    Vec3 r = m.node[i] - centre;
    r.z = 0;
    r *= 1.0 / norm(r);
    radialSum += std::abs(dot(force[i], r));
    EXPECT_LT(norm(tangentialPart(force[i], r)), 1e-12 * scale);
  }
  // exactly the lattice's: p dV/dR of the ring's two half-bands, p 2 pi R h f(n)
  const double cylinder = pressure * 2 * pi * radius * l.ringSpacing;
  const double lattice = cylinder * staggeredVolumeFactor(l.around);
  EXPECT_NEAR(radialSum / lattice, 1, 1e-12);
  RecordProperty("ring_over_lattice_minus_1", fmt::format("{:.3g}", radialSum / lattice - 1));
  RecordProperty(
      "ring_over_cylinder_minus_1",
      fmt::format("{:.4g}", radialSum / (pressure * 2 * pi * radius * l.ringSpacing) - 1));
  // the cylinder's within the discretisation error pi^2 / (2 n^2) (0.12 % at n = 63)
  const double error = pi * pi / (2.0 * l.around * l.around);
  EXPECT_NEAR(radialSum / cylinder, 1, 1.01 * error);
  EXPECT_GT(std::abs(radialSum / cylinder - 1), 0.99 * error);
}

TEST(MembranePressure, VolumeOfTheStaggeredRingsThenOfTheCylinder) {
  for (const int a : {0, 1, 2}) {
    const Membrane m = cylindricalMembrane(radius, height, a, centre, spacing, sheetStiffness);
    const CylindricalLattice l = cylindricalLattice(radius, height, spacing);
    const double v = enclosedVolume(m, m.node), cylinder = pi * radius * radius * height;
    // exact for the stacked antiprism bands (prismatoid formula)
    const double n = l.around;
    const double staggered =
        height * n * radius * radius * std::sin(pi / n) * (1 + 2 * std::cos(pi / n)) / 3;
    EXPECT_NEAR(v / staggered, 1, 1e-12);
    RecordProperty("volume_over_staggered_minus_1_axis" + std::to_string(a),
                   fmt::format("{:.3g}", v / staggered - 1));
    RecordProperty("volume_over_cylinder_minus_1_axis" + std::to_string(a),
                   fmt::format("{:.4g}", v / cylinder - 1));
    EXPECT_NEAR(staggered / cylinder, staggeredVolumeFactor(l.around), 1e-15);
    // more than the prism on the rings' n-gons (unstaggered), less than the cylinder
    const double prism = cylinder * n / (2 * pi) * std::sin(2 * pi / n);
    EXPECT_GT(v, prism);
    EXPECT_NEAR(v / cylinder, 1, 1.01 * pi * pi / (2 * n * n));
  }
}

TEST(MembranePressure, VolumeIsTheDivergenceTheoremsOfAnyClosedShape) {
  const Membrane m = membrane();
  // a uniform scaling by s multiplies the volume by s^3, whatever the deformation
  const std::vector<Vec3> x = displaced(m, 0.2 * spacing, 7);
  std::vector<Vec3> scaled = x;
  for (Vec3& p : scaled) p = centre + 1.5 * (p - centre);
  EXPECT_NEAR(enclosedVolume(m, scaled) / enclosedVolume(m, x), 1.5 * 1.5 * 1.5, 1e-12);
  // moving one interior node by dx changes V by dx . (its pressure force) / (-p)
  const Index node = (cylindricalLattice(radius, height, spacing).intervals / 2) * 63 + 5;
  std::vector<Vec3> force(m.size());
  addPressureForces(m, x, pressure, force);
  const Vec3 dx{1e-7, -2e-7, 1.5e-7};
  std::vector<Vec3> moved = x, back = x;
  moved[node] += dx;
  back[node] -= dx;
  const double dv = (enclosedVolume(m, moved) - enclosedVolume(m, back)) / 2;
  EXPECT_NEAR(dv / (dot(force[node], dx) / -pressure), 1, 1e-6);
}

TEST(MembranePressure, SamePositionsSameBits) {
  const Membrane m = membrane();
  const std::vector<Vec3> x = displaced(m, 0.2 * spacing, 11);
  std::vector<Vec3> first(m.size()), second(m.size());
  addPressureForces(m, x, pressure, first);
  addPressureForces(m, x, pressure, second);
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(Vec3)), 0);
  const double v = enclosedVolume(m, x), again = enclosedVolume(m, x);
  EXPECT_EQ(std::memcmp(&v, &again, sizeof v), 0);
}

}  // namespace
}  // namespace demcrete::test
