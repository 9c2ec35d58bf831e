// A yawed shot ([protocol] yaw, docs/IMPACT.md): the aimed projectile's axis makes the yaw
// with its velocity, in the plane of the obliquity, its lowest point `standoff` along the
// line from the face; no yaw gives the orientation and position of an unyawed aim bit for
// bit; the overlap check sees the tilted body; yaw with freedom = "axial", or out of
// [0, 90), is refused naming the key; a short yawed shot turns the projectile (its nose
// struck off the line of its centre of mass).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "protocol/impact.hpp"
#include "protocol/lab_test.hpp"
#include "setup/config_reader.hpp"
#include "setup/impact_config.hpp"
#include "setup/packing.hpp"
#include "setup/run_config.hpp"

namespace demcrete::test {
namespace {

namespace fs = std::filesystem;

constexpr double degree = std::numbers::pi / 180;

// the impact_test.cpp slab and projectile
const std::string slab = R"(
[pack]
n_particles = 800
box = ["60 mm", "20 mm", "60 mm"]
compacity = 0.58
seed = 3
[material]
[simulation]
record_interval = 10
[output]
snapshots = false
)";
std::string shot(const std::string& extra, const std::string& freedom) {
  return R"(
[protocol]
type = "impact"
velocity = "400 m/s"
)" + extra +
         R"(
[protocol.projectile]
nose = "ogive"
crh = 2
diameter = "10 mm"
shank_length = "20 mm"
mass = "20 g"
freedom = ")" +
         freedom + "\"\n";
}

ImpactConfig configOf(const std::string& text) {
  return readRunTable(toml::parse(text), ".").protocol.impact;
}

const Box target{{0, 0, 0}, {0.06, 0.02, 0.06}};

TEST(ImpactYaw, TheAxisMakesTheYawWithTheVelocityInThePlaneOfTheObliquity) {
  const ImpactConfig c = configOf(
      slab + shot("duration = \"0.1 ms\"\nangle = 20\nyaw = 30\nstandoff = \"2 mm\"", "all"));
  EXPECT_EQ(c.yaw, 30);
  Body b = projectileBody(c);
  const Shot s = shotAt(c, target);
  aimProjectile(b, s, 2e-3, c.velocity);
  // the velocity along the line, 20 deg from -y toward +x; the axis 50 deg from -y
  EXPECT_NEAR(b.velocity.x, 400 * std::sin(20 * degree), 1e-12);
  EXPECT_NEAR(b.velocity.y, -400 * std::cos(20 * degree), 1e-12);
  EXPECT_EQ(b.velocity.z, 0);
  EXPECT_NEAR(b.normal.x, std::sin(50 * degree), 1e-15);
  EXPECT_NEAR(b.normal.y, -std::cos(50 * degree), 1e-15);
  EXPECT_EQ(b.normal.z, 0);
  EXPECT_NEAR(std::acos(dot(b.normal, b.velocity) / norm(b.velocity)), 30 * degree, 1e-12);
  // the body's frame turns its +y onto the axis
  const auto rows = rotationRows(b.orientation);
  const Vec3 turnedUp{rows[0].y, rows[1].y, rows[2].y};
  EXPECT_NEAR(norm(turnedUp - b.normal), 0, 1e-15);
  // its centre on the shot line; its lowest point 2 mm along the line from the face's plane
  const Vec3 off = b.position - s.point;
  EXPECT_NEAR(norm(off - dot(off, s.direction) * s.direction), 0, 1e-15);
  const double gap = lowestAlong(b, {0, 1, 0}) - target.hi.y;
  EXPECT_NEAR(gap, 2e-3 * std::cos(20 * degree), 1e-12);
  // tilted past the tip's half-angle (41.4 deg for crh 2: sin = l / s = sqrt(7) / 4), its
  // lowest point is on the nose's arc, below the tip: the lowest of the surface's points by
  // brute force, (u, rho(u)) on 2,000 sections x 720 directions
  const double a = b.radius, l = b.nose.length, back = l + b.length;
  const Vec3 e1 = anyPerpendicular(b.normal), e2 = cross(b.normal, e1);
  const Vec3 tip = b.position + b.nose.tipDistance * b.normal;
  double lowest = tip.y;
  for (int i = 0; i <= 2000; ++i) {
    const double u = back * i / 2000, rho = projectileSection(b.nose, a, b.length, u);
    for (int j = 0; j < 720; ++j) {
      const double t = 2 * std::numbers::pi * j / 720;
      const Vec3 x = tip - u * b.normal + rho * std::cos(t) * e1 + rho * std::sin(t) * e2;
      lowest = std::min(lowest, x.y);
    }
  }
  EXPECT_NEAR(lowestAlong(b, {0, 1, 0}), lowest, 1e-8);
  EXPECT_LE(lowestAlong(b, {0, 1, 0}), lowest);
  EXPECT_GT(tip.y - lowest, 5e-6);
}

TEST(ImpactYaw, NoYawAimsAsBeforeBitForBit) {
  for (const char* angle : {"0", "30"}) {
    const ImpactConfig c =
        configOf(slab + shot(std::string("duration = \"0.1 ms\"\nangle = ") + angle, "axial"));
    EXPECT_EQ(c.yaw, 0);
    Body b = projectileBody(c);
    const Shot s = shotAt(c, target);
    EXPECT_EQ(s.axis, s.direction);
    aimProjectile(b, s, 1e-3, c.velocity);
    // the aim before the yaw: the frame turned onto the line, the tip standoff short of it
    const Vec3 up{0, 1, 0}, turn = cross(up, s.direction);
    const double sine = norm(turn), a = std::atan2(sine, dot(up, s.direction));
    const Quaternion q = rotationQuaternion(sine > 0 ? turn * (a / sine) : Vec3{a, 0, 0});
    EXPECT_EQ(b.orientation, q);
    EXPECT_EQ(b.normal, s.direction);
    EXPECT_EQ(b.position, s.point - (1e-3 + b.nose.tipDistance) * s.direction);
  }
}

TEST(ImpactYaw, TheOverlapCheckSeesTheTiltedBody) {
  const ImpactConfig c =
      configOf(slab + shot("duration = \"0.1 ms\"\nyaw = 80\nstandoff = \"1 mm\"", "all"));
  const Sample sample = generatePacking(
      readRunTable(toml::parse(slab + shot("duration = 1", "all")), ".").pack->settings);
  Body b = impactProjectile(c, sample);  // aimed clear of it
  EXPECT_EQ(spheresOverlapping(b, sample), 0u);
  // nearly across the line: its lowest point (by the shoulder) dipped 1 mm into the slab, the
  // tip still above it
  b.position.y -= 1e-3 + 1e-3;
  EXPECT_GT((b.position + b.nose.tipDistance * b.normal).y, target.hi.y);
  EXPECT_GT(spheresOverlapping(b, sample), 0u);
}

class ImpactYawRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("demcrete-yaw-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  LabTest run(const std::string& text, const std::string& name) {
    const RunConfig c = readRunTable(toml::parse(text), dir);
    LabTestOptions o;
    o.out = dir / name;
    o.plot = false;
    o.handleSignals = false;
    return runLabTest(c, o);
  }
  std::string refusal(const std::string& text) {
    try {
      run(text, "refused");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  fs::path dir;
};

TEST_F(ImpactYawRun, AYawAlongTheAxisOnlyOrOutOfRangeIsRefusedNamingTheKey) {
  const std::string axial = refusal(slab + shot("duration = \"0.1 ms\"\nyaw = 5", "axial"));
  EXPECT_NE(axial.find("protocol.yaw = 5 deg"), std::string::npos) << axial;
  EXPECT_NE(axial.find("freedom = \"all\""), std::string::npos) << axial;
  EXPECT_EQ(axial.find('\n'), std::string::npos);
  // the axis past the face's plane: angle + yaw of 90 deg or more
  const std::string past =
      refusal(slab + shot("duration = \"0.1 ms\"\nangle = 60\nyaw = 30", "all"));
  EXPECT_NE(past.find("protocol.angle + protocol.yaw = 60 + 30 deg"), std::string::npos) << past;
  EXPECT_EQ(past.find('\n'), std::string::npos);
  for (const char* yaw : {"90", "-1"}) {
    const std::string e =
        refusal(slab + shot(std::string("duration = \"0.1 ms\"\nyaw = ") + yaw, "all"));
    EXPECT_NE(e.find(std::string("protocol.yaw = ") + yaw), std::string::npos) << e;
  }
}

TEST_F(ImpactYawRun, AYawedProjectileIsTurnedByTheTarget) {
  const LabTest t = run(slab + shot("duration = \"0.1 ms\"\nyaw = 20", "all"), "yawed");
  const Body& p = t.bodies.back();
  ASSERT_EQ(p.name, "projectile");
  // the axis 20 deg from -y toward +x: the slab pushes the nose up, ahead of the centre of
  // mass along +x, and turns the axis on toward +x (about +z)
  const double mvd = 0.02 * 400 * 0.01;  // momentum x diameter [kg m^2/s]
  std::printf("angular momentum (%.3g, %.3g, %.3g) kg m^2/s; m v d = %.3g\n", p.angularMomentum.x,
              p.angularMomentum.y, p.angularMomentum.z, mvd);
  EXPECT_GT(p.angularMomentum.z, 0.02 * mvd);
  EXPECT_GT(p.angularMomentum.z,
            2 * std::max(std::abs(p.angularMomentum.x), std::abs(p.angularMomentum.y)));
  // without the yaw, the slab's disorder alone turns it far less
  const LabTest straight = run(slab + shot("duration = \"0.1 ms\"", "all"), "straight");
  const Vec3 l0 = straight.bodies.back().angularMomentum;
  std::printf("without the yaw (%.3g, %.3g, %.3g) kg m^2/s\n", l0.x, l0.y, l0.z);
  EXPECT_LT(norm(l0), 0.5 * p.angularMomentum.z);
  // the axis turned on, past the yaw it started with
  EXPECT_GT(std::atan2(p.normal.x, -p.normal.y), 20 * degree);
  EXPECT_LT(t.summary["energy"]["relative_error_highest"].get<double>(), 0.01);
  // resolved, the yaw reads back
  const auto resolved = toml::parse_file((dir / "yawed" / "config.resolved.toml").string());
  EXPECT_EQ(resolved["protocol"]["yaw"].value<double>(), 20.0);
}

}  // namespace
}  // namespace demcrete::test
