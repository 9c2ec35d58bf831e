#pragma once
// Pair search on a uniform cell grid: every pair (i < j) of spheres whose centres are at
// most `factor (R_i + R_j) + margin` apart, without an all-pairs search. The output is
// sorted by (i, j), whatever the thread count, so that everything built from it (links,
// contact lists) has a canonical order.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace demcrete {

using Index = std::uint32_t;

struct IndexPair {
  Index a, b;  // a < b
  bool operator==(const IndexPair&) const = default;
  auto operator<=>(const IndexPair&) const = default;
};

std::vector<IndexPair> pairsWithin(const std::vector<Vec3>& position,
                                   const std::vector<double>& radius, double factor, double margin);

}  // namespace demcrete
