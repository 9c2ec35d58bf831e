#pragma once
// The link loop of the step: every link through the link law, each adding its forces and
// torques straight to its two spheres (which start the step at zero), in link order for
// each sphere, so that the sums have the bits of a gather over the incidence for any
// thread count (sim/link_chunk.hpp). The law runs in lanes where a group of links is in
// the common case of laws/link_law_lanes.hpp (4 links per instruction with AVX2, 8 with
// AVX-512), by the scalar law elsewhere; every SimdPath gives the same bits, and each
// link writes only its own state and result slots.
#include "core/simd_path.hpp"
#include "laws/link_law.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"
#include "sim/link_chunk.hpp"

namespace demcrete {

// sets p.force and p.torque to the sums of the links' forces; adds what the links
// dissipated to `dissipated`, when given: those whose sphere a is countedFrom or above (the
// others, across a rank's boundary, are another rank's to count: sim/domain.hpp)
LinkLoopCounts evaluateLinks(Links& links, const LinkLaw& law, Particles& p, double dt,
                             SimdPath path = activeSimdPath(),
                             DissipationSums* dissipated = nullptr, Index countedFrom = 0);

}  // namespace demcrete
