// The run config: a good config resolves with units and defaults; bad ones end with a
// one-line ConfigError naming the key, the value and what is allowed.
#include <gtest/gtest.h>

#include "config_errors.hpp"
#include "protocol/protocol.hpp"
#include "setup/run_config.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::writeConfig;

const std::string sample = "[sample]\nfile = \"s.sample\"\n";

void expectError(const std::string& text, const std::vector<std::string>& parts) {
  test::expectMessage(errorOf([&] { readRunConfig(writeConfig(text)); }), text, parts);
}

TEST(RunConfig, ReadsATriaxialWithUnits) {
  const std::string file = writeConfig(
      sample +
      "[material]\nyoung = \"30 GPa\"\n[protocol]\ntype = \"triaxial\"\nconfinement = \"50 "
      "MPa\"\npressure_rate = \"20 GPa/s\"\nstrain_rate = \"0.5 1/s\"\nunload = true\n"
      "[simulation]\nrecord_interval = 20\nservo_max_speed = \"200 mm/s\"\n");
  const RunConfig c = readRunConfig(file);
  EXPECT_EQ(c.sampleFile, std::filesystem::path(file).parent_path() / "s.sample");
  EXPECT_DOUBLE_EQ(c.material.young, 30e9);
  EXPECT_FALSE(c.interactionRangeGiven);
  EXPECT_EQ(c.protocol.type, "triaxial");
  EXPECT_DOUBLE_EQ(c.protocol.confinement, 50e6);
  EXPECT_DOUBLE_EQ(c.protocol.pressure_rate, 20e9);
  EXPECT_DOUBLE_EQ(c.protocol.strain_rate, 0.5);
  EXPECT_DOUBLE_EQ(c.protocol.axial_strain_limit, 0.02);
  EXPECT_EQ(c.recordInterval, 20);
  EXPECT_DOUBLE_EQ(c.servo.maxSpeed, 0.2);
  // its stages: hydrostatic, deviatoric, axial unloading, confinement unloading
  const Protocol p = buildProtocol(c.protocol);
  ASSERT_EQ(p.stages.size(), 4u);
  EXPECT_EQ(p.stages[0].name, "hydrostatic");
  EXPECT_EQ(p.stages[1].axial.drive, AxisGoal::Drive::strainRate);
  EXPECT_EQ(p.stages[1].lateral[0].drive, AxisGoal::Drive::stress);
  EXPECT_DOUBLE_EQ(p.stages[1].lateral[0].stress, 50e6);
  EXPECT_DOUBLE_EQ(p.stages[2].axial.stress, 50e6);
  EXPECT_DOUBLE_EQ(p.stages[3].lateral[0].stress, 0.0);
}

TEST(RunConfig, UniaxialTestsRemoveTheLateralPlates) {
  const RunConfig c =
      readRunConfig(writeConfig(sample + "[protocol]\ntype = \"uniaxial-tension\"\n"));
  const Protocol p = buildProtocol(c.protocol);
  ASSERT_EQ(p.stages.size(), 1u);
  EXPECT_TRUE(p.glueEnds);
  EXPECT_EQ(p.stages[0].lateral[0].drive, AxisGoal::Drive::removed);
  EXPECT_LT(p.stages[0].axial.strainRate, 0.0);  // pulled
  EXPECT_DOUBLE_EQ(p.stages[0].stop.axialStrain, 0.002);
}

TEST(RunConfig, BadInput) {
  expectError(sample, {"protocol is missing", "triaxial"});
  // a membrane around a packed box: refused before anything is packed
  expectError(
      "[pack]\n[specimen]\nconfinement = \"membrane\"\n[protocol]\ntype = \"hydrostatic\"\n",
      {"specimen.confinement = \"membrane\"", "no cylinder along y", "rigid"});
  expectError(sample + "[protocol]\n", {"protocol.type is missing", "hydrostatic"});
  expectError(sample + "[protocol]\ntype = \"biaxial\"\n",
              {"protocol.type = \"biaxial\"", "uniaxial-compression"});
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\nconfinement = 1e6\n",
              {"protocol.confinement = 1000000", "unknown key", "p_max"});
  expectError(sample + "[protocol]\ntype = \"triaxial\"\n",
              {"protocol.confinement is missing", "Pa"});
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\np_max = \"650 mm\"\n",
              {"protocol.p_max = \"650 mm\"", "MPa"});
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\nunload = \"yes\"\n",
              {"protocol.unload = \"yes\"", "true or false"});
  expectError(sample + "[protocol]\ntype = \"uniaxial-compression\"\npeak_fraction = 1.5\n",
              {"protocol.peak_fraction = 1.5", "[0, 1)"});
  expectError("[protocol]\ntype = \"hydrostatic\"\n", {"sample is missing", "[pack]"});
  expectError(sample + "[pack]\n[protocol]\ntype = \"hydrostatic\"\n", {"pack", "either"});
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\n[simulation]\nrecord_interval = 0\n",
              {"simulation.record_interval = 0", "integer > 0"});
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\n[simulaton]\n",
              {"simulaton", "unknown key", "simulation"});
  // the step's safety factor: up to 2 (docs/QUASISTATIC.md), the limit itself allowed
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\n[simulation]\ntime_step_safety = 2.5\n",
              {"simulation.time_step_safety = 2.5", "a number in [0.001, 2]"});
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\n[simulation]\nskin = 5\n",
              {"simulation.skin = 5", "a number in [0.01, 4]"});
  expectError(sample + "[protocol]\ntype = \"hydrostatic\"\nspeed_ramp_transits = -1\n",
              {"protocol.speed_ramp_transits = -1", ">= 0"});
}

TEST(RunConfig, TheLabTestsDefaultsOfTheConvergenceStudy) {
  // docs/QUASISTATIC.md: safety 1.6 (2 allowed), uniaxial 0.25 1/s, triaxial 2 1/s and
  // 200 GPa/s, hydrostatic 200 GPa/s
  const auto read = [&](const std::string& protocol, const std::string& simulation = "") {
    return readRunConfig(writeConfig(sample + "[protocol]\n" + protocol + simulation));
  };
  EXPECT_DOUBLE_EQ(read("type = \"hydrostatic\"\n").simulation.timeStepSafety, 1.6);
  EXPECT_DOUBLE_EQ(read("type = \"hydrostatic\"\n").protocol.pressure_rate, 200e9);
  EXPECT_DOUBLE_EQ(read("type = \"uniaxial-compression\"\n").protocol.strain_rate, 0.25);
  EXPECT_DOUBLE_EQ(read("type = \"uniaxial-tension\"\n").protocol.strain_rate, 0.25);
  const RunConfig t = read("type = \"triaxial\"\nconfinement = \"50 MPa\"\n");
  EXPECT_DOUBLE_EQ(t.protocol.strain_rate, 2.0);
  EXPECT_DOUBLE_EQ(t.protocol.pressure_rate, 200e9);
  EXPECT_DOUBLE_EQ(t.protocol.speed_ramp_transits, 0.0);
  EXPECT_DOUBLE_EQ(read("type = \"hydrostatic\"\n", "[simulation]\ntime_step_safety = 2\n")
                       .simulation.timeStepSafety,
                   2.0);
  // the Verlet skin: 0.2 R_min, or as [simulation] gives it
  EXPECT_DOUBLE_EQ(read("type = \"hydrostatic\"\n").simulation.skinFraction, 0.2);
  EXPECT_DOUBLE_EQ(
      read("type = \"hydrostatic\"\n", "[simulation]\nskin = 0.7\n").simulation.skinFraction, 0.7);
}

}  // namespace
}  // namespace demcrete
