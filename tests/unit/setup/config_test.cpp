// Bad input: each invalid config ends with a ConfigError whose message names the key, the
// value and what is allowed. Units convert to SI.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "config_errors.hpp"
#include "setup/config_reader.hpp"
#include "setup/law_config.hpp"
#include "setup/material_config.hpp"
#include "setup/units.hpp"

namespace demcrete {
namespace {

const std::string goodPair = "[pair]\nr1 = \"1.5 mm\"\nr2 = 1.5e-3\ndistance = \"3.3 mm\"\n";
const std::string goodPath = "[[path]]\nsteps = 10\nnormal = \"-1 um\"\n";

using test::errorOf;
using test::writeConfig;

void expectError(const std::string& text, const std::vector<std::string>& parts) {
  test::expectMessage(errorOf([&] { readLawConfig(writeConfig(text)); }), text, parts);
}

TEST(Units, QuantitiesConvertToSI) {
  EXPECT_DOUBLE_EQ(*parseQuantity("650 MPa", Dimension::stress), 650e6);
  EXPECT_DOUBLE_EQ(*parseQuantity("25GPa", Dimension::stress), 25e9);
  EXPECT_DOUBLE_EQ(*parseQuantity("1.5 mm", Dimension::length), 1.5e-3);
  EXPECT_DOUBLE_EQ(*parseQuantity("0.1 1/s", Dimension::rate), 0.1);
  EXPECT_DOUBLE_EQ(*parseQuantity("0.2 %", Dimension::none), 0.002);
  EXPECT_NEAR(*parseQuantity("1 rad", Dimension::angle), 57.29577951308232, 1e-12);
  EXPECT_FALSE(parseQuantity("650 MPa", Dimension::length));
  EXPECT_FALSE(parseQuantity("MPa", Dimension::stress));
  EXPECT_FALSE(parseQuantity("12 parsecs", Dimension::length));
}

TEST(LawConfig, ReadsAGoodConfig) {
  const LawConfig c = readLawConfig(writeConfig(
      "[material]\nyoung = \"30 GPa\"\neps_max = \"0.3 %\"\nfriction_angle_link = \"0.5 rad\"\n"
      "link_shear_failure = \"break\"\n" +
      goodPair + "kind = \"contact\"\n" + goodPath + "[[path]]\nsteps = 5\nroll = \"2 mrad\"\n"));
  EXPECT_DOUBLE_EQ(c.material.young, 30e9);
  EXPECT_DOUBLE_EQ(c.material.eps_max, 0.003);
  EXPECT_NEAR(c.material.friction_angle_link, 28.64788975654116, 1e-12);
  EXPECT_EQ(c.material.link_shear_failure, LinkShearFailure::breakLink);
  EXPECT_EQ(c.pair.kind, PairKind::contact);
  EXPECT_DOUBLE_EQ(c.pair.distance, 3.3e-3);
  ASSERT_EQ(c.path.size(), 2u);
  EXPECT_DOUBLE_EQ(c.path[0].normal, -1e-6);
  EXPECT_DOUBLE_EQ(c.path[1].roll, 2e-3);
}

TEST(LawConfig, UnknownKeys) {
  expectError("[material]\nyoungs = 1e9\n" + goodPair + goodPath,
              {"material.youngs", "unknown key", "young"});
  expectError(goodPair + "radius = 1\n" + goodPath, {"pair.radius", "unknown key"});
  expectError(goodPair + goodPath + "speed = 3\n", {"path[0].speed", "unknown key"});
  expectError("[materials]\n" + goodPair + goodPath, {"materials", "unknown key"});
}

TEST(LawConfig, WrongTypeOrUnit) {
  expectError("[material]\nyoung = \"25 mm\"\n" + goodPair + goodPath,
              {"material.young", "\"25 mm\"", "unit", "MPa"});
  expectError("[material]\nyoung = true\n" + goodPair + goodPath,
              {"material.young", "true", "type"});
  expectError("[material]\nlink_shear_failure = \"crumble\"\n" + goodPair + goodPath,
              {"material.link_shear_failure", "crumble", "\"slide\", \"break\""});
  expectError("[pair]\nr1 = 1e-3\nr2 = 1e-3\ndistance = 2e-3\nkind = \"spring\"\n" + goodPath,
              {"pair.kind", "spring", "\"link\", \"contact\""});
}

TEST(LawConfig, RadiiStiffnessesStrengths) {
  expectError("[pair]\nr1 = -1e-3\nr2 = 1e-3\ndistance = 2e-3\n" + goodPath,
              {"pair.r1", "-0.001", "> 0"});
  expectError("[pair]\nr1 = nan\nr2 = 1e-3\ndistance = 2e-3\n" + goodPath,
              {"pair.r1", "nan", "> 0"});
  expectError("[material]\nyoung = -25e9\n" + goodPair + goodPath, {"material.young", "> 0"});
  expectError("[material]\nalpha = 0\n" + goodPair + goodPath, {"material.alpha", "> 0"});
  expectError("[material]\nbeta = -0.1\n" + goodPair + goodPath, {"material.beta", ">= 0"});
  expectError("[material]\ntensile_strength = \"-9 MPa\"\n" + goodPair + goodPath,
              {"material.tensile_strength", "-9 MPa", ">= 0"});
  expectError("[material]\ncohesion = nan\n" + goodPair + goodPath, {"material.cohesion", "nan"});
  expectError("[material]\neps_max = 0\n" + goodPair + goodPath, {"material.eps_max", "0", "> 0"});
  expectError("[material]\neps_max = -0.002\n" + goodPair + goodPath, {"material.eps_max", "> 0"});
  expectError("[material]\nlambda = 0.5\n" + goodPair + goodPath, {"material.lambda", ">= 1"});
}

// the tensile rate law: its two keys, a reference rate with no law refused, and a
// material table that reads back with the law (and without it, as before: no rate keys)
TEST(LawConfig, TensileRateLaw) {
  expectError("[material]\ntensile_rate_law = \"cpm\"\n" + goodPair + goodPath,
              {"material.tensile_rate_law", "cpm", "\"none\", \"mc2010\""});
  expectError("[material]\ntensile_rate_law = \"mc2010\"\ntensile_rate_reference = 0\n" + goodPair +
                  goodPath,
              {"material.tensile_rate_reference", "> 0"});
  expectError("[material]\ntensile_rate_reference = \"1 1/s\"\n" + goodPair + goodPath,
              {"material.tensile_rate_reference = \"1 1/s\"", "tensile_rate_law = \"none\""});
  toml::table t = toml::parse(
      "[material]\ntensile_rate_law = \"mc2010\"\ntensile_rate_reference = \"0.25 1/s\"\n");
  const Material m = readMaterial(t["material"].as_table());
  EXPECT_EQ(m.tensile_rate_law, TensileRateLaw::mc2010);
  EXPECT_EQ(m.tensile_rate_reference, 0.25);
  const toml::table back = materialTable(m);
  const Material again = readMaterial(&back);
  EXPECT_EQ(again.tensile_rate_law, TensileRateLaw::mc2010);
  EXPECT_EQ(again.tensile_rate_reference, 0.25);
  EXPECT_FALSE(materialTable(Material{}).contains("tensile_rate_law"));
  EXPECT_FALSE(materialTable(Material{}).contains("tensile_rate_reference"));
}

TEST(LawConfig, FrictionAngleOutsideZeroToNinety) {
  expectError("[material]\nfriction_angle_link = 90\n" + goodPair + goodPath,
              {"material.friction_angle_link", "90", "[0, 90)", "deg"});
  expectError("[material]\nfriction_angle_contact = -1\n" + goodPair + goodPath,
              {"material.friction_angle_contact", "-1", "[0, 90)"});
  expectError("[material]\nfriction_angle_contact = \"2 rad\"\n" + goodPair + goodPath,
              {"material.friction_angle_contact", "2 rad", "[0, 90)"});
}

TEST(LawConfig, PathSegments) {
  expectError(goodPair + "[[path]]\nsteps = 0\n", {"path[0].steps", "0", "integer > 0"});
  expectError(goodPair + goodPath + "[[path]]\nsteps = -3\n",
              {"path[1].steps", "-3", "integer > 0"});
  expectError(goodPair + "[[path]]\nsteps = 2.5\n", {"path[0].steps", "2.5", "integer > 0"});
  expectError(goodPair + "[[path]]\nnormal = 1e-6\n", {"path[0].steps", "missing"});
  expectError(goodPair, {"path", "missing"});
  expectError(goodPath, {"pair", "missing"});
  expectError(goodPair + "[[path]]\nsteps = 3\nrotate = [1, 2]\n", {"path[0].rotate", "3 numbers"});
}

TEST(LawConfig, SyntaxErrorNamesTheFileAndLine) {
  expectError(goodPair + "[[path]\nsteps = 3\n", {".toml:5", "not valid TOML"});
}

}  // namespace
}  // namespace demcrete
