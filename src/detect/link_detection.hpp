#pragma once
// Link detection (SPEC section 3): a link for every pair with D_ab <= gamma (R_a + R_b),
// and the interaction range gamma that gives a requested mean number of links per sphere.
#include <vector>

#include "detect/cell_grid.hpp"
#include "model/sample.hpp"

namespace demcrete {

// the pairs to link, sorted by (a, b)
std::vector<IndexPair> linkPairs(const Sample& sample, double interactionRange);

// the smallest gamma with at least meanLinks * N / 2 pairs inside it (mean links per
// sphere = 2 pairs / N); throws std::runtime_error if no gamma <= maxRange reaches it
double interactionRangeFor(const Sample& sample, double meanLinks, double maxRange = 2.0);

}  // namespace demcrete
