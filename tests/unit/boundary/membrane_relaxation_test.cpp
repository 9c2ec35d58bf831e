// The membrane alone under a pressure inside it (p < 0 in the outside-fluid convention of
// boundary/membrane_pressure.hpp), its links following laws/membrane_law.hpp, relaxed to
// static equilibrium by damped dynamic relaxation: the hoop strain at mid-height is
// p R / (E_m t) within 1 % with the axial direction free (pure hoop), and the plane-strain
// (1 - nu^2) p R / (E_m t) with nu = 1/3 with both ends held axially; both match the
// lattice's own first-order prediction (laws/membrane_law.hpp) to 0.1 %. Node forces are
// the same bits when computed twice.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "boundary/membrane_pressure.hpp"
#include "laws/membrane_law.hpp"
#include "setup/membrane_mesh.hpp"

namespace demcrete::test {
namespace {

constexpr double radius = 0.05, height = 0.1, spacing = 0.005, sheetStiffness = 2e5;
constexpr double pi = std::numbers::pi;
constexpr int axis = 2;
const Vec3 centre{0.0, 0.0, 0.0};
// a pressure inside giving a hoop strain of 1e-4, so that the large-strain terms stay
// below 1e-4 relative
constexpr double insidePressure = 1e-4 * sheetStiffness / radius;  // [Pa]

// the links' and the pressure's forces on every node
void nodeForces(const Membrane& m, const MembraneLinkLaw& law, std::span<const Vec3> x, double p,
                std::vector<Vec3>& force) {
  std::fill(force.begin(), force.end(), Vec3{});
  addMembraneLinkForces(m, law, x, force);
  addPressureForces(m, x, p, force);
}

constexpr double residualTolerance = 1e-8;

struct Relaxed {
  std::vector<Vec3> position;
  long steps = 0;
  double residual = 0;  // the largest free force left over the pressure force on a node
};

// damped dynamic relaxation: unit node masses, leapfrog at 0.4 sqrt(m / k_e), viscous damping
// tuned to the lattice's slowest modes; the axial coordinate of the nodes in `heldRings`'
// end rings stays put (their radial and tangential ones are free). Stops once every node's
// free force is under 1e-8 of the pressure force on a node (the rounding of the link forces
// leaves about 1e-9).
Relaxed relax(const Membrane& m, double p, std::initializer_list<int> heldRings) {
  const MembraneLinkLaw law = MembraneLinkLaw::forSheet(m.stiffness);
  const CylindricalLattice l = cylindricalLattice(radius, height, spacing);
  std::vector<bool> held(m.size(), false);
  for (const int end : heldRings)
    for (const Index i : m.endRing[end]) held[i] = true;
  const double dt = 0.4 / std::sqrt(law.kn), nodeLoad = std::abs(p) * l.chord * l.ringSpacing;
  // the slowest modes: the breathing of a ring, ~ (2 pi / n) sqrt(k), and an axial wave along
  // the height, ~ (pi / 2m) sqrt(k); damped near critically
  const double slowest = std::min(2 * pi / l.around, pi / (2.0 * l.intervals)) * std::sqrt(law.kn);
  const double keep = 1.0 - 2.0 * slowest * dt;
  constexpr long maxSteps = 50000;

  Relaxed r{m.node};
  std::vector<Vec3> velocity(m.size()), force(m.size());
  for (; r.steps < maxSteps; ++r.steps) {
    nodeForces(m, law, r.position, p, force);
    r.residual = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (held[i]) component(force[i], axis) = 0;
      r.residual = std::max(r.residual, norm(force[i]) / nodeLoad);
    }
    if (r.residual < residualTolerance) break;
    for (std::size_t i = 0; i < m.size(); ++i) {
      velocity[i] = velocity[i] * keep + dt * force[i];
      r.position[i] += dt * velocity[i];
    }
  }
  return r;
}

// mean (rho - R) / R over ring j, and the axial strain between rings j - 2 and j + 2
double hoopStrain(const std::vector<Vec3>& x, int ring, int around) {
  double sum = 0;
  for (int k = 0; k < around; ++k) {
    const Vec3& p = x[ring * around + k];
    sum += std::hypot(p.x, p.y) / radius - 1;
  }
  return sum / around;
}
double axialStrain(const std::vector<Vec3>& x, int ring, int around, double ringSpacing) {
  const auto meanHeight = [&](int j) {
    double sum = 0;
    for (int k = 0; k < around; ++k) sum += x[j * around + k].z;
    return sum / around;
  };
  return (meanHeight(ring + 2) - meanHeight(ring - 2)) / (4 * ringSpacing) - 1;
}

TEST(MembraneRelaxation, HoopStrainWithTheAxialDirectionFree) {
  const Membrane m = cylindricalMembrane(radius, height, axis, centre, spacing, sheetStiffness);
  const CylindricalLattice l = cylindricalLattice(radius, height, spacing);
  // the low ring held axially (no rigid motion along the axis), the high one free: no axial
  // load anywhere
  const Relaxed r = relax(m, -insidePressure, {0});
  ASSERT_LT(r.residual, residualTolerance) << "not relaxed in " << r.steps << " steps";
  const int mid = l.intervals / 2;
  const double hoop = hoopStrain(r.position, mid, l.around);
  const double continuum = insidePressure * radius / sheetStiffness;
  // the lattice's hoop stiffness: hoop edges alone, the faceted triangles' load
  const double s = std::sin(pi / l.around), c = std::cos(pi / l.around);
  const double lattice = insidePressure * l.ringSpacing * (1 + 2 * c) /
                         (6 * MembraneLinkLaw::forSheet(sheetStiffness).kn * s);
  RecordProperty("steps", std::to_string(r.steps));
  RecordProperty("hoop_over_continuum", fmt::format("{:.6g}", hoop / continuum));
  RecordProperty("hoop_over_lattice", fmt::format("{:.6g}", hoop / lattice));
  EXPECT_NEAR(hoop / continuum, 1, 0.01);
  EXPECT_NEAR(hoop / lattice, 1, 1e-3);
  // the same strain all along the middle third
  for (int j = l.intervals / 3; j <= 2 * l.intervals / 3; ++j)
    EXPECT_NEAR(hoopStrain(r.position, j, l.around) / hoop, 1, 1e-3) << "ring " << j;
  // Poisson's contraction: the diagonals keep their length, eps_z = -(2 R sin(pi / 2n) / h)^2
  // eps_theta, -1/3 eps_theta for equilateral triangles
  const double stagger = 2 * radius * std::sin(pi / (2 * l.around)) / l.ringSpacing;
  const double axial = axialStrain(r.position, mid, l.around, l.ringSpacing);
  RecordProperty("axial_over_hoop", fmt::format("{:.6g}", axial / hoop));
  EXPECT_NEAR(axial / hoop, -stagger * stagger, 2e-3);
  EXPECT_NEAR(axial / hoop, -membraneLatticePoissonRatio, 0.01);
}

TEST(MembraneRelaxation, HoopStrainWithBothEndsHeldAxially) {
  const Membrane m = cylindricalMembrane(radius, height, axis, centre, spacing, sheetStiffness);
  const CylindricalLattice l = cylindricalLattice(radius, height, spacing);
  const Relaxed r = relax(m, -insidePressure, {0, 1});
  ASSERT_LT(r.residual, residualTolerance) << "not relaxed in " << r.steps << " steps";
  const int mid = l.intervals / 2;
  const double hoop = hoopStrain(r.position, mid, l.around);
  const double axial = axialStrain(r.position, mid, l.around, l.ringSpacing);
  // the held length: no axial strain on the whole, little at mid-height (the end rings,
  // with half a node's load on full hoop edges, stretch less, and so lengthen by Poisson)
  EXPECT_LT(std::abs(axial), 0.02 * hoop);
  // plane stress, N_theta = p R, N_z whatever the held ends give:
  // eps_theta + nu eps_z = (1 - nu^2) p R / (E_m t), and eps_theta alone is that within 1 %
  const double nu = membraneLatticePoissonRatio;
  const double continuum = (1 - nu * nu) * insidePressure * radius / sheetStiffness;
  RecordProperty("steps", std::to_string(r.steps));
  RecordProperty("hoop_over_continuum", fmt::format("{:.6g}", hoop / continuum));
  RecordProperty("axial_over_hoop", fmt::format("{:.6g}", axial / hoop));
  RecordProperty("hoop_plus_nu_axial_over_continuum",
                 fmt::format("{:.6g}", (hoop + nu * axial) / continuum));
  EXPECT_NEAR((hoop + nu * axial) / continuum, 1, 0.01);
  EXPECT_NEAR(hoop / continuum, 1, 0.0125);
  // the lattice at that axial strain: the hoop edges and the four diagonals, stretched by
  // (4 R^2 q^2 eps_theta + h^2 eps_z) / d with q = sin(pi / 2n), pulling the node inward by
  // 2 R q^2 / d each, hold the six triangles' load p 2 h R s (1 + 2 cos(pi / n)) / 3
  const double s = std::sin(pi / l.around), c = std::cos(pi / l.around);
  const double q = std::sin(pi / (2 * l.around)), h = l.ringSpacing;
  const double d2 = 4 * radius * radius * q * q + h * h;
  const double kn = MembraneLinkLaw::forSheet(sheetStiffness).kn;
  const double load = insidePressure * 2 * h * radius * s * (1 + 2 * c) / 3;
  const double r3q4 = radius * radius * radius * q * q * q * q;
  const double lattice = (load - 8 * kn * radius * q * q * h * h * axial / d2) /
                         (4 * kn * radius * s * s + 32 * kn * r3q4 / d2);
  RecordProperty("hoop_over_lattice", fmt::format("{:.6g}", hoop / lattice));
  EXPECT_NEAR(hoop / lattice, 1, 1e-3);
}

TEST(MembraneRelaxation, NodeForcesSameBitsTwice) {
  const Membrane m = cylindricalMembrane(radius, height, axis, centre, spacing, sheetStiffness);
  const MembraneLinkLaw law = MembraneLinkLaw::forSheet(m.stiffness);
  std::vector<Vec3> x = m.node;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] *= 1.0 + 1e-3 * std::sin(0.7 * i);
  std::vector<Vec3> first(m.size()), second(m.size());
  nodeForces(m, law, x, 1e6, first);
  nodeForces(m, law, x, 1e6, second);
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(Vec3)), 0);
}

}  // namespace
}  // namespace demcrete::test
