#pragma once
// SimdPath: which build of the link loop runs. One binary holds the scalar loop (the x86-64
// baseline) and, on x86-64, the link law in lanes compiled for AVX2 (4 lanes) and for
// AVX-512 (8 lanes) from one source (sim/lanes_avx2.cpp, sim/lanes_avx512.cpp); the
// fastest that the CPU runs is chosen once, when the program first asks. Every path gives
// the same bits (tests/sim/link_loop_test.cpp), so the choice changes the speed only.
#include <string_view>
#include <vector>

namespace demcrete {

enum class SimdPath { scalar, avx2, avx512 };

std::string_view name(SimdPath path);

// the paths this build holds and this CPU (and its operating system) can run, slowest first
std::vector<SimdPath> availableSimdPaths();

// the path the link loop takes unless told otherwise: the last of availableSimdPaths(), or
// the one the environment variable DEMCRETE_SIMD names (scalar, avx2, avx512) when it is
// available (otherwise a warning on stderr, and the fastest); decided on the first call
SimdPath activeSimdPath();

}  // namespace demcrete
