#include "detect/link_detection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace demcrete {

std::vector<IndexPair> linkPairs(const Sample& sample, double interactionRange) {
  return pairsWithin(sample.position, sample.radius, interactionRange, 0.0);
}

double interactionRangeFor(const Sample& sample, double meanLinks, double maxRange) {
  const std::vector<IndexPair> pairs = pairsWithin(sample.position, sample.radius, maxRange, 0.0);
  const auto wanted = static_cast<std::size_t>(std::ceil(0.5 * meanLinks * double(sample.size())));
  if (wanted == 0) return 1.0;
  if (pairs.size() < wanted)
    throw std::runtime_error(fmt::format(
        "mean_links = {}: this packing has only {:.2f} pairs per sphere within {} (R_a + R_b)",
        meanLinks, 2.0 * double(pairs.size()) / double(sample.size()), maxRange));
  struct Ratio {
    double value;
    IndexPair pair;
  };
  std::vector<Ratio> ratio;
  ratio.reserve(pairs.size());
  for (const IndexPair& p : pairs)
    ratio.push_back({norm(sample.position[p.b] - sample.position[p.a]) /
                         (sample.radius[p.a] + sample.radius[p.b]),
                     p});
  std::nth_element(ratio.begin(), ratio.begin() + long(wanted - 1), ratio.end(),
                   [](const Ratio& x, const Ratio& y) { return x.value < y.value; });
  // the wanted-th pair must pass the test linkPairs applies (squared distances), which
  // the rounded ratio may miss by an ulp
  const Ratio& last = ratio[wanted - 1];
  const double d2 = squaredNorm(sample.position[last.pair.b] - sample.position[last.pair.a]);
  const double sum = sample.radius[last.pair.a] + sample.radius[last.pair.b];
  double gamma = last.value;
  while ((gamma * sum) * (gamma * sum) < d2) gamma = std::nextafter(gamma, 2.0 * gamma);
  return gamma;
}

}  // namespace demcrete
