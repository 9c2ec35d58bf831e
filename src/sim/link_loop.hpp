#pragma once
// The link loop of the step: evaluatePairs (sim/interaction_loop.hpp) for the links, with
// laneCount links per SIMD instruction where the whole group is in the common case of
// laws/link_law_lanes.hpp, and the scalar law for the other groups and the tail. Both give
// the same bits, so the split changes no result; each link still writes only its own
// slots (any thread count gives the same bits).
#include <cstddef>

#include "laws/link_law.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"

namespace demcrete {

struct LinkLoopCounts {
  std::size_t laneGroups = 0;   // groups of laneCount links evaluated in lanes
  std::size_t scalarLinks = 0;  // links evaluated by the scalar law
};

LinkLoopCounts evaluateLinks(Links& links, const LinkLaw& law, const Particles& p, double dt);

}  // namespace demcrete
