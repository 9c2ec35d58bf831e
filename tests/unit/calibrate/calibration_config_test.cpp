// The calibration config: targets from a targets.toml-style file and the config itself,
// the free parameters each stage takes by default, and one-line errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>

#include "../setup/config_errors.hpp"
#include "calibrate/calibration_config.hpp"
#include "calibrate/calibration_stages.hpp"
#include "calibrate/parameters.hpp"
#include "setup/material_config.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::writeConfig;

const std::string pack = "[pack]\nn_particles = 500\n";

std::string targetsFile() {
  return writeConfig("[elastic]\nyoung = 25.0e9\npoisson = 0.21\n[strength]\ncompressive = 30e6\n");
}

void expectError(const std::string& text, const std::vector<std::string>& parts) {
  test::expectMessage(errorOf([&] { readCalibrationConfig(writeConfig(text)); }), text, parts);
}

TEST(CalibrationConfig, EachParameterSetsTheMaterialKeyOfItsName) {
  for (const char* key : {"alpha", "beta", "rolling_stiffness", "tensile_strength", "softening",
                          "cohesion", "friction_angle_link", "friction_angle_contact", "eps_max",
                          "zeta1", "zeta2", "zeta3", "lambda"}) {
    ASSERT_NE(findParameter(key), nullptr) << key;
    Material m;
    parameterValue(m, key) = 123.5;
    EXPECT_EQ(materialTable(m)[key].value<double>(), 123.5) << key;
    EXPECT_EQ(parameterValue(std::as_const(m), key), 123.5) << key;
  }
  EXPECT_EQ(findParameter("density"), nullptr);  // not calibratable
}

TEST(CalibrationConfig, TargetsFromAFileAndTheConfig) {
  const CalibrationConfig c = readCalibrationConfig(writeConfig(
      pack + "[targets]\nfile = \"" + targetsFile() + "\"\nsigma_t = \"3 MPa\"\npoisson = 0.2\n"));
  ASSERT_TRUE(c.targets.young && c.targets.poisson && c.targets.sigma_c && c.targets.sigma_t);
  EXPECT_DOUBLE_EQ(*c.targets.young, 25e9);
  EXPECT_DOUBLE_EQ(*c.targets.poisson, 0.2);  // the config wins over the file
  EXPECT_DOUBLE_EQ(*c.targets.sigma_c, 30e6);
  EXPECT_DOUBLE_EQ(*c.targets.sigma_t, 3e6);
  EXPECT_EQ(c.pack->settings.n_particles, 500);
  // the stages' free parameters follow the targets; no curves: compaction and lambda empty
  auto keys = [&](StageKind k) {
    std::vector<std::string> v;
    for (const FreeParameter& p : c.stages.at(k).free) v.push_back(p.key);
    return v;
  };
  EXPECT_EQ(keys(StageKind::elastic), (std::vector<std::string>{"alpha", "beta"}));
  EXPECT_EQ(keys(StageKind::strength), (std::vector<std::string>{"tensile_strength", "cohesion"}));
  EXPECT_TRUE(keys(StageKind::compaction).empty());
  EXPECT_TRUE(stageTests(StageKind::lambda, c.targets, 1).empty());
  EXPECT_EQ(stageTests(StageKind::strength, c.targets, 1),
            (std::vector<std::string>{"tension", "compression"}));
  EXPECT_EQ(stageTests(StageKind::elastic, c.targets, 2),
            (std::vector<std::string>{"compression"}));
}

TEST(CalibrationConfig, StagesAndBoundsAsGiven) {
  const CalibrationConfig c = readCalibrationConfig(writeConfig(
      pack +
      "[targets]\nsigma_c = \"30 MPa\"\n[stages.strength]\nfree = [\"cohesion\", "
      "\"friction_angle_link\"]\nmax_evaluations = 7\n[stages.strength.bounds]\ncohesion = [\"1 "
      "MPa\", \"10 MPa\"]\n"));
  const StageSettings& s = c.stages.at(StageKind::strength);
  ASSERT_EQ(s.free.size(), 2u);
  EXPECT_EQ(s.maxEvaluations, 7);
  EXPECT_DOUBLE_EQ(s.free[0].lower, 1e6);
  EXPECT_DOUBLE_EQ(s.free[0].upper, 10e6);
  EXPECT_FALSE(s.free[1].logScale);  // angles: linear
}

TEST(CalibrationConfig, BadInputIsOneLineNamingTheKey) {
  expectError("[material]\n", {"sample", "[pack]"});
  expectError(pack + "[stages.elastic]\nfree = [\"cohesion\"]\n",
              {"stages.elastic.free", "cohesion", "alpha, beta, rolling_stiffness"});
  expectError(pack + "[stages.elastc]\n", {"stages.elastc", "elastic, strength"});
  expectError(pack +
                  "[targets]\nsigma_c = 3e7\n[stages.strength.bounds]\ncohesion = [\"5 MPa\", "
                  "\"10 MPa\"]\n",
              {"material.cohesion", "4000000", "bounds", "stages.strength"});
  expectError(pack + "[stages.strength.bounds]\ncohesion = [2e6]\n",
              {"stages.strength.bounds.cohesion", "[lower, upper]"});
  expectError(pack + "[tests.tension]\ntype = \"hydrostatic\"\n", {"tests.tension.type"});
  expectError(pack + "[tests.shear]\n", {"tests.shear", "elastic, compression"});
  expectError(pack + "[targets]\npoisson = 0.7\n", {"poisson = 0.7", "[targets]", "(0, 0.5)"});
  expectError(pack + "[stages.strength.bounds]\nfriction_angle_link = [10, 95]\n",
              {"stages.strength.bounds.friction_angle_link", "upper < 90"});
  expectError(pack + "[stages.strength.bounds]\ncohesion = [\"2 mm\", 5e6]\n",
              {"stages.strength.bounds.cohesion", "2 mm", "MPa"});
  expectError(pack + "[targets]\nfile = \"/no/such.toml\"\n", {"targets.file", "no such file"});
  expectError(pack + "[calibration]\ntolerance = 0.9\n", {"calibration.tolerance", "0.9"});
  expectError(pack + "[stages.elastic.bounds]\nrolling_stiffness = [0.1, 5]\n",
              {"stages.elastic.bounds.rolling_stiffness", "does not set", "free"});
  // a [tests.NAME] key the protocol does not know is refused before anything runs
  const std::string misspelt = writeConfig(pack + "[tests.tension]\nstrain_rat = 0.5\n");
  const CalibrationConfig bad = readCalibrationConfig(misspelt);
  test::expectMessage(errorOf([&] { checkTestProtocols(bad); }), misspelt,
                      {"tests.tension", "strain_rat"});
  const std::string hydro = writeConfig("eps1,s1\n0,0\n0.01,5e6\n");
  expectError(pack + "[targets]\nhydrostatic = \"" + hydro + "\"\n",
              {"targets.hydrostatic", "ev,p"});
  // a triaxial curve that never dilates has no transition to match
  const std::string rising = writeConfig(
      "eps1,eps2,s1,confinement\n0,0,5e7,5e7\n0.01,0.001,1e8,5e7\n0.02,0.002,1.2e8,5e7\n");
  expectError(pack + "[targets]\ntriaxial = \"" + rising + "\"\n",
              {"targets.triaxial", "no", "transition"});
}

}  // namespace
}  // namespace demcrete
