// The projectile's analytic surface (model/projectile.hpp) and its mass properties
// (setup/impact_config.hpp), against hand-derived values: distances to the tip, the ogive's
// arc, the shank, the tail and its rim; the nose's length; a flat and a hemispherical nose's
// volume, centre of mass and inertia in closed form.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "model/body.hpp"
#include "protocol/impact.hpp"
#include "record/body_polydata.hpp"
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

TEST(Projectile, InsideAShortShanksNoseTheTailMayBeNearest) {
  // a hemisphere of 5 mm on a 2 mm shank: on the axis 0.5 mm ahead of the shoulder, the
  // tail is 2.5 mm behind, the arc 4.5 mm ahead
  const double a = 0.005, L = 0.002;
  const Body b = projectile(0.5, a, L);
  const BodySurface at = surfaceOf(b, {0, -(a - 0.0005), 0});
  EXPECT_NEAR(at.distance, -0.0025, 1e-15);
  EXPECT_NEAR(at.normal.y, 1, 1e-15);  // against the tail's outward normal (-y)
}

TEST(Projectile, ItsLowestPointAlongAnyDirectionIsTheSurfacesOwn) {
  // against a fine sampling of the surface of revolution, for an ogive and a hemisphere
  for (double crh : {0.5, 3.0}) {
    const Body b = projectile(crh);
    const double back = b.nose.length + b.length;
    for (const Vec3 n : {Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{1, 0, 0}, Vec3{0.6, -0.8, 0},
                         Vec3{0.6, 0.8, 0}, Vec3{0, 0.28, -0.96}}) {
      double lowest = 1e9;
      for (int i = 0; i <= 4000; ++i) {
        const double u = back * i / 4000;
        const double rho = projectileSection(b.nose, b.radius, b.length, u);
        for (int j = 0; j < 360; ++j) {
          const double t = 2 * pi * j / 360;
          const Vec3 x{rho * std::cos(t), -u, rho * std::sin(t)};  // the tip at the origin
          lowest = std::min(lowest, dot(x, n));
        }
      }
      EXPECT_NEAR(lowestAlong(b, n), lowest, 2e-5 * b.radius)
          << "crh " << crh << " n " << n.x << " " << n.y << " " << n.z;
      EXPECT_LE(lowestAlong(b, n), lowest + 1e-15);
    }
  }
}

TEST(Projectile, CratersCountTheSpheresGoneByWhereTheyStarted) {
  // a cubic lattice of 1 mm spheres 2 mm apart in a 40 x 10 x 40 mm slab struck on y_hi:
  // the columns within 6 mm of the shot line moved away in the top two layers (entry), those
  // within 4 mm lost their links in the bottom layer (exit)
  Particles p;
  std::vector<Vec3> start;
  std::vector<std::uint32_t> before, now;
  const Box box{{0, 0, 0}, {0.04, 0.01, 0.04}};
  std::size_t entry = 0, exit = 0, entryColumns = 0, exitColumns = 0;
  for (int i = 0; i < 20; ++i)
    for (int k = 0; k < 20; ++k) {
      const Vec3 c{0.001 + 0.002 * i, 0, 0.001 + 0.002 * k};
      const double rho = std::hypot(c.x - 0.02, c.z - 0.02);
      entryColumns += rho < 0.006;
      exitColumns += rho < 0.004;
      for (int j = 0; j < 5; ++j) {
        Vec3 x{c.x, 0.001 + 0.002 * j, c.z};
        start.push_back(x);
        p.radius.push_back(0.001);
        before.push_back(j == 2 ? 0 : 6);  // the middle layer had no links: never loose
        now.push_back(before.back());
        if (rho < 0.006 && j >= 3) {
          x.y += 0.005;  // more than a mean diameter (2 mm)
          ++entry;
        }
        if (rho < 0.004 && j == 0) {
          now.back() = 0;
          ++exit;
        }
        if (j == 2) now.back() = 0;
        p.position.push_back(x);
      }
    }
  Shot shot;
  shot.face = 3;  // y_hi
  const Craters c = cratersOf(p, start, before, now, box, shot);
  EXPECT_EQ(c.entry.spheres, entry);
  EXPECT_EQ(c.exit.spheres, exit);
  const double compacity = 2000 * 4.0 / 3 * pi * 1e-9 / (0.04 * 0.01 * 0.04);
  EXPECT_NEAR(c.entry.volume, entry * 4.0 / 3 * pi * 1e-9 / compacity, 1e-18);
  // the footprint: the columns' discs, which touch but do not overlap
  EXPECT_NEAR(pi * c.entry.diameter * c.entry.diameter / 4, entryColumns * pi * 1e-6,
              0.05 * entryColumns * pi * 1e-6);  // the raster of R_min / 4 cells: +3.5 %
  EXPECT_NEAR(pi * c.exit.diameter * c.exit.diameter / 4, exitColumns * pi * 1e-6,
              0.05 * exitColumns * pi * 1e-6);
}

TEST(Projectile, ItsSnapshotSurfaceIsClosedWithItsNormalsOutward) {
  for (double crh : {0.0, 0.5, 3.0}) {
    const Body b = projectile(crh);
    const TriangleMesh m = analyticBodyTriangles(b, Box{}, 32);
    double volume = 0;
    for (const auto& [i, j, k] : m.triangle) {
      const Vec3 &x = m.vertex[i], &y = m.vertex[j], &z = m.vertex[k];
      const Vec3 n = cross(y - x, z - x);
      ASSERT_GT(norm(n), 0);  // none degenerate
      // convex: every face looks away from the centre of mass
      EXPECT_GT(dot(n, (x + y + z) * (1.0 / 3) - b.position), 0) << "crh " << crh;
      volume += dot(x - b.position, cross(y - b.position, z - b.position)) / 6;
    }
    // the facets' volume a little under the solid's (inscribed rings)
    const double exact = projectileMass(b.nose, b.radius, b.length).volume;
    EXPECT_LT(volume, exact);
    EXPECT_GT(volume, 0.98 * exact) << "crh " << crh;
  }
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
