#pragma once
// The config of `demcrete run` (one TOML file):
//   [sample]     file = "path" (a demcrete sample file, relative to the config's folder),
//                mean_links = 12 (gamma is solved for it unless [material] gives
//                interaction_range)
//   or [pack]    the settings of `demcrete pack`: the sample is generated (bitwise the same
//                for the same settings) and saved beside the results as sample.sample
//   [material]   SPEC section 10 keys (setup/material_config.hpp); file = "calibrated.toml"
//                reads the [material] of that file first, the other keys overriding it
//   [protocol]   the lab test (setup/protocol_config.hpp)
//   [specimen]   confinement = "rigid" | "membrane" and the membrane's keys
//                (setup/confinement_config.hpp)
//   [[body]]     rigid bodies beside the specimen's own, or replacing them by name
//                (setup/body_config.hpp)
//   [simulation] time_step_safety (1.6: the results within 1 % of 0.8's and 0.25 of the
//                rates', docs/QUASISTATIC.md; an impact's 1.0, setup/impact_config.hpp),
//                skin (0.2 R_min, the Verlet skin; an impact's 1.0), density_scaling
//                (false), record_interval (100 steps), servo_gain (0.2),
//                servo_max_speed ("1 m/s"), interior_margin (3, in R_max: the interior strain's
//                spheres lie farther from every plate), rebalance_threshold (1.1: on several
//                ranks the cuts move once the largest rank's work exceeds the mean by it; 1:
//                at every rebuild, 0: never; sim/migration.hpp)
//   [output]     snapshots (true: ParaView files at the start and at each stage's end),
//                snapshot_interval (0 steps: no others), slice_axis ("none" | "x" | "y" |
//                "z"), slice_position (the box's centre), slice_thickness (2 R_max),
//                checkpoint_interval ("300 s" of wall time between checkpoints; 0: only on
//                SIGINT, SIGTERM and a planned stop; docs/RELIABILITY.md)
// Unknown tables and keys are ConfigErrors naming the key, the value and what is allowed.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "boundary/servo.hpp"
#include "model/material.hpp"
#include "model/simulation_settings.hpp"
#include "setup/body_config.hpp"
#include "setup/confinement_config.hpp"
#include "setup/pack_config.hpp"
#include "setup/protocol_config.hpp"

namespace demcrete {

// the simulation settings of a lab test unless [simulation] says otherwise
// (1.6: the fastest step that keeps every result of the convergence study within 1 % of
// 0.8's, docs/QUASISTATIC.md)
inline SimulationSettings labTestSimulation() {
  SimulationSettings s;
  s.timeStepSafety = 1.6;
  return s;
}

// where a config's sample comes from: [sample] file (relative to the config's folder) and
// mean_links, or a [pack] table; exactly one of the two (ConfigErrors otherwise)
struct SampleSource {
  std::filesystem::path file;  // empty with [pack]
  std::optional<PackConfig> pack;
  double meanLinks = defaultMeanLinks;
};
SampleSource readSampleSource(const toml::table* sample, const toml::table* pack,
                              const std::filesystem::path& configDir);

struct RunConfig {
  std::filesystem::path sampleFile;  // empty with [pack]
  std::optional<PackConfig> pack;
  double meanLinks = defaultMeanLinks;
  bool interactionRangeGiven = false;
  Material material;
  ProtocolConfig protocol;
  ConfinementConfig confinement;  // [specimen]
  BodyTables bodies;              // [[body]]: merged with the specimen's (setup/body_config.hpp)
  SimulationSettings simulation = labTestSimulation();
  ServoSettings servo;
  std::int64_t recordInterval = 100;
  double interiorMargin = 3;  // in R_max
  bool snapshots = true;
  std::int64_t snapshotInterval = 0;
  int sliceAxis = -1;                                   // -1: none
  std::optional<double> slicePosition, sliceThickness;  // [m]; absent: from the sample
  double checkpointInterval = 300;                      // wall time [s]; 0: none but on stops
};

RunConfig readRunConfig(const std::filesystem::path& file);

// the same from a parsed table (a front end's own, e.g. a Python dict); relative paths
// (the sample file, a material file) are taken from `configDir`
RunConfig readRunTable(const toml::table& root, const std::filesystem::path& configDir);

// the [simulation] table into c.simulation, c.servo, c.recordInterval and c.interiorMargin
// (what a front end that builds its own Simulation reads, the Python module)
void readSimulationTable(const toml::table& table, RunConfig& c);

// the config with every default filled in; `gamma` is the interaction range used,
// `sampleFile` where the sample is (read, or saved), and the slice as used
toml::table resolvedRunTable(const RunConfig& c, double gamma, const std::string& sampleFile,
                             double slicePosition, double sliceThickness);

}  // namespace demcrete
