#pragma once
// The [protocol] table of `demcrete run` (SPEC section 7): the lab test and its settings.
// Keys by test (each with its default):
//   all:        type, strain_rate (uniaxial "0.25 1/s", triaxial "2 1/s": docs/QUASISTATIC.md),
//               modulus_strain (0.001),
//   stress_tolerance
//               (0.01), unbalanced_max (0: no rate control), rate_factor_min (0.1),
//               rate_factor_max (1), max_steps (5,000,000), speed_ramp_transits (0: the
//               platens start at full speed)
//   uniaxial-compression, uniaxial-tension: peak_fraction (0.5), axial_strain_limit
//               (0.01 / 0.002); tension: held_layer (0: one mean sphere diameter)
//   brazilian:  strain_rate ("0.25 1/s"), peak_fraction (0.5), axial_strain_limit (0.01),
//               on a disc sample whose axis is across y (protocol/lab_test.cpp checks it)
//   hydrostatic: p_max ("650 MPa"), pressure_rate ("200 GPa/s"), unload (false)
//   triaxial:   confinement, pressure_rate ("200 GPa/s"), loading ("strain" | "stress"),
//               axial_stress_rate ("100 GPa/s", with loading = "stress"),
//               axial_strain_limit (0.02), peak_fraction (0: off), unload (false)
//   path:       [[protocol.stage]] tables (setup/stage_table.hpp), modulus_strain,
//               glue_ends (false: the end layers glued to the platens), held_layer
//   impact:     the shot and [protocol.projectile] (setup/impact_config.hpp): one stage,
//               every face free (removed), until the projectile has left the rear face,
//               has stopped, or the duration has passed
// Every type resolves to its stage list (`stages`: a preset's expansion,
// setup/protocol_presets.hpp); a preset given with a stage list (as config.resolved.toml
// writes it) must list exactly its expansion. Unknown keys, keys of another test and bad
// values are ConfigErrors.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "model/stage.hpp"
#include "setup/impact_config.hpp"

namespace demcrete {

struct ProtocolConfig {
  std::string type;          // uniaxial-compression | uniaxial-tension | brazilian | hydrostatic |
                             // triaxial | path | impact
  double strain_rate = 1.0;  // axial, compression positive magnitude [1/s]
  double modulus_strain = 1e-3;  // E and nu from the slope up to this axial strain [-]
  double stress_tolerance = 0.01;
  double unbalanced_max = 0;  // > 0: adapt the loading rates to keep the ratio under it
  double rate_factor_min = 0.1, rate_factor_max = 1.0;
  std::int64_t max_steps = 5'000'000;
  // a strain-rate goal's speed ramps up from 0 over this many transits of a compression wave
  // through the sample's axial length at each stage's start (0: full speed at once)
  double speed_ramp_transits = 0;
  double peak_fraction = 0.5;
  double axial_strain_limit = 0.01;
  double held_layer = 0;  // [m]; 0: one mean sphere diameter
  double p_max = 650e6;
  double pressure_rate = defaultStressRate;  // [Pa/s]
  bool unload = false;
  double confinement = 0;
  std::string loading = "strain";
  double axial_stress_rate = defaultStressRate;  // [Pa/s]
  bool glue_ends = false;                        // path: the end layers glued to the platens
  ImpactConfig impact;                           // impact: the shot
  std::vector<Stage> stages;                     // as read (a path) or expanded (a preset)
};

ProtocolConfig readProtocolTable(const toml::table* table,
                                 const std::filesystem::path& configDir = {});

// the table as resolved (only the keys its type uses), for config.resolved.toml
toml::table protocolTable(const ProtocolConfig& c);

}  // namespace demcrete
