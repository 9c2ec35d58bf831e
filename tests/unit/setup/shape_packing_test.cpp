// Packings of a cylinder (axis y) and a disc (axis z) on a few hundred spheres: every centre
// inside, no sphere over the curved wall or the end planes beyond the tolerance, the target
// compacity of the shape's own volume, near-isotropic links, 12 links per sphere after the
// gamma solve, and the same bits from the same seed. No timing assertions.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "detect/cell_grid.hpp"
#include "setup/packing.hpp"
#include "setup/sample_measures.hpp"

namespace demcrete {
namespace {

constexpr double testScale = 0.43;  // as packing_test: the paper's sphere sizes in 800 spheres

// 30 x 60 mm, 628 spheres (800 pi / 4: the box test's sphere sizes)
PackSettings cylinderSettings() {
  PackSettings s;
  s.shape = {ShapeKind::cylinder, cylinderAxis, experimentDiameter * testScale,
             experimentCylinderHeight * testScale};
  s.n_particles = 628;
  s.compacity = 0.57;  // as the 800-sphere box: the two have the same wall area per volume
  return s;
}

// 40 x 20 mm, 334 spheres at the paper's sphere sizes; more wall per volume than the box
PackSettings discSettings() {
  PackSettings s;
  s.shape = {ShapeKind::disc, discAxis, 0.04, 0.02};
  s.n_particles = 334;
  s.compacity = 0.56;
  return s;
}

struct Case {
  const char* name;
  PackSettings settings;
};

class ShapePacking : public testing::TestWithParam<Case> {
 protected:
  static const Sample& sampleOf(const Case& c) {
    static const Sample cylinder = generatePacking(cylinderSettings());
    static const Sample disc = generatePacking(discSettings());
    return c.settings.shape.kind == ShapeKind::cylinder ? cylinder : disc;
  }
};

TEST_P(ShapePacking, InsideTheWallsAtTheCompacity) {
  const PackSettings& settings = GetParam().settings;
  const Sample& s = sampleOf(GetParam());
  ASSERT_EQ(s.size(), std::size_t(settings.n_particles));
  EXPECT_EQ(s.shape, settings.shape);
  EXPECT_EQ(s.box.lo, Vec3{});
  EXPECT_EQ(component(s.box.size(), settings.shape.axis), settings.shape.length);
  EXPECT_EQ(component(s.box.size(), (settings.shape.axis + 1) % 3), settings.shape.diameter);
  const double rMin = *std::min_element(s.radius.begin(), s.radius.end());
  const double tolerance = settings.overlap_tolerance * rMin;
  double solid = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3& p = s.position[i];
    const double r = s.radius[i];
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    // the centre inside, the sphere within the walls (curved and ends) to the tolerance
    ASSERT_GT(wallDistance(s, p), 0.0) << "sphere " << i;
    ASSERT_LE(axisDistance(s.box, s.shape, p) + r, 0.5 * s.shape.diameter + tolerance)
        << "sphere " << i;
    const double along = component(p, s.shape.axis);
    ASSERT_GE(along - r, -tolerance) << "sphere " << i;
    ASSERT_LE(along + r, s.shape.length + tolerance) << "sphere " << i;
  }
  EXPECT_NEAR(solid / shapeVolume(s.box, s.shape), settings.compacity, 1e-12);
  double largest = 0;
  for (const IndexPair& p : pairsWithin(s.position, s.radius, 1.0, 0.0))
    largest =
        std::max(largest, s.radius[p.a] + s.radius[p.b] - norm(s.position[p.b] - s.position[p.a]));
  EXPECT_LT(largest, tolerance);
  EXPECT_GT(largest, 0.0);  // dense: spheres touch
  // the random start fills the whole cross-section: some sphere touches the curved wall
  double nearest = 1;
  for (std::size_t i = 0; i < s.size(); ++i)
    nearest = std::min(nearest, 0.5 * s.shape.diameter -
                                    axisDistance(s.box, s.shape, s.position[i]) - s.radius[i]);
  EXPECT_LT(nearest, tolerance);
}

TEST_P(ShapePacking, TwelveLinksNearIsotropic) {
  const SampleReport r = measureSample(sampleOf(GetParam()), 12);
  EXPECT_GE(r.mean_links, 12.0);
  EXPECT_LT(r.mean_links, 12.0 + 4.0 / double(r.n_particles));  // the next pair overshoots
  EXPECT_GT(r.interaction_range, 1.0);
  // sampling noise with L links is ~1/sqrt(L): 0.017 for the cylinder's 3,800 links, 0.024
  // for the disc's 2,000; measured 0.017 and 0.026
  EXPECT_LT(r.isotropy, 0.05);
  EXPECT_EQ(r.max_wall_overlap, 0.0);
  EXPECT_NEAR(r.compacity, GetParam().settings.compacity, 1e-12);
  EXPECT_EQ(r.shape.kind, GetParam().settings.shape.kind);
  EXPECT_FALSE(r.compacity_profile.fraction.empty());
}

TEST_P(ShapePacking, SameSeedSameBits) {
  const Sample again = generatePacking(GetParam().settings);
  EXPECT_EQ(again.position, sampleOf(GetParam()).position);
  EXPECT_EQ(again.radius, sampleOf(GetParam()).radius);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ShapePacking,
                         testing::Values(Case{"cylinder", cylinderSettings()},
                                         Case{"disc", discSettings()}),
                         [](const testing::TestParamInfo<Case>& c) { return c.param.name; });

TEST(ShapePacking, RefusesAShapeTooThinForItsSpheres) {
  PackSettings s = cylinderSettings();
  s.shape.diameter = 0.004;
  s.n_particles = 2;
  EXPECT_THROW(generatePacking(s), std::invalid_argument);
  s = cylinderSettings();
  s.shape.length = 0;
  EXPECT_THROW(generatePacking(s), std::invalid_argument);
}

TEST(SampleShape, Geometry) {
  const Box box{{0, 0, 0}, {2, 5, 2}};
  const SampleShape cylinder{ShapeKind::cylinder, 1, 2, 5};
  EXPECT_DOUBLE_EQ(shapeVolume(box, cylinder), std::numbers::pi * 5);
  EXPECT_DOUBLE_EQ(shapeVolume(box, SampleShape{}), 20);
  EXPECT_DOUBLE_EQ(axisDistance(box, cylinder, {1.6, 3, 1.8}), 1.0);
  EXPECT_DOUBLE_EQ(wallDistance(box, cylinder, {1.3, 2.5, 1.4}), 0.5);  // the curved wall
  EXPECT_DOUBLE_EQ(wallDistance(box, cylinder, {1, 0.2, 1}), 0.2);      // an end plane
  EXPECT_LT(wallDistance(box, cylinder, {1.9, 2.5, 1.9}), 0.0);         // in a box corner
  EXPECT_NEAR(wallDistance(box, SampleShape{}, {1.9, 2.5, 1.9}), 0.1, 1e-15);
}

}  // namespace
}  // namespace demcrete
