// Free bodies (boundary/body_motion.hpp): a projectile moved by the spheres' load on it, by
// the spheres' leapfrog. Checked by hand: a head-on elastic strike on one sphere conserves
// momentum to rounding and ends with the velocities of a 1D elastic collision; an axial
// projectile struck off its axis gains no sideways motion; with six degrees of freedom the
// total linear and angular momentum stay to rounding while the strike turns it; its motion
// refreshes only the body contacts, and finds the sphere it strikes.
#include <cmath>

#include <gtest/gtest.h>

#include "lattice.hpp"
#include "setup/impact_config.hpp"
#include "sim/simulation.hpp"

namespace demcrete::test {
namespace {

constexpr double r = 1e-3;

// one sphere at the origin, at rest, and a projectile above it flying down along -y, its
// tip `gap` above the sphere's top, offset sideways by `offset` along x
Simulation strike(const std::string& nose, const std::string& freedom, double offset,
                  double massRatio, double speed, double gap = 0.02 * r) {
  Sample s;
  s.position = {{0, 0, 0}};
  s.radius = {r};
  s.box = {{-r, -r, -r}, {r, r, r}};
  SimulationSettings set;
  set.spatialOrder = false;
  set.timeStep = 1e-8;
  Simulation sim(s, elasticMaterial(), set);
  ImpactConfig c;
  c.nose = nose;
  c.crh = nose == "hemispherical" ? 0.5 : 0.0;
  c.diameter = 4 * r;
  c.shank_length = 4 * r;
  c.mass = massRatio * sim.particles.mass[0];
  c.freedom = freedom;
  Body b = projectileBody(c);
  Shot shot;
  shot.direction = shot.axis = {0, -1, 0};
  // the tip `gap` above the point struck (aimProjectile); a hemisphere of radius a struck off
  // its axis: its centre a + r + gap from the sphere's
  const double a = 2 * r;
  const double tip = nose == "hemispherical"
                         ? std::sqrt((a + r + gap) * (a + r + gap) - offset * offset) - a
                         : r + gap;
  shot.point = {offset, tip - gap, 0};
  aimProjectile(b, shot, gap, speed);
  sim.setBodies({b});
  return sim;
}

struct Momenta {
  Vec3 linear, angular;  // about the origin
};
Momenta momenta(const Simulation& sim) {
  Momenta m;
  const Particles& p = sim.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    m.linear += p.mass[i] * p.velocity[i];
    m.angular += cross(p.position[i], p.mass[i] * p.velocity[i]) + p.inertia[i] * p.spin[i];
  }
  for (const Body& b : sim.bodies) {
    m.linear += b.mass * b.velocity;
    m.angular += cross(b.position, b.mass * b.velocity) + b.angularMomentum;
  }
  return m;
}

TEST(FreeBodies, AHeadOnStrikeIsAnElasticCollisionWithMomentumToRounding) {
  const double ratio = 10, v = 5;
  Simulation sim = strike("flat", "axial", 0, ratio, v);
  const double scale = ratio * sim.particles.mass[0] * v;
  const Momenta before = momenta(sim);
  bool touched = false;
  for (int i = 0; i < 3000; ++i) {
    sim.step();
    touched = touched || sim.bodies[0].normalForce > 0;
    ASSERT_NEAR(momenta(sim).linear.y, before.linear.y, 1e-12 * scale) << "step " << i;
  }
  ASSERT_TRUE(touched);
  EXPECT_EQ(sim.bodies[0].normalForce, 0.0);  // apart again
  // a linear spring without damping: v_p = (M - m) / (M + m) v, v_s = 2 M / (M + m) v
  EXPECT_NEAR(sim.bodies[0].velocity.y, -(ratio - 1) / (ratio + 1) * v, 1e-3 * v);
  EXPECT_NEAR(sim.particles.velocity[0].y, -2 * ratio / (ratio + 1) * v, 1e-3 * v);
  const EnergyBalance e = sim.energy();
  EXPECT_NEAR(e.initial, 0.5 * ratio * sim.particles.mass[0] * v * v, 1e-9 * e.initial);
  EXPECT_LT(std::abs(e.relativeError()), 1e-5);  // the contact's onset in a step
  EXPECT_EQ(e.work, 0.0);                        // the projectile is part of the system: no work
}

TEST(FreeBodies, AnAxialProjectileStruckOffItsAxisOnlyMovesAlongIt) {
  Simulation sim = strike("hemispherical", "axial", 0.8 * r, 10, 5);
  bool touched = false;
  for (int i = 0; i < 3000; ++i) {
    sim.step();
    touched = touched || sim.bodies[0].normalForce > 0;
  }
  ASSERT_TRUE(touched);
  EXPECT_GT(std::abs(sim.particles.velocity[0].x), 0.1);  // the sphere went sideways
  EXPECT_EQ(sim.bodies[0].velocity.x, 0.0);
  EXPECT_EQ(sim.bodies[0].velocity.z, 0.0);
  EXPECT_EQ(sim.bodies[0].angularVelocity, Vec3{});
}

TEST(FreeBodies, SixDegreesOfFreedomKeepMomentumAndAngularMomentumWhileTheStrikeTurnsIt) {
  const double ratio = 3, v = 5;
  Simulation sim = strike("hemispherical", "all", 0.8 * r, ratio, v);
  const double scale = ratio * sim.particles.mass[0] * v;
  const Momenta before = momenta(sim);
  for (int i = 0; i < 3000; ++i) {
    sim.step();
    const Momenta now = momenta(sim);
    ASSERT_LT(norm(now.linear - before.linear), 1e-12 * scale) << "step " << i;
    ASSERT_LT(norm(now.angular - before.angular), 1e-12 * scale * 4 * r) << "step " << i;
  }
  const Body& b = sim.bodies[0];
  EXPECT_GT(std::abs(b.velocity.x), 1e-3);  // pushed sideways
  EXPECT_GT(norm(b.angularVelocity), 1.0);  // and turned [rad/s]
  EXPECT_LT(std::abs(sim.energy().relativeError()), 1e-4);
}

TEST(FreeBodies, AFreeBodysMotionRefreshesOnlyTheBodyContactsAndFindsTheSphere) {
  // from 20 skins away: the projectile crosses many half skins before it strikes
  Simulation sim = strike("flat", "axial", 0, 10, 5, 4 * r);
  const std::size_t rebuilds = sim.detection().rebuilds();
  ASSERT_EQ(sim.bodyContacts.size(), 0u);
  bool touched = false;
  for (int i = 0; i < 100000 && !touched; ++i) {
    sim.step();
    touched = sim.bodies[0].normalForce > 0;
    if (!touched) ASSERT_GT(sim.bodies[0].position.y - sim.bodies[0].nose.tipDistance, 0.5 * r);
  }
  ASSERT_TRUE(touched);
  EXPECT_EQ(sim.detection().rebuilds(), rebuilds);  // the sphere never moved a half skin
  // the first touch, once moved on by the step that felt it: under two steps' travel
  const double overlap = r - (sim.bodies[0].position.y - sim.bodies[0].nose.tipDistance);
  EXPECT_GT(overlap, 0);
  EXPECT_LT(overlap, 2 * 5 * 1e-8 * (1 + 1e-9));
}

}  // namespace
}  // namespace demcrete::test
