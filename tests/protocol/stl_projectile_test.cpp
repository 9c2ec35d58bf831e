// An STL projectile ([protocol.projectile] nose = "stl", docs/IMPACT.md): a meshed box has
// the mass properties of a box by hand, in a frame at its centre of mass with its axis
// along +y; a finely faceted ogive-nosed cylinder has the analytic projectile's volume, tip
// and inertia within its faceting; a short shot through quick_shot.toml's slab slows it,
// closes the energy balance as the analytic shot does and gives the same bits on 1 and 2
// threads; bad input is refused with one line naming the key.
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../unit/detect/mesh_shapes.hpp"
#include "protocol/impact.hpp"
#include "protocol/lab_test.hpp"
#include "setup/config_reader.hpp"
#include "setup/impact_config.hpp"
#include "setup/mesh_solid.hpp"
#include "setup/run_config.hpp"
#include "setup/stl_file.hpp"

namespace demcrete::test {
namespace {

namespace fs = std::filesystem;

// a tangent ogive of radius a, calibre-radius-head psi, ahead of a shank of length L, as a
// closed outward mesh: its axis along +y, the tail at y = 0; `facets` around, `rings` on
// the nose at equal steps of the arc's angle, each vertex on the true surface
TriangleMesh ogiveMesh(double a, double psi, double shank, int facets, int rings) {
  const double s = 2 * a * psi, l = a * std::sqrt(4 * psi - 1), tipAngle = std::asin(l / s);
  std::vector<std::pair<double, double>> meridian{{0, a}};  // (y, rho), from the tail's rim
  for (int k = 0; k < rings; ++k) {
    const double phi = tipAngle * k / rings;
    meridian.push_back({shank + s * std::sin(phi), -(s - a) + s * std::cos(phi)});
  }
  TriangleMesh m;
  m.vertex = {{0, 0, 0}, {0, l + shank, 0}};  // the tail's centre, the tip
  for (const auto& [y, rho] : meridian)
    for (int j = 0; j < facets; ++j) {
      const double t = 2 * std::numbers::pi * j / facets;
      m.vertex.push_back({rho * std::cos(t), y, rho * std::sin(t)});
    }
  const auto id = [&](std::size_t i, int j) { return Index(2 + i * facets + j % facets); };
  for (int j = 0; j < facets; ++j) m.triangle.push_back({0, id(0, j), id(0, j + 1)});
  for (std::size_t i = 0; i + 1 < meridian.size(); ++i)
    for (int j = 0; j < facets; ++j) {
      m.triangle.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangle.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const std::size_t last = meridian.size() - 1;
  for (int j = 0; j < facets; ++j) m.triangle.push_back({1, id(last, j + 1), id(last, j)});
  return m;
}

// quick_shot.toml's slab and shot, a few hundred steps
const std::string slab = R"(
[pack]
n_particles = 3000
box = ["150 mm", "40 mm", "150 mm"]
radius_ratio = 2
compacity = 0.59
seed = 1
mean_links = 12
[material]
[simulation]
record_interval = 20
[output]
snapshots = false
[protocol]
type = "impact"
velocity = "606 m/s"
face = "y_hi"
duration = "0.05 ms"
damping = 0
)";
const std::string ogive = R"(
[protocol.projectile]
nose = "ogive"
crh = 3.0
diameter = "25.4 mm"
shank_length = "101.6 mm"
mass = "0.50 kg"
freedom = "axial"
)";

class StlProjectile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("demcrete-stl-projectile-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  // a [protocol.projectile] of the mesh written to `name` in the test's folder
  std::string stlTable(const TriangleMesh& mesh, const std::string& name,
                       const std::string& extra) {
    writeStl((dir / name).string(), mesh, StlFormat::binary);
    return "[protocol.projectile]\nnose = \"stl\"\nfile = \"" + name + "\"\n" + extra + "\n";
  }
  ImpactConfig read(const std::string& text) {
    return readRunTable(toml::parse(text), dir).protocol.impact;
  }
  std::string refusal(const std::string& text) {
    try {
      read(text);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  LabTest run(const std::string& text, const std::string& name, int threads = 1) {
    const RunConfig c = readRunTable(toml::parse(text), dir);
    LabTestOptions o;
    o.out = dir / name;
    o.threads = threads;
    o.plot = false;
    o.handleSignals = false;
    return runLabTest(c, o);
  }
  fs::path dir;
};

TEST_F(StlProjectile, AMeshedBoxHasABoxsMassPropertiesByHand) {
  // 10 x 10 x 30 mm along z, its low corner at (5, -7, 2) mm, in mm; the nose along +z
  TriangleMesh box = unitCube();
  for (Vec3& v : box.vertex) v = Vec3{10 * v.x + 5, 10 * v.y - 7, 30 * v.z + 2};
  const ImpactConfig c =
      read(slab + stlTable(box, "box.stl", "scale = 0.001\naxis = [0, 0, 2]\nmass = \"0.2 kg\""));
  EXPECT_EQ(c.axis, (Vec3{0, 0, 2}));  // as given: its direction is what counts
  const Body b = projectileBody(c);
  EXPECT_EQ(b.shape, BodyShape::mesh);
  EXPECT_EQ(b.normal, (Vec3{0, 1, 0}));
  EXPECT_NEAR(b.nose.tipDistance, 0.015, 1e-15);
  // about its axis m (a^2 + b^2) / 12, across it m (a^2 + L^2) / 12 either way
  EXPECT_NEAR(b.axialInertia, 0.2 * (1e-4 + 1e-4) / 12, 1e-18);
  EXPECT_NEAR(b.transverseInertia, 0.2 * (1e-4 + 9e-4) / 12, 1e-18);
  // its frame: the centre of mass at the origin, the axis (z) along +y
  const TriangleMesh m = projectileMesh(c);
  const MeshSolid s = meshSolid(m);
  EXPECT_NEAR(s.volume, 3e-6, 1e-18);
  EXPECT_NEAR(norm(s.centroid), 0, 1e-17);
  EXPECT_NEAR(s.moment.yy, 3e-6 * 9e-4 / 12, 1e-20);
  // given inertias win
  const Body given = projectileBody(read(slab + stlTable(box, "box2.stl",
                                                         "scale = 0.001\nmass = \"0.2 kg\"\n"
                                                         "axial_inertia = 1e-5")));
  EXPECT_EQ(given.axialInertia, 1e-5);
  EXPECT_NEAR(given.nose.tipDistance, 0.005, 1e-15);  // the default axis, +y
}

TEST_F(StlProjectile, AFinelyFacetedOgiveIsTheAnalyticProjectileWithinItsFacets) {
  const double a = 0.0127, shank = 0.1016;
  const ImpactConfig analytic = read(slab + ogive);
  const ImpactConfig faceted =
      read(slab + stlTable(ogiveMesh(a, 3.0, shank, 256, 96), "fine.stl", "mass = \"0.50 kg\""));
  const Body p = projectileBody(analytic), q = projectileBody(faceted);
  const ProjectileMass exact = projectileMass(p.nose, a, shank);
  const double volume = meshSolid(projectileMesh(faceted)).volume;
  std::printf("volume %.6g / %.6g, tip %.6g / %.6g m, I_a %.6g / %.6g, I_t %.6g / %.6g\n", volume,
              exact.volume, q.nose.tipDistance, p.nose.tipDistance, q.axialInertia, p.axialInertia,
              q.transverseInertia, p.transverseInertia);
  // the inscribed polygon of 256 sides holds sin(x) / x = 1 - 1.0e-4 of the circle's area
  // (x = 2 pi / 256), its r^4 1 - 2.0e-4
  EXPECT_NEAR(volume / exact.volume, 1 - 1.0e-4, 3e-5);
  EXPECT_NEAR(q.nose.tipDistance / p.nose.tipDistance, 1, 2e-5);
  EXPECT_NEAR(q.axialInertia / p.axialInertia, 1 - 1.0e-4, 5e-5);
  EXPECT_NEAR(q.transverseInertia / p.transverseInertia, 1, 5e-5);
}

TEST_F(StlProjectile, AShortShotSlowsItAndClosesTheBalanceAsTheAnalyticShot) {
  const std::string stl = slab + stlTable(ogiveMesh(12.7, 3.0, 101.6, 48, 16), "ogive.stl",
                                          "scale = 0.001\nmass = \"0.50 kg\"\nfreedom = \"axial\"");
  const LabTest t = run(stl, "stl");
  const LabTest exact = run(slab + ogive, "analytic");
  const Body& p = t.bodies.back();
  ASSERT_EQ(p.name, "projectile");
  ASSERT_EQ(p.shape, BodyShape::mesh);
  const double v = -p.velocity.y, v0 = -exact.bodies.back().velocity.y;
  const auto& e = t.summary["energy"];
  std::printf(
      "after %s steps: %.2f m/s (analytic %.2f m/s), depth %.4f m (%.4f), energy error "
      "%.2e (%.2e), %s broken links (%s)\n",
      t.summary["steps"].dump().c_str(), v, v0, t.log.penetration, exact.log.penetration,
      e["relative_error_highest"].get<double>(),
      exact.summary["energy"]["relative_error_highest"].get<double>(),
      t.summary["broken_links"].dump().c_str(), exact.summary["broken_links"].dump().c_str());
  EXPECT_GT(t.summary["steps"].get<int>(), 200);
  // into the slab and slowed, as the analytic projectile is
  EXPECT_GT(t.log.penetration, 0.01);
  EXPECT_LT(v, 606 - 5);
  EXPECT_GT(v, 0.5 * 606);
  EXPECT_NEAR(606 - v, 606 - v0, 0.05 * (606 - v0));
  EXPECT_NEAR(t.log.penetration, exact.log.penetration, 0.02 * exact.log.penetration);
  // the energy balance closes: the impact tests' 1 %
  EXPECT_NEAR(e["initial"].get<double>(), 0.5 * 0.5 * 606 * 606, 1e-9 * 0.5 * 0.5 * 606 * 606);
  EXPECT_LT(e["relative_error_highest"].get<double>(), 0.01);
  EXPECT_EQ(t.summary["impact"]["projectile"]["nose"], "stl");
  // the same bits on two threads
  EXPECT_EQ(run(stl, "two", 2).summary["state_hash"], t.summary["state_hash"]);
}

// config.resolved.toml reads back to the same projectile, bit for bit: its axis is written
// as given (a normalised [1, 1, 0] normalised again moved its last bit and the state_hash)
TEST_F(StlProjectile, TheResolvedConfigReadsBackToTheSameProjectile) {
  const ImpactConfig c = read(slab + stlTable(ogiveMesh(0.0127, 3, 0.1016, 32, 8), "o.stl",
                                              "mass = \"0.5 kg\"\naxis = [1, 1, 0]"));
  toml::table root = toml::parse(slab);
  toml::table protocol = *root["protocol"].as_table();
  insertImpact(protocol, c);
  root.insert_or_assign("protocol", protocol);
  const ImpactConfig again = readRunTable(root, dir).protocol.impact;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(again.axis.x), std::bit_cast<std::uint64_t>(c.axis.x));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(again.axis.y), std::bit_cast<std::uint64_t>(c.axis.y));
  const TriangleMesh a = projectileMesh(c), b = projectileMesh(again);
  ASSERT_EQ(a.vertex.size(), b.vertex.size());
  for (std::size_t i = 0; i < a.vertex.size(); ++i) EXPECT_TRUE(a.vertex[i] == b.vertex[i]) << i;
  const Body pa = projectileBody(c), pb = projectileBody(again);
  EXPECT_EQ(pa.axialInertia, pb.axialInertia);
  EXPECT_EQ(pa.transverseInertia, pb.transverseInertia);
  EXPECT_EQ(pa.nose.tipDistance, pb.nose.tipDistance);
}

// with six degrees of freedom the axis must be a principal one: a box 1 x 2 x 3 turned off
// its axes is refused, the same box along an edge is not
TEST_F(StlProjectile, AnAxisThatIsNotPrincipalIsRefusedWithAllSixFreedoms) {
  TriangleMesh box = unitCube();
  for (Vec3& v : box.vertex) v = {v.x, 2 * v.y, 3 * v.z};
  const std::string tilted = "mass = \"1 kg\"\nfreedom = \"all\"\naxis = [0, 1, 1]";
  const std::string e = refusal(slab + stlTable(box, "b1.stl", tilted));
  EXPECT_NE(e.find("protocol.projectile.axis = [0, 1, 1]: not a principal axis"), std::string::npos)
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_EQ(refusal(slab + stlTable(box, "b2.stl", "mass = \"1 kg\"\nfreedom = \"all\"")),
            "(accepted)");
  // along its axis only, the products of inertia never act
  EXPECT_EQ(refusal(slab + stlTable(box, "b3.stl", "mass = \"1 kg\"\naxis = [0, 1, 1]")),
            "(accepted)");
}

TEST_F(StlProjectile, BadInputIsRefusedNamingTheKey) {
  const auto expectOneLine = [](const std::string& e, const std::string& part) {
    EXPECT_NE(e.find(part), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  };
  const TriangleMesh cube = unitCube();
  expectOneLine(refusal(slab + "[protocol.projectile]\nnose = \"stl\"\nmass = \"1 kg\"\n"),
                "protocol.projectile.file is missing");
  expectOneLine(refusal(slab + "[protocol.projectile]\nnose = \"stl\"\nfile = \"none.stl\"\n"
                               "mass = \"1 kg\"\n"),
                "protocol.projectile.file");
  TriangleMesh open = cube;
  open.triangle.pop_back();
  expectOneLine(refusal(slab + stlTable(open, "open.stl", "mass = \"1 kg\"")),
                "protocol.projectile.file");
  EXPECT_NE(refusal(slab + stlTable(open, "open2.stl", "mass = \"1 kg\"")).find("not a closed"),
            std::string::npos);
  expectOneLine(refusal(slab + stlTable(cube, "zero.stl", "mass = 0")),
                "protocol.projectile.mass = 0");
  expectOneLine(refusal(slab + stlTable(cube, "axis.stl", "mass = \"1 kg\"\naxis = [0, 0, 0]")),
                "protocol.projectile.axis = [0, 0, 0]");
  // an analytic nose's keys are not an STL projectile's
  expectOneLine(refusal(slab + stlTable(cube, "d.stl", "mass = \"1 kg\"\ndiameter = \"1 cm\"")),
                "protocol.projectile.diameter");
  // a mesh wound inward is turned outward
  TriangleMesh inward = cube;
  for (auto& t : inward.triangle) std::swap(t[1], t[2]);
  const ImpactConfig c = read(slab + stlTable(inward, "inward.stl", "mass = \"1 kg\""));
  EXPECT_NEAR(meshSolid(projectileMesh(c)).volume, 1, 1e-12);
}

}  // namespace
}  // namespace demcrete::test
