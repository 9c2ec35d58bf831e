#include "record/body_polydata.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "record/mesh_polydata.hpp"

namespace demcrete {

namespace {

// a grid of (rows + 1) x (columns + 1) points, point(i, j), as two triangles per quad
TriangleMesh quadGrid(int rows, int columns, const auto& point) {
  TriangleMesh m;
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j <= columns; ++j) m.vertex.push_back(point(i, j));
  auto id = [&](int i, int j) { return Index(i * (columns + 1) + j); };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      m.triangle.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangle.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// the half extent of the box seen along direction d
double halfSpan(const Box& extent, const Vec3& d) {
  const Vec3 size = extent.hi - extent.lo;
  return 0.5 * (std::abs(d.x) * size.x + std::abs(d.y) * size.y + std::abs(d.z) * size.z);
}

}  // namespace

TriangleMesh analyticBodyTriangles(const Body& b, const Box& extent, int facets) {
  const Vec3 u = anyPerpendicular(b.normal), v = cross(b.normal, u);
  const double pi = std::numbers::pi;
  switch (b.shape) {
    case BodyShape::plane: {
      // a square about the body's point, as wide as the specimen's diagonal
      const double half = 0.5 * norm(extent.hi - extent.lo);
      return quadGrid(1, 1, [&](int i, int j) {
        return b.position + (half * (2 * i - 1)) * u + (half * (2 * j - 1)) * v;
      });
    }
    case BodyShape::cylinder: {
      const double half = b.length > 0 ? 0.5 * b.length : halfSpan(extent, b.normal);
      return quadGrid(1, facets, [&](int i, int j) {
        const double a = 2 * pi * j / facets;
        return b.position + (half * (2 * i - 1)) * b.normal +
               b.radius * (std::cos(a) * u + std::sin(a) * v);
      });
    }
    case BodyShape::sphere: {
      const int parallels = std::max(2, facets / 2);
      return quadGrid(parallels, facets, [&](int i, int j) {
        const double polar = pi * i / parallels, a = 2 * pi * j / facets;
        return b.position + b.radius * (std::cos(polar) * b.normal +
                                        std::sin(polar) * (std::cos(a) * u + std::sin(a) * v));
      });
    }
    case BodyShape::projectile: {
      // rings from the tip back: the nose in `facets / 2` rings (a flat nose: its face's
      // rim), the shank's end; a fan closes the tip and the tail, so that no triangle is
      // degenerate
      std::vector<std::pair<double, double>> ring;  // (u, rho)
      const int rings = b.nose.length > 0 ? std::max(2, facets / 2) : 0;
      for (int i = 1; i <= rings; ++i) {
        const double at = b.nose.length * i / rings;
        ring.emplace_back(at, projectileSection(b.nose, b.radius, b.length, at));
      }
      if (rings == 0) ring.emplace_back(0.0, b.radius);
      ring.emplace_back(b.nose.length + b.length, b.radius);
      const Vec3 tip = b.position + b.nose.tipDistance * b.normal;
      TriangleMesh m;
      m.vertex.push_back(tip);
      for (const auto& [at, rho] : ring)
        for (int j = 0; j < facets; ++j) {
          const double angle = 2 * pi * j / facets;
          m.vertex.push_back(tip - at * b.normal +
                             rho * (std::cos(angle) * u + std::sin(angle) * v));
        }
      m.vertex.push_back(tip - (b.nose.length + b.length) * b.normal);
      const Index tail = Index(m.vertex.size() - 1);
      auto id = [&](std::size_t i, int j) { return Index(1 + i * facets + (j % facets)); };
      // each triangle's normal points out of the projectile
      for (int j = 0; j < facets; ++j) m.triangle.push_back({0, id(0, j), id(0, j + 1)});
      for (std::size_t i = 0; i + 1 < ring.size(); ++i)
        for (int j = 0; j < facets; ++j) {
          m.triangle.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
          m.triangle.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        }
      for (int j = 0; j < facets; ++j)
        m.triangle.push_back({tail, id(ring.size() - 1, j + 1), id(ring.size() - 1, j)});
      return m;
    }
    case BodyShape::mesh:
    case BodyShape::membrane: break;
  }
  return {};
}

VtkPolyData analyticBodyPolyData(const Body& body, const Box& extent) {
  const TriangleMesh m = analyticBodyTriangles(body, extent);
  return meshPolyData(m, std::vector<Vec3>(m.triangle.size(), body.force));
}

}  // namespace demcrete
