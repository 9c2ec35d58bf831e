// The packing generator on small samples (800 spheres, a box with the paper's proportions
// scaled to keep the spheres' size): reproducible from the seed, within the overlap
// tolerance, inside the box, at the target compacity, isotropic; bad settings and jamming
// are refused. No timing assertions.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "detect/cell_grid.hpp"
#include "detect/link_detection.hpp"
#include "record/sample_report.hpp"
#include "setup/packing.hpp"

namespace demcrete {
namespace {

constexpr double testScale = 0.43;  // ~ (800 / 10000)^(1/3): the paper's sphere sizes

PackSettings smallSettings() {
  PackSettings s;
  s.n_particles = 800;
  s.box = paperBox * testScale;
  s.compacity = 0.57;  // 800 spheres in this box jam near 0.585 (docs/SAMPLE.md)
  return s;
}

const Sample& smallSample() {
  static const Sample sample = generatePacking(smallSettings());
  return sample;
}

double solidFraction(const Sample& s) {
  double solid = 0;
  for (double r : s.radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return solid / s.box.volume();
}

double largestOverlap(const Sample& s) {
  double largest = 0;
  for (const IndexPair& p : pairsWithin(s.position, s.radius, 1.0, 0.0))
    largest =
        std::max(largest, s.radius[p.a] + s.radius[p.b] - norm(s.position[p.b] - s.position[p.a]));
  return largest;
}

TEST(Random, MatchesTheReferenceXoshiro256StarStar) {
  // Vigna's reference C code, seeded with four splitmix64 outputs of seed 1
  Random random(1);
  EXPECT_EQ(random.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(random.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(random.next(), 0x92f89756082a4514ULL);
  std::uint64_t state = 0;
  EXPECT_EQ(splitMix64(state), 0xe220a8397b1dcdafULL);
  Random other(2);
  for (int i = 0; i < 1000; ++i) {
    const double u = other.uniform(2.0, 3.0);
    ASSERT_GE(u, 2.0);
    ASSERT_LT(u, 3.0);
  }
}

TEST(Packing, SameSeedSameBitsOtherSeedOtherSample) {
  const Sample& a = smallSample();
  const Sample b = generatePacking(smallSettings());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.seed, 1u);

  PackSettings other = smallSettings();
  other.seed = 2;
  const Sample c = generatePacking(other);
  ASSERT_EQ(c.size(), a.size());
  EXPECT_NE(c.radius, a.radius);
  EXPECT_NE(c.position, a.position);
  EXPECT_EQ(c.seed, 2u);
}

TEST(Packing, WithinToleranceInsideTheBoxAtTheCompacity) {
  const PackSettings settings = smallSettings();
  const Sample& s = smallSample();
  ASSERT_EQ(s.size(), 800u);
  const double rMin = *std::min_element(s.radius.begin(), s.radius.end());
  const double rMax = *std::max_element(s.radius.begin(), s.radius.end());
  EXPECT_NEAR(rMax / rMin, settings.radius_ratio, 0.05);
  EXPECT_NEAR(solidFraction(s), settings.compacity, 1e-12);
  EXPECT_LT(largestOverlap(s), settings.overlap_tolerance * rMin);
  EXPECT_GT(largestOverlap(s), 0.0);  // dense: spheres touch
  EXPECT_EQ(s.box.lo, Vec3{});
  EXPECT_EQ(s.box.hi, settings.box);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 p = s.position[i];
    const double r = s.radius[i];
    ASSERT_TRUE(p.x - r >= 0 && p.y - r >= 0 && p.z - r >= 0) << "sphere " << i;
    ASSERT_TRUE(p.x + r <= s.box.hi.x && p.y + r <= s.box.hi.y && p.z + r <= s.box.hi.z)
        << "sphere " << i;
  }
}

TEST(Packing, Isotropic) {
  const Sample& s = smallSample();
  std::vector<Vec3> directions;
  for (const IndexPair& p : linkPairs(s, interactionRangeFor(s, 12))) {
    const Vec3 d = s.position[p.b] - s.position[p.a];
    directions.push_back(d * (1 / norm(d)));
  }
  // 800 spheres give ~4800 links: sampling noise alone is ~0.01; the 10,000-sphere default
  // measures 0.006 (docs/SAMPLE.md)
  EXPECT_LT(fabricDeviator(fabricTensor(directions)), 0.03);
}

TEST(Packing, ExplicitRadii) {
  PackSettings settings = smallSettings();
  settings.r_min = 1.5e-3;
  settings.r_max = 2.5e-3;
  const Sample s = generatePacking(settings);
  const auto [lo, hi] = std::minmax_element(s.radius.begin(), s.radius.end());
  EXPECT_GE(*lo, 1.5e-3);
  EXPECT_LT(*hi, 2.5e-3);
  EXPECT_LT(*lo, 1.52e-3);
  EXPECT_GT(*hi, 2.48e-3);
  EXPECT_LT(largestOverlap(s), settings.overlap_tolerance * 1.5e-3);
  const double expected = expectedSolidVolume(800, 1.5e-3, 2.5e-3) / s.box.volume();
  EXPECT_NEAR(solidFraction(s), expected, 0.02);
}

TEST(Packing, TooDenseJamsAndSaysSo) {
  PackSettings settings = smallSettings();
  settings.compacity = 0.61;
  try {
    generatePacking(settings);
    FAIL() << "a jammed packing was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("jammed at compacity 0.6100"), std::string::npos)
        << e.what();
  }
}

TEST(Packing, RefusesImpossibleSettings) {
  PackSettings settings = smallSettings();
  settings.n_particles = 0;
  EXPECT_THROW(generatePacking(settings), std::invalid_argument);
  settings = smallSettings();
  settings.compacity = 0.7;
  EXPECT_THROW(generatePacking(settings), std::invalid_argument);
  settings = smallSettings();
  settings.box = {0.01, 0.01, 0.01};
  settings.n_particles = 1;  // a sphere of radius 5.2 mm in a 10 mm box
  EXPECT_THROW(generatePacking(settings), std::invalid_argument);
  settings = smallSettings();
  settings.r_min = 3e-3;
  settings.r_max = 2e-3;
  EXPECT_THROW(generatePacking(settings), std::invalid_argument);
}

TEST(Packing, ExpectedSolidVolume) {
  // the mean of R^3 for R uniform in [1, 2] is (16 - 1) / 4
  EXPECT_DOUBLE_EQ(expectedSolidVolume(3, 1, 2), 3 * 4.0 / 3.0 * std::numbers::pi * 15 / 4);
  EXPECT_DOUBLE_EQ(expectedSolidVolume(1, 2, 2), 4.0 / 3.0 * std::numbers::pi * 8);
}

}  // namespace
}  // namespace demcrete
