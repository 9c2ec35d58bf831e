// Loading paths (issue 12) on the small sample: an oedometric path keeps its lateral
// strains exactly 0; a proportional path holds sigma3 = k sigma1; triaxial extension holds
// its lateral stress while the axial stress falls below it; a true-triaxial path holds a
// different stress on each axis; a repeated group runs its cycles and each stage stops by
// its own test; each preset written out as a path gives bitwise the same run; a stage that
// never stops ends at max_steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lab_test_fixture.hpp"
#include "setup/protocol_config.hpp"

namespace demcrete::test {
namespace {

const MacroState& lastRow(const RunLog& log, std::size_t stage) {
  const StageLog& s = log.stages.at(stage);
  return log.rows[s.firstRow + s.rows - 1];
}

TEST(Paths, OedometricKeepsTheLateralStrainsExactlyZero) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "seating"
axial = { stress = "2 MPa", stress_rate = "200 GPa/s" }
lateral = { stress = "2 MPa", stress_rate = "200 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "oedometric loading"
axial = { stress = "50 MPa", stress_rate = "300 GPa/s" }
lateral = { fixed = true }
until = { stress_reached = true }
[[protocol.stage]]
name = "oedometric unloading"
axial = { stress = "5 MPa", stress_rate = "300 GPa/s" }
lateral = { fixed = true }
until = { stress_reached = true }
)");
  const LabRun run = runLab(c, Material{});
  ASSERT_EQ(run.log.stages.size(), 3u);
  for (const StageLog& s : run.log.stages) EXPECT_EQ(s.stoppedBy, "stress reached") << s.name;
  // from the seating stage's last row, which is the oedometric stage's start
  const MacroState& seated = lastRow(run.log, 0);
  for (std::size_t r = run.log.stages[1].firstRow; r < run.log.rows.size(); ++r) {
    const MacroState& m = run.log.rows[r];
    ASSERT_EQ(m.strain[1], seated.strain[1]) << "step " << m.step;
    ASSERT_EQ(m.strain[2], seated.strain[2]) << "step " << m.step;
    for (int n : {0, 1, 4, 5}) ASSERT_EQ(m.bodies[n].position, seated.bodies[n].position) << n;
  }
  const MacroState& top = lastRow(run.log, 1);
  EXPECT_NEAR(top.stress[0], 50e6, 0.5e6);
  EXPECT_GT(top.strain[0], seated.strain[0]);
  // K0 = d sigma3 / d sigma1: the confined sample pushes on its sides, less than the axial
  const double k0 = (top.stress[1] + top.stress[2] - seated.stress[1] - seated.stress[2]) /
                    (2 * (top.stress[0] - seated.stress[0]));
  std::printf("oedometric: eps1 %.4g at 50 MPa, K0 %.3f\n", top.strain[0], k0);
  EXPECT_GT(k0, 0.02);
  EXPECT_LT(k0, 1.0);
  EXPECT_NEAR(lastRow(run.log, 2).stress[0], 5e6, 0.01 * 45e6);
  // neither a loading stage nor a hydrostatic test: the seating stage is not its p_reached
  EXPECT_FALSE(run.results.loadingStage);
  EXPECT_FALSE(run.results.p_reached);
}

TEST(Paths, ProportionalHoldsSigma3AtKTimesSigma1) {
  const double k = 0.5;
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "seating"
axial = { stress = "2 MPa", stress_rate = "200 GPa/s" }
lateral = { stress = "2 MPa", stress_rate = "200 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "proportional"
axial = { stress = "60 MPa", stress_rate = "50 GPa/s" }
lateral = { ratio = 0.5 }
until = { stress_reached = true }
)");
  const LabRun run = runLab(c, Material{});
  const StageLog& s = run.log.stages.at(1);
  EXPECT_EQ(s.stoppedBy, "stress reached");
  const double strain = lastRow(run.log, 1).strain[0] - run.log.rows[s.firstRow].strain[0];
  double worst = 0;
  std::size_t rows = 0;
  for (std::size_t r = s.firstRow; r < s.firstRow + s.rows; ++r) {
    const MacroState& m = run.log.rows[r];
    if (m.strain[0] - run.log.rows[s.firstRow].strain[0] < 0.05 * strain) continue;
    for (int d : {1, 2}) worst = std::max(worst, std::abs(m.stress[d] / (k * m.stress[0]) - 1));
    ++rows;
  }
  std::printf("proportional: sigma3/sigma1 off k by at most %.2e over %zu rows\n", worst, rows);
  EXPECT_GT(rows, 20u);
  EXPECT_LT(worst, 0.01);
}

// a proportional path from zero stress, the axial at a strain rate: the plain servo trails
// the moving target by about gain^-1 steps of its change (on this sample, to 0.5 %: 0.65 %
// off k after 5 % of the stage; on the quick sample, to 1 %: 1.03 %); fed forward against
// the contacts' stiffness alone, by less than half that (0.28 %); with the share of it the
// servo measured, 0.096 %
double worstRatioErrorAfter(const LabRun& run, std::size_t stage, double k, double from) {
  const StageLog& s = run.log.stages.at(stage);
  const double e0 = run.log.rows[s.firstRow].strain[0];
  const double strain = lastRow(run.log, stage).strain[0] - e0;
  double worst = 0;
  for (std::size_t r = s.firstRow; r < s.firstRow + s.rows; ++r) {
    const MacroState& m = run.log.rows[r];
    if (m.strain[0] - e0 < from * strain) continue;
    for (int d : {1, 2}) worst = std::max(worst, std::abs(m.stress[d] / (k * m.stress[0]) - 1));
  }
  return worst;
}

TEST(Paths, AProportionalPathFromZeroTracksItsRatioFromTheFirstSteps) {
  const double k = 0.5;
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "proportional"
axial = { strain_rate = "1 1/s" }
lateral = { ratio = 0.5 }
until = { axial_strain = 0.005 }
)");
  const LabRun run = runLab(c, Material{});
  ASSERT_EQ(run.log.stages.size(), 1u);
  const double worst = worstRatioErrorAfter(run, 0, k, 0.05);
  std::printf("proportional from zero: sigma3/sigma1 off k by at most %.2e after 5 %%\n", worst);
  EXPECT_GT(lastRow(run.log, 0).stress[0], 1e6);
  EXPECT_LT(worst, 0.004);
}

// a stress ramp from zero on every axis: the plain servo trails it by its change over about
// 1 / gain steps against the specimen's share of the contacts' stiffness (on the quick
// sample at 200 GPa/s: 4.7 % of the target at 5 % of the ramp, 2.5 % at 12 %); fed forward
// with the share it measured, it stays within 1 % after 5 % of the ramp
TEST(Paths, AStressRampTracksItsTargetFromTheFirstSteps) {
  const double rate = 200e9, final = 60e6;  // [Pa/s], [Pa]
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "ramp"
axial = { stress = "60 MPa", stress_rate = "200 GPa/s" }
lateral = { stress = "60 MPa", stress_rate = "200 GPa/s" }
until = { stress_reached = true }
)");
  const LabRun run = runLab(c, Material{});
  ASSERT_EQ(run.log.stages.size(), 1u);
  EXPECT_EQ(run.log.stages[0].stoppedBy, "stress reached");
  double worst = 0;
  std::size_t rows = 0;
  for (const MacroState& m : run.log.rows) {
    const double target = rate * m.time;  // no rate factor: the quasi-static control is off
    if (target < 0.05 * final || target >= final) continue;
    for (double s : m.stress) worst = std::max(worst, std::abs(s / target - 1));
    ++rows;
  }
  std::printf("stress ramp from zero: off its target by at most %.2e after 5 %% (%zu rows)\n",
              worst, rows);
  EXPECT_GT(rows, 20u);
  EXPECT_LT(worst, 0.01);
}

TEST(Paths, ExtensionHoldsTheLateralStressWhileTheAxialFallsBelowIt) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "hydrostatic"
axial = { stress = "20 MPa", stress_rate = "300 GPa/s" }
lateral = { stress = "20 MPa", stress_rate = "300 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "extension"
axial = { strain_rate = "-4 1/s" }
lateral = { hold = true }
until = { axial_strain = 0.0015 }
)");
  const LabRun run = runLab(c, Material{});
  ASSERT_EQ(run.log.stages.size(), 2u);
  const StageLog& e = run.log.stages[1];
  EXPECT_EQ(e.stoppedBy, "axial strain limit");
  const MacroState& start = run.log.rows[e.firstRow];
  const double held = 0.5 * (start.stress[1] + start.stress[2]);
  double worst = 0;
  for (std::size_t r = e.firstRow + e.rows / 10; r < e.firstRow + e.rows; ++r)
    for (int d : {1, 2}) worst = std::max(worst, std::abs(run.log.rows[r].stress[d] / held - 1));
  const MacroState& end = lastRow(run.log, 1);
  std::printf(
      "extension: lateral off its held %.4g Pa by at most %.2e; end s1 %.4g Pa, q %.4g Pa\n", held,
      worst, end.stress[0], end.q);
  EXPECT_NEAR(held, 20e6, 0.2e6);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(end.stress[0], 0.5 * held);
  EXPECT_LT(end.q, 0.0);
  EXPECT_LT(end.strain[0], start.strain[0]);  // extension is negative
  // the analysis reads the extension stage, in extension
  EXPECT_EQ(run.results.loadingStage, std::optional<std::size_t>(1));
  EXPECT_LT(run.results.peak_q.value(), 0.0);
  EXPECT_FALSE(run.results.transition_q);
}

TEST(Paths, TrueTriaxialHoldsEachAxisAtItsOwnStress) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "hydrostatic"
axial = { stress = "15 MPa", stress_rate = "300 GPa/s" }
lateral = { stress = "15 MPa", stress_rate = "300 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "z up"
axial = { hold = true }
x = { hold = true }
z = { stress = "30 MPa", stress_rate = "300 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "axial"
axial = { strain_rate = "4 1/s" }
x = { hold = true }
z = { hold = true }
until = { axial_strain = 0.0015 }
[[protocol.stage]]
name = "rest"
axial = { hold = true }
lateral = { hold = true }
until = { steps = 300 }
)");
  const LabRun run = runLab(c, Material{});
  ASSERT_EQ(run.log.stages.size(), 4u);
  const StageLog& a = run.log.stages[2];
  EXPECT_EQ(a.stoppedBy, "axial strain limit");
  double worst[2] = {0, 0};
  for (std::size_t r = a.firstRow + a.rows / 10; r < a.firstRow + a.rows; ++r) {
    worst[0] = std::max(worst[0], std::abs(run.log.rows[r].stress[1] / 15e6 - 1));
    worst[1] = std::max(worst[1], std::abs(run.log.rows[r].stress[2] / 30e6 - 1));
  }
  std::printf("true triaxial: x off 15 MPa by %.2e, z off 30 MPa by %.2e; q %.4g Pa\n", worst[0],
              worst[1], lastRow(run.log, 2).q);
  EXPECT_LT(worst[0], 0.01);
  EXPECT_LT(worst[1], 0.01);
  EXPECT_GT(lastRow(run.log, 2).stress[0], 40e6);  // the axial stress rose past both
  EXPECT_NEAR(run.results.confinement.value(), 22.5e6, 0.3e6);
  // a shared lateral hold keeps each direction at its own stress, not their mean
  const MacroState& rest = lastRow(run.log, 3);
  EXPECT_NEAR(rest.stress[1], 15e6, 0.15e6);
  EXPECT_NEAR(rest.stress[2], 30e6, 0.3e6);
}

TEST(Paths, CyclesRunInOrderAndEachStageStopsByItsOwnTest) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
repeat = 3
[[protocol.stage.stages]]
name = "loading"
axial = { stress = ["20 MPa", "40 MPa", "60 MPa"], stress_rate = "500 GPa/s" }
lateral = { stress = ["20 MPa", "40 MPa", "60 MPa"], stress_rate = "500 GPa/s" }
until = { stress_reached = true }
[[protocol.stage.stages]]
name = "unloading"
axial = { stress = "5 MPa", stress_rate = "500 GPa/s" }
lateral = { stress = "5 MPa", stress_rate = "500 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "rest"
axial = { hold = true }
lateral = { hold = true }
until = { steps = 300 }
)");
  const LabRun run = runLab(c, Material{}, 50, tinyPack());
  ASSERT_EQ(run.log.stages.size(), 7u);
  const double tops[3] = {20e6, 40e6, 60e6};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(run.log.stages[2 * i].name, "loading " + std::to_string(i + 1));
    EXPECT_EQ(run.log.stages[2 * i + 1].name, "unloading " + std::to_string(i + 1));
    EXPECT_EQ(run.log.stages[2 * i].stoppedBy, "stress reached");
    EXPECT_EQ(run.log.stages[2 * i + 1].stoppedBy, "stress reached");
    // reached within the stress tolerance (1 %) of each ramp's amplitude
    EXPECT_NEAR(lastRow(run.log, 2 * i).p, tops[i], 0.01 * tops[i]);
    EXPECT_NEAR(lastRow(run.log, 2 * i + 1).p, 5e6, 0.01 * (tops[i] - 5e6));
  }
  EXPECT_EQ(run.log.stages[6].stoppedBy, "steps");
  EXPECT_EQ(run.log.stages[6].steps, 300);
  // no loading stage: the hydrostatic result is the highest cycle's
  EXPECT_EQ(run.results.hydrostaticStage, std::optional<std::size_t>(4));
}

TEST(Paths, StopsOnPAndQAndVolumetricStrain) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "to p"
axial = { stress = "50 MPa", stress_rate = "300 GPa/s" }
lateral = { stress = "50 MPa", stress_rate = "300 GPa/s" }
until = { p = "12 MPa" }
[[protocol.stage]]
name = "to q"
axial = { strain_rate = "4 1/s" }
lateral = { hold = true }
until = { q = "8 MPa" }
[[protocol.stage]]
name = "to ev"
axial = { strain_rate = "4 1/s" }
lateral = { fixed = true }
until = { volumetric_strain = 0.0005 }
[[protocol.stage]]
name = "down to p"
axial = { stress = "2 MPa", stress_rate = "300 GPa/s" }
lateral = { stress = "2 MPa", stress_rate = "300 GPa/s" }
until = { p = "6 MPa" }
)");
  const LabRun run = runLab(c, Material{}, 50, tinyPack());
  ASSERT_EQ(run.log.stages.size(), 4u);
  EXPECT_EQ(run.log.stages[0].stoppedBy, "p reached");
  EXPECT_GE(lastRow(run.log, 0).p, 12e6);
  EXPECT_LT(lastRow(run.log, 0).p, 13e6);
  EXPECT_EQ(run.log.stages[1].stoppedBy, "q reached");
  EXPECT_GE(lastRow(run.log, 1).q, 8e6);
  EXPECT_EQ(run.log.stages[2].stoppedBy, "volumetric strain limit");
  EXPECT_GE(lastRow(run.log, 2).ev - lastRow(run.log, 1).ev, 0.0005);
  EXPECT_LT(lastRow(run.log, 2).ev - lastRow(run.log, 1).ev, 0.0006);
  // p reached from above: the stage started over it and stopped once under it
  EXPECT_GT(lastRow(run.log, 2).p, 6e6);
  EXPECT_EQ(run.log.stages[3].stoppedBy, "p reached");
  EXPECT_LE(lastRow(run.log, 3).p, 6e6);
  EXPECT_GT(lastRow(run.log, 3).p, 5.5e6);
}

TEST(Paths, TheLoadingStageIsTheOneThatStrainsNotASeatingStage) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "seating"
axial = { stress = "1 MPa", stress_rate = "300 GPa/s" }
lateral = { removed = true }
until = { stress_reached = true }
[[protocol.stage]]
name = "compression"
axial = { strain_rate = "4 1/s" }
lateral = { removed = true }
until = { axial_strain = 0.0006 }
)");
  const LabRun run = runLab(c, elasticOnly(), 20, tinyPack());
  ASSERT_EQ(run.log.stages.size(), 2u);
  EXPECT_EQ(run.results.loadingStage, std::optional<std::size_t>(1));
  EXPECT_GT(run.results.young.value(), 1e9);
  EXPECT_GT(run.results.sigma_c.value(), 5e6);  // the compression's, not the seating's 1 MPa
}

TEST(Paths, AHydrostaticResultSurvivesARestAfterIt) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "hydrostatic"
axial = { stress = "20 MPa", stress_rate = "300 GPa/s" }
lateral = { stress = "20 MPa", stress_rate = "300 GPa/s" }
until = { stress_reached = true }
[[protocol.stage]]
name = "rest"
axial = { hold = true }
lateral = { hold = true }
until = { steps = 1000 }
)");
  const LabRun run = runLab(c, Material{}, 50, tinyPack());
  EXPECT_EQ(run.results.hydrostaticStage, std::optional<std::size_t>(0));
  EXPECT_NEAR(run.results.p_reached.value(), 20e6, 0.2e6);
}

// a preset and its stage list written out as a path (what config.resolved.toml holds)
ProtocolConfig asPath(const ProtocolConfig& preset) {
  toml::table t = protocolTable(preset);
  toml::table path{{"type", "path"},
                   {"modulus_strain", preset.modulus_strain},
                   {"max_steps", preset.max_steps},
                   {"glue_ends", buildProtocol(preset).glueEnds},
                   {"stage", *t["stage"].as_array()}};
  std::ostringstream text;
  text << toml::table{{"protocol", path}};
  const toml::table read = toml::parse(text.str());
  return readProtocolTable(read["protocol"].as_table());
}

void expectSameRun(const ProtocolConfig& preset) {
  const LabRun a = runLab(preset, Material{}, 50, tinyPack());
  const LabRun b = runLab(asPath(preset), Material{}, 50, tinyPack());
  EXPECT_EQ(a.hash, b.hash) << preset.type;
  ASSERT_EQ(a.log.rows.size(), b.log.rows.size()) << preset.type;
  for (std::size_t k = 0; k < a.log.rows.size(); ++k) {
    ASSERT_EQ(a.log.rows[k].stress, b.log.rows[k].stress) << preset.type << " row " << k;
    ASSERT_EQ(a.log.rows[k].interiorStrain, b.log.rows[k].interiorStrain) << preset.type;
  }
  EXPECT_EQ(a.results.young, b.results.young) << preset.type;
  EXPECT_EQ(a.results.peak_q, b.results.peak_q) << preset.type;
  EXPECT_EQ(a.results.transition_q, b.results.transition_q) << preset.type;
  EXPECT_EQ(a.results.p_reached, b.results.p_reached) << preset.type;
  EXPECT_EQ(a.results.sigma_t, b.results.sigma_t) << preset.type;
}

TEST(Paths, EachPresetWrittenOutAsAPathGivesTheSameBits) {
  ProtocolConfig compression = protocolOf("uniaxial-compression");
  compression.strain_rate = 4.0;
  compression.axial_strain_limit = 5e-4;
  ProtocolConfig tension = protocolOf("uniaxial-tension");
  tension.strain_rate = 4.0;
  tension.axial_strain_limit = 3e-4;
  ProtocolConfig hydrostatic = protocolOf("hydrostatic");
  hydrostatic.p_max = 30e6;
  hydrostatic.pressure_rate = 300e9;
  hydrostatic.unload = true;
  ProtocolConfig triaxial = protocolOf("triaxial");
  triaxial.confinement = 10e6;
  triaxial.strain_rate = 4.0;
  triaxial.axial_strain_limit = 5e-4;
  triaxial.peak_fraction = 0.9;
  triaxial.unload = true;
  ProtocolConfig stress = protocolOf("triaxial");
  stress.confinement = 5e6;
  stress.loading = "stress";
  stress.axial_strain_limit = 3e-4;
  for (const ProtocolConfig& p : {compression, tension, hydrostatic, triaxial, stress})
    expectSameRun(p);
}

TEST(Paths, AStageThatNeverStopsEndsAtMaxSteps) {
  const ProtocolConfig c = pathOf(R"(
[[protocol.stage]]
name = "forever"
axial = { hold = true }
lateral = { hold = true }
until = { p = "1 GPa" }
)",
                                  "max_steps = 250\n");
  const LabRun run = runLab(c, Material{});
  EXPECT_TRUE(run.log.maxStepsReached);
  ASSERT_EQ(run.log.stages.size(), 1u);
  EXPECT_EQ(run.log.stages[0].stoppedBy, "max_steps");
  EXPECT_EQ(run.log.stages[0].steps, 250);
}

}  // namespace
}  // namespace demcrete::test
