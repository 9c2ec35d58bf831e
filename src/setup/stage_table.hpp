#pragma once
// The stages of a loading path in the config (docs/CONFIG.md): one [[protocol.stage]] table
// per stage, in order, each with
//   name     its name (default "stage N")
//   axial    the platens' goal; lateral (the four lateral plates), or x and z apart
//   until    the stop tests, at least one: stress_reached, axial_strain, volumetric_strain,
//            p, q, steps, peak_fraction (with peak_min_strain)
// A goal is an inline table with exactly one kind: fixed = true, removed = true (not
// axial), strain_rate (signed, compression positive), stress with stress_rate (default
// "100 GPa/s"), hold = true, ratio = k (not axial). A group of stages repeats:
//   [[protocol.stage]]
//   repeat = 3
//   [[protocol.stage.stages]]   # its stages, run in order, 3 times
// where any value may be an array of one value per repetition, and each stage's name gets
// the repetition's number unless the name is such an array.
#include <vector>

#include <toml++/toml.h>

#include "model/stage.hpp"

namespace demcrete {

// the stages, groups expanded; modulusStrain sets peak_min_strain's default (a fifth of
// it). Bad input is a ConfigError naming the stage by number and name, the key, the value
// and what is allowed.
std::vector<Stage> readStages(const toml::array& stages, double modulusStrain);

// a stage as its [[protocol.stage]] table (config.resolved.toml); readStages gives it back
toml::table stageTable(const Stage& s);

}  // namespace demcrete
