// The law's energy (laws/law_energy.hpp, LawResult::dissipated): on every branch, the work
// done on a pair along a path, summed here by the trapezoid rule from the law's forces,
// equals what the pair stores at the end plus what the law says it dissipated. Each path
// is driven in the pair's fixed frame (n = x, shear along y, rolling about z), so the work
// needs no frame: W = sum 1/2 (F_before + F_after) . dU over the normal, shear and rolling
// parts. The hand value of the fracture energy, 1/2 Kn u_peak u_rupture, is checked too.
#include <cmath>

#include "law_fixture.hpp"
#include "laws/law_energy.hpp"
#include "laws/material_laws.hpp"

namespace demcrete::test {
namespace {

// a link (or contact) driven step by step; sums the work and the law's dissipation
struct Driven {
  LinkLaw linkLaw;
  ContactLaw contactLaw;
  bool isLink = true;
  double r = 1.5e-3, distance;
  LinkState link;
  TangentialState contact;
  LawResult last;
  double work = 0;
  Dissipation dissipated;
  bool broke = false;

  Driven(const Material& m, double d, bool linked)
      : linkLaw(linkLawOf(m)), contactLaw(contactLawOf(m)), isLink(linked), distance(d) {
    link = LinkLaw::newState(d);
    last = evaluate({}, {});
  }

  PairConstants constants() const { return pairConstants(linkLaw.stiffness, r, r); }

  LawResult evaluate(const Vec3& shear, const Vec3& rotation) {
    PairKinematics k;
    k.normal = {1, 0, 0};
    k.distance = distance;
    k.radiusA = k.radiusB = r;
    k.armA = armOfA(distance, r, r);
    k.armB = distance - k.armA;
    k.shearIncrement = shear;
    k.rotationIncrement = rotation;
    return isLink ? linkLaw(k, link) : contactLaw(k, contact);
  }

  // dn: change of the distance, ds: shear of b along y, dr: rotation of b about z, in
  // `steps` equal steps
  void drive(double dn, double ds, double dr, int steps) {
    for (int i = 0; i < steps; ++i) {
      distance += dn / steps;
      const Vec3 du{0, ds / steps, 0}, dtheta{0, 0, dr / steps};
      const LawResult now = evaluate(du, dtheta);
      // the spheres' work on the pair: b's force is Fn (-n) + Fs, its moment M
      work += 0.5 * (last.normalForce + now.normalForce) * -(dn / steps);
      work -= 0.5 * dot(last.shearForce + now.shearForce, du);
      work -= 0.5 * dot(last.moment + now.moment, dtheta);
      dissipated.friction += now.dissipated.friction;
      dissipated.rolling += now.dissipated.rolling;
      dissipated.softening += now.dissipated.softening;
      broke = broke || now.broke;
      last = now;
    }
  }

  double stored() const {
    const PairConstants c = constants();
    if (!isLink)
      return 0.5 * last.normalForce * last.normalForce / c.kn + tangentialStored(c, contact);
    if (link.broken)
      return 0.5 * last.normalForce * last.normalForce / c.kn +
             tangentialStored(c, link.tangential);
    return linkNormalStored(linkLaw.normalLaw, c, link.normal, last.normalForce) +
           tangentialStored(c, link.tangential);
  }
  double compaction() const {
    return isLink ? compactionDissipated(linkLaw.normalLaw, constants(), link.normal) : 0.0;
  }
  double softening() const {
    return (isLink ? softeningDissipated(linkLaw.normalLaw, constants(), link.normal) : 0.0) +
           dissipated.softening;
  }
  double balance() const {
    return stored() + compaction() + softening() + dissipated.friction + dissipated.rolling;
  }
};

// |work - balance| within `tol` of the work
void expectCloses(const Driven& d, double tol) {
  EXPECT_GT(d.work, 0.0);
  EXPECT_NEAR(d.balance(), d.work, tol * d.work)
      << "stored " << d.stored() << " compaction " << d.compaction() << " softening "
      << d.softening() << " friction " << d.dissipated.friction << " rolling "
      << d.dissipated.rolling;
}

TEST(LawEnergy, LinearCompressionAndTensionStoreTheirWork) {
  Pair p;
  Driven d(p.m, p.dEq, true);
  d.drive(-2e-6, 0, 0, 50);
  EXPECT_NEAR(d.stored(), 0.5 * p.kn() * 4e-12, 1e-12 * p.kn());
  d.drive(3e-6, 0, 0, 50);  // through zero into tension, before the peak
  expectCloses(d, 1e-9);
  EXPECT_EQ(d.compaction() + d.softening() + d.dissipated.friction, 0.0);
}

TEST(LawEnergy, CompactionDissipatesTheAreaOfItsLoop) {
  Pair p;
  Driven d(p.m, p.dEq, true);
  // onto the envelope to eps = 5 %, back to zero force and beyond, then reloaded
  d.drive(-0.05 * p.dEq, 0, 0, 4000);
  d.drive(0.04 * p.dEq, 0, 0, 2000);
  expectCloses(d, 1e-5);
  EXPECT_GT(d.compaction(), 0.5 * d.work);
  d.drive(-0.045 * p.dEq, 0, 0, 4000);
  expectCloses(d, 1e-5);
}

TEST(LawEnergy, SofteningToRuptureDissipatesTheFractureEnergy) {
  Pair p;
  Driven d(p.m, p.dEq, true);
  const double uPeak = p.m.tensile_strength * p.area() / p.kn();
  const double uRupture = uPeak * (1.0 + p.m.softening);
  // past the peak, halfway down the softening line, back to zero force, then to rupture
  d.drive(uPeak * (1.0 + 0.5 * p.m.softening), 0, 0, 3000);
  expectCloses(d, 1e-6);
  EXPECT_GT(d.softening(), 0.0);
  d.drive(-uPeak, 0, 0, 500);
  expectCloses(d, 1e-6);
  d.drive(uRupture, 0, 0, 3000);
  ASSERT_TRUE(d.broke);
  // everything the tension curve held: 1/2 Kn u_peak u_rupture, by hand
  EXPECT_NEAR(d.softening(), 0.5 * p.kn() * uPeak * uRupture, 1e-9 * d.work);
  expectCloses(d, 1e-6);
}

TEST(LawEnergy, ShearSlipDissipatesTheSlipTimesTheForce) {
  Pair p;
  Driven d(p.m, p.dEq, true);
  d.drive(-2e-6, 0, 0, 20);
  const double before = d.work;
  d.drive(0, 4e-5, 0, 2000);  // well past the cap
  expectCloses(d, 1e-9);
  // sliding at the cap: the slip (total less the elastic part) times the cap, by hand
  const double cap = d.last.shearForce.y * -1.0;
  const double slip = 4e-5 - cap / p.ks();
  EXPECT_NEAR(d.dissipated.friction, cap * slip, 1e-3 * cap * slip);
  EXPECT_NEAR(d.work - before, cap * slip + 0.5 * cap * cap / p.ks(), 1e-3 * d.work);
}

TEST(LawEnergy, RollingPlasticityDissipatesItsSlip) {
  Pair p;
  Driven d(p.m, p.dEq, true);
  d.drive(-2e-6, 0, 0, 20);
  d.drive(0, 0, 0.02, 2000);
  expectCloses(d, 1e-9);
  EXPECT_GT(d.dissipated.rolling, 0.5 * d.work);
}

TEST(LawEnergy, AnOpeningContactLetsItsShearGoToFriction) {
  Pair p;
  Driven d(p.m, 2 * 1.5e-3, false);
  d.drive(-3e-6, 0, 0, 30);
  d.drive(0, 2e-6, 0, 200);  // sheared, sliding
  // the normal force falls, and the cap with it, then the pair opens
  d.drive(5e-6, 0, 0, 300);
  EXPECT_EQ(d.stored(), 0.0);
  expectCloses(d, 1e-9);
}

TEST(LawEnergy, AShearBreakReleasesTheLinksSprings) {
  Pair p;
  p.m.link_shear_failure = LinkShearFailure::breakLink;
  Driven d(p.m, p.dEq, true);
  d.drive(-2e-6, 0, 0, 20);
  d.drive(0, 4e-5, 0, 2000);
  ASSERT_TRUE(d.broke);
  EXPECT_GT(d.dissipated.softening, 0.0);
  expectCloses(d, 1e-9);
}

TEST(LawEnergy, ElasticUnloadingStoresTheEnvelopesWorkAndGivesItBack) {
  Pair p;
  p.m.compaction_unloading = CompactionUnloading::elastic;
  Driven d(p.m, p.dEq, true);
  d.drive(-0.06 * p.dEq, 0, 0, 6000);
  expectCloses(d, 1e-5);
  EXPECT_EQ(d.compaction(), 0.0);  // a reversible envelope
  EXPECT_GT(d.stored(), 0.99 * d.work);
  const double loaded = d.work;
  d.drive(0.06 * p.dEq, 0, 0, 6000);  // all of it back
  EXPECT_NEAR(d.work, 0.0, 1e-5 * loaded);
}

TEST(LawEnergy, TheEnvelopesIntegralIsItsArea) {
  Pair p;
  const CompactionEnvelope e{p.m.eps_max, p.m.zeta1, p.m.zeta2, p.m.zeta3};
  for (const double eps : {0.001, 0.02, 0.08, 0.2}) {
    double area = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) area += e.at((i + 0.5) * eps / n).force * eps / n;
    EXPECT_NEAR(envelopeWork(e, eps), area, 1e-8 * area) << eps;
  }
}

}  // namespace
}  // namespace demcrete::test
