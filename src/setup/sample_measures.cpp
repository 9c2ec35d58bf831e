#include "setup/sample_measures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "detect/cell_grid.hpp"
#include "detect/link_detection.hpp"

namespace demcrete {

SampleReport measureSample(const Sample& sample, double meanLinks) {
  SampleReport r;
  const std::size_t n = sample.size();
  r.n_particles = n;
  r.box = sample.box.size();
  r.shape = sample.shape;
  r.volume = shapeVolume(sample.box, sample.shape);
  r.seed = sample.seed;
  if (n == 0) return r;

  // radii and compacity
  const auto [lo, hi] = std::minmax_element(sample.radius.begin(), sample.radius.end());
  r.r_min = *lo;
  r.r_max = *hi;
  double sum = 0, solid = 0;
  for (double radius : sample.radius) {
    sum += radius;
    solid += 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  }
  r.r_mean = sum / double(n);
  r.compacity = solid / r.volume;
  r.radius_histogram = histogram(sample.radius, r.r_min, r.r_max, radiusHistogramBins);

  // overlaps between spheres and over the box
  for (const IndexPair& p : pairsWithin(sample.position, sample.radius, 1.0, 0.0)) {
    const double d = norm(sample.position[p.b] - sample.position[p.a]);
    r.max_overlap = std::max(r.max_overlap, sample.radius[p.a] + sample.radius[p.b] - d);
  }
  for (std::size_t i = 0; i < n; ++i)
    r.max_wall_overlap =
        std::max(r.max_wall_overlap, sample.radius[i] - wallDistance(sample, sample.position[i]));
  r.max_overlap /= r.r_min;
  r.max_wall_overlap /= r.r_min;

  // links at the interaction range for the requested mean link count
  r.mean_links_requested = meanLinks;
  r.interaction_range = interactionRangeFor(sample, meanLinks);
  const std::vector<IndexPair> links = linkPairs(sample, r.interaction_range);
  r.links = links.size();
  r.mean_links = 2.0 * double(links.size()) / double(n);
  std::vector<Vec3> directions;
  std::vector<double> axialCosine;
  directions.reserve(links.size());
  axialCosine.reserve(links.size());
  for (const IndexPair& p : links) {
    const Vec3 d = sample.position[p.b] - sample.position[p.a];
    const double length = norm(d);
    if (!(length > 0)) continue;
    directions.push_back(d * (1.0 / length));
    axialCosine.push_back(std::abs(directions.back().y));
  }
  r.fabric = fabricTensor(directions);
  r.isotropy = fabricDeviator(r.fabric);
  r.orientation_histogram = histogram(axialCosine, 0.0, 1.0, orientationHistogramBins);

  // the compacity by depth from the wall, in layers one mean diameter thick
  const double meanDiameter = 2 * r.r_mean;
  r.compacity_profile = compacityProfile(sample, meanDiameter, profileWallLayers * meanDiameter);
  return r;
}

}  // namespace demcrete
