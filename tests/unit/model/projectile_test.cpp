// The projectile's analytic surface (model/projectile.hpp) and its mass properties
// (setup/impact_config.hpp), against hand-derived values: distances to the tip, the ogive's
// arc, the shank, the tail and its rim; the nose's length; a flat and a hemispherical nose's
// volume, centre of mass and inertia in closed form.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "model/body.hpp"
#include "setup/impact_config.hpp"

namespace demcrete {
namespace {

constexpr double pi = std::numbers::pi;

Body projectile(double crh, double a = 0.0127, double shank = 0.1016) {
  ImpactConfig c;
  c.nose = crh == 0 ? "flat" : "ogive";
  c.crh = crh;
  c.diameter = 2 * a;
  c.shank_length = shank;
  c.mass = 0.5;
  Body b = projectileBody(c);
  // its tip at the origin, its nose toward +y: the body lies at y < 0, u = -y
  b.normal = {0, 1, 0};
  b.position = -b.nose.tipDistance * b.normal;
  return b;
}

TEST(Projectile, TheOgivesNoseLengthIsHanchaksFromItsCrh) {
  // a sqrt(4 psi - 1): CRH 3 on 25.4 mm gives 42.1 mm (Hanchak et al. 1992)
  EXPECT_NEAR(noseLength(0.0127, 3.0), 0.0421, 5e-5);
  EXPECT_DOUBLE_EQ(noseLength(0.0127, 0.5), 0.0127);  // a hemisphere
  EXPECT_EQ(noseLength(0.0127, 0.0), 0.0);            // flat
}

TEST(Projectile, DistancesToTheOgiveMatchTheGeometryByHand) {
  const double a = 0.0127, psi = 3, s = 2 * a * psi, l = noseLength(a, psi), L = 0.1016;
  const Body b = projectile(psi, a, L);
  // ahead of the tip, on the axis: the tip is nearest (the ogive ends in a point)
  BodySurface at = surfaceOf(b, {0, 0.01, 0});
  EXPECT_NEAR(at.distance, 0.01, 1e-15);
  EXPECT_NEAR(at.normal.y, -1, 1e-15);
  // on the arc's normal at angle t from the shoulder, h outside: distance h, normal inward
  const double t = 0.5 * std::asin(l / s), h = 0.002;
  // the arc's centre at u = l, rho = -(s - a); the point at radius s + h from it
  const double u = l - (s + h) * std::sin(t), rho = -(s - a) + (s + h) * std::cos(t);
  at = surfaceOf(b, {rho, -u, 0});
  EXPECT_NEAR(at.distance, h, 1e-14);
  EXPECT_NEAR(at.normal.x, -std::cos(t), 1e-12);
  EXPECT_NEAR(at.normal.y, -std::sin(t), 1e-12);
  // the same point h inside: -h, the same normal (into the body)
  const double ui = l - (s - h) * std::sin(t), ri = -(s - a) + (s - h) * std::cos(t);
  at = surfaceOf(b, {0, -ui, ri});
  EXPECT_NEAR(at.distance, -h, 1e-14);
  // beside the shank, behind the tail, beyond the tail's rim
  at = surfaceOf(b, {a + 0.003, -(l + 0.5 * L), 0});
  EXPECT_NEAR(at.distance, 0.003, 1e-14);
  EXPECT_NEAR(at.normal.x, -1, 1e-15);
  at = surfaceOf(b, {0.001, -(l + L + 0.004), 0});
  EXPECT_NEAR(at.distance, 0.004, 1e-14);
  EXPECT_NEAR(at.normal.y, 1, 1e-15);
  at = surfaceOf(b, {a + 0.003, -(l + L + 0.004), 0});
  EXPECT_NEAR(at.distance, 0.005, 1e-14);
  EXPECT_NEAR(at.normal.x, -0.6, 1e-12);
  EXPECT_NEAR(at.normal.y, 0.8, 1e-12);
  // inside the shank, nearer its side than its tail
  at = surfaceOf(b, {a - 0.002, -(l + 0.5 * L), 0});
  EXPECT_NEAR(at.distance, -0.002, 1e-14);
}

TEST(Projectile, AFlatAndAHemisphericalNose) {
  const double a = 0.01, L = 0.05;
  const Body flat = projectile(0, a, L);
  BodySurface at = surfaceOf(flat, {0.004, 0.003, 0});  // ahead of the flat face
  EXPECT_NEAR(at.distance, 0.003, 1e-15);
  EXPECT_NEAR(at.normal.y, -1, 1e-15);
  at = surfaceOf(flat, {a + 0.003, 0.004, 0});  // beyond the face's rim
  EXPECT_NEAR(at.distance, 0.005, 1e-14);
  at = surfaceOf(flat, {0, -0.001, 0});  // just inside the face
  EXPECT_NEAR(at.distance, -0.001, 1e-15);
  EXPECT_NEAR(at.normal.y, -1, 1e-15);
  // a hemisphere: every point ahead is at |x - c| - a from its centre c
  const Body hemi = projectile(0.5, a, L);
  const Vec3 c{0, -a, 0}, x{0.007, 0.004, -0.002};
  at = surfaceOf(hemi, x);
  EXPECT_NEAR(at.distance, norm(x - c) - a, 1e-15);
  const Vec3 n = (c - x) * (1.0 / norm(c - x));
  EXPECT_NEAR(norm(at.normal - n), 0, 1e-14);
}

TEST(Projectile, MassPropertiesOfAFlatNoseAreACylindersAndOfAHemisphereTheirsToo) {
  const double a = 0.01, L = 0.05;
  ProjectileNose flat;
  ProjectileMass m = projectileMass(flat, a, L);
  EXPECT_NEAR(m.volume, pi * a * a * L, 1e-18);
  EXPECT_NEAR(m.tipDistance, 0.5 * L, 1e-15);
  EXPECT_NEAR(m.axial, 0.5 * a * a, 1e-16);
  EXPECT_NEAR(m.transverse, 0.25 * a * a + L * L / 12, 1e-15);
  // a hemisphere of radius a ahead of the shank: its centroid 3a/8 ahead of its base,
  // 2/5 a^2 about the axis per unit mass, (83/320) a^2 across through its own centroid
  ProjectileNose hemi{0.5, a, 0};
  m = projectileMass(hemi, a, L);
  const double vh = 2.0 / 3 * pi * a * a * a, vc = pi * a * a * L, v = vh + vc;
  EXPECT_NEAR(m.volume / v, 1, 1e-9);
  const double uh = a - 3.0 / 8 * a, uc = a + 0.5 * L;  // centroids behind the tip
  const double centre = (vh * uh + vc * uc) / v;
  EXPECT_NEAR(m.tipDistance / centre, 1, 1e-9);
  const double axial = (vh * 0.4 * a * a + vc * 0.5 * a * a) / v;
  EXPECT_NEAR(m.axial / axial, 1, 1e-9);
  const double across = (vh * (83.0 / 320 * a * a + (uh - centre) * (uh - centre)) +
                         vc * (0.25 * a * a + L * L / 12 + (uc - centre) * (uc - centre))) /
                        v;
  EXPECT_NEAR(m.transverse / across, 1, 1e-9);
}

TEST(Projectile, HanchaksProjectileIsSolidSteel) {
  // 0.50 kg in the volume of the ogive projectile: the density of steel (7,850 kg/m^3)
  const Body b = projectile(3.0);
  const double v = projectileMass(b.nose, b.radius, b.length).volume;
  EXPECT_NEAR(0.5 / v, 7850, 250);
}

}  // namespace
}  // namespace demcrete
