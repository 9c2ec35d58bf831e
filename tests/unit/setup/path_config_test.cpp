// Loading paths in the config (issue 12): a path reads into its stages with units, goals
// and stop tests; a repeated group expands with one value per repetition; every preset
// resolves to its stage list, and that list written out reads back to the same stages
// (also as the preset's own `stage` array); bad input ends with one line naming the stage
// by number and name, the key, the value and what is allowed.
#include <gtest/gtest.h>

#include <sstream>

#include "config_errors.hpp"
#include "protocol/protocol.hpp"
#include "setup/protocol_config.hpp"
#include "setup/protocol_presets.hpp"
#include "setup/stage_table.hpp"

namespace demcrete {
namespace {

using Drive = AxisGoal::Drive;

ProtocolConfig readText(const std::string& text) {
  const toml::table t = toml::parse(text);
  return readProtocolTable(t["protocol"].as_table());
}

void expectError(const std::string& text, const std::vector<std::string>& parts) {
  test::expectMessage(test::errorOf([&] { readText(text); }), text, parts);
}

const std::string oedometric = R"(
[protocol]
type = "path"
max_steps = 1000
[[protocol.stage]]
name = "hydrostatic"
axial = { stress = "100 MPa", stress_rate = "50 GPa/s" }
lateral = { stress = "100 MPa" }
until = { stress_reached = true }
[[protocol.stage]]
name = "oedometric"
axial = { strain_rate = "1 1/s" }
lateral = { fixed = true }
until = { axial_strain = 0.05, p = "300 MPa" }
)";

TEST(PathConfig, ReadsStagesWithUnitsGoalsAndStops) {
  const ProtocolConfig c = readText(oedometric);
  EXPECT_EQ(c.type, "path");
  EXPECT_EQ(c.max_steps, 1000);
  ASSERT_EQ(c.stages.size(), 2u);
  const Stage& h = c.stages[0];
  EXPECT_EQ(h.name, "hydrostatic");
  EXPECT_EQ(h.axial.drive, Drive::stress);
  EXPECT_DOUBLE_EQ(h.axial.stress, 100e6);
  EXPECT_DOUBLE_EQ(h.axial.stressRate, 50e9);
  EXPECT_DOUBLE_EQ(h.lateral[1].stressRate, 100e9);  // the default rate
  EXPECT_TRUE(h.lateralShared);
  EXPECT_TRUE(h.stop.stressReached);
  const Stage& o = c.stages[1];
  EXPECT_EQ(o.axial.drive, Drive::strainRate);
  EXPECT_DOUBLE_EQ(o.axial.strainRate, 1.0);
  EXPECT_EQ(o.lateral[0].drive, Drive::fixed);
  EXPECT_EQ(o.lateral[1].drive, Drive::fixed);
  EXPECT_DOUBLE_EQ(o.stop.axialStrain, 0.05);
  ASSERT_TRUE(o.stop.p);
  EXPECT_DOUBLE_EQ(*o.stop.p, 300e6);
  EXPECT_FALSE(o.stop.stressReached);
  EXPECT_EQ(buildProtocol(c).stages, c.stages);
}

TEST(PathConfig, TrueTriaxialRatioHoldAndExtension) {
  const ProtocolConfig c = readText(R"(
[protocol]
type = "path"
[[protocol.stage]]
axial = { hold = true }
x = { stress = "50 MPa" }
z = { ratio = 0.5 }
until = { steps = 100, q = "-10 MPa" }
[[protocol.stage]]
axial = { strain_rate = "-0.5 1/s" }
lateral = { hold = true }
until = { peak_fraction = 0.8, volumetric_strain = "0.5 %" }
)");
  ASSERT_EQ(c.stages.size(), 2u);
  const Stage& t = c.stages[0];
  EXPECT_EQ(t.name, "stage 1");
  EXPECT_FALSE(t.lateralShared);
  EXPECT_EQ(t.axial.drive, Drive::hold);
  EXPECT_EQ(t.lateral[0].drive, Drive::stress);
  EXPECT_DOUBLE_EQ(t.lateral[0].stress, 50e6);
  EXPECT_EQ(t.lateral[1].drive, Drive::ratio);
  EXPECT_DOUBLE_EQ(t.lateral[1].ratio, 0.5);
  EXPECT_EQ(t.stop.steps, 100);
  EXPECT_DOUBLE_EQ(*t.stop.q, -10e6);
  const Stage& e = c.stages[1];
  EXPECT_DOUBLE_EQ(e.axial.strainRate, -0.5);
  EXPECT_DOUBLE_EQ(e.stop.peakFraction, 0.8);
  EXPECT_DOUBLE_EQ(e.stop.peakMinStrain, 0.2 * c.modulus_strain);
  EXPECT_DOUBLE_EQ(e.stop.volumetricStrain, 0.005);
}

const std::string cyclic = R"(
[protocol]
type = "path"
[[protocol.stage]]
name = "seating"
axial = { stress = "1 MPa" }
lateral = { stress = "1 MPa" }
until = { stress_reached = true }
[[protocol.stage]]
repeat = 3
[[protocol.stage.stages]]
name = "loading"
axial = { stress = ["200 MPa", "400 MPa", "650 MPa"] }
lateral = { stress = ["200 MPa", "400 MPa", "650 MPa"] }
until = { stress_reached = true }
[[protocol.stage.stages]]
name = ["down a", "down b", "down c"]
axial = { stress = "10 MPa" }
lateral = { stress = "10 MPa" }
until = { stress_reached = true }
)";

TEST(PathConfig, RepeatedGroupExpandsWithOneValuePerRepetition) {
  const ProtocolConfig c = readText(cyclic);
  ASSERT_EQ(c.stages.size(), 7u);
  EXPECT_EQ(c.stages[0].name, "seating");
  EXPECT_EQ(c.stages[0].cycle, 0);
  const double tops[3] = {200e6, 400e6, 650e6};
  const char* downs[3] = {"down a", "down b", "down c"};
  for (int i = 0; i < 3; ++i) {
    const Stage& up = c.stages[1 + 2 * i];
    const Stage& down = c.stages[2 + 2 * i];
    EXPECT_EQ(up.name, "loading " + std::to_string(i + 1));
    EXPECT_EQ(up.cycle, i + 1);
    EXPECT_DOUBLE_EQ(up.axial.stress, tops[i]);
    EXPECT_DOUBLE_EQ(up.lateral[0].stress, tops[i]);
    EXPECT_EQ(down.name, downs[i]);
    EXPECT_EQ(down.cycle, i + 1);
    EXPECT_DOUBLE_EQ(down.axial.stress, 10e6);
  }
}

// a config's stages written out (as config.resolved.toml does) and read again
std::vector<Stage> roundTrip(const ProtocolConfig& c) {
  toml::table root{{"protocol", protocolTable(c)}};
  std::ostringstream text;
  text << root;
  return readText(text.str()).stages;
}

const std::string trueTriaxial = R"(
[protocol]
type = "path"
[[protocol.stage]]
axial = { hold = true }
x = { stress = "50 MPa" }
z = { ratio = 0.5 }
until = { steps = 100, q = "-10 MPa", p = "1 MPa" }
[[protocol.stage]]
axial = { strain_rate = "-0.5 1/s" }
lateral = { hold = true }
until = { peak_fraction = 0.8, volumetric_strain = "0.5 %", axial_strain = 0.01 }
)";

TEST(PathConfig, StagesWrittenOutReadBackTheSame) {
  for (const std::string& text : {oedometric, cyclic, trueTriaxial})
    EXPECT_EQ(roundTrip(readText(text)), readText(text).stages);
}

TEST(PathConfig, DefaultNamesFollowTheFile) {
  const ProtocolConfig c = readText(R"(
[protocol]
type = "path"
[[protocol.stage]]
axial = { hold = true }
lateral = { hold = true }
until = { steps = 1 }
[[protocol.stage]]
repeat = 2
[[protocol.stage.stages]]
axial = { hold = true }
lateral = { hold = true }
until = { steps = 1 }
)");
  ASSERT_EQ(c.stages.size(), 3u);
  EXPECT_EQ(c.stages[0].name, "stage 1");
  EXPECT_EQ(c.stages[1].name, "stage 2.1 1");
  EXPECT_EQ(c.stages[2].name, "stage 2.1 2");
  EXPECT_EQ(c.stages[2].cycle, 2);
}

TEST(PathConfig, EveryPresetResolvesToItsStagesAndReadsBackAsAPath) {
  const std::vector<std::string> presets = {
      "type = \"uniaxial-compression\"",
      "type = \"uniaxial-tension\"",
      "type = \"hydrostatic\"\nunload = true",
      "type = \"triaxial\"\nconfinement = \"50 MPa\"\nunload = true",
      "type = \"triaxial\"\nconfinement = 0\nloading = \"stress\"\npeak_fraction = 0.5",
  };
  for (const std::string& p : presets) {
    const ProtocolConfig c = readText("[protocol]\n" + p + "\n");
    EXPECT_EQ(c.stages, presetStages(c)) << p;
    EXPECT_EQ(buildProtocol(c).stages, c.stages) << p;
    // the resolved table (type and keys, and its stage list) reads back to the same list
    EXPECT_EQ(roundTrip(c), c.stages) << p;
    // and the list alone, as type = "path", gives the same stages
    toml::table t = protocolTable(c);
    toml::table path{{"type", "path"}, {"stage", *t["stage"].as_array()}};
    if (c.type == "uniaxial-tension") path.insert("glue_ends", true);
    std::ostringstream text;
    text << toml::table{{"protocol", path}};
    const ProtocolConfig asPath = readText(text.str());
    EXPECT_EQ(asPath.stages, c.stages) << p;
    EXPECT_EQ(buildProtocol(asPath).glueEnds, buildProtocol(c).glueEnds) << p;
  }
  // a preset whose stage list is not its own is refused
  toml::table t = protocolTable(readText("[protocol]\ntype = \"hydrostatic\"\n"));
  t.insert_or_assign("p_max", 600e6);
  std::ostringstream text;
  text << toml::table{{"protocol", t}};
  expectError(text.str(), {"protocol.stage", "hydrostatic", "preset's own stage list"});
}

const std::string head = "[protocol]\ntype = \"path\"\n[[protocol.stage]]\nname = \"squeeze\"\n";

TEST(PathConfig, BadInput) {
  expectError("[protocol]\ntype = \"path\"\n", {"protocol.stage is missing"});
  // a billion repetitions are refused before they are expanded (found by fuzzing)
  expectError(
      "[protocol]\ntype = \"path\"\n[[protocol.stage]]\nrepeat = 1000000000\n"
      "[[protocol.stage.stages]]\naxial = { fixed = true }\nlateral = { fixed = true }\n"
      "until = { steps = 1 }\n",
      {"protocol stage 1", "repeat = 1000000000 of 1 stages", "more than 100000 stages"});
  // a stage without a stop test
  expectError(head + "axial = { fixed = true }\nlateral = { fixed = true }\n",
              {"protocol stage 1 \"squeeze\"", "until is missing"});
  expectError(head + "axial = { fixed = true }\nlateral = { fixed = true }\nuntil = {}\n",
              {"protocol stage 1 \"squeeze\"", "no stop test", "stress_reached"});
  // two goals of different kinds on one axis
  expectError(head +
                  "axial = { fixed = true, strain_rate = 1 }\nlateral = { fixed = true }\n"
                  "until = { steps = 10 }\n",
              {"protocol stage 1 \"squeeze\"", "axial", "fixed and strain_rate", "exactly one"});
  // ratio and removed on the axial goal
  expectError(
      head + "axial = { ratio = 0.5 }\nlateral = { fixed = true }\nuntil = { steps = 10 }\n",
      {"protocol stage 1 \"squeeze\"", "axial.ratio = 0.5", "not on the axial goal"});
  // the axial platens may be removed (a free specimen: an impact), but not brought back
  expectError(
      head +
          "axial = { removed = true }\nlateral = { fixed = true }\nuntil = { steps = 1 }\n"
          "[[protocol.stage]]\nname = \"back\"\naxial = { fixed = true }\n"
          "lateral = { fixed = true }\nuntil = { steps = 1 }\n",
      {"protocol stage 2 \"back\"", "axial plates back after the first stage removed them"});
  // an unknown key, in a goal, in the stop tests and in the stage
  expectError(head + "axial = { stres = 1 }\nlateral = { fixed = true }\nuntil = { steps = 10 }\n",
              {"protocol stage 1 \"squeeze\"", "axial.stres = 1", "unknown key", "exactly one"});
  expectError(head + "axial = {}\nlateral = { fixed = true }\nuntil = { steps = 10 }\n",
              {"protocol stage 1 \"squeeze\"", "axial: no goal"});
  expectError(
      head +
          "axial = { stress = 1, rate = 2 }\nlateral = { fixed = true }\nuntil = { steps = 10 }\n",
      {"axial.rate = 2", "unknown key", "stress_rate"});
  expectError(
      head + "axial = { fixed = true }\nlateral = { fixed = true }\nuntil = { strain = 0.1 }\n",
      {"until.strain = 0.1", "unknown key", "axial_strain"});
  expectError(head +
                  "axial = { fixed = true }\nlateral = { fixed = true }\nuntil = { steps = 1 "
                  "}\nspeed = 1\n",
              {"protocol stage 1 \"squeeze\"", "speed = 1", "unknown key"});
  // a stress of the wrong sign for the plates' contact
  expectError(
      head +
          "axial = { stress = \"-5 MPa\" }\nlateral = { fixed = true }\nuntil = { steps = 10 }\n",
      {"protocol stage 1 \"squeeze\"", "axial.stress = \"-5 MPa\"", "cannot pull"});
  // the second stage names itself
  expectError(head +
                  "axial = { fixed = true }\nlateral = { fixed = true }\nuntil = { steps = 1 }\n"
                  "[[protocol.stage]]\nname = \"shear\"\naxial = { fixed = true }\n"
                  "lateral = { ratio = -1 }\nuntil = { steps = 1 }\n",
              {"protocol stage 2 \"shear\"", "lateral.ratio = -1", ">= 0"});
  // lateral beside x, neither, stress_reached without a stress goal
  expectError(head +
                  "axial = { fixed = true }\nlateral = { fixed = true }\nx = { fixed = true }\n"
                  "until = { steps = 1 }\n",
              {"x: given beside lateral"});
  expectError(head + "axial = { fixed = true }\nx = { fixed = true }\nuntil = { steps = 1 }\n",
              {"z is missing"});
  expectError(head +
                  "axial = { strain_rate = 1 }\nlateral = { fixed = true }\n"
                  "until = { stress_reached = true }\n",
              {"until.stress_reached = true", "no goal of this stage has a stress target"});
  expectError(
      head + "axial = { strain_rate = 0 }\nlateral = { fixed = true }\nuntil = { steps = 1 }\n",
      {"axial.strain_rate = 0", "nonzero"});
  expectError(head +
                  "axial = { strain_rate = 1 }\nlateral = { removed = true }\n"
                  "until = { volumetric_strain = 0.01 }\n",
              {"until.volumetric_strain", "removed"});
  // removed plates come back
  expectError(
      head +
          "axial = { strain_rate = 1 }\nlateral = { removed = true }\nuntil = { steps = 1 }\n"
          "[[protocol.stage]]\nname = \"back\"\naxial = { fixed = true }\n"
          "lateral = { fixed = true }\nuntil = { steps = 1 }\n",
      {"protocol stage 2 \"back\"", "lateral plates back after the first stage removed them",
       "every stage or in none"});
  // numbered as in the file, a group's stage by its repetition
  expectError(
      "[protocol]\ntype = \"path\"\n[[protocol.stage]]\naxial = { strain_rate = 1 }\n"
      "lateral = { removed = true }\nuntil = { steps = 1 }\n[[protocol.stage]]\nrepeat = 2\n"
      "[[protocol.stage.stages]]\nname = \"up\"\naxial = { strain_rate = 1 }\n"
      "lateral = { removed = true }\nuntil = { steps = 1 }\n[[protocol.stage]]\n"
      "name = \"u\"\naxial = { strain_rate = 1 }\nlateral = { fixed = true }\n"
      "until = { steps = 1 }\n",
      {"protocol stage 3 \"u\"", "lateral plates back after the first stage removed them"});
  // a repeated group: wrong count of values, no stages, nested
  expectError(
      "[protocol]\ntype = \"path\"\n[[protocol.stage]]\nrepeat = 2\n[[protocol.stage.stages]]\n"
      "axial = { stress = [1, 2, 3] }\nlateral = { fixed = true }\nuntil = { steps = 1 }\n",
      {"protocol stage 1 (repeat = 2, repetition 1), its stage 1", "axial.stress = [ 1, 2, 3 ]",
       "3 values", "one value per repetition (2)"});
  expectError("[protocol]\ntype = \"path\"\n[[protocol.stage]]\nrepeat = 2\n",
              {"protocol stage 1", "without stages"});
  expectError("[protocol]\ntype = \"path\"\n[[protocol.stage]]\nrepeat = 0\n",
              {"protocol stage 1", "repeat = 0", "integer > 0"});
  // keys of the presets are not a path's
  expectError(
      "[protocol]\ntype = \"path\"\nstrain_rate = 1\n[[protocol.stage]]\n"
      "axial = { fixed = true }\nlateral = { fixed = true }\nuntil = { steps = 1 }\n",
      {"protocol.strain_rate", "unknown key"});
}

}  // namespace
}  // namespace demcrete
