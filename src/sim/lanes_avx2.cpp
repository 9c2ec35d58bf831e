// The kernels in lanes for AVX2: four lanes, W = 4: the link loop (sim/link_kernel.hpp) and
// the integrator (sim/integrator_lanes.hpp). Everything
// included before the target region is compiled for the x86-64 baseline, as in every other
// file; the kernel's headers are compiled inside it, in namespace demcrete::avx2, for this
// instruction set only (no fma: -ffp-contract=off and no FMA instruction either). The
// program calls these functions only where core/simd_path.hpp found the instructions.
#include "sim/integrator.hpp"
#include "sim/link_chunk.hpp"

#if defined(__x86_64__)
#include <immintrin.h>

#include <cstdint>
#include <cstring>
#include <numbers>
#include <utility>

#include "core/vec3.hpp"
#include "laws/link_law.hpp"
#include "model/interaction_state.hpp"
#include "model/particles.hpp"

#define DEMCRETE_SIMD_NS avx2
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif

#include "sim/integrator_lanes.hpp"
#include "sim/link_kernel.hpp"

namespace demcrete::avx2 {
namespace {
void evaluateChunkInLanes(LinkChunk& c) { evaluateChunk<4>(c); }
void integrateInLanes(IntegratorChunk& c) { integrateRange<4>(c); }
}  // namespace
}  // namespace demcrete::avx2

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

namespace demcrete {
void evaluateLinkChunkAvx2(LinkChunk& c) { avx2::evaluateChunkInLanes(c); }
void integrateChunkAvx2(IntegratorChunk& c) { avx2::integrateInLanes(c); }
}  // namespace demcrete
#endif
