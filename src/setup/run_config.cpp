#include "setup/run_config.hpp"

#include <fmt/format.h>

#include "setup/body_config.hpp"
#include "setup/config_reader.hpp"
#include "setup/material_config.hpp"

namespace demcrete {

SampleSource readSampleSource(const toml::table* sample, const toml::table* pack,
                              const std::filesystem::path& configDir) {
  if (sample && pack)
    throw ConfigError(
        "pack: given beside [sample]; allowed: either [sample] file = \"...\" or [pack] settings");
  if (!sample && !pack)
    throw ConfigError(
        "sample is missing; allowed: a [sample] table with file = \"path\", or a [pack] table");
  SampleSource s;
  if (pack) {
    s.pack = readPackTable(pack);
    s.meanLinks = s.pack->mean_links;
    return s;
  }
  TableReader r(*sample, "sample");
  if (!r.has("file"))
    throw ConfigError("sample.file is missing; allowed: the path of a demcrete sample file");
  s.file = r.text("file", "");
  if (s.file.is_relative()) s.file = configDir / s.file;
  s.meanLinks = r.quantity("mean_links", Dimension::none, s.meanLinks, positive());
  r.finish();
  return s;
}

void readSimulationTable(const toml::table& table, RunConfig& c) {
  TableReader r(table, "simulation");
  c.simulation.timeStepSafety =
      r.quantity("time_step_safety", Dimension::none, c.simulation.timeStepSafety,
                 closed(1e-3, maxTimeStepSafety));
  c.simulation.skinFraction =
      r.quantity("skin", Dimension::none, c.simulation.skinFraction, closed(0.01, maxSkinFraction));
  c.simulation.densityScaling = r.flag("density_scaling", c.simulation.densityScaling);
  c.recordInterval = r.positiveInteger("record_interval", c.recordInterval);
  c.servo.gain = r.quantity("servo_gain", Dimension::none, c.servo.gain, closed(1e-6, 1.0));
  c.servo.maxSpeed = r.quantity("servo_max_speed", Dimension::speed, c.servo.maxSpeed, positive());
  c.interiorMargin =
      r.quantity("interior_margin", Dimension::none, c.interiorMargin, nonNegative());
  c.simulation.rebalanceThreshold =
      r.quantity("rebalance_threshold", Dimension::none, c.simulation.rebalanceThreshold,
                 Allowed{[](double v) { return v == 0 || v >= 1; }, "0 (never) or >= 1"});
  r.finish();
}

RunConfig readRunConfig(const std::filesystem::path& file) {
  return readRunTable(parseConfigFile(file.string()), file.parent_path());
}

RunConfig readRunTable(const toml::table& root, const std::filesystem::path& configDir) {
  TableReader top(root, "");
  RunConfig c;

  const SampleSource source =
      readSampleSource(top.subtable("sample"), top.subtable("pack"), configDir);
  c.sampleFile = source.file;
  c.pack = source.pack;
  c.meanLinks = source.meanLinks;

  const toml::table material = expandMaterialTable(top.subtable("material"), configDir);
  c.material = readMaterial(&material);
  c.interactionRangeGiven = material.contains("interaction_range");
  c.protocol = readProtocolTable(top.subtable("protocol"), configDir);
  c.confinement = readSpecimenTable(top.subtable("specimen"));
  // a packed sample's shape is known now (a sample file is checked when it is read)
  if (c.pack) checkConfinementShape(c.confinement, c.pack->settings.shape);
  c.bodies = readBodyTables(top.array("body"), configDir);

  // a wave problem takes a shorter step than a quasi-static test (setup/impact_config.hpp)
  // and a wider skin: its fragments fly at hundreds of m/s (setup/impact_config.hpp)
  if (c.protocol.type == "impact") {
    c.simulation.timeStepSafety = impactTimeStepSafety;
    c.simulation.skinFraction = impactSkinFraction;
  }
  if (const toml::table* sim = top.subtable("simulation")) readSimulationTable(*sim, c);
  // the blow-up guard (sim/motion_check.hpp, blowUpSkinFraction) stops a run once a sphere moves a
  // share of the skin in a step: the debris of an impact moves up to about twice the projectile's
  // travel
  if (c.protocol.type == "impact" && c.simulation.skinFraction * blowUpSkinFraction <
                                         impactDebrisTravel * c.protocol.impact.max_travel)
    throw ConfigError(fmt::format(
        "simulation.skin = {}: allowed for an impact: at least {} (the debris moves up to {} "
        "times protocol.max_travel = {} R_min a step, and the blow-up guard stops a run at {} of "
        "the skin)",
        c.simulation.skinFraction,
        impactDebrisTravel * c.protocol.impact.max_travel / blowUpSkinFraction, impactDebrisTravel,
        c.protocol.impact.max_travel, blowUpSkinFraction));
  if (const toml::table* out = top.subtable("output")) {
    TableReader r(*out, "output");
    c.snapshots = r.flag("snapshots", c.snapshots);
    c.snapshotInterval = r.nonNegativeInteger("snapshot_interval", c.snapshotInterval);
    const std::string axis = r.choice("slice_axis", "none", {"none", "x", "y", "z"});
    c.sliceAxis = axis == "none" ? -1 : axis[0] - 'x';
    if (r.has("slice_position"))
      c.slicePosition = r.quantity("slice_position", Dimension::length, 0, anyFinite());
    if (r.has("slice_thickness"))
      c.sliceThickness = r.quantity("slice_thickness", Dimension::length, 0, positive());
    c.checkpointInterval =
        r.quantity("checkpoint_interval", Dimension::time, c.checkpointInterval, nonNegative());
    r.finish();
  }
  top.finish();
  return c;
}

toml::table resolvedRunTable(const RunConfig& c, double gamma, const std::string& sampleFile,
                             double slicePosition, double sliceThickness) {
  toml::table material = materialTable(c.material);
  if (c.material.links) material.insert_or_assign("interaction_range", gamma);
  toml::table root{
      {"sample", toml::table{{"file", sampleFile}, {"mean_links", c.meanLinks}}},
      {"material", material},
      {"protocol", protocolTable(c.protocol)},
      {"simulation", toml::table{{"time_step_safety", c.simulation.timeStepSafety},
                                 {"skin", c.simulation.skinFraction},
                                 {"density_scaling", c.simulation.densityScaling},
                                 {"record_interval", c.recordInterval},
                                 {"servo_gain", c.servo.gain},
                                 {"servo_max_speed", c.servo.maxSpeed},
                                 {"interior_margin", c.interiorMargin},
                                 {"rebalance_threshold", c.simulation.rebalanceThreshold}}},
  };
  toml::table output{{"snapshots", c.snapshots},
                     {"snapshot_interval", c.snapshotInterval},
                     {"slice_axis", c.sliceAxis < 0 ? std::string("none")
                                                    : std::string(1, char('x' + c.sliceAxis))},
                     {"checkpoint_interval", c.checkpointInterval}};
  if (c.sliceAxis >= 0) {
    output.insert("slice_position", slicePosition);
    output.insert("slice_thickness", sliceThickness);
  }
  root.insert("output", output);
  if (!c.bodies.bodies.empty()) root.insert("body", bodyTables(c.bodies));
  // only a membrane writes [specimen]: the rigid default leaves the resolved config as it was
  if (c.confinement.membrane) root.insert("specimen", specimenTable(c.confinement));
  return root;
}

}  // namespace demcrete
