// The energy balance of whole lab tests (sim/energy.hpp, curve.csv's E_ and D_ columns):
// a quasi-static hydrostatic loading and unloading closes within 2 % (the impact issue's
// bound) at every row past its first ones, with compaction, friction and damping each
// counted; a tension test that breaks its links counts softening. Each check fails if a
// branch's work went uncounted: the balance would miss it. Under the tensile rate law
// (laws/tensile_rate.hpp) the links' stronger fracture is counted the same way.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "lab_test_fixture.hpp"
#include "setup/protocol_config.hpp"

namespace demcrete::test {
namespace {

// the largest |relative error| over the rows that have had `fraction` of the run's work in
double worstError(const RunLog& log, double fraction) {
  double worst = 0;
  const double in = log.rows.back().energy.workIn;
  for (const MacroState& m : log.rows)
    if (m.energy.workIn >= fraction * in)
      worst = std::max(worst, std::abs(m.energy.relativeError()));
  return worst;
}

TEST(EnergyBalance, AHydrostaticLoadingAndUnloadingCloses) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "loading"
axial = { stress = "150 MPa", stress_rate = "600 GPa/s" }
lateral = { stress = "150 MPa", stress_rate = "600 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "unloading"
axial = { stress = "5 MPa", stress_rate = "600 GPa/s" }
lateral = { stress = "5 MPa", stress_rate = "600 GPa/s" }
until = { stress_reached = true }
)");
  const LabRun run = runLab(c, Material{}, 20);
  const EnergyBalance& e = run.log.rows.back().energy;
  std::printf(
      "hydrostatic 150 MPa and back: work %.4g J in %.4g J, compaction %.4g, friction "
      "%.4g, damping %.4g, elastic %.4g, error %.3g\n",
      e.work, e.workIn, e.compaction, e.friction, e.damping, e.elastic, e.relativeError());
  EXPECT_LT(std::abs(e.relativeError()), 0.02);
  EXPECT_LT(worstError(run.log, 0.05), 0.02);
  // every term it must count is there: the envelope's loops hold most of what stayed in
  EXPECT_GT(e.compaction, 0.5 * e.work);
  EXPECT_GT(e.friction, 0.0);
  EXPECT_GT(e.damping, 0.0);
  // unloaded: most of the stored energy came back out through the plates
  EXPECT_LT(e.work, 0.9 * e.workIn);
}

TEST(EnergyBalance, ATensionTestThatBreaksItsLinksCountsTheirFracture) {
  ProtocolConfig c = protocolOf("uniaxial-tension");
  c.strain_rate = 1.0;
  const LabRun run = runLab(c, Material{}, 20);
  const EnergyBalance& e = run.log.rows.back().energy;
  std::printf("tension: work %.4g J, softening %.4g, elastic %.4g, error %.3g, broken %zu\n",
              e.work, e.softening, e.elastic, e.relativeError(), run.log.rows.back().broken);
  ASSERT_GT(run.log.rows.back().broken, 0u);
  EXPECT_GT(e.softening, 0.0);
  EXPECT_LT(std::abs(e.relativeError()), 0.02);
  EXPECT_LT(worstError(run.log, 0.05), 0.02);
}

// a tension test at 3 1/s (fast enough for the rate law, slow enough that the platens
// measure a strength: docs/DYNAMIC.md), with and without the law, on 1 and 2 threads: the
// law's stronger links still close the balance, its strength rises by about MC2010's factor
// for that rate, (3 / 0.1)^0.018 = 1.063, and its bits do not depend on the threads
TEST(EnergyBalance, UnderTheTensileRateLawATensionTestClosesAndIsStronger) {
  ProtocolConfig c = protocolOf("uniaxial-tension");
  c.strain_rate = 3.0;
  Material rated;
  rated.tensile_rate_law = TensileRateLaw::mc2010;
  rated.tensile_rate_reference = 0.1;
  omp_set_num_threads(1);
  const LabRun one = runLab(c, rated, 20);
  omp_set_num_threads(2);
  const LabRun two = runLab(c, rated, 20);
  const LabRun paper = runLab(c, Material{}, 20);
  const EnergyBalance& e = two.log.rows.back().energy;
  const double gain = *two.results.sigma_t / *paper.results.sigma_t;
  std::printf(
      "rate law at 3 1/s: sigma_t %.4g against %.4g MPa (x %.4f), softening %.4g J, "
      "error %.3g\n",
      *two.results.sigma_t / 1e6, *paper.results.sigma_t / 1e6, gain, e.softening,
      e.relativeError());
  EXPECT_EQ(one.hash, two.hash);
  EXPECT_NE(two.hash, paper.hash);
  EXPECT_GT(gain, 1.02);
  EXPECT_LT(gain, 1.12);
  EXPECT_GT(e.softening, 0.0);
  EXPECT_LT(std::abs(e.relativeError()), 0.02);
  EXPECT_LT(worstError(two.log, 0.05), 0.02);
}

}  // namespace
}  // namespace demcrete::test
