#include "detect/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <exception>

#if defined(_OPENMP)
#include <omp.h>
#else
inline int omp_get_max_threads() { return 1; }
#endif

#include "core/parallel.hpp"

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

  // The search goes cell by cell over the spheres' positions and radii copied in cell order,
  // so that neighbouring spheres are searched one after the other from the same few runs of
  // memory; in index order, as the spheres of a packing are drawn, every search began with
  // cache misses. The cell order is cut into one run per thread; each sphere's partners
  // (higher indices) are kept sorted in its thread's buffer, then all are written out in index
  // order: the same pairs in the same order for any thread count.
  struct Entry {
    Vec3 position;
    double radius;
    Index index;
  };
  std::vector<Entry> inCells(n);
  for (std::size_t k = 0; k < n; ++k)
    inCells[k] = {position[sorted[k]], radius[sorted[k]], sorted[k]};
  // sphere i's partners: found[owner[i]][first[i]], count[i] of them
  std::vector<std::size_t> first(n);
  std::vector<Index> count(n);
  std::vector<int> owner(n);
  const int runs = long(n) >= minParallelItems ? std::max(1, omp_get_max_threads()) : 1;
  std::vector<std::vector<Index>> found(static_cast<std::size_t>(runs));
  // one run of the cell order
  auto search = [&](int run) {
    std::vector<Index>& mine = found[static_cast<std::size_t>(run)];
    const std::size_t from = n * std::size_t(run) / std::size_t(runs);
    const std::size_t to = n * std::size_t(run + 1) / std::size_t(runs);
    for (std::size_t k = from; k < to; ++k) {
      const Entry& me = inCells[k];
      const long c = cellOf[me.index];
      const long cx = c / (ny * nz), cy = (c / nz) % ny, cz = c % nz;
      const std::size_t begin = mine.size();
      for (long x = std::max(0L, cx - 1); x <= std::min(nx - 1, cx + 1); ++x)
        for (long y = std::max(0L, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
          for (long z = std::max(0L, cz - 1); z <= std::min(nz - 1, cz + 1); ++z) {
            const std::size_t cellIndex = static_cast<std::size_t>((x * ny + y) * nz + z);
            for (Index m = start[cellIndex]; m < start[cellIndex + 1]; ++m) {
              const Entry& e = inCells[m];
              if (e.index <= me.index) continue;
              const double reach = factor * (me.radius + e.radius) + margin;
              if (squaredNorm(e.position - me.position) <= reach * reach) mine.push_back(e.index);
            }
          }
      std::sort(mine.begin() + std::ptrdiff_t(begin), mine.end());
      first[me.index] = begin;
      count[me.index] = Index(mine.size() - begin);
      owner[me.index] = run;
    }
  };
  // an exception (std::bad_alloc) may not leave a parallel region: each run keeps its own
  std::vector<std::exception_ptr> failed(static_cast<std::size_t>(runs));
#pragma omp parallel for schedule(static, 1) num_threads(runs) if (runs > 1)
  for (int run = 0; run < runs; ++run) {
    try {
      search(run);
    } catch (...) {
      failed[static_cast<std::size_t>(run)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& f : failed)
    if (f) std::rethrow_exception(f);
  // the grid's arrays go before the pairs come (the peak memory of a large search)
  std::vector<long>().swap(cellOf);
  std::vector<Index>().swap(sorted);
  std::vector<Index>().swap(start);
  std::vector<Entry>().swap(inCells);
  std::size_t total = 0;
  for (const std::vector<Index>& f : found) total += f.size();
  pairs.reserve(total);
  for (std::size_t i = 0; i < n; ++i) {
    const Index* partner = found[static_cast<std::size_t>(owner[i])].data() + first[i];
    for (Index f = 0; f < count[i]; ++f) pairs.push_back({Index(i), partner[f]});
  }
  return pairs;
}

}  // namespace demcrete
