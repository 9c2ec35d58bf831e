#pragma once
// The broken links of a run as a CSV (SPEC section 9: where the cracks run): one row per
// link, in the order they broke, with the step it broke in, its two spheres (sample
// indices) and its midpoint then. scripts/plot_run.py draws the crack pattern from it.
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace demcrete {

struct BrokenLink {
  std::int64_t step = 0;       // the step it broke in
  std::uint32_t a = 0, b = 0;  // its spheres, sample indices, a < b
  Vec3 midpoint;               // of its two centres when it broke [m]
};

// header: step,a,b,x,y,z
std::string brokenLinksCsv(const std::vector<BrokenLink>& links);

}  // namespace demcrete
