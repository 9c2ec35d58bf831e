#include "setup/pack_config.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "setup/config_reader.hpp"

namespace demcrete {
namespace {

constexpr std::int64_t maxParticles = 100'000'000;  // indices are 32-bit; memory runs out first

const char* const generationOnly[] = {"n_particles", "radius_ratio", "compacity",         "r_min",
                                      "r_max",       "seed",         "overlap_tolerance", "shape",
                                      "diameter",    "height",       "thickness",         "refine"};

// the size keys of each shape
struct ShapeKeys {
  ShapeKind kind;
  const char* name;
  std::vector<std::string> keys;
  const char* allowed;
};
const ShapeKeys shapeKeys[] = {
    {ShapeKind::box, "box", {"box"}, "box = [x, y, z]"},
    {ShapeKind::cylinder, "cylinder", {"diameter", "height"}, "diameter and height"},
    {ShapeKind::disc, "disc", {"diameter", "thickness"}, "diameter and thickness"},
};
const char* const sizeKeys[] = {"box", "diameter", "height", "thickness"};

// the sphere count that gives the prism's sphere sizes (10,000 spheres at the default
// compacity in the paper's box) in `volume` at `compacity`
std::int64_t prismSizedCount(double volume, double compacity) {
  const double paperVolume = paperBox.x * paperBox.y * paperBox.z;
  return std::max<std::int64_t>(1, std::llround(double(paperParticleCount) * volume / paperVolume *
                                                compacity / defaultCompacity));
}

// [pack.refine]: the zone of finer spheres (setup/packing.hpp, RefinedZone), read once the
// sample's box is known
RefinedZone readRefinedZone(const toml::table& table, const PackSettings& s) {
  RefinedZone z;
  TableReader r(table, "pack.refine");
  if (s.shape.round())
    throw ConfigError(fmt::format(
        "pack.refine: not with pack.shape = \"{}\"; allowed: a refined zone in a box-shaped "
        "sample",
        shapeName(s.shape.kind)));
  const std::string kind = r.choice("shape", "cylinder", {"cylinder", "box"});
  z.radius_scale = r.requiredQuantity("radius_scale", Dimension::none,
                                      Allowed{[](double v) { return v > 0 && v <= 1; },
                                              "a number in (0, 1]: the zone's radii / the rest's"});
  const Vec3 box = s.box;
  auto corners = [&](const char* key) {
    if (!r.has(key))
      throw ConfigError(
          fmt::format("pack.refine.{} is missing; allowed: a corner [x, y, z] (m)", key));
    return r.vector(key, Dimension::length, {});
  };
  if (kind == "box") {
    z.kind = RefinedZone::Kind::box;
    z.box = {corners("lo"), corners("hi")};
    if (!(z.volumeIn({{0, 0, 0}, box}) > 0))
      throw ConfigError(fmt::format(
          "pack.refine.hi = [{}, {}, {}]: with lo = [{}, {}, {}] no volume inside pack.box; "
          "allowed: lo < hi on every axis, overlapping [0, box]",
          z.box.hi.x, z.box.hi.y, z.box.hi.z, z.box.lo.x, z.box.lo.y, z.box.lo.z));
    r.finish();
    return z;
  }
  z.kind = RefinedZone::Kind::cylinder;
  const std::string axis = r.choice("axis", "y", {"x", "y", "z"});
  z.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
  z.centre = r.vector("centre", Dimension::length, 0.5 * box);
  z.radius = r.requiredQuantity("radius", Dimension::length, positive());
  const int b = (z.axis + 1) % 3, c = (z.axis + 2) % 3;
  for (int k : {b, c})
    if (component(z.centre, k) - z.radius < 0 ||
        component(z.centre, k) + z.radius > component(box, k))
      throw ConfigError(fmt::format(
          "pack.refine.radius = {} m: around the axis through [{}, {}, {}] it leaves pack.box; "
          "allowed: a cylinder inside the box",
          z.radius, z.centre.x, z.centre.y, z.centre.z));
  r.finish();
  return z;
}

}  // namespace

PackConfig readPackTable(const toml::table* table) {
  PackConfig c;
  if (!table) return c;
  PackSettings& s = c.settings;
  TableReader r(*table, "pack");
  // a value as the user wrote it; an array element by element ("[0.07, \"14 cm\", 0.07]")
  auto written = [&](std::string_view key) {
    const toml::node& node = *table->get(key);
    const toml::array* a = node.as_array();
    if (!a) return describe(node);
    std::string text;
    for (const toml::node& element : *a) text += (text.empty() ? "" : ", ") + describe(element);
    return "[" + text + "]";
  };
  for (const char* key : generationOnly)
    if (r.has(key)) c.generationKeys.emplace_back(key);

  // the shape, and no size key of another shape
  const std::string shapeName = r.choice("shape", "box", {"box", "cylinder", "disc"});
  const ShapeKeys& shape = *std::find_if(std::begin(shapeKeys), std::end(shapeKeys),
                                         [&](const ShapeKeys& k) { return shapeName == k.name; });
  for (const char* key : sizeKeys)
    if (r.has(key) && std::find(shape.keys.begin(), shape.keys.end(), key) == shape.keys.end())
      throw ConfigError(fmt::format("pack.{} = {}: not with pack.shape = \"{}\"; allowed: {}", key,
                                    written(key), shape.name, shape.allowed));
  s.shape.kind = shape.kind;
  if (s.shape.round()) {
    const bool cylinder = shape.kind == ShapeKind::cylinder;
    const char* lengthKey = cylinder ? "height" : "thickness";
    s.shape.axis = cylinder ? cylinderAxis : discAxis;
    s.shape.diameter = r.quantity("diameter", Dimension::length, experimentDiameter, positive());
    s.shape.length =
        r.quantity(lengthKey, Dimension::length,
                   cylinder ? experimentCylinderHeight : experimentDiscThickness, positive());
  }

  // count and box
  s.n_particles = r.positiveInteger("n_particles", s.n_particles);
  if (s.n_particles > maxParticles)
    throw ConfigError(fmt::format("pack.n_particles = {}: allowed: an integer in [1, {}]",
                                  s.n_particles, maxParticles));
  c.boxGiven = r.has("box");
  if (c.boxGiven && !(table->get("box")->is_array() && table->get("box")->as_array()->size() == 3))
    throw ConfigError(
        fmt::format("pack.box = {}: allowed: an array of 3 numbers (m)", written("box")));
  s.box = r.vector("box", Dimension::length, s.box);
  if (!(s.box.x > 0 && s.box.y > 0 && s.box.z > 0))
    throw ConfigError(
        fmt::format("pack.box = {}: allowed: three side lengths > 0 (m)", written("box")));

  // radii: from the compacity and the radius ratio, or given
  const Allowed compacityRange{[](double v) { return v > 0 && v <= maxCompacity; },
                               fmt::format("a number in (0, {}]", maxCompacity)};
  s.radius_ratio = r.quantity("radius_ratio", Dimension::none, s.radius_ratio, atLeast(1));
  s.compacity = r.quantity("compacity", Dimension::none, s.compacity, compacityRange);
  s.r_min = r.quantity("r_min", Dimension::length, 0.0, positive());
  s.r_max = r.quantity("r_max", Dimension::length, 0.0, positive());
  const bool radiiGiven = r.has("r_min") || r.has("r_max");
  if (radiiGiven) {
    for (const char* key : {"compacity", "radius_ratio"})
      if (r.has(key))
        throw ConfigError(fmt::format(
            "pack.{} = {}: not with pack.r_min and pack.r_max, which set the radii; allowed: "
            "compacity and radius_ratio, or r_min and r_max",
            key, written(key)));
    for (const auto& [given, other] : {std::pair{"r_min", "r_max"}, std::pair{"r_max", "r_min"}})
      if (r.has(given) && !r.has(other))
        throw ConfigError(fmt::format("pack.{} = {} without pack.{}; allowed: both or neither",
                                      given, written(given), other));
    if (s.r_min > s.r_max)
      throw ConfigError(
          fmt::format("pack.r_min = {}: larger than pack.r_max = {}; allowed: r_min "
                      "<= r_max",
                      written("r_min"), written("r_max")));
    const double filled =
        expectedSolidVolume(s.n_particles, s.r_min, s.r_max) / shapeVolume(packingBox(s), s.shape);
    if (filled > maxCompacity)
      throw ConfigError(fmt::format(
          "pack.r_max = {}: {} spheres with radii in [r_min, r_max] would fill {:.3f} of the {}; "
          "allowed: radii that fill at most {} (the densest this method packs)",
          written("r_max"), s.n_particles, filled, shape.name, maxCompacity));
  }

  // a round shape's default count: the prism's sphere sizes
  if (s.shape.round() && !r.has("n_particles") && !radiiGiven)
    s.n_particles = prismSizedCount(shapeVolume(packingBox(s), s.shape), s.compacity);

  // a shape that holds the largest sphere (its expected size when the radii follow compacity)
  const double volume = shapeVolume(packingBox(s), s.shape);
  const double rMax =
      radiiGiven
          ? s.r_max
          : s.radius_ratio * std::cbrt(s.compacity * volume /
                                       expectedSolidVolume(s.n_particles, 1.0, s.radius_ratio));
  if (s.shape.round() && std::min(s.shape.diameter, s.shape.length) <= 2 * rMax) {
    const char* key = s.shape.diameter <= 2 * rMax ? "diameter" : shape.keys[1].c_str();
    throw ConfigError(fmt::format(
        "pack.{} = {}: smaller than a sphere (R_max = {:.4g} m); allowed: a diameter and a {} "
        "> 2 R_max",
        key,
        r.has(key)
            ? written(key)
            : fmt::format("{}", key == std::string("diameter") ? s.shape.diameter : s.shape.length),
        rMax, shape.keys[1]));
  }
  if (!s.shape.round() && std::min({s.box.x, s.box.y, s.box.z}) <= 2 * rMax)
    throw ConfigError(fmt::format(
        "pack.box = {}: smaller than a sphere (R_max = {:.4g} m); allowed: every side > 2 R_max",
        c.boxGiven ? written("box") : fmt::format("[{}, {}, {}]", s.box.x, s.box.y, s.box.z),
        rMax));

  if (const toml::table* zone = r.subtable("refine")) {
    if (radiiGiven)
      throw ConfigError(
          "pack.refine: not with pack.r_min and pack.r_max; allowed: a refined zone with "
          "compacity and radius_ratio");
    s.refine = readRefinedZone(*zone, s);
    const std::int64_t inZone = refinedCount(s);
    if (inZone < 1 || inZone >= s.n_particles)
      throw ConfigError(fmt::format(
          "pack.refine: the zone would hold {} of the pack.n_particles = {} spheres; allowed: a "
          "zone that holds at least one, with one outside it",
          inZone, s.n_particles));
  }

  // the rest
  s.seed = static_cast<std::uint64_t>(r.positiveInteger("seed", std::int64_t(s.seed)));
  c.mean_links = r.quantity("mean_links", Dimension::none, c.mean_links, positive());
  const Allowed toleranceRange{[](double v) { return v > 0 && v <= maxOverlapTolerance; },
                               fmt::format("a number in (0, {}]", maxOverlapTolerance)};
  s.overlap_tolerance =
      r.quantity("overlap_tolerance", Dimension::none, s.overlap_tolerance, toleranceRange);
  r.finish();
  return c;
}

PackConfig readPackConfig(const std::string& file) {
  if (file.empty()) return {};
  const toml::table root = parseConfigFile(file);
  TableReader top(root, "");
  PackConfig c = readPackTable(top.subtable("pack"));
  top.finish();
  return c;
}

}  // namespace demcrete
