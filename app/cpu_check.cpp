// The release presets build for x86-64-v3 (CMakePresets.json). This check is compiled for
// the x86-64 baseline and runs before any static initializer of the program (constructor
// priority 101), so that on an older CPU demcrete says what it needs instead of dying on
// an illegal instruction.
#include <cstdio>
#include <cstdlib>

#if defined(__AVX2__)
namespace {

[[gnu::constructor(101), gnu::target("arch=x86-64")]] void requireX86_64_v3() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
      __builtin_cpu_supports("bmi2"))
    return;
  std::fputs(
      "demcrete: this build needs an x86-64-v3 CPU (AVX2, FMA, BMI2); on this one, build the "
      "portable preset: cmake --preset portable && cmake --build --preset portable\n",
      stderr);
  std::_Exit(1);
}

}  // namespace
#endif
