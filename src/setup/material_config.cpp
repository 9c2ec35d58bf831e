#include "setup/material_config.hpp"

#include <array>
#include <string_view>

#include <fmt/format.h>

#include "setup/config_reader.hpp"

namespace demcrete {

namespace {

// the keys that only links read (SPEC 4.1, 4.3's link cap, section 3's gamma)
constexpr std::array<std::string_view, 14> linkKeys = {"eps_max",
                                                       "tensile_strength",
                                                       "cohesion",
                                                       "softening",
                                                       "friction_angle_link",
                                                       "zeta1",
                                                       "zeta2",
                                                       "zeta3",
                                                       "lambda",
                                                       "interaction_range",
                                                       "link_shear_failure",
                                                       "compaction_unloading",
                                                       "tensile_rate_law",
                                                       "tensile_rate_reference"};

// a granular material has no links: a link key would be a value that changes nothing
void refuseLinkKeys(const toml::table& table) {
  for (std::string_view key : linkKeys)
    if (const toml::node* node = table.get(key))
      throw ConfigError(fmt::format(
          "material.{} = {}: not with material.links = false (no links); allowed: young, alpha, "
          "beta, friction_angle_contact, rolling_plasticity, rolling_stiffness, density, "
          "damping, platen_friction",
          key, describe(*node)));
}

}  // namespace

Material readMaterial(const toml::table* table) {
  Material m;
  if (!table) return m;
  TableReader r(*table, "material");
  m.links = r.flag("links", m.links);
  if (!m.links) refuseLinkKeys(*table);
  const Allowed angle = halfOpen(0, 90);
  m.young = r.quantity("young", Dimension::stress, m.young, positive());
  m.alpha = r.quantity("alpha", Dimension::none, m.alpha, positive());
  m.beta = r.quantity("beta", Dimension::none, m.beta, nonNegative());
  m.eps_max = r.quantity("eps_max", Dimension::none, m.eps_max, positive());
  m.tensile_strength =
      r.quantity("tensile_strength", Dimension::stress, m.tensile_strength, nonNegative());
  m.cohesion = r.quantity("cohesion", Dimension::stress, m.cohesion, nonNegative());
  m.softening = r.quantity("softening", Dimension::none, m.softening, nonNegative());
  m.friction_angle_link =
      r.quantity("friction_angle_link", Dimension::angle, m.friction_angle_link, angle);
  m.friction_angle_contact =
      r.quantity("friction_angle_contact", Dimension::angle, m.friction_angle_contact, angle);
  m.zeta1 = r.quantity("zeta1", Dimension::none, m.zeta1, nonNegative());
  m.zeta2 = r.quantity("zeta2", Dimension::none, m.zeta2, nonNegative());
  m.zeta3 = r.quantity("zeta3", Dimension::none, m.zeta3, nonNegative());
  if (m.zeta1 + m.zeta3 <= 0)
    throw ConfigError(fmt::format(
        "material.zeta1 + material.zeta3 = {}: allowed: > 0 (the compaction envelope must rise)",
        m.zeta1 + m.zeta3));
  m.lambda = r.quantity("lambda", Dimension::none, m.lambda, atLeast(1));
  m.interaction_range =
      r.quantity("interaction_range", Dimension::none, m.interaction_range, atLeast(1));
  m.rolling_plasticity =
      r.quantity("rolling_plasticity", Dimension::none, m.rolling_plasticity, nonNegative());
  m.rolling_stiffness =
      r.quantity("rolling_stiffness", Dimension::none, m.rolling_stiffness, nonNegative());
  m.density = r.quantity("density", Dimension::density, m.density, positive());
  m.damping = r.quantity("damping", Dimension::none, m.damping, halfOpen(0, 1));
  m.platen_friction =
      r.quantity("platen_friction", Dimension::none, m.platen_friction, nonNegative());
  m.link_shear_failure = r.choice("link_shear_failure", std::string(name(m.link_shear_failure)),
                                  {"slide", "break"}) == "slide"
                             ? LinkShearFailure::slide
                             : LinkShearFailure::breakLink;
  m.compaction_unloading =
      r.choice("compaction_unloading", std::string(name(m.compaction_unloading)),
               {"plastic", "elastic"}) == "plastic"
          ? CompactionUnloading::plastic
          : CompactionUnloading::elastic;
  m.tensile_rate_law = r.choice("tensile_rate_law", std::string(name(m.tensile_rate_law)),
                                {"none", "mc2010"}) == "none"
                           ? TensileRateLaw::none
                           : TensileRateLaw::mc2010;
  if (m.tensile_rate_law == TensileRateLaw::none && table->contains("tensile_rate_reference"))
    throw ConfigError(fmt::format(
        "material.tensile_rate_reference = {}: not with material.tensile_rate_law = \"none\" "
        "(it would change nothing); allowed: tensile_rate_law = \"mc2010\" beside it",
        describe(*table->get("tensile_rate_reference"))));
  m.tensile_rate_reference =
      r.quantity("tensile_rate_reference", Dimension::rate, m.tensile_rate_reference, positive());
  r.finish();
  return m;
}

toml::table expandMaterialTable(const toml::table* table, const std::filesystem::path& configDir) {
  if (!table) return {};
  const toml::node* file = table->get("file");
  if (!file) return *table;
  if (!file->is_string())
    throw ConfigError(
        fmt::format("material.file = {}: allowed: the path of a TOML file with a [material] table",
                    describe(*file)));
  std::filesystem::path path = file->as_string()->get();
  if (path.is_relative()) path = configDir / path;
  const toml::table root = parseConfigFile(path.string());
  const toml::table* base = root["material"].as_table();
  if (!base)
    throw ConfigError(
        fmt::format("material.file = \"{}\": no [material] table in it; allowed: "
                    "a file with one (a calibrated.toml)",
                    path.string()));
  if (base->contains("file"))
    throw ConfigError(
        fmt::format("material.file = \"{}\": its [material] has a file key too; "
                    "allowed: one level",
                    path.string()));
  toml::table merged = *base;
  for (const auto& [key, value] : *table)
    if (key.str() != "file") merged.insert_or_assign(key.str(), value);
  return merged;
}

toml::table materialTable(const Material& m) {
  // a granular material: its contact keys only, so that the table reads back
  if (!m.links)
    return toml::table{
        {"links", false},
        {"young", m.young},
        {"alpha", m.alpha},
        {"beta", m.beta},
        {"friction_angle_contact", m.friction_angle_contact},
        {"rolling_plasticity", m.rolling_plasticity},
        {"rolling_stiffness", m.rolling_stiffness},
        {"density", m.density},
        {"damping", m.damping},
        {"platen_friction", m.platen_friction},
    };
  // with links, `links = true` is left out, and so is the rate law when there is none: the
  // tables of today, bit for bit
  toml::table t{
      {"young", m.young},
      {"alpha", m.alpha},
      {"beta", m.beta},
      {"eps_max", m.eps_max},
      {"tensile_strength", m.tensile_strength},
      {"cohesion", m.cohesion},
      {"softening", m.softening},
      {"friction_angle_link", m.friction_angle_link},
      {"friction_angle_contact", m.friction_angle_contact},
      {"zeta1", m.zeta1},
      {"zeta2", m.zeta2},
      {"zeta3", m.zeta3},
      {"lambda", m.lambda},
      {"interaction_range", m.interaction_range},
      {"rolling_plasticity", m.rolling_plasticity},
      {"rolling_stiffness", m.rolling_stiffness},
      {"density", m.density},
      {"damping", m.damping},
      {"platen_friction", m.platen_friction},
      {"link_shear_failure", std::string(name(m.link_shear_failure))},
      {"compaction_unloading", std::string(name(m.compaction_unloading))},
  };
  if (m.tensile_rate_law != TensileRateLaw::none) {
    t.insert("tensile_rate_law", std::string(name(m.tensile_rate_law)));
    t.insert("tensile_rate_reference", m.tensile_rate_reference);
  }
  return t;
}

}  // namespace demcrete
