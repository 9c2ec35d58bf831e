// MembraneLinkLaw: one link's force, and the sheet that equal links on an equilateral
// lattice make: E t = 2 k / sqrt(3), nu = 1/3, the same in every direction (the derivation in
// laws/membrane_law.hpp), measured as the stress of a uniform strain by the virial of one
// node's three links.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laws/membrane_law.hpp"

namespace demcrete::test {
namespace {

TEST(MembraneLinkLaw, SpringAlongTheLinkInTensionAndCompression) {
  const MembraneLinkLaw law{3e4};
  const Vec3 a{1, 2, 3}, u = Vec3{2, -1, 2} * (1.0 / 3.0);
  const double l0 = 0.01;
  // stretched by 1e-4: pulls b back toward a
  const Vec3 f = law(a, a + (l0 + 1e-4) * u, l0);
  EXPECT_NEAR(dot(f, u), -law.kn * 1e-4, 1e-10);
  EXPECT_NEAR(norm(tangentialPart(f, u)), 0, 1e-12);
  // shortened: pushes b away
  EXPECT_NEAR(dot(law(a, a + (l0 - 2e-4) * u, l0), u), law.kn * 2e-4, 1e-10);
  // at rest (to the rounding of the positions), and with both nodes at one point: nothing
  EXPECT_NEAR(norm(law(a, a + l0 * u, l0)), 0.0, 1e-10);
  EXPECT_EQ(law(Vec3{}, Vec3{l0, 0, 0}, l0), Vec3{});
  EXPECT_EQ(law(a, a, l0), Vec3{});
  // the sheet's law
  EXPECT_DOUBLE_EQ(MembraneLinkLaw::forSheet(2e5).kn, std::sqrt(3.0) / 2 * 2e5);
}

// the in-plane stress [N/m] (xx, yy, xy) of the lattice strained by the small strain
// (exx, eyy, exy), its links at `angle` from x, of spacing a: the virial of one node's three
// links over the area per node
std::array<double, 3> sheetStress(const MembraneLinkLaw& law, double angle, double a, double exx,
                                  double eyy, double exy) {
  std::array<double, 3> stress{};
  for (int dir = 0; dir < 3; ++dir) {
    const double phi = angle + dir * std::numbers::pi / 3;
    const Vec3 u{std::cos(phi), std::sin(phi), 0};
    const Vec3 l{a * ((1 + exx) * u.x + exy * u.y), a * (exy * u.x + (1 + eyy) * u.y), 0};
    const Vec3 f = law(Vec3{}, l, a);  // on the far node: -tension along l
    stress[0] -= f.x * l.x;
    stress[1] -= f.y * l.y;
    stress[2] -= f.x * l.y;
  }
  const double area = std::sqrt(3.0) / 2 * a * a;
  for (double& s : stress) s /= area;
  return stress;
}

TEST(MembraneLinkLaw, EquilateralLatticeIsAnIsotropicSheet) {
  const double sheetStiffness = 2e5;  // E_m t [N/m]
  const MembraneLinkLaw law = MembraneLinkLaw::forSheet(sheetStiffness);
  const double strain = 1e-7, nu = membraneLatticePoissonRatio;
  for (const double angle : {0.0, 0.3, 1.1}) {
    for (const double a : {1e-3, 5e-3}) {
      // uniaxial stress: exx = e, eyy = -nu e gives sigma_yy = 0, sigma_xx = E t e
      const auto uniaxial = sheetStress(law, angle, a, strain, -nu * strain, 0);
      EXPECT_NEAR(uniaxial[0] / (sheetStiffness * strain), 1, 1e-6);
      EXPECT_NEAR(uniaxial[1] / (sheetStiffness * strain), 0, 1e-6);
      EXPECT_NEAR(uniaxial[2] / (sheetStiffness * strain), 0, 1e-6);
      // shear: sigma_xy = 2 G exy with G = E t / (2 (1 + nu))
      const auto shear = sheetStress(law, angle, a, 0, 0, strain);
      EXPECT_NEAR(shear[2] / (sheetStiffness / (1 + nu) * strain), 1, 1e-6);
    }
  }
}

TEST(MembraneLinkLaw, AddsEveryLinkToItsTwoNodes) {
  Membrane m;
  m.node = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.edge = {{0, 1}, {0, 2}, {1, 2}};
  m.edgeRestLength = {0.9, 1.0, 1.5};
  const MembraneLinkLaw law{10};
  std::vector<Vec3> position = m.node, force(3);
  addMembraneLinkForces(m, law, position, force);
  // link 0-1 stretched by 0.1 pulls 1 toward 0; link 1-2 (sqrt 2 < 1.5) pushes them apart
  const double push = 10 * (1.5 - std::sqrt(2.0)) / std::sqrt(2.0);
  EXPECT_NEAR(force[1].x, -1.0 + push, 1e-14);
  EXPECT_NEAR(force[1].y, -push, 1e-14);
  EXPECT_NEAR(force[0].x, 1.0, 1e-14);
  EXPECT_NEAR(force[0].y, 0.0, 1e-14);
  EXPECT_NEAR(force[2].x, -push, 1e-14);
  EXPECT_NEAR(force[2].y, push, 1e-14);
  // links are internal: no resultant
  EXPECT_NEAR(norm(force[0] + force[1] + force[2]), 0, 1e-14);
}

}  // namespace
}  // namespace demcrete::test
