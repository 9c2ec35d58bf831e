// Plates and servo: sphere-plate contacts by hand, and a stress servo that reaches its
// target and holds it within 1 % while a neighbour plate moves.
#include <gtest/gtest.h>

#include "lattice.hpp"
#include "sim/simulation.hpp"

namespace demcrete::test {
namespace {

SimulationSettings inOrder() {
  SimulationSettings s;
  s.spatialOrder = false;
  return s;
}

// the lattice's bounding box: every sphere touches the plates it faces
Box boundingBox(const Sample& s) {
  Box b{s.position[0], s.position[0]};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3& p = s.position[i];
    const double r = s.radius[i];
    b.lo = {std::min(b.lo.x, p.x - r), std::min(b.lo.y, p.y - r), std::min(b.lo.z, p.z - r)};
    b.hi = {std::max(b.hi.x, p.x + r), std::max(b.hi.y, p.y + r), std::max(b.hi.z, p.z + r)};
  }
  return b;
}

TEST(Plates, SpherePlateContactByHand) {
  Sample s;
  const double r = 1e-3;
  s.position = {{0, 0, 0}};
  s.radius = {r};
  Material m = elasticMaterial();
  SimulationSettings set = inOrder();
  set.timeStep = 1e-8;
  Simulation sim(s, m, set);
  sim.addBoxPlates({{-2 * r, -2 * r, -2 * r}, {2 * r, 0.999 * r, 2 * r}}, 0.0, 0.5);
  ASSERT_EQ(sim.plateContacts.size(), 1u);  // only y+ is within the skin
  sim.step();
  const double kn = m.alpha * m.young * r;  // as a contact with R_avg = R
  const double overlap = 1e-3 * r;
  EXPECT_NEAR(sim.plates[3].normalForce, kn * overlap, 1e-9 * kn * overlap);
  EXPECT_NEAR(sim.particles.force[0].y, -kn * overlap, 1e-9 * kn * overlap);
  EXPECT_NEAR(plateStress(sim.plates, 3), kn * overlap / (16 * r * r), 1e-6);
  // the platen's friction: slide the sphere along x (held: no spin, same overlap) past
  // Ks us = 0.5 Fn, i.e. us > 2 um
  for (int i = 0; i < 400; ++i) {
    sim.particles.velocity[0] = {1.0, 0, 0};
    sim.particles.spin[0] = {};
    sim.particles.position[0] = {sim.particles.position[0].x, 0, 0};
    sim.step();
  }
  EXPECT_NEAR(std::abs(sim.particles.force[0].x), 0.5 * kn * overlap, 1e-6 * kn * overlap);
  EXPECT_LT(sim.particles.force[0].x, 0.0);  // opposes the sliding
}

TEST(Plates, StressServoReachesAndHoldsItsTarget) {
  const Sample s = lattice(6);
  Material m = elasticMaterial();
  m.damping = 0.3;
  Simulation sim(s, m, inOrder());
  sim.addBoxPlates(boundingBox(s), 0.0, 0.0);
  const double target = 2e6;  // Pa
  for (auto& c : sim.plateControls) c = {PlateControl::Mode::stress, target};
  sim.servo.maxSpeed = 0.05;
  for (int i = 0; i < 20000; ++i) sim.step();
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    for (int n = 0; n < 6; ++n)
      ASSERT_NEAR(plateStress(sim.plates, n), target, 0.01 * target)
          << "plate " << n << " step " << i;
  }
  // a neighbour plate (x+) now moves inward; the servoed y and z plates hold the target
  sim.plateControls[1] = {PlateControl::Mode::velocity, 0.2};  // m/s: strain rate 16 1/s
  for (int i = 0; i < 5000; ++i) {
    sim.step();
    if (i < 500) continue;  // the servo's first reaction
    for (int n : {2, 3, 4, 5})
      ASSERT_NEAR(plateStress(sim.plates, n), target, 0.01 * target)
          << "plate " << n << " step " << i;
  }
  EXPECT_GT(plateStress(sim.plates, 1), 1.05 * target);  // the moving plate compresses
}

// glued layers, by hand: two linked spheres, each glued to its platen; pulling the top
// platen stretches the link, and both platens read its tension
TEST(Plates, GluedLayersFollowTheirPlatenAndReadTheLink) {
  Sample s;
  const double r = 1e-3, d = 2.1e-3;
  s.position = {{0, 0, 0}, {0, d, 0}};
  s.radius = {r, r};
  Material m = elasticMaterial();
  SimulationSettings set = inOrder();
  set.timeStep = 1e-8;
  Simulation sim(s, m, set);
  ASSERT_EQ(sim.links.size(), 1u);
  const double gap = 1e-9;
  sim.addBoxPlates({{-2 * r, -r - gap, -2 * r}, {2 * r, d + r + gap, 2 * r}}, 0.0, 0.0);
  EXPECT_EQ(sim.holdEndLayer(2, 0.5 * r), 1u);  // y-: sphere 0
  EXPECT_EQ(sim.holdEndLayer(3, 0.5 * r), 1u);  // y+: sphere 1
  const double v = 0.01;                        // m/s, outward
  sim.plateControls[3] = {PlateControl::Mode::velocity, -v};
  const int n = 200;
  for (int i = 0; i < n; ++i) sim.step();
  EXPECT_NEAR(sim.particles.position[1].y, d + n * 1e-8 * v, 1e-15);
  EXPECT_EQ(sim.particles.position[0].y, 0.0);
  EXPECT_EQ(sim.particles.spin[1], Vec3{});
  // the forces of the last step saw the positions before its move
  const double kn = m.alpha * m.young * r;
  const double tension = kn * (n - 1) * 1e-8 * v;
  EXPECT_NEAR(sim.plates[3].normalForce, -tension, 1e-9 * tension);
  EXPECT_NEAR(sim.plates[2].normalForce, -tension, 1e-9 * tension);
  EXPECT_NEAR(sim.plates[3].position, d + r + gap + n * 1e-8 * v, 1e-15);
}

}  // namespace
}  // namespace demcrete::test
