// The compacity profile against hand-derived volumes: a sphere's volume deeper than a depth
// from a box's face, edge and corner and from a cylinder's curved wall and end plane (caps,
// octants, a sphere inside a coaxial cylinder), and the layers' fractions of two spheres.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "record/compacity_profile.hpp"

namespace demcrete {
namespace {

constexpr double sphere = 4.0 / 3.0 * std::numbers::pi;  // the unit sphere's volume
constexpr double exact = 1e-9;                           // relative

// the volume of a unit sphere's cap of height h
double cap(double h) { return std::numbers::pi * h * h * (3 - h) / 3; }

const Box cube{{0, 0, 0}, {10, 10, 10}};
const SampleShape box{};

TEST(CompacityProfile, SphereAtAFaceOfABox) {
  // centre 1 from the x = 0 face (the slices cross the face), then from z = 0 (the slices'
  // range is cut)
  for (const Vec3& c : {Vec3{1, 5, 5}, Vec3{5, 5, 1}}) {
    EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, c, 1, 0), sphere, exact * sphere);
    EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, c, 1, 1), sphere / 2, exact * sphere);
    EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, c, 1, 0.5), sphere - cap(0.5), exact * sphere);
    EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, c, 1, 1.7), cap(0.3), exact * sphere);
    EXPECT_EQ(sphereVolumeDeeperThan(cube, box, c, 1, 2), 0.0);
  }
}

TEST(CompacityProfile, SphereAtAnEdgeAndACornerOfABox) {
  EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, {1, 1, 5}, 1, 1), sphere / 4, exact * sphere);
  EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, {1, 5, 1}, 1, 1), sphere / 4, exact * sphere);
  EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, {1, 1, 1}, 1, 1), sphere / 8, exact * sphere);
  // half a sphere over the face, a cap over the other: the half's share of the cap is half
  EXPECT_NEAR(sphereVolumeDeeperThan(cube, box, {1, 1.5, 5}, 1, 1), (sphere - cap(0.5)) / 2,
              exact * sphere);
}

TEST(CompacityProfile, SphereInACylinder) {
  // a cylinder of radius 3 along y, 20 long
  const Box bounds{{0, 0, 0}, {6, 20, 6}};
  const SampleShape cylinder{ShapeKind::cylinder, 1, 6, 20};
  const Vec3 onAxis{3, 10, 3};
  EXPECT_NEAR(sphereVolumeDeeperThan(bounds, cylinder, onAxis, 1, 1.9), sphere, exact * sphere);
  // inside the coaxial cylinder of radius a = 0.5: 4/3 pi (1 - (1 - a^2)^(3/2))
  EXPECT_NEAR(sphereVolumeDeeperThan(bounds, cylinder, onAxis, 1, 2.5),
              sphere * (1 - std::pow(0.75, 1.5)), exact * sphere);
  // the end plane y = 0 cuts a cap
  EXPECT_NEAR(sphereVolumeDeeperThan(bounds, cylinder, {3, 1, 3}, 1, 0.5), sphere - cap(0.5),
              exact * sphere);
  // touching the curved wall from inside, its centre 1 deep: the region deeper than 1 is the
  // convex disc of radius 2 about the axis, which holds less than the half beyond its tangent
  const double touching = sphereVolumeDeeperThan(bounds, cylinder, {5, 10, 3}, 1, 1);
  EXPECT_LT(touching, sphere / 2);
  EXPECT_GT(touching, sphere / 2 * 0.85);
  EXPECT_NEAR(shapeVolumeDeeperThan(bounds, cylinder, 1), std::numbers::pi * 4 * 18, 1e-12);
}

TEST(CompacityProfile, LayersOfTwoSpheres) {
  // one sphere against the x = 0 face, one at the centre of the cube (the bulk)
  Sample s;
  s.box = cube;
  s.position = {{1, 5, 5}, {5, 5, 5}};
  s.radius = {1, 1};
  const CompacityProfile p = compacityProfile(s, 1, 3);
  ASSERT_EQ(p.edges.size(), 6u);  // 0, 1, ..., 5: the centre lies 5 deep
  ASSERT_EQ(p.fraction.size(), 5u);
  EXPECT_NEAR(p.fraction[0], sphere / 2 / (1000 - 512), exact);
  EXPECT_NEAR(p.fraction[1], sphere / 2 / (512 - 216), exact);
  EXPECT_EQ(p.fraction[2], 0.0);
  EXPECT_EQ(p.fraction[3], 0.0);
  EXPECT_NEAR(p.fraction[4], sphere / 8, exact);  // the cube [4, 6]^3 holds the centre sphere
  EXPECT_NEAR(p.bulk, sphere / 64, exact);        // [3, 7]^3
  ASSERT_EQ(p.deviation.size(), 3u);
  EXPECT_NEAR(p.deviation[0], p.fraction[0] / p.bulk - 1, exact);
  EXPECT_EQ(p.deviation[2], -1.0);
  EXPECT_EQ(p.worstDeviation, -1.0);
  // no bulk core in a thin box: no deviations
  s.box = {{0, 0, 0}, {10, 10, 4}};
  s.position = {{1, 5, 2}};
  s.radius = {1};
  EXPECT_TRUE(compacityProfile(s, 1, 3).deviation.empty());
}

}  // namespace
}  // namespace demcrete
