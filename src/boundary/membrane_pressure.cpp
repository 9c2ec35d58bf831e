#include "boundary/membrane_pressure.hpp"

namespace demcrete {

void addPressureForces(const Membrane& membrane, std::span<const Vec3> position, double p,
                       std::span<Vec3> force) {
  for (const auto& t : membrane.triangle) {
    const Vec3 third =
        trianglePressureForce(p, position[t[0]], position[t[1]], position[t[2]]) * (1.0 / 3.0);
    for (const Index node : t) force[node] += third;
  }
}

Vec3 ringCentroid(const Membrane& membrane, int end, std::span<const Vec3> position) {
  const std::vector<Index>& ring = membrane.endRing[end];
  Vec3 sum;
  for (const Index node : ring) sum += position[node];
  return sum * (1.0 / static_cast<double>(ring.size()));
}

std::vector<std::array<Vec3, 3>> endCapTriangles(const Membrane& membrane,
                                                 std::span<const Vec3> position) {
  std::vector<std::array<Vec3, 3>> caps;
  for (int end = 0; end < 2; ++end) {
    const std::vector<Index>& ring = membrane.endRing[end];
    const Vec3 centroid = ringCentroid(membrane, end, position);
    for (std::size_t k = 0; k < ring.size(); ++k)
      caps.push_back({centroid, position[ring[k]], position[ring[(k + 1) % ring.size()]]});
  }
  return caps;
}

double enclosedVolume(const Membrane& membrane, std::span<const Vec3> position) {
  const Vec3 origin =
      (ringCentroid(membrane, 0, position) + ringCentroid(membrane, 1, position)) * 0.5;
  const auto tripleProduct = [&origin](const Vec3& x1, const Vec3& x2, const Vec3& x3) {
    return dot(x1 - origin, cross(x2 - origin, x3 - origin));
  };
  double sum = 0;
  for (const auto& t : membrane.triangle)
    sum += tripleProduct(position[t[0]], position[t[1]], position[t[2]]);
  for (const auto& cap : endCapTriangles(membrane, position))
    sum += tripleProduct(cap[0], cap[1], cap[2]);
  return sum / 6.0;
}

}  // namespace demcrete
