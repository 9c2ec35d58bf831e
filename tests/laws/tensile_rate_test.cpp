// The tensile rate law (laws/tensile_rate.hpp, docs/DYNAMIC.md "The rate law") on two
// spheres: a link opened at a constant strain rate, step by step, its opening speed given
// to the law as the spheres would. The expected values are written here from fib MC2010's
// eq. 5.1-106/107 and SPEC 4.1's tension curve, not from src/laws.
#include <bit>
#include <cmath>
#include <cstdint>

#include "law_fixture.hpp"
#include "laws/law_energy.hpp"
#include "laws/material_laws.hpp"

namespace demcrete::test {
namespace {

// MC2010's tension DIF, by hand: (r / 1e-6)^0.018 up to 10 1/s, 0.0062 (r / 1e-6)^(1/3) above
double dif(double rate) {
  return rate <= 10 ? std::pow(rate / 1e-6, 0.018) : 0.0062 * std::pow(rate / 1e-6, 1.0 / 3.0);
}

Material rateMaterial() {
  Material m;
  m.tensile_rate_law = TensileRateLaw::mc2010;
  m.tensile_rate_reference = 0.1;
  return m;
}

// a link of two spheres of radius r, opened (or closed) `du` over `steps` steps of dt
struct Opened {
  LinkLaw law;
  double r = 1.5e-3, dEq = 3.3e-3, distance = 3.3e-3, dt = 1e-8;
  LinkState s = LinkLaw::newState(3.3e-3);
  LawResult last;
  double work = 0, peak = 0;  // the work done on the link, the largest pull [N]
  bool broke = false;
  Dissipation dissipated;

  explicit Opened(const Material& m) : law(linkLawOf(m)) {}
  PairConstants constants() const { return pairConstants(law.stiffness, r, r); }
  double uStatic() const {
    return law.normalLaw.tensileStrength * constants().area / constants().kn;
  }

  // `du` in `steps` steps at the speed du / (steps dt)
  void open(double du, int steps) {
    for (int i = 0; i < steps && !broke; ++i) {
      distance += du / steps;
      PairKinematics k;
      k.normal = {1, 0, 0};
      k.distance = distance;
      k.radiusA = k.radiusB = r;
      k.armA = armOfA(distance, r, r);
      k.armB = distance - k.armA;
      k.openingSpeed = du / steps / dt;
      const LawResult now = law(k, s);
      work += 0.5 * (last.normalForce + now.normalForce) * -(du / steps);
      peak = std::max(peak, -now.normalForce);
      dissipated.softening += now.dissipated.softening;
      broke = broke || now.broke;
      last = now;
    }
  }
  // the strain rate of opening `du` in `steps` steps [1/s]
  double rate(double du, int steps) const { return du / steps / dt / dEq; }
};

TEST(TensileRate, TheFactorIsMc2010sRatioToTheReferenceRate) {
  const TensileRate law{true, 0.1};
  for (double rate : {0.2, 1.0, 3.0, 10.0, 30.0, 100.0, 1000.0})
    EXPECT_NEAR(law.factor(rate), dif(rate) / dif(0.1), 1e-12) << rate;
  // at and below the reference rate, and closing: the static strength, exactly
  for (double rate : {0.1, 0.01, 0.0, -50.0}) EXPECT_EQ(law.factor(rate), 1.0) << rate;
  // MC2010's two branches meet at 10 1/s (to its three digits)
  EXPECT_NEAR(mc2010TensionDif(10.0) / (0.0062 * std::cbrt(1e7)), 1.0, 1e-3);
  // a hand value: 100 1/s against 0.1 1/s
  EXPECT_NEAR(law.factor(100.0), 0.0062 * std::cbrt(1e8) / std::pow(1e5, 0.018), 1e-12);
}

TEST(TensileRate, AtAConstantRateThePeakIsTheStaticOneTimesTheFactor) {
  for (double rate : {1.0, 30.0, 300.0}) {
    Opened link(rateMaterial());
    const double uStatic = link.uStatic(), f = dif(rate) / dif(0.1);
    const int steps = 20000;
    const double du = 1.2 * f * uStatic;  // past the dynamic peak, before its rupture
    link.dt = du / steps / (rate * link.dEq);
    link.open(du, steps);
    ASSERT_FALSE(link.broke);
    const PairConstants c = link.constants();
    // the peak, within one step's rise
    EXPECT_NEAR(link.peak, f * link.law.normalLaw.tensileStrength * c.area,
                c.kn * du / steps * 1.001)
        << rate;
    EXPECT_NEAR(link.s.normal.peakOpening, f * uStatic, du / steps) << rate;
    // on the dynamic softening line: (u_R - u) Kn / zeta, u_R = u_peak (1 + zeta)
    const double uPeak = link.s.normal.peakOpening, zeta = link.law.normalLaw.softening;
    EXPECT_NEAR(-link.last.normalForce, (uPeak * (1 + zeta) - du) * c.kn / zeta,
                1e-9 * c.kn * uPeak);
    EXPECT_EQ(link.last.state, InteractionState::softening);
  }
}

TEST(TensileRate, BelowTheReferenceRateItIsThePapersLawBitForBit) {
  Opened rated(rateMaterial()), paper{Material{}};
  for (Opened* o : {&rated, &paper}) {
    o->dt = 1e-3;  // 1e-6 m in 1,000 steps of 1 ms: 3e-4 1/s
    o->open(0.8 * o->uStatic(), 1000);
    o->open(-0.5 * o->uStatic(), 500);
    o->open(3.0 * o->uStatic(), 3000);
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(rated.last.normalForce),
            std::bit_cast<std::uint64_t>(paper.last.normalForce));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(rated.work), std::bit_cast<std::uint64_t>(paper.work));
  EXPECT_EQ(rated.s.normal.maxOpening, paper.s.normal.maxOpening);
  EXPECT_EQ(rated.s.normal.peakOpening, rated.uStatic());  // fixed at the static peak
  EXPECT_EQ(paper.s.normal.peakOpening, 0.0);              // never written without the law
}

TEST(TensileRate, OnceFixedThePeakStaysWhenTheRateFalls) {
  Opened link(rateMaterial());
  const double uStatic = link.uStatic(), zeta = link.law.normalLaw.softening;
  const double rate = 100, f = dif(rate) / dif(0.1);
  // fast past the dynamic peak, then slowly on: the fast curve's softening line
  link.dt = 1.5 * f * uStatic / 3000 / (rate * link.dEq);
  link.open(1.5 * f * uStatic, 3000);
  const double fixed = link.s.normal.peakOpening;
  ASSERT_NEAR(fixed, f * uStatic, 1e-3 * fixed);
  link.dt = 1.0;  // a crawl
  link.open(0.5 * f * uStatic, 100);
  EXPECT_EQ(link.s.normal.peakOpening, fixed);
  const double u = 2.0 * f * uStatic;
  EXPECT_NEAR(-link.last.normalForce, (fixed * (1 + zeta) - u) * link.constants().kn / zeta,
              1e-9 * link.constants().kn * fixed);
}

TEST(TensileRate, ALinkIsNoWeakerThanWhatItHasHeld) {
  Opened link(rateMaterial());
  const double uStatic = link.uStatic();
  // fast to 1.5 times the static peak (before the dynamic one), back a little, then slowly
  // on: it peaks where it had been, not at the static strength
  link.dt = 1.5 * uStatic / 1500 / (300 * link.dEq);
  link.open(1.5 * uStatic, 1500);
  EXPECT_EQ(link.last.state, InteractionState::tension);
  EXPECT_EQ(link.s.normal.peakOpening, 0.0);
  const double held = link.s.normal.maxOpening;
  EXPECT_NEAR(held, 1.5 * uStatic, 1e-9 * uStatic);
  link.dt = 1.0;
  link.open(-0.2 * uStatic, 200);
  EXPECT_EQ(link.last.state, InteractionState::tension);
  link.open(0.4 * uStatic, 400);
  EXPECT_EQ(link.s.normal.peakOpening, held);
  EXPECT_EQ(link.last.state, InteractionState::softening);
}

TEST(TensileRate, RuptureReleasesTheDynamicCurvesWholeArea) {
  const double rate = 1000, f = dif(rate) / dif(0.1);
  Opened link(rateMaterial());
  const double uStatic = link.uStatic(), zeta = link.law.normalLaw.softening;
  const double du = f * uStatic * (1 + zeta) * 1.01;
  link.dt = du / 40000 / (rate * link.dEq);
  link.open(du, 40000);
  ASSERT_TRUE(link.broke);
  // 1/2 Kn u_peak u_rupture of the dynamic curve: f^2 times the static fracture energy
  const double uPeak = link.s.normal.peakOpening;
  EXPECT_NEAR(uPeak, f * uStatic, du / 40000);
  const double fracture = 0.5 * link.constants().kn * uPeak * uPeak * (1 + zeta);
  EXPECT_NEAR(link.dissipated.softening +
                  softeningDissipated(link.law.normalLaw, link.constants(), link.s.normal),
              fracture, 1e-9 * fracture);
  // the trapezoid rule's work on the way matches it, within the last step's
  EXPECT_NEAR(link.work, fracture, 2e-4 * fracture);
  EXPECT_GT(fracture, 0.9 * f * f * 0.5 * link.constants().kn * uStatic * uStatic * (1 + zeta));
}

TEST(TensileRate, StoredAndSoftenedEnergyCloseTheWorkOnTheWay) {
  const double rate = 100, f = dif(rate) / dif(0.1);
  Opened link(rateMaterial());
  const double uStatic = link.uStatic();
  link.dt = 2.0 * f * uStatic / 20000 / (rate * link.dEq);
  link.open(2.0 * f * uStatic, 20000);  // onto the dynamic softening line
  link.dt = 1.0;
  link.open(-f * uStatic, 10000);  // slowly back on the secant
  ASSERT_FALSE(link.broke);
  const PairConstants c = link.constants();
  const double stored =
      linkNormalStored(link.law.normalLaw, c, link.s.normal, link.last.normalForce);
  const double softened = softeningDissipated(link.law.normalLaw, c, link.s.normal);
  EXPECT_GT(softened, 0.0);
  EXPECT_NEAR(stored + softened, link.work, 1e-4 * link.work);
}

}  // namespace
}  // namespace demcrete::test
