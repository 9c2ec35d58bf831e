#pragma once
// The [pack] table of `demcrete pack`: the packing to generate (setup/packing.hpp) and the
// mean link count its report solves gamma for. Keys: shape = "box" (default), "cylinder" or
// "disc"; a box's box = [x, y, z] side lengths; a cylinder's diameter and height (axis y); a
// disc's diameter and thickness (axis z); n_particles (a round shape's default: the prism's
// sphere sizes), radius_ratio, compacity, r_min, r_max (instead of radius_ratio and
// compacity), seed, mean_links, overlap_tolerance, and [pack.refine], a zone of finer spheres
// (shape = "cylinder" with axis, centre and radius, or "box" with lo and hi; radius_scale,
// its radii / the rest's); unknown keys, a size key of another
// shape and values no packing satisfies are ConfigErrors naming the key, the value and what
// is allowed.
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
