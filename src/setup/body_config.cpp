#include "setup/body_config.hpp"

#include <cmath>

#include <fmt/format.h>

#include "boundary/specimen_bodies.hpp"
#include "setup/config_reader.hpp"
#include "setup/stl_file.hpp"

namespace demcrete {

namespace {

const std::vector<std::string> shapeNames = {"plane", "cylinder", "sphere", "mesh"};
const std::vector<std::string> goalNames = {"none", "x", "y", "z", "radial"};

std::string shapeName(BodyShape s) { return shapeNames[std::size_t(s)]; }
std::string goalName(BodyGoal g) { return goalNames[std::size_t(int(g) + 1)]; }

// a unit vector from a nonzero one
Vec3 unit(TableReader& r, std::string_view key, Vec3 fallback) {
  const Vec3 v = r.vector(key, Dimension::none, fallback);
  const double n = norm(v);
  if (!(n > 0))
    throw ConfigError(
        fmt::format("{} = [{}, {}, {}]: allowed: a nonzero direction", r.name(key), v.x, v.y, v.z));
  return v * (1.0 / n);
}

Body readBody(const toml::table& t, const std::string& where, const std::filesystem::path& dir,
              BodyTables& tables) {
  TableReader r(t, where);
  Body b;
  b.name = r.text("name", "");
  if (b.name.empty() || b.name.find_first_of(", \t\n\"") != std::string::npos)
    throw ConfigError(
        fmt::format("{} = \"{}\": allowed: a name without spaces or commas (it "
                    "names curve.csv's columns)",
                    r.name("name"), b.name));
  const std::string shape = r.choice("shape", "plane", shapeNames);
  b.shape = BodyShape(std::find(shapeNames.begin(), shapeNames.end(), shape) - shapeNames.begin());
  const std::string goal = r.choice("goal", "none", goalNames);
  b.goal =
      BodyGoal(int(std::find(goalNames.begin(), goalNames.end(), goal) - goalNames.begin()) - 1);
  b.position = r.vector("position", Dimension::length, {});
  b.friction = r.quantity("friction", Dimension::none, 0.0, nonNegative());
  b.velocity = r.vector("velocity", Dimension::speed, {});
  b.angularVelocity = r.vector("angular_velocity", Dimension::rate, {});
  switch (b.shape) {
    case BodyShape::plane: b.normal = unit(r, "normal", {0, 1, 0}); break;
    case BodyShape::cylinder:
      b.normal = unit(r, "axis", {0, 1, 0});
      b.length = r.quantity("length", Dimension::length, 0.0, nonNegative());
      b.inside = r.flag("inside", true);
      [[fallthrough]];
    case BodyShape::sphere:
      b.radius = r.requiredQuantity("radius", Dimension::length, positive());
      b.radialVelocity = r.quantity("radial_velocity", Dimension::speed, 0.0, anyFinite());
      break;
    case BodyShape::mesh: {
      const std::string file = r.text("file", "");
      if (file.empty())
        throw ConfigError(
            fmt::format("{} is missing; allowed: an STL file (ASCII or binary)", r.name("file")));
      const double scale = r.quantity("scale", Dimension::none, 1.0, positive());
      const std::string path = std::filesystem::absolute(dir / file).lexically_normal().string();
      TriangleMesh mesh = readStl(path, r.name("file"), scale);
      const bool closed = r.flag("closed", false);
      if (closed) requireClosed(mesh, r.name("file"), path);
      tables.meshClosed.push_back(closed);
      b.mesh = Index(tables.meshes.size());
      tables.meshes.push_back(std::move(mesh));
      tables.meshFiles.push_back(path);
      tables.meshScales.push_back(scale);
      break;
    }
    // not among the shapes a [[body]] names: a membrane comes of [specimen], a projectile
    // of [protocol.projectile]
    case BodyShape::membrane:
    case BodyShape::projectile: break;
  }
  // what the specimen's geometry reads (boundary/specimen_geometry.hpp) must hold
  const bool axial = b.goal == BodyGoal::x || b.goal == BodyGoal::y || b.goal == BodyGoal::z;
  if (axial && (b.shape != BodyShape::plane || std::abs(component(b.normal, int(b.goal))) != 1.0))
    throw ConfigError(fmt::format("{} = \"{}\": allowed for a plane normal to {} only",
                                  r.name("goal"), goal, goal));
  if (b.goal == BodyGoal::radial && (b.shape != BodyShape::cylinder || !b.inside))
    throw ConfigError(
        fmt::format("{} = \"radial\": allowed for a cylinder with the spheres "
                    "inside only",
                    r.name("goal")));
  r.finish();
  return b;
}

toml::array vectorNode(const Vec3& v) { return toml::array{v.x, v.y, v.z}; }

}  // namespace

BodyTables readBodyTables(const toml::array* bodies, const std::filesystem::path& configDir) {
  BodyTables tables;
  std::vector<Body>& out = tables.bodies;
  if (!bodies) return tables;
  for (std::size_t k = 0; k < bodies->size(); ++k) {
    const std::string where = fmt::format("body[{}]", k + 1);
    const toml::table* t = bodies->get(k)->as_table();
    if (!t) throw ConfigError(fmt::format("{}: allowed: a table ([[body]])", where));
    out.push_back(readBody(*t, where, configDir, tables));
    for (std::size_t j = 0; j + 1 < out.size(); ++j)
      if (out[j].name == out.back().name)
        throw ConfigError(fmt::format("{}.name = \"{}\": allowed: a name no other body has", where,
                                      out.back().name));
  }
  return tables;
}

toml::array bodyTables(const BodyTables& tables) {
  toml::array out;
  for (const Body& b : tables.bodies) {
    toml::table t{{"name", b.name},
                  {"shape", shapeName(b.shape)},
                  {"goal", goalName(b.goal)},
                  {"position", vectorNode(b.position)},
                  {"friction", b.friction},
                  {"velocity", vectorNode(b.velocity)},
                  {"angular_velocity", vectorNode(b.angularVelocity)}};
    if (b.shape == BodyShape::plane) t.insert("normal", vectorNode(b.normal));
    if (b.shape == BodyShape::cylinder) {
      t.insert("axis", vectorNode(b.normal));
      t.insert("length", b.length);
      t.insert("inside", b.inside);
    }
    if (b.shape == BodyShape::cylinder || b.shape == BodyShape::sphere) {
      t.insert("radius", b.radius);
      t.insert("radial_velocity", b.radialVelocity);
    }
    if (b.shape == BodyShape::mesh) {
      t.insert("file", tables.meshFiles[b.mesh]);
      t.insert("scale", tables.meshScales[b.mesh]);
      t.insert("closed", bool(tables.meshClosed[b.mesh]));
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<Body> runBodies(const Sample& sample, const std::vector<Body>& extra,
                            double lateralFriction, double platenFriction, int loadingAxis) {
  std::vector<Body> bodies = specimenBodies(sample, lateralFriction, platenFriction, loadingAxis);
  for (const Body& b : extra) {
    auto same =
        std::find_if(bodies.begin(), bodies.end(), [&](const Body& o) { return o.name == b.name; });
    if (same != bodies.end())
      *same = b;
    else
      bodies.push_back(b);
  }
  // what the specimen's geometry reads (boundary/specimen_geometry.hpp): one plane per goal
  // and side, one wall, around the loading axis, with no lateral plane beside it
  int walls = 0;
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    const Body& b = bodies[n];
    if (b.goal == BodyGoal::radial) {
      ++walls;
      if (std::abs(component(b.normal, loadingAxis)) != 1.0)
        throw ConfigError(
            fmt::format("body \"{}\": goal = \"radial\" with its axis off the "
                        "loading axis {}; allowed: a wall around it",
                        b.name, "xyz"[loadingAxis]));
    }
    const bool axial = b.goal == BodyGoal::x || b.goal == BodyGoal::y || b.goal == BodyGoal::z;
    for (std::size_t m = 0; m < n && axial; ++m)
      if (bodies[m].goal == b.goal &&
          (component(bodies[m].normal, int(b.goal)) < 0) == (component(b.normal, int(b.goal)) < 0))
        throw ConfigError(
            fmt::format("body \"{}\": goal = \"{}\" on the side of \"{}\"; allowed: "
                        "one plane per goal and side",
                        b.name, goalName(b.goal), bodies[m].name));
  }
  for (const Body& b : bodies) {
    const bool lateral =
        b.goal != BodyGoal::none && b.goal != BodyGoal::radial && int(b.goal) != loadingAxis;
    if (walls > 1 || (walls == 1 && lateral))
      throw ConfigError(fmt::format(
          "body \"{}\": goal = \"{}\" beside {}; allowed: one radial wall and no lateral plane "
          "driven beside it",
          b.name, goalName(b.goal), walls > 1 ? "another radial wall" : "a radial wall"));
  }
  for (const Body& b : bodies)
    for (std::size_t i = 0; i < sample.size(); ++i)
      if (surfaceOf(b, sample.position[i]).distance < 0 && withinLength(b, sample.position[i]))
        throw ConfigError(fmt::format(
            "body \"{}\": sphere {} at ({:.6g}, {:.6g}, {:.6g}) m lies beyond its surface: the "
            "body cuts through the specimen; allowed: a body clear of every sphere's centre",
            b.name, i, sample.position[i].x, sample.position[i].y, sample.position[i].z));
  return bodies;
}

}  // namespace demcrete
