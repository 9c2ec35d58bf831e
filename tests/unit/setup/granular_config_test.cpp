// [material] links: true by default (the tables of today), false reads a granular material
// (contact keys only), refuses every link key with one line naming it, reads back from
// its resolved table, and is refused by calibrate and by a law driver's link pair.
#include <string>

#include <gtest/gtest.h>

#include "calibrate/calibration_config.hpp"
#include "config_errors.hpp"
#include "setup/law_config.hpp"
#include "setup/material_config.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::writeConfig;

Material materialOf(const std::string& text) {
  const toml::table t = toml::parse(text);
  return readMaterial(t["material"].as_table());
}

void expectRefused(const std::string& text, const std::vector<std::string>& parts) {
  test::expectMessage(errorOf([&] { materialOf(text); }), text, parts);
}

TEST(GranularConfig, LinksByDefault) {
  EXPECT_TRUE(materialOf("[material]\n").links);
  EXPECT_TRUE(materialOf("[material]\nlinks = true\ncohesion = \"3 MPa\"\n").links);
  // the resolved table of a cohesive material is today's: no links key
  EXPECT_FALSE(materialTable(Material{}).contains("links"));
  EXPECT_TRUE(materialTable(Material{}).contains("cohesion"));
}

TEST(GranularConfig, ReadsAGranularMaterial) {
  const Material m = materialOf(
      "[material]\nlinks = false\nfriction_angle_contact = \"25 deg\"\nyoung = \"70 GPa\"\n");
  EXPECT_FALSE(m.links);
  EXPECT_DOUBLE_EQ(m.friction_angle_contact, 25);
  EXPECT_DOUBLE_EQ(m.young, 70e9);
}

TEST(GranularConfig, EveryLinkKeyIsRefused) {
  for (const std::string key :
       {"eps_max", "tensile_strength", "cohesion", "softening", "friction_angle_link", "zeta1",
        "zeta2", "zeta3", "lambda", "interaction_range"})
    expectRefused("[material]\nlinks = false\n" + key + " = 2\n",
                  {"material." + key + " = 2", "links = false", "friction_angle_contact"});
  expectRefused("[material]\nlinks = false\nlink_shear_failure = \"break\"\n",
                {"material.link_shear_failure = \"break\"", "links = false"});
  expectRefused("[material]\nlinks = false\ncompaction_unloading = \"elastic\"\n",
                {"material.compaction_unloading", "links = false"});
}

TEST(GranularConfig, WrongType) {
  expectRefused("[material]\nlinks = \"no\"\n", {"material.links", "\"no\""});
  expectRefused("[material]\nlinks = 0\n", {"material.links", "0"});
}

TEST(GranularConfig, ResolvedTableReadsBack) {
  Material m =
      materialOf("[material]\nlinks = false\nfriction_angle_contact = 35\ndamping = 0.2\n");
  const toml::table t = toml::table{{"material", materialTable(m)}};
  EXPECT_FALSE(t["material"]["links"].value_or(true));
  EXPECT_FALSE(t["material"].as_table()->contains("interaction_range"));
  const Material back = readMaterial(t["material"].as_table());
  EXPECT_FALSE(back.links);
  EXPECT_DOUBLE_EQ(back.friction_angle_contact, 35);
  EXPECT_DOUBLE_EQ(back.damping, 0.2);
}

TEST(GranularConfig, LawDriverPairIsAContact) {
  const std::string pair = "[pair]\nr1 = 1e-3\nr2 = 1e-3\ndistance = 2e-3\n";
  const std::string path = "[[path]]\nsteps = 2\nnormal = \"-1 um\"\n";
  const LawConfig c = readLawConfig(writeConfig("[material]\nlinks = false\n" + pair + path));
  EXPECT_EQ(c.pair.kind, PairKind::contact);
  const std::string text = "[material]\nlinks = false\n" + pair + "kind = \"link\"\n" + path;
  test::expectMessage(errorOf([&] { readLawConfig(writeConfig(text)); }), text,
                      {"pair.kind = \"link\"", "links = false", "\"contact\""});
}

TEST(GranularConfig, CalibrateRefusesIt) {
  const std::string text =
      "[pack]\nn_particles = 300\n[material]\nlinks = false\n[targets]\nyoung = \"25 GPa\"\n";
  test::expectMessage(errorOf([&] { readCalibrationConfig(writeConfig(text)); }), text,
                      {"material.links = false", "calibrate", "allowed: true"});
}

}  // namespace
}  // namespace demcrete
