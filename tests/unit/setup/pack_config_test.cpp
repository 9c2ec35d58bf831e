// The [pack] table: defaults, units, and one ConfigError line naming the key, the value and
// what is allowed for each input no packing satisfies.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "config_errors.hpp"
#include "setup/config_reader.hpp"
#include "setup/pack_config.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::writeConfig;

void expectError(const std::string& pack, const std::vector<std::string>& parts) {
  test::expectMessage(errorOf([&] { readPackConfig(writeConfig("[pack]\n" + pack)); }), pack,
                      parts);
}

TEST(PackConfig, DefaultsAreThePapersSample) {
  const PackConfig c = readPackConfig("");
  EXPECT_EQ(c.settings.n_particles, 10000);
  EXPECT_EQ(c.settings.box, (Vec3{0.07, 0.14, 0.07}));
  EXPECT_EQ(c.settings.radius_ratio, 2.0);
  EXPECT_EQ(c.settings.compacity, defaultCompacity);
  EXPECT_FALSE(c.settings.explicitRadii());
  EXPECT_EQ(c.settings.seed, 1u);
  EXPECT_EQ(c.mean_links, 12.0);
  EXPECT_EQ(c.settings.overlap_tolerance, 0.005);
  EXPECT_FALSE(c.boxGiven);
  EXPECT_TRUE(c.generationKeys.empty());
  EXPECT_EQ(readPackConfig(writeConfig("")).settings.n_particles, 10000);
}

TEST(PackConfig, ReadsKeysWithUnits) {
  PackConfig c = readPackConfig(writeConfig(
      "[pack]\nn_particles = 2000\nbox = [\"70 mm\", 0.14, \"7 cm\"]\nradius_ratio = 1.5\n"
      "compacity = \"60 %\"\nseed = 42\nmean_links = 10\noverlap_tolerance = \"0.2 %\"\n"));
  EXPECT_EQ(c.settings.n_particles, 2000);
  EXPECT_DOUBLE_EQ(c.settings.box.x, 0.07);
  EXPECT_DOUBLE_EQ(c.settings.box.z, 0.07);
  EXPECT_EQ(c.settings.radius_ratio, 1.5);
  EXPECT_DOUBLE_EQ(c.settings.compacity, 0.6);
  EXPECT_EQ(c.settings.seed, 42u);
  EXPECT_EQ(c.mean_links, 10.0);
  EXPECT_DOUBLE_EQ(c.settings.overlap_tolerance, 0.002);
  EXPECT_TRUE(c.boxGiven);
  EXPECT_EQ(c.generationKeys.size(), 5u);

  c = readPackConfig(writeConfig("[pack]\nr_min = \"1.5 mm\"\nr_max = \"2.5 mm\"\n"));
  EXPECT_TRUE(c.settings.explicitRadii());
  EXPECT_DOUBLE_EQ(c.settings.r_min, 1.5e-3);
  EXPECT_DOUBLE_EQ(c.settings.r_max, 2.5e-3);
}

TEST(PackConfig, BadCounts) {
  expectError("n_particles = 0", {"pack.n_particles = 0", "an integer > 0"});
  expectError("n_particles = -5", {"pack.n_particles = -5", "an integer > 0"});
  expectError("n_particles = 2.5", {"pack.n_particles = 2.5", "an integer > 0"});
  expectError("n_particles = 1000000000", {"pack.n_particles = 1000000000", "[1, 100000000]"});
  expectError("seed = 0", {"pack.seed = 0", "an integer > 0"});
}

TEST(PackConfig, BadRadii) {
  expectError("r_min = \"3 mm\"\nr_max = \"2 mm\"",
              {"pack.r_min = \"3 mm\"", "larger than pack.r_max = \"2 mm\"", "r_min <= r_max"});
  expectError("r_min = 0.001", {"pack.r_min = 0.001 without pack.r_max", "both or neither"});
  expectError("r_max = 0.001", {"pack.r_max = 0.001 without pack.r_min"});
  expectError("r_min = 0.001\nr_max = 0.002\ncompacity = 0.6",
              {"pack.compacity = 0.6", "not with pack.r_min and pack.r_max"});
  expectError("r_min = 0.001\nr_max = 0.002\nradius_ratio = 2",
              {"pack.radius_ratio = 2", "not with pack.r_min"});
  expectError("r_min = -0.001\nr_max = 0.002", {"pack.r_min = -0.001", "> 0"});
  expectError("radius_ratio = 0.5", {"pack.radius_ratio = 0.5", ">= 1"});
  // 10,000 spheres of 3-4 mm in the paper's box fill 2.67 times its volume
  expectError("r_min = \"3 mm\"\nr_max = \"4 mm\"",
              {"pack.r_max = \"4 mm\"", "would fill 2.671", "at most 0.64"});
}

TEST(PackConfig, CompacitiesNoPackingReaches) {
  expectError("compacity = 0", {"pack.compacity = 0", "(0, 0.64]"});
  expectError("compacity = -0.2", {"pack.compacity = -0.2", "(0, 0.64]"});
  expectError("compacity = 0.7", {"pack.compacity = 0.7", "(0, 0.64]"});
  expectError("compacity = \"74 %\"", {"pack.compacity = \"74 %\"", "(0, 0.64]"});
  expectError("compacity = nan", {"pack.compacity = nan", "out of range"});
  expectError("compacity = \"dense\"", {"pack.compacity = \"dense\"", "wrong type"});
}

TEST(PackConfig, BadBoxes) {
  expectError("box = [0.07, 0.14]", {"pack.box = [0.07, 0.14]", "3 numbers"});
  expectError("box = [0.07, 0, 0.07]", {"pack.box = [0.07, 0, 0.07]", "> 0"});
  expectError("box = [0.07, -0.14, 0.07]", {"pack.box", "> 0"});
  expectError("box = [0.07, nan, 0.07]", {"pack.box[1] = nan", "out of range"});
  // one sphere filling 60 % of a 1 cm cube: the expected R_max is 6.7 mm
  expectError("n_particles = 1\nbox = [0.01, 0.01, 0.01]\ncompacity = 0.6",
              {"pack.box = [0.01, 0.01, 0.01]", "smaller than a sphere", "2 R_max"});
  expectError("box = [0.07, 0.14, 0.004]\nr_min = 0.001\nr_max = 0.0021\nn_particles = 10",
              {"pack.box = [0.07, 0.14, 0.004]", "smaller than a sphere"});
}

TEST(PackConfig, Shapes) {
  // the experiments' cylinder by default, at the prism's sphere sizes: 10,000 pi / 4 spheres
  PackConfig c = readPackConfig(writeConfig("[pack]\nshape = \"cylinder\"\n"));
  EXPECT_EQ(c.settings.shape, (SampleShape{ShapeKind::cylinder, 1, 0.07, 0.14}));
  EXPECT_EQ(c.settings.n_particles, 7854);
  EXPECT_EQ(c.generationKeys, std::vector<std::string>{"shape"});
  c = readPackConfig(
      writeConfig("[pack]\nshape = \"disc\"\ndiameter = \"70 mm\"\nthickness = \"35 mm\"\n"
                  "compacity = 0.59\n"));
  EXPECT_EQ(c.settings.shape.kind, ShapeKind::disc);
  EXPECT_EQ(c.settings.shape.axis, 2);
  EXPECT_DOUBLE_EQ(c.settings.shape.diameter, 0.07);
  EXPECT_DOUBLE_EQ(c.settings.shape.length, 0.035);
  EXPECT_EQ(c.settings.n_particles, 1884);  // 10,000 x volume ratio x 0.59 / 0.615
  c = readPackConfig(writeConfig("[pack]\nshape = \"cylinder\"\nn_particles = 500\n"));
  EXPECT_EQ(c.settings.n_particles, 500);
  // a box keeps today's keys and defaults
  c = readPackConfig(writeConfig("[pack]\nshape = \"box\"\n"));
  EXPECT_EQ(c.settings.shape, SampleShape{});
  EXPECT_EQ(c.settings.n_particles, 10000);
  EXPECT_EQ(c.settings.box, paperBox);
}

TEST(PackConfig, KeysOfAnotherShape) {
  expectError("shape = \"cylinder\"\nbox = [0.07, 0.14, 0.07]",
              {"pack.box = [0.07, 0.14, 0.07]", "not with pack.shape = \"cylinder\"",
               "allowed: diameter and height"});
  expectError("shape = \"cylinder\"\nthickness = 0.03",
              {"pack.thickness = 0.03", "not with pack.shape = \"cylinder\""});
  expectError("shape = \"disc\"\nheight = 0.03",
              {"pack.height = 0.03", "allowed: diameter and thickness"});
  expectError("diameter = 0.07", {"pack.diameter = 0.07", "not with pack.shape = \"box\"",
                                  "allowed: box = [x, y, z]"});
  expectError("shape = \"sphere\"", {"pack.shape = \"sphere\"", "box", "cylinder", "disc"});
  expectError("shape = \"cylinder\"\ndiameter = 0", {"pack.diameter = 0", "> 0"});
  expectError("shape = \"disc\"\nthickness = \"-1 mm\"", {"pack.thickness", "> 0"});
  expectError("shape = \"cylinder\"\ndiameter = 0.004\nn_particles = 2",
              {"pack.diameter = 0.004", "smaller than a sphere", "2 R_max"});
  expectError(
      "shape = \"disc\"\nthickness = 0.004\nr_min = 0.001\nr_max = 0.0021\n"
      "n_particles = 10",
      {"pack.thickness = 0.004", "smaller than a sphere"});
}

TEST(PackConfig, OtherBadValues) {
  expectError("mean_links = 0", {"pack.mean_links = 0", "> 0"});
  expectError("overlap_tolerance = 0", {"pack.overlap_tolerance = 0", "(0, 0.1]"});
  expectError("overlap_tolerance = 0.5", {"pack.overlap_tolerance = 0.5", "(0, 0.1]"});
  expectError("particles = 100", {"pack.particles", "unknown key", "n_particles"});
  const std::string message = [] {
    try {
      readPackConfig(writeConfig("[packing]\nn_particles = 5\n"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(message.find("packing"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key"), std::string::npos) << message;
}

}  // namespace
}  // namespace demcrete
