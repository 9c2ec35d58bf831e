#include "core/simd_path.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace demcrete {

std::string_view name(SimdPath path) {
  switch (path) {
    case SimdPath::scalar: return "scalar";
    case SimdPath::avx2: return "avx2";
    case SimdPath::avx512: return "avx512";
  }
  return "?";
}

std::vector<SimdPath> availableSimdPaths() {
  std::vector<SimdPath> paths = {SimdPath::scalar};
#if defined(__x86_64__)
  // __builtin_cpu_supports also checks that the operating system saves the registers
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) paths.push_back(SimdPath::avx2);
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw"))
    paths.push_back(SimdPath::avx512);
#endif
  return paths;
}

namespace {

SimdPath choosePath() {
  const std::vector<SimdPath> paths = availableSimdPaths();
  const char* asked = std::getenv("DEMCRETE_SIMD");
  if (asked == nullptr || *asked == '\0') return paths.back();
  for (SimdPath p : paths)
    if (name(p) == asked) return p;
  std::string allowed;
  for (SimdPath p : paths) allowed += (allowed.empty() ? "" : ", ") + std::string(name(p));
  std::fprintf(stderr, "demcrete: warning: DEMCRETE_SIMD=%s is not available here (%s); using %s\n",
               asked, allowed.c_str(), std::string(name(paths.back())).c_str());
  return paths.back();
}

}  // namespace

SimdPath activeSimdPath() {
  static const SimdPath path = choosePath();
  return path;
}

}  // namespace demcrete
