#include "detect/mesh_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "detect/mesh_contact.hpp"

namespace demcrete {

namespace {

// the bounding boxes are grown by this fraction of (reach + the largest coordinate) beyond
// the reach, so that rounding in the box and in the distance test never drops a triangle
// that the distance test keeps [-]
constexpr double binningMargin = 1e-9;
// no more cells than this many per triangle (plus a few): a sparse mesh gets larger cells
constexpr double cellsPerTriangle = 8.0;
constexpr double fewCells = 64.0;

}  // namespace

MeshGrid::MeshGrid(const TriangleMesh& mesh, double reach) : mesh_(&mesh), reach_(reach) {
  if (!(reach >= 0) || !std::isfinite(reach))
    throw std::invalid_argument("MeshGrid: the reach must be finite and non-negative");
  const std::size_t n = mesh.triangle.size();
  if (n == 0 || mesh.vertex.empty()) {
    start_.assign(1, 0);
    return;
  }

  // each triangle's box, grown by the reach and the rounding margin
  double largest = 0;
  for (const Vec3& v : mesh.vertex)
    largest = std::max({largest, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!std::isfinite(largest)) throw std::runtime_error("MeshGrid: a vertex is not finite");
  const double grow = reach + binningMargin * (reach + largest);
  std::vector<Vec3> boxLo(n), boxHi(n);
  double meanSize = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const auto& [i, j, k] = mesh.triangle[t];
    const Vec3 &a = mesh.vertex[i], &b = mesh.vertex[j], &c = mesh.vertex[k];
    boxLo[t] =
        Vec3{std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})} -
        Vec3{grow, grow, grow};
    boxHi[t] =
        Vec3{std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})} +
        Vec3{grow, grow, grow};
    const Vec3 size = boxHi[t] - boxLo[t];
    meanSize += std::max({size.x, size.y, size.z}) / double(n);
    lo_ = t == 0 ? boxLo[t]
                 : Vec3{std::min(lo_.x, boxLo[t].x), std::min(lo_.y, boxLo[t].y),
                        std::min(lo_.z, boxLo[t].z)};
    hi_ = t == 0 ? boxHi[t]
                 : Vec3{std::max(hi_.x, boxHi[t].x), std::max(hi_.y, boxHi[t].y),
                        std::max(hi_.z, boxHi[t].z)};
  }

  // cells about a grown triangle's size, so a triangle meets a few; within the cell budget
  cell_ = std::max(meanSize, std::numeric_limits<double>::min());
  const double maxCells = cellsPerTriangle * double(n) + fewCells;
  auto along = [&](double e) { return static_cast<long>(std::min(e / cell_, 1e15)) + 1; };
  auto cells = [&] {
    const Vec3 e = hi_ - lo_;
    return double(along(e.x)) * double(along(e.y)) * double(along(e.z));
  };
  while (cells() > maxCells) cell_ *= std::max(1.25, std::cbrt(cells() / maxCells));
  count_ = {along(hi_.x - lo_.x), along(hi_.y - lo_.y), along(hi_.z - lo_.z)};

  // two passes over the cells each box meets: count, then fill in triangle order
  start_.assign(static_cast<std::size_t>(count_[0] * count_[1] * count_[2]) + 1, 0);
  auto forCells = [&](std::size_t t, auto visit) {
    const long x0 = cellAlong(boxLo[t].x, 0), x1 = cellAlong(boxHi[t].x, 0);
    const long y0 = cellAlong(boxLo[t].y, 1), y1 = cellAlong(boxHi[t].y, 1);
    const long z0 = cellAlong(boxLo[t].z, 2), z1 = cellAlong(boxHi[t].z, 2);
    for (long x = x0; x <= x1; ++x)
      for (long y = y0; y <= y1; ++y)
        for (long z = z0; z <= z1; ++z)
          visit(static_cast<std::size_t>((x * count_[1] + y) * count_[2] + z));
  };
  for (std::size_t t = 0; t < n; ++t) forCells(t, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  triangles_.resize(start_.back());
  std::vector<Index> fill(start_.begin(), start_.end() - 1);
  for (std::size_t t = 0; t < n; ++t)
    forCells(t, [&](std::size_t c) { triangles_[fill[c]++] = Index(t); });
}

long MeshGrid::cellAlong(double v, int axis) const {
  return std::clamp(static_cast<long>((v - component(lo_, axis)) / cell_), 0L, count_[axis] - 1);
}

std::vector<SphereTriangle> MeshGrid::candidates(const std::vector<Vec3>& position,
                                                 const std::vector<double>& radius,
                                                 double skin) const {
  std::vector<SphereTriangle> found;
  if (triangles_.empty()) return found;
  for (std::size_t s = 0; s < position.size(); ++s) {
    const Vec3& p = position[s];
    if (!std::isfinite(p.x + p.y + p.z))
      throw std::runtime_error(
          "a sphere has a non-finite position: the motion became unstable (time step too "
          "large?)");
    if (radius[s] + skin > reach_)
      throw std::invalid_argument("MeshGrid: a sphere's radius + skin exceeds the grid's reach");
    // a centre outside the grid's box is beyond the reach of every triangle
    if (p.x < lo_.x || p.y < lo_.y || p.z < lo_.z || p.x > hi_.x || p.y > hi_.y || p.z > hi_.z)
      continue;
    const std::size_t c = static_cast<std::size_t>(
        (cellAlong(p.x, 0) * count_[1] + cellAlong(p.y, 1)) * count_[2] + cellAlong(p.z, 2));
    // the cell's triangles are in increasing id, each once
    for (Index k = start_[c]; k < start_[c + 1]; ++k) {
      const Index t = triangles_[k];
      if (distanceToTriangle(p, *mesh_, t) - radius[s] <= skin) found.push_back({Index(s), t});
    }
  }
  return found;
}

std::vector<SphereTriangle> sphereTriangleCandidates(const std::vector<Vec3>& position,
                                                     const std::vector<double>& radius,
                                                     const TriangleMesh& mesh, double skin) {
  double largest = 0;
  for (double r : radius) largest = std::max(largest, r);
  return MeshGrid(mesh, skin + largest).candidates(position, radius, skin);
}

std::vector<Vec3> placedVertices(const std::vector<Vec3>& local,
                                 const std::array<Vec3, 3>& rotationRows, const Vec3& translation) {
  std::vector<Vec3> world;
  world.reserve(local.size());
  for (const Vec3& v : local)
    world.push_back(
        Vec3{dot(rotationRows[0], v), dot(rotationRows[1], v), dot(rotationRows[2], v)} +
        translation);
  return world;
}

}  // namespace demcrete
