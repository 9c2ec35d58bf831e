#include "detect/spatial_order.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace demcrete {

namespace {

// spreads the low 21 bits of v so that two zero bits separate each
std::uint64_t spread(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

}  // namespace

std::vector<Index> mortonOrder(const Sample& sample) {
  const std::size_t n = sample.size();
  Vec3 lo = n ? sample.position[0] : Vec3{}, hi = lo;
  for (const Vec3& p : sample.position) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-300});
  constexpr double cells = double((1u << 21) - 1);  // 21 bits per axis
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = (cells / extent) * (sample.position[i] - lo);
    key[i] = spread(std::uint64_t(q.x)) | spread(std::uint64_t(q.y)) << 1 |
             spread(std::uint64_t(q.z)) << 2;
  }
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index(0));
  // ties (equal keys) keep the sample order: the result is deterministic
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return key[a] < key[b]; });
  return order;
}

Sample reordered(const Sample& sample, const std::vector<Index>& order) {
  Sample out;
  out.box = sample.box;
  out.shape = sample.shape;
  out.seed = sample.seed;
  out.position.reserve(order.size());
  out.radius.reserve(order.size());
  for (Index i : order) {
    out.position.push_back(sample.position[i]);
    out.radius.push_back(sample.radius[i]);
  }
  return out;
}

}  // namespace demcrete
