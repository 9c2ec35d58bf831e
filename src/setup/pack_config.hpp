#pragma once
// The [pack] table of `demcrete pack`: the packing to generate (setup/packing.hpp) and the
// mean link count its report solves gamma for. Keys: n_particles, box = [x, y, z] side
// lengths, radius_ratio, compacity, r_min, r_max (instead of radius_ratio and compacity),
// seed, mean_links, overlap_tolerance; unknown keys and values no packing satisfies are
// ConfigErrors naming the key, the value and what is allowed.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "setup/packing.hpp"

namespace demcrete {

constexpr double defaultMeanLinks = 12;      // SPEC section 3
constexpr double maxOverlapTolerance = 0.1;  // of R_min: beyond, spheres interpenetrate

struct PackConfig {
  PackSettings settings;
  double mean_links = defaultMeanLinks;
  bool boxGiven = false;
  std::vector<std::string> generationKeys;  // keys given that only a generated packing uses
};

// reads [pack] (absent: the defaults)
PackConfig readPackTable(const toml::table* table);

// reads a config file with a [pack] table and nothing else; "" gives the defaults
PackConfig readPackConfig(const std::string& file);

}  // namespace demcrete
