// A refined zone ([pack.refine], setup/packing.hpp): a cylinder or a box of spheres
// radius_scale times finer, as many more per volume as keeps the compacity. Checked on a
// small slab: the count split by hand, the radii of each population, the zone's spheres where
// it is, the same compacity inside and out, the same bits from the same seed, and every bad
// input refused on one line.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config_errors.hpp"
#include "detect/cell_grid.hpp"
#include "setup/pack_config.hpp"
#include "setup/packing.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::writeConfig;

constexpr double sphereVolume = 4.0 / 3.0 * std::numbers::pi;

// a 60 x 20 x 60 mm slab, a cylinder of radius 12 mm along y through its centre, twice finer
PackSettings slab() {
  PackSettings s;
  s.n_particles = 1500;
  s.box = {0.06, 0.02, 0.06};
  s.compacity = 0.57;
  s.refine.kind = RefinedZone::Kind::cylinder;
  s.refine.axis = 1;
  s.refine.centre = {0.03, 0.01, 0.03};
  s.refine.radius = 0.012;
  s.refine.radius_scale = 0.5;
  return s;
}

const Sample& slabSample() {
  static const Sample sample = generatePacking(slab());
  return sample;
}

double axisDistance(const Vec3& p) { return std::hypot(p.x - 0.03, p.z - 0.03); }

// the solid fraction of the spheres whose centres lie between two distances from the axis,
// over that annulus' volume
double annulusCompacity(const Sample& s, double from, double to) {
  double solid = 0;
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    const double d = axisDistance(s.position[i]);
    if (d >= from && d < to) solid += sphereVolume * std::pow(s.radius[i], 3);
  }
  return solid / (std::numbers::pi * (to * to - from * from) * s.box.size().y);
}

TEST(RefinedZone, CountsSplitByHand) {
  // V = 60 x 20 x 60 = 72,000 mm^3, the zone pi 12^2 20 = 9,047.8 mm^3; per volume the zone
  // holds 8 times as many: n_z = 1500 (8 V_z) / (V - V_z + 8 V_z) = 802.3
  const double zone = std::numbers::pi * 144 * 20, total = 72000;
  EXPECT_NEAR(slab().refine.volumeIn({{0, 0, 0}, slab().box}) * 1e9, zone, 1e-6);
  EXPECT_EQ(refinedCount(slab()), std::llround(1500 * 8 * zone / (total - zone + 8 * zone)));
  EXPECT_EQ(refinedCount(slab()), 802);
  PackSettings none = slab();
  none.refine = {};
  EXPECT_EQ(refinedCount(none), 0);
}

TEST(RefinedZone, ItsSpheresAreFinerAndWhereItIs) {
  const Sample& s = slabSample();
  ASSERT_EQ(s.radius.size(), 1500u);
  const std::size_t outside = 1500 - 802;
  double outerMin = 1, outerMax = 0, zoneMin = 1, zoneMax = 0;
  for (std::size_t i = 0; i < outside; ++i) {
    outerMin = std::min(outerMin, s.radius[i]);
    outerMax = std::max(outerMax, s.radius[i]);
  }
  for (std::size_t i = outside; i < s.radius.size(); ++i) {
    zoneMin = std::min(zoneMin, s.radius[i]);
    zoneMax = std::max(zoneMax, s.radius[i]);
  }
  // each population spans its [R_min, 2 R_min], the zone's R_min half the rest's
  EXPECT_LE(outerMax, 2 * outerMin * (1 + 1e-12));
  EXPECT_GT(outerMax, 1.9 * outerMin);
  EXPECT_LE(zoneMax, outerMin * (1 + 1e-12));
  EXPECT_GE(zoneMin, 0.5 * outerMin * (1 - 1e-12));
  EXPECT_LT(zoneMin, 0.55 * outerMin);
  // the relaxation moves a sphere by about its size: the zone's stay near the cylinder, the
  // rest near its outside
  int inside = 0;
  for (std::size_t i = outside; i < s.radius.size(); ++i) {
    EXPECT_LT(axisDistance(s.position[i]), 0.012 + 2 * outerMax) << i;
    inside += axisDistance(s.position[i]) <= 0.012;
  }
  EXPECT_GT(inside, 0.85 * 802);
  for (std::size_t i = 0; i < outside; ++i)
    EXPECT_GT(axisDistance(s.position[i]), 0.012 - 2 * outerMax) << i;
}

TEST(RefinedZone, TheSameCompacityInsideAndOutAndNoOverlap) {
  const Sample& s = slabSample();
  double solid = 0;
  for (double r : s.radius) solid += sphereVolume * r * r * r;
  EXPECT_NEAR(solid / s.box.volume(), 0.57, 1e-9);
  // the core of the zone and a ring well outside it, both between the same two walls
  const double core = annulusCompacity(s, 0, 0.009);
  const double ring = annulusCompacity(s, 0.016, 0.028);
  EXPECT_NEAR(core, ring, 0.04) << "core " << core << " ring " << ring;
  EXPECT_GT(core, 0.5);
  double largest = 0;
  for (const IndexPair& p : pairsWithin(s.position, s.radius, 1.0, 0.0))
    largest =
        std::max(largest, s.radius[p.a] + s.radius[p.b] - norm(s.position[p.b] - s.position[p.a]));
  // the tolerance is on the smallest spheres' R_min
  double smallest = 1;
  for (double r : s.radius) smallest = std::min(smallest, r);
  EXPECT_LE(largest, defaultOverlapTolerance * smallest * 1.01);
}

TEST(RefinedZone, SameSeedSameBitsAndABoxZone) {
  const Sample again = generatePacking(slab());
  EXPECT_EQ(again.position, slabSample().position);
  EXPECT_EQ(again.radius, slabSample().radius);
  // a layer under the struck face y_hi, 6 mm deep, three times finer
  PackSettings layer = slab();
  layer.refine = {};
  layer.refine.kind = RefinedZone::Kind::box;
  layer.refine.box = {{-1, 0.014, -1}, {1, 1, 1}};  // clipped to the slab
  layer.refine.radius_scale = 1.0 / 3;
  EXPECT_NEAR(layer.refine.volumeIn({{0, 0, 0}, layer.box}), 0.06 * 0.006 * 0.06, 1e-15);
  const Sample s = generatePacking(layer);
  const std::size_t outside = 1500 - static_cast<std::size_t>(refinedCount(layer));
  double meanZoneY = 0;
  for (std::size_t i = outside; i < s.radius.size(); ++i) meanZoneY += s.position[i].y;
  meanZoneY /= double(s.radius.size() - outside);
  EXPECT_NEAR(meanZoneY, 0.017, 0.001);  // the layer's middle
  EXPECT_NE(s.position, slabSample().position);
}

// the message of generatePacking's refusal, or "" when it packs
std::string refusal(const PackSettings& s) {
  try {
    generatePacking(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const PackSettings& s, const std::vector<std::string>& parts) {
  const std::string message = refusal(s);
  ASSERT_FALSE(message.empty());
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const std::string& part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << message << "\nmissing: " << part;
}

TEST(RefinedZone, BadZonesAreRefused) {
  PackSettings thin = slab();
  thin.refine.radius = 0.001;  // thinner than its spheres
  expectRefused(thin, {"pack.refine", "thinner than its largest sphere", "allowed: a radius"});
  PackSettings empty = slab();
  empty.n_particles = 1;
  expectRefused(empty, {"pack.refine", "pack.n_particles = 1", "allowed"});
  PackSettings scale = slab();
  scale.refine.radius_scale = 0;
  expectRefused(scale, {"pack.refine", "radius_scale = 0", "(0, 1]"});
  PackSettings radii = slab();
  radii.r_min = 1e-3;
  radii.r_max = 2e-3;
  expectRefused(radii, {"pack.refine", "r_min and r_max"});
  // no place outside the zone for the rest's largest spheres: refused, not drawn forever.
  // A layer from y = 1 mm up holds 1,490 of the 1,500; the other ten (R_min about 2.4 mm)
  // would need their centres below 1 mm, at least their radius from the wall.
  PackSettings layer = slab();
  layer.refine = {};
  layer.refine.kind = RefinedZone::Kind::box;
  layer.refine.box = {{-1, 0.001, -1}, {1, 1, 1}};
  layer.refine.radius_scale = 0.5;
  expectRefused(layer, {"pack.refine leaves no room outside it", "allowed"});
  // a cylinder whose corners of the room (the box less R_max) lie all inside it
  PackSettings post;
  post.n_particles = 200;
  post.box = {0.02, 0.2, 0.02};
  post.compacity = 0.6;
  post.refine.kind = RefinedZone::Kind::cylinder;
  post.refine.centre = {0.01, 0.1, 0.01};
  post.refine.radius = 0.01;
  post.refine.radius_scale = 0.5;
  expectRefused(post, {"pack.refine leaves no room outside it"});
}

void expectError(const std::string& refine, const std::vector<std::string>& parts,
                 const std::string& pack = "box = [0.06, 0.02, 0.06]\n") {
  const std::string text = "[pack]\n" + pack + "[pack.refine]\n" + refine;
  test::expectMessage(errorOf([&] { readPackConfig(writeConfig(text)); }), text, parts);
}

TEST(RefinedZone, ReadFromPackRefine) {
  const PackConfig c =
      readPackConfig(writeConfig("[pack]\nbox = [\"60 mm\", \"20 mm\", \"60 mm\"]\n[pack.refine]\n"
                                 "radius = \"12 mm\"\nradius_scale = 0.5\n"));
  EXPECT_EQ(c.settings.refine.kind, RefinedZone::Kind::cylinder);
  EXPECT_EQ(c.settings.refine.axis, 1);
  EXPECT_NEAR(c.settings.refine.centre.x, 0.03, 1e-15);  // the box's centre by default
  EXPECT_NEAR(c.settings.refine.radius, 0.012, 1e-15);
  EXPECT_EQ(c.settings.refine.radius_scale, 0.5);
  EXPECT_EQ(c.generationKeys, std::vector<std::string>{"refine"});
  const PackConfig b = readPackConfig(writeConfig(
      "[pack]\nbox = [0.06, 0.02, 0.06]\n[pack.refine]\nshape = \"box\"\nlo = [0, 0.014, 0]\n"
      "hi = [0.06, 0.02, 0.06]\nradius_scale = 0.25\n"));
  EXPECT_EQ(b.settings.refine.kind, RefinedZone::Kind::box);
  EXPECT_EQ(b.settings.refine.box.lo.y, 0.014);

  expectError("radius = 0.012\n", {"pack.refine.radius_scale", "missing"});
  expectError("radius = 0.012\nradius_scale = 1.5\n", {"radius_scale", "1.5", "(0, 1]"});
  expectError("radius = 0.012\nradius_scale = 0\n", {"radius_scale", "(0, 1]"});
  expectError("radius_scale = 0.5\n", {"pack.refine.radius", "missing"});
  expectError("radius = 0.04\nradius_scale = 0.5\n", {"pack.refine.radius", "0.04", "inside"});
  expectError("radius = 0.01\ncentre = [0.005, 0.01, 0.03]\nradius_scale = 0.5\n",
              {"pack.refine.radius", "0.005", "inside"});
  expectError("radius = 0.01\naxis = \"w\"\nradius_scale = 0.5\n", {"pack.refine.axis", "w"});
  expectError("shape = \"sphere\"\nradius_scale = 0.5\n", {"pack.refine.shape", "sphere"});
  expectError("shape = \"box\"\nradius_scale = 0.5\nhi = [1, 1, 1]\n",
              {"pack.refine.lo", "missing"});
  expectError("shape = \"box\"\nradius_scale = 0.5\nlo = [0.1, 0, 0]\nhi = [1, 1, 1]\n",
              {"pack.refine.hi", "no volume"});
  expectError("radius = 0.012\nradius_scale = 0.5\nwidth = 3\n", {"pack.refine", "width"});
  expectError("radius = 0.012\nradius_scale = 0.5\n", {"pack.refine", "cylinder", "box-shaped"},
              "shape = \"cylinder\"\n");
  expectError("radius = 0.012\nradius_scale = 0.5\n", {"pack.refine", "r_min and pack.r_max"},
              "box = [0.06, 0.02, 0.06]\nn_particles = 500\nr_min = 0.001\nr_max = 0.002\n");
  expectError("shape = \"box\"\nlo = [-1, -1, -1]\nhi = [1, 1, 1]\nradius_scale = 0.5\n",
              {"pack.refine", "1500 of the pack.n_particles = 1500", "one outside it"},
              "box = [0.06, 0.02, 0.06]\nn_particles = 1500\n");
}

}  // namespace
}  // namespace demcrete
