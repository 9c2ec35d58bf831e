#pragma once
// Spatial order: the spheres sorted along a Morton (Z-order) curve of their positions, so
// that neighbours in space are neighbours in memory and a link's two spheres are usually
// in cache together. Returns the permutation: order[k] = sample index of sphere k.
#include <vector>

#include "detect/cell_grid.hpp"
#include "model/sample.hpp"

namespace demcrete {

std::vector<Index> mortonOrder(const Sample& sample);

// the sample with its spheres in the given order
Sample reordered(const Sample& sample, const std::vector<Index>& order);

}  // namespace demcrete
