// Bodies and servo: sphere-body contacts by hand for every shape (plane, cylinder wall
// inside and outside, sphere), a moving and turning body's velocity at the contact, the
// torque on a body, the stress servo on planes and on a cylinder wall that reaches its target
// and holds it within 1 % while a neighbour moves, glued layers.
#include <gtest/gtest.h>

#include <numbers>

#include "boundary/body_motion.hpp"
#include "boundary/specimen_geometry.hpp"
#include "lattice.hpp"
#include "sim/body_loop.hpp"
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

TEST(Bodies, SpherePlaneContactByHand) {
  Sample s;
  const double r = 1e-3;
  s.position = {{0, 0, 0}};
  s.radius = {r};
  Material m = elasticMaterial();
  SimulationSettings set = inOrder();
  set.timeStep = 1e-8;
  Simulation sim(s, m, set);
  sim.addBoxPlates({{-2 * r, -2 * r, -2 * r}, {2 * r, 0.999 * r, 2 * r}}, 0.0, 0.5);
  ASSERT_EQ(sim.bodyContacts.size(), 1u);  // only y+ is within the skin
  sim.step();
  const double kn = m.alpha * m.young * r;  // as a contact with R_avg = R
  const double overlap = 1e-3 * r;
  EXPECT_NEAR(sim.bodies[3].normalForce, kn * overlap, 1e-9 * kn * overlap);
  EXPECT_NEAR(sim.particles.force[0].y, -kn * overlap, 1e-9 * kn * overlap);
  EXPECT_NEAR(bodyStress(sim.bodies, 3), kn * overlap / (16 * r * r), 1e-6);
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

TEST(Bodies, StressServoOnPlanesReachesAndHoldsItsTarget) {
  const Sample s = lattice(6);
  Material m = elasticMaterial();
  m.damping = 0.3;
  Simulation sim(s, m, inOrder());
  sim.addBoxPlates(boundingBox(s), 0.0, 0.0);
  const double target = 2e6;  // Pa
  for (auto& c : sim.bodyControls) c = {BodyControl::Mode::stress, target};
  sim.servo.maxSpeed = 0.05;
  for (int i = 0; i < 20000; ++i) sim.step();
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    for (int n = 0; n < 6; ++n)
      ASSERT_NEAR(bodyStress(sim.bodies, n), target, 0.01 * target)
          << "body " << n << " step " << i;
  }
  // a neighbour plate (x+) now moves inward; the servoed y and z plates hold the target
  sim.bodyControls[1] = {BodyControl::Mode::velocity, 0.2};  // m/s: strain rate 16 1/s
  for (int i = 0; i < 5000; ++i) {
    sim.step();
    if (i < 500) continue;  // the servo's first reaction
    for (int n : {2, 3, 4, 5})
      ASSERT_NEAR(bodyStress(sim.bodies, n), target, 0.01 * target)
          << "body " << n << " step " << i;
  }
  EXPECT_GT(bodyStress(sim.bodies, 1), 1.05 * target);  // the moving plate compresses
}

// glued layers, by hand: two linked spheres, each glued to its platen; pulling the top
// platen stretches the link, and both platens read its tension
TEST(Bodies, GluedLayersFollowTheirPlatenAndReadTheLink) {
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
  sim.bodyControls[3] = {BodyControl::Mode::velocity, -v};
  const int n = 200;
  for (int i = 0; i < n; ++i) sim.step();
  EXPECT_NEAR(sim.particles.position[1].y, d + n * 1e-8 * v, 1e-15);
  EXPECT_EQ(sim.particles.position[0].y, 0.0);
  EXPECT_EQ(sim.particles.spin[1], Vec3{});
  // the forces of the last step saw the positions before its move
  const double kn = m.alpha * m.young * r;
  const double tension = kn * (n - 1) * 1e-8 * v;
  EXPECT_NEAR(sim.bodies[3].normalForce, -tension, 1e-9 * tension);
  EXPECT_NEAR(sim.bodies[2].normalForce, -tension, 1e-9 * tension);
  EXPECT_NEAR(sim.bodies[3].position.y, d + r + gap + n * 1e-8 * v, 1e-15);
}

// one sphere of radius r at x and one body: the simulation after one step of 1e-8 s
struct OneSphere {
  double r = 1e-3;
  Material m = elasticMaterial();
  double kn() const { return m.alpha * m.young * r; }  // as a contact with R_avg = R
};

Simulation oneSphereWith(const Vec3& x, double r, const Material& m, const Body& body) {
  Sample s;
  s.position = {x};
  s.radius = {r};
  SimulationSettings set = inOrder();
  set.timeStep = 1e-8;
  Simulation sim(s, m, set);
  sim.setBodies({body});
  sim.step();
  return sim;
}

TEST(Bodies, CylinderWallContactByHandInsideAndOutside) {
  const OneSphere o;
  const double r = o.r, wallRadius = 5 * r, overlap = 1e-3 * r, h = 2 * r;
  Body wall;
  wall.shape = BodyShape::cylinder;
  wall.normal = {0, 1, 0};
  wall.radius = wallRadius;
  // inside: the sphere's surface past the wall by `overlap`, at height h above the centre
  {
    Simulation sim = oneSphereWith({wallRadius - r + overlap, h, 0}, r, o.m, wall);
    const double fn = o.kn() * overlap;
    ASSERT_EQ(sim.bodyContacts.size(), 1u);
    EXPECT_NEAR(sim.bodies[0].normalForce, fn, 1e-9 * fn);
    EXPECT_NEAR(sim.particles.force[0].x, -fn, 1e-9 * fn);  // pushed toward the axis
    EXPECT_NEAR(sim.bodies[0].force.x, fn, 1e-9 * fn);
    // about the centre: the contact point (R, h, 0) times (fn, 0, 0)
    EXPECT_NEAR(sim.bodies[0].torque.z, -h * fn, 1e-9 * h * fn);
    EXPECT_NEAR(sim.bodies[0].torque.x, 0.0, 1e-12 * h * fn);
  }
  // outside: the sphere pushed away from the axis
  wall.inside = false;
  {
    Simulation sim = oneSphereWith({0, 0, -(wallRadius + r - overlap)}, r, o.m, wall);
    const double fn = o.kn() * overlap;
    ASSERT_EQ(sim.bodyContacts.size(), 1u);
    EXPECT_NEAR(sim.bodies[0].normalForce, fn, 1e-9 * fn);
    EXPECT_NEAR(sim.particles.force[0].z, -fn, 1e-9 * fn);
  }
  // a bounded wall touches no sphere beyond its length
  wall.inside = true;
  wall.length = 2 * r;
  EXPECT_EQ(oneSphereWith({wallRadius - r + overlap, 1.5 * r, 0}, r, o.m, wall).bodyContacts.size(),
            0u);
}

TEST(Bodies, RigidSphereContactByHand) {
  const OneSphere o;
  const double r = o.r, big = 10 * r, overlap = 2e-3 * r;
  Body ball;
  ball.shape = BodyShape::sphere;
  ball.position = {1e-3, 2e-3, 3e-3};
  ball.radius = big;
  const Vec3 direction = Vec3{2, -1, 2} * (1.0 / 3.0);
  Simulation sim = oneSphereWith(ball.position + (big + r - overlap) * direction, r, o.m, ball);
  const double fn = o.kn() * overlap;
  EXPECT_NEAR(sim.bodies[0].normalForce, fn, 1e-9 * fn);
  for (double c : {0, 1, 2}) {
    const double expected = fn * (c == 0 ? direction.x : (c == 1 ? direction.y : direction.z));
    const Vec3& f = sim.particles.force[0];
    EXPECT_NEAR(c == 0 ? f.x : (c == 1 ? f.y : f.z), expected, 1e-9 * fn) << c;
  }
  // the force passes through the centre: no torque about it
  EXPECT_NEAR(norm(sim.bodies[0].torque), 0.0, 1e-12 * fn * big);
}

// a plane moving along x and turning about y, over a sphere at rest: the shear increment is
// the body's velocity at the contact point, v + w x (c - p), in the plane, times dt
TEST(Bodies, AMovingTurningBodysVelocityAtTheContact) {
  const double r = 1e-3, v = 0.3, w = 40, lever = 5e-3, dt = 1e-7;
  Particles p;
  p.position = {{0, 0, 0}};
  p.radius = {r};
  p.velocity = p.spin = {{}};
  Body plane;
  plane.normal = {0, 1, 0};
  plane.position = {lever, 0.999 * r, 0};
  plane.velocity = {v, 0, 0};
  plane.angularVelocity = {0, w, 0};
  const PairKinematics k = bodyKinematics(p, 0, plane, dt);
  EXPECT_DOUBLE_EQ(k.distance, 0.999 * r);
  EXPECT_EQ(k.normal, (Vec3{0, 1, 0}));
  // c - p = (-lever, 0, 0); w x (c - p) = (0, 0, w lever)
  EXPECT_NEAR(k.shearIncrement.x, v * dt, 1e-15 * v * dt);
  EXPECT_NEAR(k.shearIncrement.y, 0.0, 1e-20);
  EXPECT_NEAR(k.shearIncrement.z, w * lever * dt, 1e-15 * w * lever * dt);
}

TEST(Bodies, MotionTurnsTheNormalAndMovesThePose) {
  const Vec3 turned = rotated({1, 0, 0}, {0, 0, 0.5 * std::numbers::pi});
  EXPECT_NEAR(turned.x, 0.0, 1e-15);
  EXPECT_NEAR(turned.y, 1.0, 1e-15);
  std::vector<Body> bodies(1);
  Body& b = bodies[0];
  b.shape = BodyShape::cylinder;
  b.normal = {1, 0, 0};
  b.radius = 1.0;
  b.velocity = {1, 2, 3};
  b.radialVelocity = -0.5;
  b.angularVelocity = {0, 0, 0.25 * std::numbers::pi};  // a quarter turn in 2 s
  for (int i = 0; i < 2000; ++i) moveBodies(bodies, 1e-3);
  EXPECT_NEAR(b.normal.x, 0.0, 1e-12);
  EXPECT_NEAR(b.normal.y, 1.0, 1e-12);
  EXPECT_NEAR(norm(b.normal), 1.0, 1e-15);
  EXPECT_NEAR(b.position.z, 6.0, 1e-12);
  EXPECT_NEAR(b.radius, 0.0, 1e-12);
  // how far its points within reach moved, for detection: the pose's change
  BodyPose pose{{0, 0, 6}, {1, 0, 0}, 0.0, 3.0};
  EXPECT_NEAR(bodyMoved(b, pose), norm(Vec3{2, 4, 0}) + 3.0 * std::sqrt(2.0), 1e-11);
}

// a cylinder wall servoed to a radial stress around a lattice between two servoed platens:
// both reach the target and hold it within 1 %, the wall's area is 2 pi R H, the platens'
// pi R^2, and the specimen's extent across the axis is the wall's diameter
TEST(Bodies, RadialServoOnACylinderWallReachesAndHoldsItsTarget) {
  const Sample s = lattice(6);
  Material m = elasticMaterial();
  m.damping = 0.3;
  Simulation sim(s, m, inOrder());
  const Box box = boundingBox(s);
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  std::vector<Body> bodies(3);
  for (int n : {0, 1}) {
    bodies[n].goal = BodyGoal::y;
    bodies[n].normal = {0, n == 0 ? -1.0 : 1.0, 0};
    bodies[n].position = {centre.x, n == 0 ? box.lo.y : box.hi.y, centre.z};
  }
  Body& wall = bodies[2];
  wall.shape = BodyShape::cylinder;
  wall.goal = BodyGoal::radial;
  wall.position = centre;
  wall.normal = {0, 1, 0};
  // touching the outermost sphere
  for (std::size_t i = 0; i < s.size(); ++i)
    wall.radius = std::max(wall.radius,
                           norm(tangentialPart(s.position[i] - centre, wall.normal)) + s.radius[i]);
  const double radius0 = wall.radius;
  sim.setBodies(bodies);
  const double target = 2e6;  // Pa
  for (auto& c : sim.bodyControls) c = {BodyControl::Mode::stress, target};
  sim.servo.maxSpeed = 0.05;
  for (int i = 0; i < 30000; ++i) sim.step();
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    for (int n = 0; n < 3; ++n)
      ASSERT_NEAR(bodyStress(sim.bodies, n), target, 0.01 * target)
          << "body " << n << " step " << i;
  }
  const Body& w = sim.bodies[2];
  const double height = sim.bodies[1].position.y - sim.bodies[0].position.y;
  EXPECT_DOUBLE_EQ(bodyArea(sim.bodies, 2), 2 * std::numbers::pi * w.radius * height);
  EXPECT_DOUBLE_EQ(bodyArea(sim.bodies, 0), std::numbers::pi * w.radius * w.radius);
  EXPECT_DOUBLE_EQ(specimenLength(sim.bodies, 0), 2 * w.radius);
  EXPECT_DOUBLE_EQ(specimenLength(sim.bodies, 1), height);
  // the wall only changed its radius
  EXPECT_EQ(w.position, centre);
  EXPECT_LT(w.radius, radius0);
  // a platen now moves inward; the wall holds the target
  sim.bodyControls[1] = {BodyControl::Mode::velocity, 0.2};
  for (int i = 0; i < 4000; ++i) {
    sim.step();
    if (i < 500) continue;
    ASSERT_NEAR(bodyStress(sim.bodies, 2), target, 0.01 * target) << "step " << i;
  }
}

}  // namespace
}  // namespace demcrete::test
