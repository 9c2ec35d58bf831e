// The lab tests' checks (issue 4): quasi-static elastic moduli that converge as the rate
// halves and move with alpha and beta; a hydrostatic curve linear without compaction and
// with the paper's slope drop and rise with it; a triaxial test whose lateral plates hold
// the confinement within 1 %; a tension test that breaks links past a peak; bitwise
// reproducibility across thread counts.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "lab_test_fixture.hpp"

namespace demcrete::test {
namespace {

ProtocolConfig elasticCompression(double rate) {
  ProtocolConfig c = protocolOf("uniaxial-compression");
  c.strain_rate = rate;
  c.peak_fraction = 0;  // elastic: no peak
  c.axial_strain_limit = 1.2e-3;
  c.modulus_strain = 1e-3;
  return c;
}

TEST(LabTests, ElasticModuliConvergeAsTheStrainRateHalves) {
  const LabRun fast = runLab(elasticCompression(2.0), elasticOnly());
  const LabRun slow = runLab(elasticCompression(1.0), elasticOnly());
  ASSERT_TRUE(fast.results.young && slow.results.young && fast.results.poisson &&
              slow.results.poisson);
  EXPECT_GT(*slow.results.young, 1e9);
  EXPECT_GT(*slow.results.poisson, 0.0);
  EXPECT_LT(*slow.results.poisson, 0.5);
  std::printf("E %.4g / %.4g Pa, nu %.4f / %.4f (rate 2 / 1 1/s)\n", *fast.results.young,
              *slow.results.young, *fast.results.poisson, *slow.results.poisson);
  EXPECT_NEAR(*fast.results.young / *slow.results.young, 1.0, 0.02);
  EXPECT_NEAR(*fast.results.poisson / *slow.results.poisson, 1.0, 0.02);
  EXPECT_EQ(slow.log.stages.at(0).stoppedBy, "axial strain limit");
  // the lateral plates are removed: they carry nothing from the first step on
  for (const MacroState& m : slow.log.rows) {
    ASSERT_EQ(m.stress[1], 0.0) << "step " << m.step;
    ASSERT_EQ(m.stress[2], 0.0) << "step " << m.step;
  }
}

TEST(LabTests, ElasticModuliMoveWithAlphaAndBeta) {
  const LabRun base = runLab(elasticCompression(1.0), elasticOnly());
  Material stiffer = elasticOnly();
  stiffer.alpha = 2.0;
  const LabRun alpha2 = runLab(elasticCompression(1.0), stiffer);
  Material shear = elasticOnly();
  shear.beta = 0.5;
  const LabRun beta2 = runLab(elasticCompression(1.0), shear);
  std::printf("E %.4g, alpha 2: %.4g, beta 0.5: %.4g Pa; nu %.4f, %.4f, %.4f\n",
              *base.results.young, *alpha2.results.young, *beta2.results.young,
              *base.results.poisson, *alpha2.results.poisson, *beta2.results.poisson);
  // Kn and Ks both double with alpha: E doubles (quasi-statically), nu stays
  EXPECT_NEAR(*alpha2.results.young / *base.results.young, 2.0, 0.1);
  EXPECT_NEAR(*alpha2.results.poisson, *base.results.poisson, 0.02);
  // a stiffer shear spring: stiffer and less lateral expansion
  EXPECT_GT(*beta2.results.young, 1.05 * *base.results.young);
  EXPECT_LT(*beta2.results.poisson, *base.results.poisson - 0.02);
}

// the mean unbalanced-force ratio over the second half of the rows
double laterUnbalanced(const RunLog& log) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = log.rows.size() / 2; k < log.rows.size(); ++k, ++n)
    sum += log.rows[k].unbalanced;
  return sum / double(n);
}

TEST(LabTests, RateControlKeepsTheUnbalancedForceUnderItsBound) {
  ProtocolConfig free = elasticCompression(8.0);
  const LabRun fast = runLab(free, elasticOnly());
  ProtocolConfig held = free;
  held.unbalanced_max = 0.5 * laterUnbalanced(fast.log);  // half what the fast run gives
  held.rate_factor_min = 0.05;
  const LabRun run = runLab(held, elasticOnly());
  std::printf("unbalanced: %.4f free at 8 1/s, %.4f held under %.4f, lowest rate factor %.3f\n",
              laterUnbalanced(fast.log), laterUnbalanced(run.log), held.unbalanced_max,
              run.log.rateFactorLowest);
  EXPECT_LT(run.log.rateFactorLowest, 0.9);
  EXPECT_GE(run.log.rateFactorLowest, held.rate_factor_min);
  EXPECT_LT(laterUnbalanced(run.log), held.unbalanced_max);
  EXPECT_GT(run.log.stages.at(0).steps, fast.log.stages.at(0).steps);  // slower loading
}

// the tangent dp/dev around a fraction of p_max, from the hydrostatic stage's rows
double tangentModulus(const RunLog& log, double p) {
  const std::vector<MacroState>& rows = log.rows;
  std::size_t i = 1;
  while (i + 1 < rows.size() && rows[i].p < p) ++i;
  const std::size_t lo = i > 5 ? i - 5 : 1, hi = std::min(i + 5, rows.size() - 1);
  return (rows[hi].p - rows[lo].p) / (rows[hi].ev - rows[lo].ev);
}

TEST(LabTests, HydrostaticIsLinearWithoutCompaction) {
  ProtocolConfig c = protocolOf("hydrostatic");
  c.p_max = 100e6;
  c.pressure_rate = 100e9;
  const LabRun run = runLab(c, elasticOnly());
  ASSERT_EQ(run.log.stages.at(0).stoppedBy, "stress reached");
  EXPECT_NEAR(run.results.p_reached.value(), 100e6, 1e6);
  const double k25 = tangentModulus(run.log, 25e6), k50 = tangentModulus(run.log, 50e6),
               k90 = tangentModulus(run.log, 90e6);
  std::printf("dp/dev at 25, 50, 90 MPa: %.4g %.4g %.4g Pa\n", k25, k50, k90);
  EXPECT_NEAR(k50 / k25, 1.0, 0.05);
  EXPECT_NEAR(k90 / k25, 1.0, 0.05);
  EXPECT_EQ(run.log.rows.back().counts[std::size_t(InteractionState::compressionHardening)], 0u);
}

TEST(LabTests, TriaxialUnloadingReturnsToTheConfinementThenToZero) {
  ProtocolConfig c = protocolOf("triaxial");
  c.confinement = 10e6;
  c.axial_strain_limit = 5e-4;
  c.unload = true;
  const LabRun run = runLab(c, elasticOnly());
  ASSERT_EQ(run.log.stages.size(), 4u);
  for (const StageLog& s : {run.log.stages[0], run.log.stages[2], run.log.stages[3]})
    EXPECT_EQ(s.stoppedBy, "stress reached") << s.name;
  const MacroState& axialDone =
      run.log.rows[run.log.stages[2].firstRow + run.log.stages[2].rows - 1];
  EXPECT_NEAR(axialDone.stress[0], c.confinement, 0.01 * c.confinement);
  EXPECT_NEAR(axialDone.q, 0.0, 0.02 * c.confinement);
  const MacroState& last = run.log.rows.back();
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(last.stress[d], 0.0, 0.01 * c.confinement) << d;
  // elastic links: the strains return near zero
  EXPECT_LT(std::abs(last.interiorStrain[0]),
            0.1 * run.log.rows[run.log.stages[2].firstRow].interiorStrain[0]);
}

TEST(LabTests, HydrostaticSlopeDropsAtCompactionAndRisesAtHighPressure) {
  ProtocolConfig c = protocolOf("hydrostatic");
  c.p_max = 650e6;
  c.pressure_rate = 300e9;
  Material m;  // the paper's Table 1
  const LabRun run = runLab(c, m);
  ASSERT_EQ(run.log.stages.at(0).stoppedBy, "stress reached");
  const double initial = tangentModulus(run.log, 20e6);
  double lowest = initial, pAtLowest = 0;
  for (double p = 40e6; p <= 400e6; p += 20e6)
    if (tangentModulus(run.log, p) < lowest) {
      lowest = tangentModulus(run.log, p);
      pAtLowest = p;
    }
  const double final = tangentModulus(run.log, 620e6);
  std::printf("dp/dev initial %.4g, lowest %.4g at %.0f MPa, at 620 MPa %.4g Pa\n", initial, lowest,
              pAtLowest / 1e6, final);
  EXPECT_LT(lowest, 0.85 * initial) << "the slope drops once links compact";
  EXPECT_GT(final, 1.15 * lowest) << "and rises again at high pressure";
  EXPECT_GT(pAtLowest, 40e6);
  EXPECT_GT(run.log.rows.back().counts[std::size_t(InteractionState::compressionHardening)],
            run.initialLinks / 2);
}

TEST(LabTests, TriaxialHoldsTheConfinementAndEvMatchesTheBox) {
  ProtocolConfig c = protocolOf("triaxial");
  c.confinement = 20e6;
  c.strain_rate = 1.0;
  c.axial_strain_limit = 3e-3;
  c.peak_fraction = 0.9;  // must not fire on the start-up transient of the stage
  const LabRun run = runLab(c, Material{});
  ASSERT_EQ(run.log.stages.size(), 2u);
  const StageLog& dev = run.log.stages[1];
  EXPECT_EQ(dev.stoppedBy, "axial strain limit");
  ASSERT_GT(dev.rows, 20u);
  const MacroState& first = run.log.rows[dev.firstRow];
  for (std::size_t k = dev.firstRow + dev.rows / 10; k < dev.firstRow + dev.rows; ++k) {
    const MacroState& m = run.log.rows[k];
    EXPECT_NEAR(m.stress[1], c.confinement, 0.01 * c.confinement) << "row " << k;
    EXPECT_NEAR(m.stress[2], c.confinement, 0.01 * c.confinement) << "row " << k;
    // ev from the plates' box, computed here from the plane bodies' positions
    auto volumeOf = [](const MacroState& row) {
      const std::vector<BodyReading>& x = row.bodies;
      return (x[1].position.x - x[0].position.x) * (x[3].position.y - x[2].position.y) *
             (x[5].position.z - x[4].position.z);
    };
    const double volume = volumeOf(m), volume0 = volumeOf(run.log.rows.front());
    EXPECT_NEAR(m.ev, 1.0 - volume / volume0, 1e-12) << "row " << k;
  }
  double worst = 0;
  for (std::size_t k = dev.firstRow + dev.rows / 10; k < dev.firstRow + dev.rows; ++k)
    for (int d : {1, 2})
      worst = std::max(worst, std::abs(run.log.rows[k].stress[d] / c.confinement - 1));
  std::printf("lateral stress: largest relative error %.2e over %zu rows; q %.4g Pa\n", worst,
              dev.rows, run.log.rows.back().q);
  EXPECT_GT(run.log.rows.back().q, first.q + 10e6);  // the deviator rose
  EXPECT_GT(run.results.peak_q.value(), 10e6);
}

TEST(LabTests, TriaxialStressLoadingFollowsItsRate) {
  ProtocolConfig c = protocolOf("triaxial");
  c.confinement = 10e6;
  c.loading = "stress";
  c.axial_stress_rate = 20e9;  // Pa/s
  c.axial_strain_limit = 5e-4;
  const LabRun run = runLab(c, elasticOnly());
  const StageLog& dev = run.log.stages.at(1);
  EXPECT_EQ(dev.stoppedBy, "axial strain limit");
  const MacroState& first = run.log.rows[dev.firstRow];
  double worst = 0;
  for (std::size_t k = dev.firstRow + dev.rows / 4; k < dev.firstRow + dev.rows; ++k) {
    const MacroState& m = run.log.rows[k];
    const double expected = c.axial_stress_rate * (m.time - first.time);
    worst = std::max(worst, std::abs(m.q - first.q - expected) / expected);
  }
  std::printf("stress loading: q - q0 off the ramp by at most %.2e of it over %lld steps\n", worst,
              static_cast<long long>(dev.steps));
  EXPECT_LT(worst, 0.02);
}

TEST(LabTests, UniaxialTensionBreaksLinksPastAPeak) {
  ProtocolConfig c = protocolOf("uniaxial-tension");
  c.strain_rate = 1.0;
  c.peak_fraction = 0.5;
  const LabRun run = runLab(c, Material{}, 20);
  EXPECT_EQ(run.log.stages.at(0).stoppedBy, "past the peak");
  EXPECT_GT(run.log.heldSpheres, 0u);
  const double peak = run.results.sigma_t.value();
  EXPECT_GT(peak, 1e6);
  EXPECT_LT(run.results.eps1_at_peak.value(), 0.0);  // extension is negative
  const MacroState& last = run.log.rows.back();
  std::printf("sigma_t %.4g Pa at eps1 %.3g, last s1 %.4g Pa, broken %zu\n", peak,
              run.results.eps1_at_peak.value(), last.stress[0], last.broken);
  EXPECT_LT(-last.stress[0], 0.55 * peak);  // the drop after the peak
  EXPECT_GT(last.broken, 0u);
  EXPECT_GT(last.broken, run.log.rows[run.log.rows.size() / 4].broken);
}

TEST(LabTests, BitwiseTheSameForOneAndTwoThreads) {
  ProtocolConfig c = protocolOf("triaxial");
  c.confinement = 10e6;
  c.axial_strain_limit = 5e-4;
  omp_set_num_threads(1);
  const LabRun one = runLab(c, Material{});
  omp_set_num_threads(2);
  const LabRun two = runLab(c, Material{});
  omp_set_num_threads(1);
  EXPECT_EQ(one.hash, two.hash);
  ASSERT_EQ(one.log.rows.size(), two.log.rows.size());
  for (std::size_t k = 0; k < one.log.rows.size(); ++k) {
    EXPECT_EQ(one.log.rows[k].q, two.log.rows[k].q);
    EXPECT_EQ(one.log.rows[k].unbalanced, two.log.rows[k].unbalanced);
  }
}

}  // namespace
}  // namespace demcrete::test
