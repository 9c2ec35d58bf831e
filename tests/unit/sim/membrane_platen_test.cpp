// The platens hold the membrane's free nodes back (sim/membrane_loop.hpp, addPlatenContacts),
// by hand: a free node nearer than its radius to a platen's face is pushed back along the
// face's normal by kn times the overlap, kn = alpha E r (a sphere-body contact of the node's
// radius r); the platen takes the reaction in its force and torque, not in its normal force;
// a node farther in, a tied node and a removed platen give nothing.
#include <gtest/gtest.h>

#include "laws/material_laws.hpp"
#include "sim/membrane_loop.hpp"

namespace demcrete::test {
namespace {

constexpr double nodeRadius = 1e-3;

struct Rig {
  std::vector<Body> bodies;
  MembraneBoundary m;
  ContactLaw law = contactLawOf(Material{});
  Rig() {
    Body lo, hi;
    lo.shape = hi.shape = BodyShape::plane;
    lo.normal = {0, -1, 0};
    hi.normal = {0, 1, 0};
    lo.position = {0.02, 0.0, 0.02};
    hi.position = {0.02, 0.1, 0.02};
    bodies = {lo, hi};
    m.membrane.nodeRadius = nodeRadius;
    m.platen = {0, 1};
    // 0: free, 0.4 r from the top face inside (overlap 0.6 r); 1: free, 2 r inside (none);
    // 2: tied, on the top face; 3: free, 0.3 r beyond the bottom face (overlap 1.3 r)
    m.position = {{0.05, 0.1 - 0.4 * nodeRadius, 0.02},
                  {0.05, 0.1 - 2 * nodeRadius, 0.02},
                  {0.05, 0.1, 0.02},
                  {0.0, -0.3 * nodeRadius, 0.05}};
    m.force.assign(4, Vec3{});
    m.tiedTo = {-1, -1, 1, -1};
  }
};

TEST(MembranePlatens, ANodeWithinItsRadiusOfAFaceIsPushedBackAndThePlatenTakesTheReaction) {
  Rig r;
  addPlatenContacts(r.m, r.bodies, r.law);
  const double kn = r.law.stiffness.alphaYoung * nodeRadius;
  EXPECT_NEAR(r.m.force[0].y, -kn * 0.6 * nodeRadius, 1e-12 * kn * nodeRadius);
  EXPECT_EQ(r.m.force[0].x, 0.0);
  EXPECT_EQ(r.m.force[0].z, 0.0);
  EXPECT_EQ(r.m.force[1].y, 0.0);  // farther in than its radius
  EXPECT_EQ(r.m.force[2].y, 0.0);  // tied to the platen
  EXPECT_NEAR(r.m.force[3].y, kn * 1.3 * nodeRadius, 1e-12 * kn * nodeRadius);
  // Newton's third law on each platen, and the torque of the reaction at the contact point
  EXPECT_DOUBLE_EQ(r.bodies[1].force.y, -r.m.force[0].y);
  EXPECT_DOUBLE_EQ(r.bodies[0].force.y, -r.m.force[3].y);
  const Vec3 arm = Vec3{0.05, 0.1 + 0.6 * nodeRadius, 0.02} - r.bodies[1].position;
  const Vec3 torque = cross(arm, Vec3{0, -r.m.force[0].y, 0});
  EXPECT_NEAR(r.bodies[1].torque.z, torque.z, 1e-12 * std::abs(torque.z));
  EXPECT_EQ(r.bodies[1].normalForce, 0.0);  // not the specimen's stress
  EXPECT_EQ(r.bodies[0].normalForce, 0.0);
}

TEST(MembranePlatens, ARemovedPlatenHoldsNothing) {
  Rig r;
  r.bodies[1].active = false;
  addPlatenContacts(r.m, r.bodies, r.law);
  EXPECT_EQ(r.m.force[0].y, 0.0);
  EXPECT_EQ(r.bodies[1].force.y, 0.0);
  EXPECT_GT(r.m.force[3].y, 0.0);  // the other one still does
}

}  // namespace
}  // namespace demcrete::test
