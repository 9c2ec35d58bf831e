// Normal law of links and contacts, branch by branch, against hand-derived values
// (SPEC sections 4.1, 4.2, 4.5). The expected values are computed in the test from the
// paper's equations, not from src/laws.
#include <algorithm>

#include "law_fixture.hpp"
#include "laws/material_laws.hpp"

namespace demcrete::test {
namespace {

using S = InteractionState;

// hand value of the plastic-unloading line after a maximum strain epsPm (SPEC 4.1)
double unloadingLine(const Pair& p, double epsPm, double d) {
  const double dPm = p.dEq * (1.0 - epsPm);
  const double ku = std::max(p.kn(), p.envelopeTangent(dPm));
  return p.envelope(dPm) - ku * (d - dPm);
}

TEST(NormalLink, LinearCompression) {
  Pair p;
  const auto out = p.drive({normalBy(-0.001 * p.dEq, 50)});
  ASSERT_EQ(out.size(), 51u);
  for (const auto& s : out) {
    EXPECT_TRUE(near(s.normalForce, p.kn() * (p.dEq - s.distance), 1e-9));
    EXPECT_EQ(s.state, S::compressionLinear);
  }
  EXPECT_GT(out.back().normalForce, 0.0);
}

TEST(NormalLink, CompactionEnvelopeAtSeveralStrains) {
  Pair p;
  const auto out = p.drive({normalBy(-0.1 * p.dEq, 1000)});
  int hardening = 0;
  for (const auto& s : out) {
    EXPECT_TRUE(near(s.normalForce, p.envelope(s.distance), 1.0));
    EXPECT_EQ(s.state, s.strain > p.m.eps_max ? S::compressionHardening : S::compressionLinear);
    hardening += s.state == S::compressionHardening;
  }
  EXPECT_GT(hardening, 900);
  // spot values: eps = 0.001 (linear), 0.01 and 0.1 (hardening)
  EXPECT_TRUE(near(out[10].normalForce, p.kn() * 0.001 * p.dEq, 1.0));
  EXPECT_TRUE(near(out[100].strain, 0.01, 1e-3));
  EXPECT_TRUE(near(out[1000].normalForce, p.envelope(p.dEq * 0.9), 1.0));
}

// tangent passes Kn at about eps = 0.047 with Table 1 values; 0.02 is below, 0.08 above
TEST(NormalLink, UnloadReloadBelowTangentKn) {
  Pair p;
  const double epsPm = 0.02;
  ASSERT_LT(p.envelopeTangent(p.dEq * (1 - epsPm)), p.kn());
  const auto out = p.drive({normalBy(-epsPm * p.dEq, 200), normalBy(0.01 * p.dEq, 100),
                            normalBy(-0.01 * p.dEq, 100), normalBy(-0.01 * p.dEq, 100)});
  for (size_t i = 201; i <= 400; ++i) {  // unloading, then reloading on the same line
    EXPECT_TRUE(near(out[i].normalForce, unloadingLine(p, epsPm, out[i].distance), 1.0)) << i;
    EXPECT_TRUE(near(
        out[i].normalForce,
        p.envelope(p.dEq * (1 - epsPm)) - p.kn() * (out[i].distance - p.dEq * (1 - epsPm)), 1.0));
    EXPECT_EQ(out[i].state, S::compressionHardening);  // eps >= 0.01 > eps_max
  }
  for (size_t i = 401; i <= 500; ++i)  // past eps_pm: back on the envelope
    EXPECT_TRUE(near(out[i].normalForce, p.envelope(out[i].distance), 1.0)) << i;
}

TEST(NormalLink, UnloadReloadAboveTangentKn) {
  Pair p;
  const double epsPm = 0.08;
  const double dPm = p.dEq * (1 - epsPm);
  ASSERT_GT(p.envelopeTangent(dPm), p.kn());
  // the hand tangent agrees with a centred finite difference of the hand envelope
  const double h = 1e-9;
  EXPECT_NEAR((p.envelope(dPm - h) - p.envelope(dPm + h)) / (2 * h), p.envelopeTangent(dPm),
              1e-5 * p.kn());
  const auto out = p.drive(
      {normalBy(-epsPm * p.dEq, 400), normalBy(0.002 * p.dEq, 100), normalBy(-0.004 * p.dEq, 100)});
  for (size_t i = 401; i <= 550; ++i) {
    const double expected = out[i].strain >= epsPm ? p.envelope(out[i].distance)
                                                   : unloadingLine(p, epsPm, out[i].distance);
    EXPECT_TRUE(near(out[i].normalForce, expected, 1.0)) << i;
  }
  for (size_t i = 551; i <= 600; ++i)
    EXPECT_TRUE(near(out[i].normalForce, p.envelope(out[i].distance), 1.0)) << i;
}

// after high compaction the unloading line reaches zero force, then the tensile peak,
// at distances shorter than D_eq: D_ref = D_pm + F_env(D_pm) / K_u
TEST(NormalLink, UnloadingFromCompactionReachesTensionEarlier) {
  Pair p;
  p.m.cohesion = 1e12;  // keep shear out of it
  const double epsPm = 0.08;
  const double dPm = p.dEq * (1 - epsPm);
  const double ku = std::max(p.kn(), p.envelopeTangent(dPm));
  const double dRef = dPm + p.envelope(dPm) / ku;
  const double uPeak = p.m.tensile_strength * p.area() / p.kn();
  ASSERT_LT(dRef + uPeak, p.dEq);
  const double back = dRef + 0.5 * uPeak - dPm;
  const auto out = p.drive({normalBy(-epsPm * p.dEq, 400), normalBy(back, 400)});
  const auto& s = out.back();
  EXPECT_TRUE(near(s.normalForce, -p.kn() * (s.distance - dRef), 1.0));
  EXPECT_EQ(s.state, S::tension);
  EXPECT_LT(s.distance, p.dEq);
}

TEST(NormalLink, TensionToThePeak) {
  Pair p;
  const double uPeak = p.m.tensile_strength * p.area() / p.kn();
  const auto out = p.drive({normalBy(0.95 * uPeak, 95)});
  for (size_t i = 1; i < out.size(); ++i) {
    EXPECT_TRUE(near(out[i].normalForce, -p.kn() * (out[i].distance - p.dEq), 1e-3));
    EXPECT_EQ(out[i].state, S::tension);
  }
  EXPECT_TRUE(near(out.back().normalForce, -0.95 * p.m.tensile_strength * p.area(), 1.0));
}

TEST(NormalLink, SofteningAndSecantUnloading) {
  Pair p;
  const double uPeak = p.m.tensile_strength * p.area() / p.kn();
  const double dPeak = p.dEq + uPeak;
  const double dRupture = dPeak + p.m.softening * p.m.tensile_strength * p.area() / p.kn();
  const double uMax = uPeak + 0.5 * (dRupture - dPeak);
  const auto out = p.drive({normalBy(uMax, 300), normalBy(-0.7 * uMax, 70),
                            normalBy(0.7 * uMax, 70), normalBy(0.1 * (dRupture - dPeak), 30)});
  // on the softening line: Fn = (D - D_rupture) Kn / zeta
  for (size_t i = 1; i <= 300; ++i) {
    const double d = out[i].distance;
    const double expected =
        d <= dPeak ? -p.kn() * (d - p.dEq) : (d - dRupture) * p.kn() / p.m.softening;
    EXPECT_TRUE(near(out[i].normalForce, expected, 1.0)) << i;
    if (d > dPeak * (1 + 1e-12)) {
      EXPECT_EQ(out[i].state, S::softening) << i;
    }
  }
  // secant back toward D_ref = D_eq, and the same secant on reloading
  const double dMax = out[300].distance;
  const double fMax = (dMax - dRupture) * p.kn() / p.m.softening;
  for (size_t i = 301; i <= 440; ++i) {
    const double d = out[i].distance;
    EXPECT_TRUE(near(out[i].normalForce, fMax * (d - p.dEq) / (dMax - p.dEq), 1.0)) << i;
    EXPECT_EQ(out[i].state, S::softening);
  }
  // beyond the largest opening: the softening line again
  for (size_t i = 441; i <= 470; ++i)
    EXPECT_TRUE(
        near(out[i].normalForce, (out[i].distance - dRupture) * p.kn() / p.m.softening, 1.0));
}

TEST(NormalLink, RuptureExactlyAtDRupture) {
  Pair p;
  const LinkLaw law = linkLawOf(p.m);
  const double dRupture = p.dEq + (1 + p.m.softening) * p.m.tensile_strength * p.area() / p.kn();
  auto at = [&](double d) {
    LinkNormalState s = LinkNormal::newState(p.dEq);
    return law.normalLaw(d, p.kn(), p.area(), s);
  };
  // on the softening line, 0.1 % of the softening range short of D_rupture
  const double dPeak = p.dEq + p.m.tensile_strength * p.area() / p.kn();
  const double dBefore = dRupture - 1e-3 * (dRupture - dPeak);
  const auto before = at(dBefore);
  EXPECT_FALSE(before.ruptured);
  EXPECT_TRUE(near(before.force, (dBefore - dRupture) * p.kn() / p.m.softening, 0.0));
  EXPECT_FALSE(at(dRupture * (1 - 1e-12)).ruptured);
  // at D_rupture itself the force is zero to rounding (intact with 0-, or just broken)
  EXPECT_LT(std::abs(at(dRupture).force), 1e-9 * p.m.tensile_strength * p.area());
  EXPECT_TRUE(at(dRupture * (1 + 1e-12)).ruptured);
}

TEST(NormalLink, BrokenForGoodThenOnlyContact) {
  Pair p;
  const double uRupture = (1 + p.m.softening) * p.m.tensile_strength * p.area() / p.kn();
  const double pastRupture = 1.1 * uRupture;
  // break, come back to D_eq (a gap: still apart), then push into overlap
  const double intoOverlap = -(p.dEq - 2 * p.r) - 1e-6;
  const auto out = p.drive(
      {normalBy(pastRupture, 110), normalBy(-pastRupture, 110), normalBy(intoOverlap, 100)});
  size_t broke = 0;
  while (out[broke].state != S::broken) ++broke;
  EXPECT_GT(out[broke].distance, p.dEq + uRupture);
  EXPECT_TRUE(near(out[broke - 1].normalForce,
                   (out[broke - 1].distance - p.dEq - uRupture) * p.kn() / p.m.softening, 1.0));
  for (size_t i = broke; i <= 220; ++i) {
    EXPECT_EQ(out[i].normalForce, 0.0);
    EXPECT_EQ(out[i].state, S::broken);
  }
  const auto& last = out.back();
  EXPECT_EQ(last.state, S::contact);
  EXPECT_TRUE(near(last.normalForce, p.kn() * (2 * p.r - last.distance), 1e-3));
}

// a link compacted while its spheres overlap ruptures at a distance where they still
// overlap; its contact is at rest at D_ref, so the force does not jump at the rupture,
// and pushing back compresses it from D_ref with Kn
TEST(NormalLink, RuptureAfterCompactionLeavesAContactAtRestAtDRef) {
  Pair p;
  p.dEq = 2 * p.r;  // created touching
  p.m.cohesion = 1e12;
  const double epsPm = 0.08, dPm = p.dEq * (1 - epsPm);
  const double ku = std::max(p.kn(), p.envelopeTangent(dPm));
  const double dRef = dPm + p.envelope(dPm) / ku;
  const double uRupture = (1 + p.m.softening) * p.m.tensile_strength * p.area() / p.kn();
  ASSERT_LT(dRef + uRupture, 2 * p.r);  // the rupture happens with the spheres overlapping
  const double toRupture = dRef + 1.05 * uRupture - dPm;
  const auto out = p.drive({normalBy(-epsPm * p.dEq, 400), normalBy(toRupture, 2000),
                            normalBy(-0.5 * uRupture - 0.05 * uRupture, 100)});
  size_t i = 401;
  while (out[i].state != S::broken) ++i;
  EXPECT_GT(out[i].distance, dRef + uRupture);
  EXPECT_LT(out[i].distance, 2 * p.r);
  EXPECT_EQ(out[i].normalForce, 0.0);  // no jump to Kn (R1 + R2 - D)
  for (; i <= 2400; ++i) EXPECT_EQ(out[i].normalForce, 0.0) << i;
  // pushed back halfway toward D_ref: still beyond its rest distance, still nothing
  EXPECT_EQ(out.back().state, S::broken);
  EXPECT_EQ(out.back().normalForce, 0.0);
  // and pushed below D_ref it is a contact again, from D_ref
  const auto again = p.drive({normalBy(-epsPm * p.dEq, 400), normalBy(toRupture, 2000),
                              normalBy(dRef - 1e-6 - (dPm + toRupture), 200)});
  EXPECT_EQ(again.back().state, S::contact);
  EXPECT_TRUE(near(again.back().normalForce, p.kn() * (dRef - again.back().distance), 1e-3));
}

TEST(NormalLink, ElasticSwitchIsReversible) {
  Pair p;
  p.m.compaction_unloading = CompactionUnloading::elastic;
  const auto out = p.drive({normalBy(-0.05 * p.dEq, 200), normalBy(0.05 * p.dEq + 1e-7, 200)});
  for (const auto& s : out) {
    const double expected =
        s.distance <= p.dEq ? p.envelope(s.distance) : -p.kn() * (s.distance - p.dEq);
    EXPECT_TRUE(near(s.normalForce, expected, 1.0));
  }
  EXPECT_EQ(out.back().state, S::tension);
}

TEST(NormalContact, RepulsiveOnlyAndForgottenWhenApart) {
  Pair p;
  const PairSpec spec{p.r, p.r, 2 * p.r - 1e-5, PairKind::contact};
  const auto out = p.drive({normalBy(-1e-5, 10), normalBy(3e-5, 30)}, spec);
  for (const auto& s : out) {
    const double overlap = 2 * p.r - s.distance;
    if (overlap >= 0) {
      EXPECT_TRUE(near(s.normalForce, p.kn() * overlap, 1e-6));
      EXPECT_EQ(s.state, S::contact);
    } else {
      EXPECT_EQ(s.normalForce, 0.0);
      EXPECT_EQ(s.state, S::none);
    }
  }
}

TEST(NormalLink, UnequalRadiiUseAverageRadiusAndSmallerSurface) {
  Pair p;
  const double r1 = 1.0e-3, r2 = 2.0e-3, dEq = 3.2e-3;
  const double kn = p.m.alpha * p.m.young * 1.5e-3;
  const double area = std::numbers::pi * r1 * r1;
  const double uPeak = p.m.tensile_strength * area / kn;
  const auto out = p.drive({normalBy(0.5 * uPeak, 10)}, {r1, r2, dEq, PairKind::link});
  EXPECT_TRUE(near(out.back().normalForce, -kn * (out.back().distance - dEq), 1e-3));
  EXPECT_TRUE(near(out.back().normalForce, -0.5 * p.m.tensile_strength * area, 1e-3));
}

}  // namespace
}  // namespace demcrete::test
