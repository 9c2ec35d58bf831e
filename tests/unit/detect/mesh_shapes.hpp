#pragma once
// Meshes of the mesh tests, built by hand: a flat square, a flat fan, a convex ridge, the
// inner corner of a box, a unit cube, a triangulated sphere.
#include <cmath>
#include <numbers>

#include "model/triangle_mesh.hpp"

namespace demcrete::test {

// the unit square in z = 0 as two triangles sharing the diagonal (0,0)-(1,1); normal +z
inline TriangleMesh flatSquare() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
}

// six triangles in z = 0 around vertex 0 at the origin, the others on the unit circle
inline TriangleMesh flatFan() {
  constexpr int sides = 6;
  TriangleMesh m;
  m.vertex.push_back({0, 0, 0});
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * std::numbers::pi * k / sides;
    m.vertex.push_back({std::cos(a), std::sin(a), 0});
  }
  for (int k = 0; k < sides; ++k)
    m.triangle.push_back({0, Index(1 + k), Index(1 + (k + 1) % sides)});
  return m;
}

// a convex ridge along y at x = z = 0: face A in z = 0 for x in [-1, 0] (normal +z) and face
// B in x = 0 for z in [-1, 0] (normal +x); the ridge is the edge (1, 2)
inline TriangleMesh convexRidge() {
  return {{{-1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 1, 0}, {0, 0, -1}, {0, 1, -1}},
          {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}}};
}

// the inner corner of a box at the origin: floor z = 0 (triangles 0, 1), wall x = 0
// (triangles 2, 3) and, with `threeWalls`, wall y = 0 (triangles 4, 5), each over [0, 1]^2
inline TriangleMesh innerCorner(bool threeWalls) {
  TriangleMesh m{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}},
                 {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}}};
  if (threeWalls) {
    m.triangle.push_back({0, 1, 6});
    m.triangle.push_back({0, 6, 4});
  }
  return m;
}

// the unit cube [0, 1]^3: vertex x + 2y + 4z at (x, y, z), 12 triangles, normals outward
inline TriangleMesh unitCube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertex.push_back({double(i & 1), double((i >> 1) & 1), double(i >> 2)});
  // each face's corners counter-clockwise seen from outside, split along its first diagonal
  const Index faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangle.push_back({f[0], f[1], f[2]});
    m.triangle.push_back({f[0], f[2], f[3]});
  }
  return m;
}

// a sphere of radius `radius` at the origin, `rings` bands of latitude and `sectors` of
// longitude: 2 sectors (rings - 1) triangles, closed, normals outward
inline TriangleMesh uvSphere(double radius, int rings, int sectors) {
  TriangleMesh m;
  m.vertex.push_back({0, 0, radius});  // north pole
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double theta = std::numbers::pi * i / rings, phi = 2 * std::numbers::pi * j / sectors;
      m.vertex.push_back({radius * std::sin(theta) * std::cos(phi),
                          radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta)});
    }
  m.vertex.push_back({0, 0, -radius});  // south pole
  const Index south = Index(m.vertex.size() - 1);
  auto at = [&](int i, int j) { return Index(1 + (i - 1) * sectors + (j % sectors)); };
  for (int j = 0; j < sectors; ++j) m.triangle.push_back({0, at(1, j), at(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.triangle.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangle.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  for (int j = 0; j < sectors; ++j)
    m.triangle.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  return m;
}

}  // namespace demcrete::test
