#pragma once
// Small samples for time-loop tests: jittered cubic lattices, and a material that stays
// elastic (strengths and the compaction strain out of reach).
#include <cstdint>

#include "model/material.hpp"
#include "model/sample.hpp"

namespace demcrete::test {

// n^3 spheres of radius r (1 +- jitter), spacing s, positions jittered by +- jitter s
inline Sample lattice(int n, double r = 1e-3, double spacing = 2.05e-3, double jitter = 0.05,
                      std::uint64_t seed = 7) {
  Sample s;
  std::uint64_t state = seed;
  auto uniform = [&]() {  // splitmix64 -> [-1, 1)
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-52 - 1.0;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        s.position.push_back({(i + jitter * uniform()) * spacing,
                              (j + jitter * uniform()) * spacing,
                              (k + jitter * uniform()) * spacing});
        s.radius.push_back(r * (1.0 + jitter * uniform()));
      }
  s.box = {{-spacing, -spacing, -spacing}, {n * spacing, n * spacing, n * spacing}};
  s.seed = seed;
  return s;
}

inline Material elasticMaterial() {
  Material m;
  m.tensile_strength = 1e15;
  m.cohesion = 1e15;
  m.eps_max = 0.5;
  m.rolling_plasticity = 1e6;
  m.damping = 0.0;
  m.interaction_range = 1.5;
  return m;
}

}  // namespace demcrete::test
