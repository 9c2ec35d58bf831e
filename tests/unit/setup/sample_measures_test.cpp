// The sample report's measures against hand-derived values: the fabric deviator of simple
// direction sets, histogram bins, and every measure of a simple cubic lattice.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "record/sample_report.hpp"
#include "setup/sample_measures.hpp"

namespace demcrete {
namespace {

TEST(Fabric, DeviatorOfSimpleDirectionSets) {
  const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  EXPECT_NEAR(fabricDeviator(fabricTensor({x, y, z, -x})), std::sqrt(1.5 * (1.0 / 24)), 1e-15);
  EXPECT_NEAR(fabricDeviator(fabricTensor({x, y, z})), 0.0, 1e-15);
  EXPECT_NEAR(fabricDeviator(fabricTensor({y, -y, y})), 1.0, 1e-15);
  // links in the x-z plane only: F = diag(1/2, 0, 1/2), F':F' = 1/6
  EXPECT_NEAR(fabricDeviator(fabricTensor({x, z})), 0.5, 1e-15);
  // the 8 cube diagonals: isotropic, with off-diagonal terms that cancel
  std::vector<Vec3> diagonals;
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0})
      for (double c : {-1.0, 1.0}) diagonals.push_back(Vec3{a, b, c} * (1 / std::sqrt(3.0)));
  EXPECT_NEAR(fabricDeviator(fabricTensor(diagonals)), 0.0, 1e-15);
  // a frame rotation does not change it
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(fabricDeviator(fabricTensor({{c, s, 0}, {-s, c, 0}})), 0.5, 1e-15);
  EXPECT_EQ(fabricDeviator(fabricTensor({})), 0.0);
}

TEST(Histogram, EqualBinsTopEdgeInLastBin) {
  const Histogram h = histogram({0.0, 0.1, 0.25, 0.5, 0.99, 1.0, 1.5, -0.1}, 0.0, 1.0, 4);
  EXPECT_EQ(h.counts, (std::vector<std::int64_t>{2, 1, 1, 2}));
  EXPECT_EQ(histogram({2.0, 2.0}, 2.0, 2.0, 3).counts, (std::vector<std::int64_t>{2, 0, 0}));
}

// 3 x 3 x 3 touching spheres of radius 0.5 on a unit lattice in a 3 x 3 x 3 box
Sample cubicLattice() {
  Sample s;
  s.box = {{0, 0, 0}, {3, 3, 3}};
  s.seed = 9;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        s.position.push_back({0.5 + i, 0.5 + j, 0.5 + k});
        s.radius.push_back(0.5);
      }
  return s;
}

TEST(SampleMeasures, CubicLattice) {
  const SampleReport r = measureSample(cubicLattice(), 4.0);
  EXPECT_EQ(r.n_particles, 27u);
  EXPECT_EQ(r.box, (Vec3{3, 3, 3}));
  EXPECT_EQ(r.seed, 9u);
  EXPECT_NEAR(r.compacity, std::numbers::pi / 6, 1e-15);
  EXPECT_EQ(r.r_min, 0.5);
  EXPECT_EQ(r.r_max, 0.5);
  EXPECT_EQ(r.r_mean, 0.5);
  EXPECT_EQ(r.max_overlap, 0.0);
  EXPECT_EQ(r.max_wall_overlap, 0.0);
  // 54 nearest-neighbour pairs at D = R_a + R_b: 4 links per sphere at gamma = 1
  EXPECT_EQ(r.interaction_range, 1.0);
  EXPECT_EQ(r.links, 54u);
  EXPECT_DOUBLE_EQ(r.mean_links, 4.0);
  EXPECT_NEAR(r.isotropy, 0.0, 1e-15);
  EXPECT_NEAR(r.fabric[1][1], 1.0 / 3, 1e-15);
  // 36 links across y (|cos theta| = 0), 18 along it (1)
  ASSERT_EQ(r.orientation_histogram.counts.size(), std::size_t(orientationHistogramBins));
  EXPECT_EQ(r.orientation_histogram.counts.front(), 36);
  EXPECT_EQ(r.orientation_histogram.counts.back(), 18);
  ASSERT_EQ(r.radius_histogram.counts.size(), std::size_t(radiusHistogramBins));
  EXPECT_EQ(r.radius_histogram.counts.front(), 27);
}

TEST(SampleMeasures, OverlapsAndLongerRange) {
  Sample s = cubicLattice();
  s.position[13].x += 0.1;  // the centre sphere moves toward its +x neighbour
  s.position[0].x -= 0.05;  // a corner sphere pushes into the x = 0 wall
  const SampleReport r = measureSample(s, 12.0);
  EXPECT_NEAR(r.max_overlap, 0.2, 1e-12);  // 0.1 / r_min
  EXPECT_NEAR(r.max_wall_overlap, 0.1, 1e-12);
  // 12 links per sphere needs the face diagonals (sqrt 2) too, and more
  EXPECT_GT(r.interaction_range, std::sqrt(2.0) - 0.1);
  EXPECT_GE(r.mean_links, 12.0);
  const nlohmann::ordered_json json = toJson(r);
  for (const char* key :
       {"n_particles", "compacity", "r_min", "r_max", "r_mean", "interaction_range", "mean_links",
        "isotropy", "radius_histogram", "orientation_histogram", "generation_seconds"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_EQ(json["orientation_histogram"]["edges"].size(),
            std::size_t(orientationHistogramBins + 1));
  EXPECT_EQ(json["links"], r.links);
}

}  // namespace
}  // namespace demcrete
