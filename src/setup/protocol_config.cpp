#include "setup/protocol_config.hpp"

#include <fmt/format.h>

#include "setup/config_reader.hpp"
#include "setup/protocol_presets.hpp"
#include "setup/stage_table.hpp"

namespace demcrete {

namespace {

const std::vector<std::string> protocolTypes = {"uniaxial-compression",
                                                "uniaxial-tension",
                                                "brazilian",
                                                "hydrostatic",
                                                "triaxial",
                                                "path",
                                                "impact"};

// the presets' loading rates unless given: the fastest that keep every result of the
// convergence study within 1 % of a run at a quarter of today's rates and within half the
// seed scatter (docs/QUASISTATIC.md). The uniaxial tests peak early and their strengths
// are rate-sensitive (sigma_c +3 % at 1 1/s; on 10,000 spheres +1.7 % at 0.5, +0.4 % at
// 0.25): 0.25 1/s; the triaxial tests and the hydrostatic loading take 2 1/s and 200 GPa/s.
constexpr double uniaxialStrainRate = 0.25;
constexpr double triaxialStrainRate = 2.0;
constexpr double presetPressureRate = 200e9;

// the tests loaded along one axis only, their lateral plates removed: the uniaxial ones and
// the splitting test (a disc compressed across a diameter)
bool uniaxial(const ProtocolConfig& c) {
  return c.type.rfind("uniaxial", 0) == 0 || c.type == "brazilian";
}

}  // namespace

ProtocolConfig readProtocolTable(const toml::table* table, const std::filesystem::path& configDir) {
  if (!table)
    throw ConfigError(
        "protocol is missing; allowed: a [protocol] table with type = one of "
        "\"uniaxial-compression\", \"uniaxial-tension\", \"brazilian\", \"hydrostatic\", "
        "\"triaxial\", \"path\", \"impact\"");
  TableReader r(*table, "protocol");
  ProtocolConfig c;
  if (!r.has("type"))
    throw ConfigError(
        "protocol.type is missing; allowed: one of \"uniaxial-compression\", "
        "\"uniaxial-tension\", \"brazilian\", \"hydrostatic\", \"triaxial\", \"path\", "
        "\"impact\"");
  c.type = r.choice("type", "", protocolTypes);

  c.stress_tolerance =
      r.quantity("stress_tolerance", Dimension::none, c.stress_tolerance, halfOpen(1e-6, 0.5));
  c.unbalanced_max = r.quantity("unbalanced_max", Dimension::none, c.unbalanced_max, nonNegative());
  c.rate_factor_min =
      r.quantity("rate_factor_min", Dimension::none, c.rate_factor_min, closed(1e-6, 1.0));
  c.rate_factor_max = r.quantity("rate_factor_max", Dimension::none, c.rate_factor_max, atLeast(1));
  c.max_steps = r.positiveInteger("max_steps", c.max_steps);
  c.speed_ramp_transits =
      r.quantity("speed_ramp_transits", Dimension::none, c.speed_ramp_transits, nonNegative());

  if (c.type == "path") {
    c.modulus_strain =
        r.quantity("modulus_strain", Dimension::none, c.modulus_strain, halfOpen(1e-6, 0.1));
    c.glue_ends = r.flag("glue_ends", c.glue_ends);
    if (c.glue_ends)
      c.held_layer = r.quantity("held_layer", Dimension::length, c.held_layer, nonNegative());
    const toml::array* stages = r.array("stage");
    if (!stages)
      throw ConfigError(
          "protocol.stage is missing; allowed: one or more [[protocol.stage]] tables with "
          "type = \"path\"");
    c.stages = readStages(*stages, c.modulus_strain);
    r.finish();
    return c;
  }
  if (c.type == "impact") c.impact = readImpact(r, configDir);
  if (c.type != "hydrostatic" && c.type != "impact") {
    const double rate = uniaxial(c) ? uniaxialStrainRate : triaxialStrainRate;
    c.strain_rate = r.quantity("strain_rate", Dimension::rate, rate, positive());
    c.modulus_strain =
        r.quantity("modulus_strain", Dimension::none, c.modulus_strain, halfOpen(1e-6, 0.1));
  }
  if (uniaxial(c)) {
    c.peak_fraction = r.quantity("peak_fraction", Dimension::none, c.peak_fraction, halfOpen(0, 1));
    c.axial_strain_limit = r.quantity("axial_strain_limit", Dimension::none,
                                      c.type == "uniaxial-tension" ? 0.002 : 0.01, positive());
  }
  if (c.type == "uniaxial-tension")
    c.held_layer = r.quantity("held_layer", Dimension::length, c.held_layer, nonNegative());
  if (c.type == "hydrostatic") {
    c.p_max = r.quantity("p_max", Dimension::stress, c.p_max, positive());
    c.pressure_rate =
        r.quantity("pressure_rate", Dimension::stressRate, presetPressureRate, positive());
    c.unload = r.flag("unload", c.unload);
  }
  if (c.type == "triaxial") {
    c.confinement = r.requiredQuantity("confinement", Dimension::stress, nonNegative());
    c.pressure_rate =
        r.quantity("pressure_rate", Dimension::stressRate, presetPressureRate, positive());
    c.loading = r.choice("loading", c.loading, {"strain", "stress"});
    if (c.loading == "stress")
      c.axial_stress_rate =
          r.quantity("axial_stress_rate", Dimension::stressRate, c.axial_stress_rate, positive());
    c.axial_strain_limit = r.quantity("axial_strain_limit", Dimension::none, 0.02, positive());
    c.peak_fraction = r.quantity("peak_fraction", Dimension::none, 0.0, halfOpen(0, 1));
    c.unload = r.flag("unload", c.unload);
  }
  if (c.rate_factor_min > c.rate_factor_max)
    throw ConfigError(fmt::format("protocol.rate_factor_min = {}: allowed: <= rate_factor_max ({})",
                                  c.rate_factor_min, c.rate_factor_max));
  c.stages = presetStages(c);
  c.glue_ends = c.type == "uniaxial-tension";
  // the stage list config.resolved.toml shows: it must be the preset's own
  if (const toml::array* stages = r.array("stage"))
    if (readStages(*stages, c.modulus_strain) != c.stages)
      throw ConfigError(fmt::format(
          "protocol.stage: not the stages of type = \"{}\" with these settings; allowed: the "
          "preset's own stage list (as config.resolved.toml writes it), or type = \"path\"",
          c.type));
  r.finish();
  return c;
}

namespace {

toml::array stageArray(const std::vector<Stage>& stages) {
  toml::array a;
  for (const Stage& s : stages) a.push_back(stageTable(s));
  return a;
}

}  // namespace

toml::table protocolTable(const ProtocolConfig& c) {
  toml::table t{{"type", c.type},
                {"stress_tolerance", c.stress_tolerance},
                {"unbalanced_max", c.unbalanced_max},
                {"rate_factor_min", c.rate_factor_min},
                {"rate_factor_max", c.rate_factor_max},
                {"max_steps", c.max_steps},
                {"speed_ramp_transits", c.speed_ramp_transits}};
  if (c.type != "hydrostatic" && c.type != "path" && c.type != "impact") {
    t.insert("strain_rate", c.strain_rate);
    t.insert("modulus_strain", c.modulus_strain);
  }
  if (uniaxial(c) || c.type == "triaxial") {
    t.insert("peak_fraction", c.peak_fraction);
    t.insert("axial_strain_limit", c.axial_strain_limit);
  }
  if (c.type == "uniaxial-tension") t.insert("held_layer", c.held_layer);
  if (c.type == "hydrostatic") t.insert("p_max", c.p_max);
  if (c.type == "hydrostatic" || c.type == "triaxial") {
    t.insert("pressure_rate", c.pressure_rate);
    t.insert("unload", c.unload);
  }
  if (c.type == "triaxial") {
    t.insert("confinement", c.confinement);
    t.insert("loading", c.loading);
    if (c.loading == "stress") t.insert("axial_stress_rate", c.axial_stress_rate);
  }
  if (c.type == "impact") insertImpact(t, c.impact);
  if (c.type == "path") {
    t.insert("modulus_strain", c.modulus_strain);
    t.insert("glue_ends", c.glue_ends);
    if (c.glue_ends) t.insert("held_layer", c.held_layer);
  }
  t.insert("stage", stageArray(c.type == "path" ? c.stages : presetStages(c)));
  return t;
}

}  // namespace demcrete
