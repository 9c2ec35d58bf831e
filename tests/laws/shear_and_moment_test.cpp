// Shear caps (link Mohr-Coulomb with the lambda cap, contact friction), slide versus break,
// and the rolling/twisting moment with its plastic cap, against hand-derived values
// (SPEC sections 4.3, 4.4).
#include <algorithm>

#include "law_fixture.hpp"

namespace demcrete::test {
namespace {

using S = InteractionState;

// hand value of the link's shear strength, eqs. (15)-(16) of the paper
double linkStrength(const Pair& p, double fn) {
  const double ca = p.m.cohesion * p.area(), f = fn * p.tanDeg(p.m.friction_angle_link);
  return std::max(f < (p.m.lambda - 1) * ca ? f + ca : p.m.lambda * ca, 0.0);
}

// compress (or pull) by dn, then shear by `total`: |Fs| = min(Ks us, cap) along the way
void checkShearCap(Pair& p, double dn, double total, double expectedCap) {
  const auto out = p.drive({normalBy(dn, 10), shearBy(total, 400)});
  const double fn = out[10].normalForce;
  EXPECT_TRUE(near(linkStrength(p, fn), expectedCap, 1e-6)) << "fn " << fn;
  bool capped = false;
  for (size_t i = 11; i < out.size(); ++i) {
    EXPECT_TRUE(near(out[i].normalForce, fn, 1.0));
    const double elastic = p.ks() * out[i].shearDisplacement;
    EXPECT_TRUE(near(out[i].shearForce, std::min(elastic, expectedCap), 1e-6)) << i;
    EXPECT_LT(out[i].shearAlongT, 1e-12);  // opposes the motion of sphere 2
    capped = capped || elastic > expectedCap;
  }
  EXPECT_TRUE(capped);
}

TEST(LinkShear, CapBelowLambdaSwitch) {
  Pair p;
  const double dn = -2e-6;  // Fn = Kn 2e-6 = 75 N: Fn tan(phi) < (lambda - 1) C A
  const double fn = p.kn() * 2e-6;
  const double ca = p.m.cohesion * p.area();
  ASSERT_LT(fn * p.tanDeg(30), (p.m.lambda - 1) * ca);
  checkShearCap(p, dn, 2e-5, fn * p.tanDeg(30) + ca);
}

TEST(LinkShear, CapAboveLambdaSwitch) {
  Pair p;
  const double dn = -1.2e-5;  // into the compaction envelope: Fn ~ 414 N
  const double fn = p.envelope(p.dEq + dn);
  const double ca = p.m.cohesion * p.area();
  ASSERT_GE(fn * p.tanDeg(30), (p.m.lambda - 1) * ca);
  checkShearCap(p, dn, 4e-5, p.m.lambda * ca);
}

TEST(LinkShear, CapInTensionAndNeverBelowZero) {
  Pair p;
  const double ca = p.m.cohesion * p.area();
  const double pull = 0.8e-6;  // Fn = -30 N
  checkShearCap(p, pull, 1e-5, ca - p.kn() * pull * p.tanDeg(30));
  // C A + Fn tan(phi) < 0 (Fn < -49 N, still before the tensile peak): no shear strength
  const double far = 1.5e-6;
  ASSERT_LT(ca - p.kn() * far * p.tanDeg(30), 0.0);
  const auto out = p.drive({normalBy(far, 10), shearBy(1e-5, 10)});
  for (size_t i = 11; i < out.size(); ++i) {
    EXPECT_EQ(out[i].shearForce, 0.0);
    EXPECT_EQ(out[i].state, S::tension);
  }
}

TEST(LinkShear, BreakModeAcrossAGapLeavesNothing) {
  Pair p;
  p.m.link_shear_failure = LinkShearFailure::breakLink;
  const double fn = p.kn() * 2e-6;
  const double cap = linkStrength(p, fn);
  const auto out = p.drive({normalBy(-2e-6, 10), shearBy(2e-5, 400)});
  size_t i = 11;
  while (out[i].state != S::broken) {
    EXPECT_TRUE(near(out[i].shearForce, p.ks() * out[i].shearDisplacement, 1e-6));
    ++i;
  }
  // it broke on the first step whose trial force passed the cap
  EXPECT_GT(p.ks() * out[i].shearDisplacement, cap);
  EXPECT_LE(p.ks() * out[i - 1].shearDisplacement, cap * (1 + 1e-12));
  for (; i < out.size(); ++i) {  // D_eq = 3.3 mm > R1 + R2: the spheres are apart
    EXPECT_EQ(out[i].state, S::broken);
    EXPECT_EQ(out[i].normalForce, 0.0);
    EXPECT_EQ(out[i].shearForce, 0.0);
  }
}

TEST(LinkShear, BreakModeWithOverlapBecomesAContactKeepingItsShear) {
  Pair p;
  p.m.link_shear_failure = LinkShearFailure::breakLink;
  p.m.friction_angle_contact = 60;  // a contact stronger than the link, to see it keep Fs
  p.dEq = 2 * p.r - 4e-6;           // a link created with an overlap of 4 um
  const double dn = -2e-6;
  const auto out = p.drive({normalBy(dn, 10), shearBy(3e-5, 600)});
  size_t i = 11;
  while (out[i].state != S::contact) {
    ASSERT_EQ(out[i].state, S::compressionLinear) << i;
    ++i;
  }
  // it broke when the trial force passed the link's strength, and the contact keeps the
  // force the link carried at failure (its strength)
  const double strength = linkStrength(p, p.kn() * 2e-6);
  EXPECT_GT(p.ks() * out[i].shearDisplacement, strength);
  const double usAtBreak = out[i].shearDisplacement;
  // the contact is at rest at min(R1 + R2, D_ref) = D_eq here: Fn = Kn (D_eq - D), the
  // force the link had (no jump); shear grows from there, capped at Fn tan(phi_c)
  const double fnContact = p.kn() * (p.dEq - out[i].distance);
  EXPECT_TRUE(near(fnContact, out[i - 1].normalForce, 1e-6));
  const double capContact = fnContact * p.tanDeg(p.m.friction_angle_contact);
  ASSERT_GT(capContact, strength);
  bool capped = false;
  for (; i < out.size(); ++i) {
    EXPECT_EQ(out[i].state, S::contact);
    EXPECT_TRUE(near(out[i].normalForce, fnContact, 1e-6));
    const double elastic = strength + p.ks() * (out[i].shearDisplacement - usAtBreak);
    EXPECT_TRUE(near(out[i].shearForce, std::min(elastic, capContact), 1e-6)) << i;
    capped = capped || elastic > capContact;
  }
  EXPECT_TRUE(capped);
}

TEST(LinkShear, SlideModeKeepsTheLinkIntact) {
  Pair p;
  const auto out = p.drive({normalBy(-2e-6, 10), shearBy(1e-4, 400), normalBy(2.5e-6, 10)});
  for (size_t i = 1; i <= 410; ++i) EXPECT_EQ(out[i].state, S::compressionLinear) << i;
  // still a link: pulled past D_eq it carries tension, not nothing
  EXPECT_EQ(out.back().state, S::tension);
  EXPECT_TRUE(near(out.back().normalForce, -p.kn() * 0.5e-6, 1e-3));
}

TEST(ContactShear, FrictionCap) {
  Pair p;
  const PairSpec spec{p.r, p.r, 2 * p.r - 1e-5, PairKind::contact};
  const auto out = p.drive({shearBy(5e-5, 500)}, spec);
  const double fn = p.kn() * 1e-5;
  const double cap = fn * p.tanDeg(p.m.friction_angle_contact);
  bool capped = false;
  for (size_t i = 1; i < out.size(); ++i) {
    EXPECT_TRUE(near(out[i].normalForce, fn, 1e-6));
    EXPECT_TRUE(near(out[i].shearForce, std::min(p.ks() * out[i].shearDisplacement, cap), 1e-6));
    capped = capped || p.ks() * out[i].shearDisplacement > cap;
  }
  EXPECT_TRUE(capped);
}

TEST(ContactShear, ReversalUnloadsElasticallyFromTheCap) {
  Pair p;
  const PairSpec spec{p.r, p.r, 2 * p.r - 1e-5, PairKind::contact};
  const auto out = p.drive({shearBy(5e-5, 500), shearBy(-1e-5, 100)}, spec);
  const double cap = p.kn() * 1e-5 * p.tanDeg(p.m.friction_angle_contact);
  // from -cap (opposing + motion), a reversal of du adds +Ks du
  for (size_t i = 501; i < out.size(); ++i) {
    const double back = out[500].shearDisplacement - out[i].shearDisplacement;
    EXPECT_TRUE(near(out[i].shearAlongT, std::min(-cap + p.ks() * back, cap), 1e-6)) << i;
  }
}

TEST(RollingMoment, ElasticThenCapped) {
  Pair p;
  const double fn = p.kn() * 2e-6;
  const double cap = p.m.rolling_plasticity * fn * p.r;
  PathSegment roll;
  roll.steps = 400;
  roll.roll = 4e-3;
  const auto out = p.drive({normalBy(-2e-6, 10), roll});
  bool capped = false;
  for (size_t i = 11; i < out.size(); ++i) {
    const double elastic = p.kr() * out[i].rollAngle;
    EXPECT_TRUE(near(out[i].moment, std::min(elastic, cap), 1e-9)) << i;
    EXPECT_LT(out[i].momentAlongB, 0.0);  // M = -Kr theta
    capped = capped || elastic > cap;
  }
  EXPECT_TRUE(capped);
}

TEST(RollingMoment, TwistSharesTheCap) {
  Pair p;
  const double fn = p.kn() * 2e-6;
  const double cap = p.m.rolling_plasticity * fn * p.r;
  PathSegment twist;
  twist.steps = 100;
  twist.twist = 1e-4;  // elastic: Kr 1e-4 < cap
  PathSegment roll;
  roll.steps = 100;
  roll.roll = 1e-4;
  const auto out = p.drive({normalBy(-2e-6, 10), twist, roll});
  EXPECT_TRUE(near(out[110].moment, p.kr() * 1e-4, 1e-9));
  EXPECT_TRUE(near(out[210].moment, std::sqrt(2.0) * p.kr() * 1e-4, 1e-9));
  ASSERT_LT(out[210].moment, cap);
}

// one cap on bending and twisting together: a per-component cap would leave
// sqrt(cap^2 + (Kr twist)^2) here, 1.7 % more
TEST(RollingMoment, TwistAndBendingAreCappedTogether) {
  Pair p;
  const double cap = p.m.rolling_plasticity * p.kn() * 2e-6 * p.r;
  PathSegment twist;
  twist.steps = 100;
  twist.twist = 1e-4;  // Kr 1e-4 = 2.1e-3 N m, below the cap alone
  PathSegment roll;
  roll.steps = 100;
  roll.roll = 1e-3;  // Kr 1e-3 = 2.1e-2 N m, beyond it
  ASSERT_LT(p.kr() * 1e-4, cap);
  ASSERT_GT(p.kr() * 1e-3, cap);
  const auto out = p.drive({normalBy(-2e-6, 10), twist, roll});
  EXPECT_TRUE(near(out.back().moment, cap, 1e-9));
}

TEST(RollingMoment, NoMomentWithoutCompression) {
  Pair p;
  PathSegment roll;
  roll.steps = 10;
  roll.roll = 1e-3;
  const auto out = p.drive({normalBy(0.5e-6, 10), roll});
  for (size_t i = 11; i < out.size(); ++i) EXPECT_EQ(out[i].moment, 0.0);
}

}  // namespace
}  // namespace demcrete::test
