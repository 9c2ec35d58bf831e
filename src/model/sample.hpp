#pragma once
// Sample: a packing of spheres in a box, as generated and saved; every test of a campaign
// starts from the same one. Data only. [m]
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace demcrete {

struct Box {
  Vec3 lo, hi;  // opposite corners [m]
  Vec3 size() const { return hi - lo; }
  double volume() const {
    const Vec3 s = size();
    return s.x * s.y * s.z;
  }
};

struct Sample {
  Box box;
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::uint64_t seed = 0;  // the RNG seed that made it (0: imported)
  std::size_t size() const { return radius.size(); }
};

}  // namespace demcrete
