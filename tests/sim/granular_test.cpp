// A granular material (material.links = false): no links whatever the interaction range,
// two touching spheres interact by the contact law alone (SPEC 4.2: Kn times the overlap,
// no tension), and the first time step is estimated though no sphere touches.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/simulation.hpp"

namespace demcrete::test {
namespace {

constexpr double radius = 1e-3;   // [m]
constexpr double overlap = 5e-7;  // [m]: Kn 2 overlap stays under the tensile limit T A_int

Sample pair(double distance) {
  Sample s;
  s.position = {{0, 0, 0}, {distance, 0, 0}};
  s.radius = {radius, radius};
  return s;
}

Material granular() {
  Material m;
  m.links = false;
  m.damping = 0.0;
  return m;
}

SimulationSettings fixedStep() {
  SimulationSettings s;
  s.spatialOrder = false;
  s.timeStep = 1e-9;  // [s]
  return s;
}

// Kn = alpha E R_avg (SPEC 4)
double normalStiffness(const Material& m) { return m.alpha * m.young * radius; }

TEST(Granular, NoLinksWithinTheInteractionRange) {
  Material m = granular();
  m.interaction_range = 1.5;  // would link the pair
  const Simulation sim(pair(2 * radius - overlap), m, fixedStep());
  EXPECT_EQ(sim.links.size(), 0u);
  EXPECT_EQ(sim.initialLinks(), 0u);
  EXPECT_EQ(sim.brokenLinks(), 0u);
  ASSERT_EQ(sim.contacts.size(), 1u);
}

TEST(Granular, TouchingSpheresPushByKnTimesOverlapAndNeverPull) {
  const Material m = granular();
  Simulation sim(pair(2 * radius - overlap), m, fixedStep());
  ASSERT_EQ(sim.links.size(), 0u);
  sim.step();
  // at rest: the normal spring only, b pushed along +x
  const double fn = normalStiffness(m) * overlap;
  ASSERT_EQ(sim.contacts.size(), 1u);
  EXPECT_NEAR(sim.contacts.results.normalForce[0], fn, 1e-9 * fn);
  EXPECT_NEAR(sim.contacts.results.forceOnB[0].x, fn, 1e-9 * fn);
  // pulled apart, within the skin (still a candidate): no force at all, no tension
  sim.particles.position[1] = {2 * radius + overlap, 0, 0};
  sim.particles.velocity = {{}, {}};
  sim.step();
  ASSERT_EQ(sim.contacts.size(), 1u);
  EXPECT_EQ(sim.contacts.results.normalForce[0], 0.0);
  EXPECT_EQ(norm(sim.contacts.results.forceOnB[0]), 0.0);
}

TEST(Granular, ALinkWouldPullBack) {
  // the same pair with links: the link made at 2R - overlap pulls when opened by 2 overlaps
  Material m = granular();
  m.links = true;
  Simulation sim(pair(2 * radius - overlap), m, fixedStep());
  ASSERT_EQ(sim.links.size(), 1u);
  sim.particles.position[1] = {2 * radius + overlap, 0, 0};
  sim.step();
  const double fn = -normalStiffness(m) * 2 * overlap;
  EXPECT_NEAR(sim.links.results.normalForce[0], fn, 1e-9 * std::abs(fn));
}

TEST(Granular, FirstTimeStepAsIfTouching) {
  // apart beyond the skin: no contact candidate, yet a step: each sphere as touching one of
  // its own size, the rotational stiffness Ks R^2 + Kr = 2 beta Kn R^2 (alpha_r = 1) giving
  // sqrt(I / K_rot) = sqrt(0.4 m / (0.5 Kn)), under sqrt(m / Kn)
  const Material m = granular();
  SimulationSettings s = fixedStep();
  s.timeStep = 0;
  s.timeStepSafety = 0.5;
  const Simulation sim(pair(3 * radius), m, s);
  ASSERT_EQ(sim.contacts.size(), 0u);
  const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
  const double kRot = (m.beta + m.rolling_stiffness * m.beta) * normalStiffness(m);
  const double critical = std::sqrt(0.4 * mass / kRot);
  EXPECT_NEAR(sim.criticalTimeStep(), critical, 1e-12 * critical);
  EXPECT_NEAR(sim.timeStep(), 0.5 * critical, 1e-12 * critical);
}

TEST(Granular, FirstTimeStepCountsEveryCandidate) {
  // within the skin but apart: counted as touching, with the arm of the gap (R each here)
  const Material m = granular();
  SimulationSettings s = fixedStep();
  s.timeStep = 0;
  const Simulation one(pair(2 * radius + overlap), m, s);
  ASSERT_EQ(one.contacts.size(), 1u);
  const Simulation alone(pair(3 * radius), m, s);
  // the same stiffness (Kn, Ks and Kr of the pair): the arm differs by overlap / 2 only
  EXPECT_NEAR(one.criticalTimeStep(), alone.criticalTimeStep(), 1e-3 * alone.criticalTimeStep());
  EXPECT_LT(one.criticalTimeStep(), alone.criticalTimeStep());
}

}  // namespace
}  // namespace demcrete::test
