#pragma once
// The link loop of the step: evaluatePairs (sim/interaction_loop.hpp) for the links, with
// laneCount links per SIMD instruction where the whole group is in the common case of
// laws/link_law_lanes.hpp, and the scalar law for the other groups and the tail. Both give
// the same bits, so the split changes no result; each link still writes only its own
// slots (any thread count gives the same bits). Lanes pay in builds for AVX (the release
// preset targets x86-64-v3); with SSE2 only, the loop is scalar unless asked for lanes.
#include <cstddef>

#include "laws/link_law.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"

namespace demcrete {

struct LinkLoopCounts {
  std::size_t laneGroups = 0;   // groups of laneCount links evaluated in lanes
  std::size_t scalarLinks = 0;  // links evaluated by the scalar law
};

#if defined(__AVX__)
inline constexpr bool linkLanesPay = true;
#else
inline constexpr bool linkLanesPay = false;
#endif

LinkLoopCounts evaluateLinks(Links& links, const LinkLaw& law, const Particles& p, double dt,
                             bool inLanes = linkLanesPay);

}  // namespace demcrete
