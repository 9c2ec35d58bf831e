#include "detect/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace demcrete {

std::vector<IndexPair> pairsWithin(const std::vector<Vec3>& position,
                                   const std::vector<double>& radius, double factor,
                                   double margin) {
  const std::size_t n = position.size();
  std::vector<IndexPair> pairs;
  if (n < 2) return pairs;

  // the grid: cells at least as large as the longest possible pair distance
  Vec3 lo = position[0], hi = position[0];
  double rMax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = position[i];
    if (!std::isfinite(p.x + p.y + p.z))
      throw std::runtime_error(
          "a sphere has a non-finite position: the motion became unstable (time step too "
          "large?)");
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    rMax = std::max(rMax, radius[i]);
  }
  // cells at least as large as the longest pair; no more cells than a few per sphere, so a
  // sparse cloud gets larger cells, never wrong ones
  const double maxCells = 8.0 * double(n) + 64.0;
  const Vec3 extent = hi - lo;
  double cell = std::max(2.0 * factor * rMax + margin, std::numeric_limits<double>::min());
  // in double first: e / cell may exceed what a long holds
  auto cellsAlong = [&](double e) { return static_cast<long>(std::min(e / cell, 1e15)) + 1; };
  auto cellsIn = [&]() {
    return double(cellsAlong(extent.x)) * double(cellsAlong(extent.y)) *
           double(cellsAlong(extent.z));
  };
  // a flat or thin cloud may still exceed the budget after one cube-root scaling
  while (cellsIn() > maxCells) cell *= std::max(1.25, std::cbrt(cellsIn() / maxCells));
  const long nx = cellsAlong(extent.x), ny = cellsAlong(extent.y), nz = cellsAlong(extent.z);
  auto coord = [&](double v, double origin, long count) {
    return std::clamp(static_cast<long>((v - origin) / cell), 0L, count - 1);
  };

  // counting sort of the spheres by cell
  std::vector<long> cellOf(n);
  std::vector<Index> start(static_cast<std::size_t>(nx * ny * nz) + 1, 0), sorted(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = position[i];
    cellOf[i] = (coord(p.x, lo.x, nx) * ny + coord(p.y, lo.y, ny)) * nz + coord(p.z, lo.z, nz);
    ++start[static_cast<std::size_t>(cellOf[i]) + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted[fill[static_cast<std::size_t>(cellOf[i])]++] = Index(i);
  }

  // each sphere against the spheres of higher index in the 27 cells around it
  std::vector<Index> partners;
  for (std::size_t i = 0; i < n; ++i) {
    const long c = cellOf[i];
    const long cx = c / (ny * nz), cy = (c / nz) % ny, cz = c % nz;
    partners.clear();
    for (long x = std::max(0L, cx - 1); x <= std::min(nx - 1, cx + 1); ++x)
      for (long y = std::max(0L, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
        for (long z = std::max(0L, cz - 1); z <= std::min(nz - 1, cz + 1); ++z) {
          const std::size_t cellIndex = static_cast<std::size_t>((x * ny + y) * nz + z);
          for (Index k = start[cellIndex]; k < start[cellIndex + 1]; ++k) {
            const Index j = sorted[k];
            if (j <= i) continue;
            const double reach = factor * (radius[i] + radius[j]) + margin;
            if (squaredNorm(position[j] - position[i]) <= reach * reach) partners.push_back(j);
          }
        }
    std::sort(partners.begin(), partners.end());
    for (Index j : partners) pairs.push_back({Index(i), j});
  }
  return pairs;
}

}  // namespace demcrete
