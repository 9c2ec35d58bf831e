#pragma once
// Builds the per-sphere incidence (CSR) of a pair list: the order in which a sphere's
// interaction results are summed, fixed by interaction index.
#include <vector>

#include "model/interactions.hpp"

namespace demcrete {

Incidence buildIncidence(std::size_t particles, const std::vector<Index>& a,
                         const std::vector<Index>& b);

}  // namespace demcrete
