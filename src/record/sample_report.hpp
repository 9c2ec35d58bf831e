#pragma once
// The sample report of `demcrete pack` (SPEC section 6): compacity, radii, the links at the
// interaction range that gives the requested mean link count, the isotropy of their
// directions, the radius and orientation histograms (paper figs. 9 and 10) and the
// compacity profile by depth from the wall (record/compacity_profile.hpp), as JSON.
// Also the two measures it is built from, on plain vectors: equal-bin histograms and the
// fabric tensor of link directions.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/vec3.hpp"
#include "record/compacity_profile.hpp"

namespace demcrete {

// counts in equal bins over [lo, hi]; a value equal to hi goes to the last bin
struct Histogram {
  double lo = 0, hi = 0;
  std::vector<std::int64_t> counts;
};
Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins);

// F = mean over links of n (x) n, n the unit link direction; trace 1, I/3 when isotropic
using FabricTensor = std::array<std::array<double, 3>, 3>;
FabricTensor fabricTensor(const std::vector<Vec3>& directions);

// the normalised deviator of F: sqrt(3/2 F':F') with F' = F - I/3. 0 for an isotropic
// fabric, 1 when every link is parallel to one axis (F = e e)
double fabricDeviator(const FabricTensor& fabric);

struct SampleReport {
  std::string source;  // "generated" or the imported file
  std::size_t n_particles = 0;
  Vec3 box;  // side lengths [m] (of the bounding box for a cylinder or disc)
  SampleShape shape;
  double volume = 0;  // inside the walls [m^3]
  std::uint64_t seed = 0;
  double compacity = 0;                     // solid volume / the shape's volume
  double r_min = 0, r_max = 0, r_mean = 0;  // [m]
  double max_overlap = 0;                   // the largest sphere-sphere overlap / r_min
  double max_wall_overlap = 0;              // the largest overlap of a sphere over a wall / r_min
  double mean_links_requested = 0;
  double interaction_range = 0;  // gamma giving at least mean_links_requested
  std::size_t links = 0;         // pairs with D <= gamma (R_a + R_b)
  double mean_links = 0;         // 2 links / N
  FabricTensor fabric{};
  double isotropy = 0;  // fabricDeviator(fabric): 0 for an isotropic sample
  Histogram radius_histogram;
  Histogram orientation_histogram;     // of |cos theta|, theta the angle of a link to y
  CompacityProfile compacity_profile;  // layers one mean diameter thick
  double generation_seconds = 0;
  std::int64_t relaxation_iterations = 0;
};

nlohmann::ordered_json toJson(const SampleReport& report);

}  // namespace demcrete
