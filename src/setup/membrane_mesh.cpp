#include "setup/membrane_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace demcrete {

namespace {

void requirePositive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("membrane: the ") + what + " must be positive, not " +
                                std::to_string(value));
}

// the pair (a, b) with a < b
std::array<Index, 2> ordered(Index a, Index b) {
  return a < b ? std::array<Index, 2>{a, b} : std::array<Index, 2>{b, a};
}

}  // namespace

CylindricalLattice cylindricalLattice(double radius, double height, double spacing) {
  requirePositive(radius, "radius");
  requirePositive(height, "height");
  requirePositive(spacing, "node spacing");
  constexpr double pi = std::numbers::pi;
  CylindricalLattice lattice;
  lattice.around = std::max(3, static_cast<int>(std::lround(2.0 * pi * radius / spacing)));
  const double n = lattice.around;
  lattice.chord = 2.0 * radius * std::sin(pi / n);
  const double halfStagger = 2.0 * radius * std::sin(pi / (2.0 * n));
  lattice.idealSpacing = std::sqrt(lattice.chord * lattice.chord - halfStagger * halfStagger);
  lattice.intervals = std::max(1, static_cast<int>(std::lround(height / lattice.idealSpacing)));
  lattice.ringSpacing = height / lattice.intervals;
  return lattice;
}

double staggeredVolumeFactor(int around) {
  constexpr double pi = std::numbers::pi;
  const double n = around;
  return n * std::sin(pi / n) * (1.0 + 2.0 * std::cos(pi / n)) / (3.0 * pi);
}

Membrane cylindricalMembrane(double radius, double height, int axis, Vec3 centre, double spacing,
                             double stiffness) {
  if (axis < 0 || axis > 2)
    throw std::invalid_argument("membrane: the axis must be 0, 1 or 2, not " +
                                std::to_string(axis));
  requirePositive(stiffness, "stiffness");
  const CylindricalLattice lattice = cylindricalLattice(radius, height, spacing);
  const int n = lattice.around, m = lattice.intervals;
  constexpr double pi = std::numbers::pi;

  // a right-handed frame (e1, e2, axis): the two axes after `axis`, cyclically
  const Vec3 e1 = axisVector((axis + 1) % 3), e2 = axisVector((axis + 2) % 3);
  const Vec3 along = axisVector(axis);

  Membrane membrane;
  membrane.stiffness = stiffness;

  // nodes, ring by ring from the low end, each ring turned by half a spacing
  const auto id = [n](int ring, int k) { return static_cast<Index>(ring * n + (k % n)); };
  membrane.node.reserve(static_cast<std::size_t>(n) * (m + 1));
  for (int j = 0; j <= m; ++j) {
    const double z = -0.5 * height + j * lattice.ringSpacing;
    for (int k = 0; k < n; ++k) {
      const double angle = (2 * k + j) * pi / n;
      membrane.node.push_back(centre + radius * std::cos(angle) * e1 +
                              radius * std::sin(angle) * e2 + z * along);
    }
  }

  // triangles, band by band: up (b_k, b_k+1, t_k), then down (t_k, b_k+1, t_k+1)
  membrane.triangle.reserve(2 * static_cast<std::size_t>(n) * m);
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < n; ++k) {
      membrane.triangle.push_back({id(j, k), id(j, k + 1), id(j + 1, k)});
      membrane.triangle.push_back({id(j + 1, k), id(j, k + 1), id(j + 1, k + 1)});
    }

  // links: every triangle's edges, once each, sorted
  for (const auto& t : membrane.triangle)
    for (int e = 0; e < 3; ++e) membrane.edge.push_back(ordered(t[e], t[(e + 1) % 3]));
  std::sort(membrane.edge.begin(), membrane.edge.end());
  membrane.edge.erase(std::unique(membrane.edge.begin(), membrane.edge.end()), membrane.edge.end());
  membrane.edgeRestLength.reserve(membrane.edge.size());
  for (const auto& e : membrane.edge)
    membrane.edgeRestLength.push_back(norm(membrane.node[e[1]] - membrane.node[e[0]]));
  membrane.nodeRadius =
      0.5 * *std::min_element(membrane.edgeRestLength.begin(), membrane.edgeRestLength.end());

  // end rings: the low cap faces -axis (its ring runs clockwise about the axis), the high
  // cap +axis (counter-clockwise)
  for (int k = 0; k < n; ++k) {
    membrane.endRing[0].push_back(id(0, n - k));
    membrane.endRing[1].push_back(id(m, k));
  }
  return membrane;
}

}  // namespace demcrete
