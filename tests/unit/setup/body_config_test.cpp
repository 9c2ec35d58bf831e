// [[body]] tables: each shape's keys with units, the defaults, the merge with the specimen's
// own bodies by name, the round trip through config.resolved.toml, and the bad inputs (one
// line naming the key, the value and what is allowed): a body that cuts through the
// specimen, a goal a body cannot take, a repeated name.
#include <gtest/gtest.h>

#include "config_errors.hpp"
#include "setup/body_config.hpp"
#include "setup/config_reader.hpp"
#include "setup/run_config.hpp"
#include "setup/stl_file.hpp"

namespace demcrete {
namespace {

using test::errorOf;
using test::writeConfig;

const std::string sample =
    "[sample]\nfile = \"s.sample\"\n[protocol]\ntype = \"hydrostatic\"\np_max = \"1 MPa\"\n";

void expectError(const std::string& text, const std::vector<std::string>& parts) {
  test::expectMessage(errorOf([&] { readRunConfig(writeConfig(sample + text)); }), text, parts);
}

TEST(BodyConfig, ReadsEachShapeWithUnitsAndDefaults) {
  const RunConfig c = readRunConfig(writeConfig(
      sample +
      "[[body]]\nname = \"indenter\"\nshape = \"sphere\"\nposition = [\"10 mm\", 0, 0]\n"
      "radius = \"5 mm\"\nvelocity = [0, \"-1 mm/s\", 0]\nfriction = 0.3\n"
      "[[body]]\nname = \"sleeve\"\nshape = \"cylinder\"\naxis = [0, 0, 2]\nradius = \"40 mm\"\n"
      "length = \"30 mm\"\ninside = false\nangular_velocity = [0, 0, \"2 1/s\"]\n"
      "[[body]]\nname = \"y_hi\"\nnormal = [0, 1, 0]\ngoal = \"y\"\nfriction = 0.2\n"));
  ASSERT_EQ(c.bodies.bodies.size(), 3u);
  const std::vector<Body>& bodies = c.bodies.bodies;
  const Body& s = bodies[0];
  EXPECT_EQ(s.shape, BodyShape::sphere);
  EXPECT_EQ(s.goal, BodyGoal::none);
  EXPECT_DOUBLE_EQ(s.position.x, 0.01);
  EXPECT_DOUBLE_EQ(s.radius, 0.005);
  EXPECT_DOUBLE_EQ(s.velocity.y, -0.001);
  EXPECT_DOUBLE_EQ(s.friction, 0.3);
  const Body& w = bodies[1];
  EXPECT_EQ(w.shape, BodyShape::cylinder);
  EXPECT_EQ(w.normal, (Vec3{0, 0, 1}));  // made a unit vector
  EXPECT_DOUBLE_EQ(w.length, 0.03);
  EXPECT_FALSE(w.inside);
  EXPECT_DOUBLE_EQ(w.angularVelocity.z, 2.0);
  EXPECT_EQ(bodies[2].goal, BodyGoal::y);
  // written out and read back: the same bodies
  toml::table root = toml::parse(sample);
  root.insert("body", bodyTables(c.bodies));
  const std::vector<Body> again = readBodyTables(root["body"].as_array(), "").bodies;
  ASSERT_EQ(again.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(again[k].name, bodies[k].name);
    EXPECT_EQ(again[k].shape, bodies[k].shape);
    EXPECT_EQ(again[k].position, bodies[k].position);
    EXPECT_EQ(again[k].normal, bodies[k].normal);
    EXPECT_EQ(again[k].radius, bodies[k].radius);
    EXPECT_EQ(again[k].velocity, bodies[k].velocity);
    EXPECT_EQ(again[k].angularVelocity, bodies[k].angularVelocity);
    EXPECT_EQ(again[k].inside, bodies[k].inside);
  }
}

TEST(BodyConfig, BadBodiesAreRefusedInOneLine) {
  expectError("[[body]]\nshape = \"plane\"\n", {"body[1].name = \"\"", "allowed: a name"});
  expectError("[[body]]\nname = \"a\"\nshape = \"cone\"\n", {"body[1].shape", "cone", "plane"});
  expectError("[[body]]\nname = \"a\"\nshape = \"sphere\"\n", {"body[1].radius", "missing"});
  expectError("[[body]]\nname = \"a\"\nnormal = [0, 0, 0]\n",
              {"body[1].normal = [0, 0, 0]", "allowed: a nonzero direction"});
  expectError("[[body]]\nname = \"a\"\nnormal = [1, 1, 0]\ngoal = \"x\"\n",
              {"body[1].goal = \"x\"", "allowed for a plane normal to x only"});
  expectError("[[body]]\nname = \"a\"\nshape = \"sphere\"\nradius = 1\ngoal = \"radial\"\n",
              {"body[1].goal = \"radial\"", "allowed for a cylinder with the spheres inside"});
  expectError("[[body]]\nname = \"a\"\n[[body]]\nname = \"a\"\n",
              {"body[2].name = \"a\"", "allowed: a name no other body has"});
  expectError("[[body]]\nname = \"a\"\nspeed = 1\n", {"body[1].speed", "unknown"});
}

// a mesh body: its STL read relative to the config's folder at its scale, written back with
// its file and scale; a missing file or a required closed surface that is open refused
TEST(BodyConfig, AMeshBodyReadsItsStlBesideTheConfig) {
  const std::filesystem::path dir = std::filesystem::path(writeConfig("")).parent_path();
  TriangleMesh square;
  square.vertex = {{0, 0, 0}, {10, 0, 0}, {10, 0, 10}, {0, 0, 10}};
  square.triangle = {{0, 2, 1}, {0, 3, 2}};
  writeStl((dir / "demcrete_square.stl").string(), square, StlFormat::binary, "square");
  const RunConfig c =
      readRunConfig(writeConfig(
          sample + "[[body]]\nname = \"floor\"\nshape = \"mesh\"\nfile = \"demcrete_square.stl\"\n"
                   "scale = 0.001\nposition = [0, \"-1 mm\", 0]\n"));
  ASSERT_EQ(c.bodies.bodies.size(), 1u);
  EXPECT_EQ(c.bodies.bodies[0].shape, BodyShape::mesh);
  EXPECT_EQ(c.bodies.bodies[0].mesh, 0u);
  ASSERT_EQ(c.bodies.meshes.size(), 1u);
  EXPECT_EQ(c.bodies.meshes[0].triangle.size(), 2u);
  EXPECT_DOUBLE_EQ(c.bodies.meshes[0].vertex[2].x, 0.01);  // millimetres to metres
  const toml::array written = bodyTables(c.bodies);
  EXPECT_EQ(written[0].as_table()->get_as<std::string>("file")->get(),
            (dir / "demcrete_square.stl").string());
  EXPECT_EQ(written[0].as_table()->get_as<double>("scale")->get(), 0.001);
  expectError("[[body]]\nname = \"m\"\nshape = \"mesh\"\nfile = \"demcrete_none.stl\"\n",
              {"body[1].file", "demcrete_none.stl"});
  expectError("[[body]]\nname = \"m\"\nshape = \"mesh\"\n", {"body[1].file is missing"});
  expectError(
      "[[body]]\nname = \"m\"\nshape = \"mesh\"\nfile = \"demcrete_square.stl\"\n"
      "closed = true\n",
      {"body[1].file", "not a closed surface"});
}

Sample twoSpheres() {
  Sample s;
  s.box = {{0, 0, 0}, {0.01, 0.01, 0.01}};
  s.position = {{0.003, 0.003, 0.003}, {0.007, 0.007, 0.007}};
  s.radius = {0.002, 0.002};
  return s;
}

TEST(BodyConfig, MergedWithTheSpecimensBodiesByName) {
  Body heavier;
  heavier.name = "y_hi";
  heavier.goal = BodyGoal::y;
  heavier.position = {0.005, 0.01, 0.005};
  heavier.friction = 0.4;
  Body ball;
  ball.name = "ball";
  ball.shape = BodyShape::sphere;
  ball.position = {0.02, 0.005, 0.005};
  ball.radius = 0.004;
  const std::vector<Body> b = runBodies(twoSpheres(), {heavier, ball}, 0.0, 0.1, 1);
  ASSERT_EQ(b.size(), 7u);
  EXPECT_EQ(b[3].name, "y_hi");
  EXPECT_DOUBLE_EQ(b[3].friction, 0.4);  // replaced
  EXPECT_DOUBLE_EQ(b[2].friction, 0.1);  // the other platen keeps the material's
  EXPECT_EQ(b[6].name, "ball");
}

TEST(BodyConfig, ABodyThatCutsThroughTheSpecimenIsRefused) {
  Body ball;
  ball.name = "ball";
  ball.shape = BodyShape::sphere;
  ball.position = {0.007, 0.007, 0.01};
  ball.radius = 0.004;  // the second sphere's centre lies inside it
  const std::string message = errorOf([&] { runBodies(twoSpheres(), {ball}, 0.0, 0.1, 1); });
  test::expectMessage(message, "ball", {"body \"ball\": sphere 1", "cuts through the specimen"});
}

}  // namespace
}  // namespace demcrete
