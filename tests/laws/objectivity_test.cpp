// Objectivity: a loaded pair turned as a rigid body keeps its force magnitudes, and its
// shear force turns with the normal; the kinematics see no relative motion in a rigid
// rotation; forces and torques balance (momentum and angular momentum).
#include <cmath>

#include "core/rotation.hpp"
#include "law_fixture.hpp"
#include "laws/material_laws.hpp"
#include "laws/pair_kinematics.hpp"

namespace demcrete::test {
namespace {

Vec3 rodrigues(const Vec3& v, const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * cross(axis, v) + ((1 - c) * dot(axis, v)) * axis;
}

// compress, shear and roll a link, then turn it rigidly by `turn` over 500 steps
std::vector<PairSample> loadThenTurn(const Pair& p, const Vec3& turn) {
  PathSegment load;
  load.steps = 50;
  load.normal = -3e-6;
  load.shear = 3e-6;
  load.roll = 2e-5;
  PathSegment rigid;
  rigid.steps = 500;
  rigid.rotate = turn;
  return p.drive({load, rigid});
}

TEST(Objectivity, RigidTurnPerpendicularToTheNormal) {
  Pair p;
  const double angle = 1.2;
  const auto out = loadThenTurn(p, {0, 0, angle});
  const PairSample& loaded = out[50];
  ASSERT_GT(loaded.shearForce, 1.0);
  ASSERT_GT(loaded.moment, 0.0);
  for (size_t i = 51; i < out.size(); ++i) {
    EXPECT_TRUE(near(out[i].normalForce, loaded.normalForce, 1e-12));
    EXPECT_TRUE(near(out[i].shearForce, loaded.shearForce, 1e-12));
    EXPECT_TRUE(near(out[i].moment, loaded.moment, 1e-15));
  }
  // the shear force turned with the normal: R(z, 1.2) applied to the loaded one
  const Vec3 expected = rodrigues(loaded.shearVector, {0, 0, 1}, angle);
  EXPECT_LT(norm(out.back().shearVector - expected), 1e-10 * loaded.shearForce);
  EXPECT_LT(norm(out.back().normal - rodrigues({1, 0, 0}, {0, 0, 1}, angle)), 1e-14);
}

TEST(Objectivity, RigidTurnAboutAnAxisWithATwistPart) {
  Pair p;
  const Vec3 axis = (1.0 / std::sqrt(3.0)) * Vec3{1, 1, 1};
  const double angle = 0.9;
  const auto out = loadThenTurn(p, angle * axis);
  const PairSample& loaded = out[50];
  for (size_t i = 51; i < out.size(); ++i) {
    EXPECT_TRUE(near(out[i].normalForce, loaded.normalForce, 1e-12));
    EXPECT_TRUE(near(out[i].shearForce, loaded.shearForce, 1e-12));
    EXPECT_TRUE(near(out[i].moment, loaded.moment, 1e-15));
  }
  // splitting each step's turn into "normal onto normal, then spin about n" differs from
  // the true turn at third order in the step: the direction error falls with the square
  // of the step
  const Vec3 expected = rodrigues(loaded.shearVector, axis, angle);
  EXPECT_LT(norm(out.back().shearVector - expected), 1e-6 * loaded.shearForce);
  // and is four times smaller when the step halves
  PathSegment load;
  load.steps = 50;
  load.normal = -3e-6;
  load.shear = 3e-6;
  PathSegment coarse, fine;
  coarse.steps = 250;
  coarse.rotate = angle * axis;
  fine.steps = 500;
  fine.rotate = angle * axis;
  const auto a = p.drive({load, coarse});
  const auto b = p.drive({load, fine});
  const Vec3 target = rodrigues(a[50].shearVector, axis, angle);
  const double errCoarse = norm(a.back().shearVector - target);
  const double errFine = norm(b.back().shearVector - target);
  EXPECT_GT(errCoarse, 0.0);
  EXPECT_NEAR(errCoarse / errFine, 4.0, 0.2);
}

// positions set exactly on a rigid rotation, velocities and spins of that rotation
TEST(Objectivity, KinematicsOfARigidRotationHaveNoRelativeMotion) {
  const Vec3 omega{0.3, -0.7, 1.1};
  const Vec3 xa{0.01, 0.02, -0.005}, xb{0.0123, 0.0211, -0.0041};
  const double dt = 1e-7;
  const PairKinematics k =
      pairKinematics(xa, cross(omega, xa), omega, 1.5e-3, xb, cross(omega, xb), omega, 2.0e-3, dt);
  EXPECT_LT(norm(k.shearIncrement), 1e-22);
  EXPECT_EQ(norm(k.rotationIncrement), 0.0);
  EXPECT_NEAR(k.twistAngle, dot(omega, k.normal) * dt, 1e-22);
}

TEST(Objectivity, LinkLawUnderAnExactRigidRotationOfTwoSpheres) {
  Pair p;
  const LinkLaw law = linkLawOf(p.m);
  LinkState s = LinkLaw::newState(p.dEq);
  // load: b pushed toward a and sheared, a at rest
  const double dt = 1e-7;
  Vec3 xa{0, 0, 0}, xb{p.dEq, 0, 0};
  for (int i = 0; i < 40; ++i) {
    const Vec3 vb{-1.0, 0.5, 0.0};  // m/s: 1e-7 m approach and 5e-8 m shear per step
    xb += dt * vb;
    law(pairKinematics(xa, {}, {}, p.r, xb, vb, {}, p.r, dt), s);
  }
  const Vec3 omega{0, 0, 200.0};  // rad/s, perpendicular to n: the shear turns exactly
  const Vec3 xa0 = xa, xb0 = xb;
  LawResult r;
  LawResult loaded = law(pairKinematics(xa, {}, {}, p.r, xb, {}, {}, p.r, dt), s);
  for (int i = 1; i <= 20000; ++i) {
    const double angle = 200.0 * dt * i;
    xa = rodrigues(xa0, {0, 0, 1}, angle);
    xb = rodrigues(xb0, {0, 0, 1}, angle);
    r = law(pairKinematics(xa, cross(omega, xa), omega, p.r, xb, cross(omega, xb), omega, p.r, dt),
            s);
  }
  EXPECT_TRUE(near(r.normalForce, loaded.normalForce, 1e-6));
  EXPECT_TRUE(near(norm(r.shearForce), norm(loaded.shearForce), 1e-6));
  const Vec3 expected = rodrigues(loaded.shearForce, {0, 0, 1}, 200.0 * dt * 20000);
  EXPECT_LT(norm(r.shearForce - expected), 1e-9 * norm(loaded.shearForce));
}

// the moment acts on b and its opposite on a, beside the torques of the shear force
TEST(Balance, MomentActsOnBAndItsOppositeOnA) {
  PairKinematics k;
  k.normal = {1, 0, 0};
  k.distance = 3e-3;
  k.armA = k.armB = 1.5e-3;
  LawResult r;
  r.moment = {0, 0.02, -0.01};
  const PairForces f = pairForces(k, r);
  EXPECT_EQ(f.forceOnB, Vec3{});
  EXPECT_EQ(f.torqueOnB, r.moment);
  EXPECT_EQ(f.torqueOnA, -r.moment);
  // a shear force on b along y: torque -arm n x Fs on each sphere
  r.moment = {};
  r.shearForce = {0, 2.0, 0};
  const PairForces g = pairForces(k, r);
  EXPECT_EQ(g.torqueOnB, (Vec3{0, 0, -1.5e-3 * 2.0}));
  EXPECT_EQ(g.torqueOnA, (Vec3{0, 0, -1.5e-3 * 2.0}));
}

TEST(Balance, ForcesAndTorquesOfAPairCancel) {
  Pair p;
  const LinkLaw law = linkLawOf(p.m);
  LinkState s = LinkLaw::newState(3.1e-3);
  const Vec3 xa{0.001, 0.002, 0.003}, xb = xa + Vec3{2.0e-3, 1.5e-3, -1.0e-3};
  const double dt = 1e-7;
  PairKinematics k = pairKinematics(xa, {0.1, 0, 0}, {5, -3, 2}, 1.4e-3, xb, {-0.2, 0.3, 0.1},
                                    {-1, 4, 7}, 1.8e-3, dt);
  LawResult r;
  for (int i = 0; i < 5; ++i) r = law(k, s);
  ASSERT_GT(norm(r.shearForce), 0.0);
  ASSERT_GT(norm(r.moment), 0.0);
  const PairForces f = pairForces(k, r);
  // force on a is -forceOnB; total torque about the origin must vanish
  const Vec3 total = cross(xa, -f.forceOnB) + cross(xb, f.forceOnB) + f.torqueOnA + f.torqueOnB;
  EXPECT_LT(norm(total), 1e-13 * norm(f.forceOnB) * norm(xb));
}

}  // namespace
}  // namespace demcrete::test
