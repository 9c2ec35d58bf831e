// The stress servo on a body (boundary/servo.hpp), by hand: a held target moves the body by
// gain times the force error against the stiffness it pushes on, the very double of the
// plain servo; a moving target adds its change over the step against the stiffness the
// specimen offers (the feed forward: the contacts' times the share the body measured of its
// own moves, 1 before it has measured any), along the plane's normal and across a wall's
// radius; the speed stays within maxSpeed.
#include <gtest/gtest.h>

#include <numbers>

#include "boundary/servo.hpp"
#include "boundary/specimen_bodies.hpp"

namespace demcrete::test {
namespace {

using Mode = BodyControl::Mode;

struct Rig {
  Box box{{0, 0, 0}, {0.07, 0.14, 0.07}};
  std::vector<Body> bodies = boxPlanes(box, 0, 0, 1);
  std::vector<BodyControl> controls = std::vector<BodyControl>(6);
  std::vector<ServoResponse> response = std::vector<ServoResponse>(6);
  ServoSettings settings;
  double dt = 1e-7;
  Rig() {
    for (Body& b : bodies) {
      b.stiffness = 4e10;     // [N/m]
      b.normalForce = 2.0e4;  // [N]
    }
  }
};

constexpr int xHi = 1;

TEST(Servo, AHeldTargetCorrectsAFractionGainOfTheForceError) {
  Rig r;
  const double area = 0.14 * 0.07, target = 3e6;
  r.controls[xHi] = {Mode::stress, target, 0.0};
  updateServo(r.bodies, r.controls, r.response, r.settings, r.dt);
  const double inward = 0.2 * (target - 2.0e4 / area) * area / (4e10 * r.dt);
  EXPECT_DOUBLE_EQ(-r.bodies[xHi].velocity.x, inward);  // x_hi moves against its normal
  EXPECT_EQ(r.bodies[xHi].velocity.y, 0.0);
  EXPECT_EQ(r.bodies[xHi].velocity.z, 0.0);
}

TEST(Servo, AMovingTargetAddsItsChangeOverTheStepAgainstTheStiffness) {
  Rig held, moving;
  const double area = 0.14 * 0.07, target = 3e6, rate = 5e10;  // [Pa/s]
  held.controls[xHi] = {Mode::stress, target, 0.0};
  moving.controls[xHi] = {Mode::stress, target, rate};
  updateServo(held.bodies, held.controls, held.response, held.settings, held.dt);
  updateServo(moving.bodies, moving.controls, moving.response, moving.settings, moving.dt);
  const double extra = -moving.bodies[xHi].velocity.x - (-held.bodies[xHi].velocity.x);
  // over one step, the body moves by the target's change (rate dt) times area / stiffness
  EXPECT_NEAR(extra * moving.dt, rate * moving.dt * area / 4e10,
              1e-12 * rate * moving.dt * area / 4e10);
  EXPECT_GT(extra, 0.0);
}

TEST(Servo, AWallFollowsAMovingTargetAcrossItsRadius) {
  Rig r;
  std::vector<Body> bodies = cylinderBodies(r.box, 0.07, 0, 0, 1);
  for (Body& b : bodies) b.stiffness = 4e8, b.normalForce = 0;
  std::vector<BodyControl> held(bodies.size()), moving(bodies.size());
  const int wall = radialWall(bodies);
  held[wall] = {Mode::stress, 0.0, 0.0};
  moving[wall] = {Mode::stress, 0.0, 1e10};
  std::vector<Body> a = bodies, b = bodies;
  std::vector<ServoResponse> ra(bodies.size()), rb(bodies.size());
  updateServo(a, held, ra, r.settings, r.dt);
  updateServo(b, moving, rb, r.settings, r.dt);
  EXPECT_EQ(a[wall].radialVelocity, 0.0);  // no error, no motion
  const double area = 2.0 * std::numbers::pi * 0.035 * 0.14;
  // spheres inside: following a rising target, the radius shrinks
  EXPECT_DOUBLE_EQ(b[wall].radialVelocity, -1e10 * area / 4e8);
}

TEST(Servo, TheFeedForwardStaysWithinTheFullSpeed) {
  Rig r;
  r.controls[xHi] = {Mode::stress, 2.0e4 / (0.14 * 0.07), 1e20};
  updateServo(r.bodies, r.controls, r.response, r.settings, r.dt);
  EXPECT_EQ(-r.bodies[xHi].velocity.x, r.settings.maxSpeed);
}

}  // namespace
}  // namespace demcrete::test

namespace demcrete::test {
namespace {

// a body fed forward measures the specimen's share of the contacts' stiffness from its own
// moves: here the force gains half of K times each move, so once it has measured `warmUp`
// steps the feed forward moves twice as far as against K alone
TEST(Servo, TheFeedForwardUsesTheShareOfTheStiffnessItMeasured) {
  Rig r;
  const double area = 0.14 * 0.07, rate = 5e10, k = 4e10;
  Body& body = r.bodies[xHi];
  r.controls[xHi] = {Mode::stress, body.normalForce / area, rate};  // the feed forward only
  updateServo(r.bodies, r.controls, r.response, r.settings, r.dt);
  EXPECT_DOUBLE_EQ(-body.velocity.x, rate * area / k);  // nothing measured yet: against K
  for (std::int64_t step = 1; step <= ServoResponse::warmUp; ++step) {
    // the specimen answers the last move with half the contacts' stiffness, and the target
    // is where the force is: no error
    body.normalForce += 0.5 * k * (-body.velocity.x) * r.dt;
    r.controls[xHi].target = body.normalForce / area;
    updateServo(r.bodies, r.controls, r.response, r.settings, r.dt);
    EXPECT_EQ(r.response[xHi].measured, step);
    const double share = step < ServoResponse::warmUp ? 1.0 : 0.5;
    EXPECT_NEAR(r.response[xHi].share(), share, 1e-12) << step;
    EXPECT_NEAR(-body.velocity.x, rate * area / (share * k), 1e-12 * rate * area / k) << step;
  }
  // a held target clears what was measured, and moves as the plain servo
  r.controls[xHi].rate = 0;
  updateServo(r.bodies, r.controls, r.response, r.settings, r.dt);
  EXPECT_FALSE(r.response[xHi].feeding);
  EXPECT_EQ(r.response[xHi].measured, 0);
  EXPECT_EQ(r.response[xHi].pushed, 0.0);
  EXPECT_EQ(body.velocity.x, 0.0);
}

TEST(Servo, TheMeasuredShareStaysBetweenItsFloorAndOne) {
  ServoResponse seen;
  EXPECT_EQ(seen.share(), 1.0);
  seen.pushed = 1, seen.gained = 0.5;
  EXPECT_EQ(seen.share(), 1.0);  // not warmed up
  seen.measured = ServoResponse::warmUp;
  EXPECT_EQ(seen.share(), 0.5);
  seen.gained = 3;  // more than its own moves could gain
  EXPECT_EQ(seen.share(), 1.0);
  seen.gained = 1e-6;
  EXPECT_EQ(seen.share(), ServoResponse::shareFloor);
  seen.gained = -0.5;  // the force fell as it pushed: the least stiffness, as for next to none
  EXPECT_EQ(seen.share(), ServoResponse::shareFloor);
  seen.pushed = -2, seen.gained = -0.5;  // unloading: both fall
  EXPECT_EQ(seen.share(), 0.25);
}

}  // namespace
}  // namespace demcrete::test
