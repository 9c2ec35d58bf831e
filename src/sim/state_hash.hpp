#pragma once
// A 64-bit FNV-1a hash of the particles' positions and spins: equal hashes mean bitwise
// equal states (used to show reproducibility across runs and thread counts).
#include <cstdint>
#include <cstring>

#include "model/particles.hpp"

namespace demcrete {

inline std::uint64_t stateHash(const Particles& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const Vec3* v : {&p.position[i], &p.spin[i]}) {
      add(v->x);
      add(v->y);
      add(v->z);
    }
  }
  return h;
}

}  // namespace demcrete
