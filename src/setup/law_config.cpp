#include "setup/law_config.hpp"

#include <fmt/format.h>

#include "setup/config_reader.hpp"
#include "setup/material_config.hpp"

namespace demcrete {

LawConfig readLawConfig(const std::string& file) {
  const toml::table root = parseConfigFile(file);
  TableReader top(root, "");
  LawConfig c;
  c.material = readMaterial(top.subtable("material"));

  const toml::table* pair = top.subtable("pair");
  if (!pair)
    throw ConfigError("pair is missing; allowed: a [pair] table with r1, r2, distance, kind");
  TableReader p(*pair, "pair");
  c.pair.radius1 = p.requiredQuantity("r1", Dimension::length, positive());
  c.pair.radius2 = p.requiredQuantity("r2", Dimension::length, positive());
  c.pair.distance = p.requiredQuantity("distance", Dimension::length, positive());
  // a granular material has contacts only: its pair is one unless it says otherwise
  const std::string kind =
      p.choice("kind", c.material.links ? "link" : "contact", {"link", "contact"});
  if (kind == "link" && !c.material.links)
    throw ConfigError(
        "pair.kind = \"link\": not with material.links = false (no links); allowed: \"contact\"");
  c.pair.kind = kind == "link" ? PairKind::link : PairKind::contact;
  p.finish();

  const toml::array* segments = top.array("path");
  if (!segments || segments->empty())
    throw ConfigError("path is missing; allowed: one or more [[path]] segments");
  for (size_t i = 0; i < segments->size(); ++i) {
    const toml::table* seg = segments->get(i)->as_table();
    const std::string where = fmt::format("path[{}]", i);
    if (!seg) throw ConfigError(fmt::format("{}: allowed: a [[path]] table", where));
    TableReader r(*seg, where);
    PathSegment s;
    s.steps = r.requiredPositiveInteger("steps");
    s.normal = r.quantity("normal", Dimension::length, 0.0, anyFinite());
    s.shear = r.quantity("shear", Dimension::length, 0.0, anyFinite());
    s.roll = r.quantity("roll", Dimension::rotation, 0.0, anyFinite());
    s.twist = r.quantity("twist", Dimension::rotation, 0.0, anyFinite());
    s.rotate = r.vector("rotate", Dimension::rotation, {});
    s.duration = r.quantity("duration", Dimension::time, 0.0, nonNegative());
    r.finish();
    c.path.push_back(s);
  }
  top.finish();
  return c;
}

}  // namespace demcrete
