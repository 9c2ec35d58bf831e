// cylindricalMembrane: the staggered lattice on a cylinder's lateral surface (counts, node
// positions, outward triangles, unique sorted links that are the triangles' edges, the end
// rings in their caps' outward order) and its argument checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "setup/membrane_mesh.hpp"

namespace demcrete::test {
namespace {

constexpr double radius = 0.05, height = 0.1, spacing = 0.005, sheetStiffness = 2e5;
const Vec3 centre{0.3, -0.2, 0.7};

// a point's distance from the line through `centre` along `axis`, and its height on it
double distanceFromAxis(const Vec3& x, int axis) {
  Vec3 r = x - centre;
  component(r, axis) = 0;
  return norm(r);
}
double heightOf(const Vec3& x, int axis) { return component(x - centre, axis); }

TEST(MembraneMesh, LatticeFollowsTheSpacing) {
  const CylindricalLattice l = cylindricalLattice(radius, height, spacing);
  EXPECT_EQ(l.around, std::lround(2 * std::numbers::pi * radius / spacing));
  EXPECT_EQ(l.around, 63);
  EXPECT_DOUBLE_EQ(l.chord, 2 * radius * std::sin(std::numbers::pi / 63));
  // equilateral at the ideal spacing: the diagonal (pi / n apart, h0 up) equals the chord
  const double diagonal = std::hypot(2 * radius * std::sin(std::numbers::pi / 126), l.idealSpacing);
  EXPECT_NEAR(diagonal, l.chord, 1e-15);
  EXPECT_EQ(l.intervals, std::lround(height / l.idealSpacing));
  EXPECT_DOUBLE_EQ(l.ringSpacing * l.intervals, height);
  EXPECT_LE(std::abs(l.ringSpacing / l.idealSpacing - 1), 0.5 / l.intervals);
  // a tiny cylinder still gets a triangle of nodes and one interval
  const CylindricalLattice tiny = cylindricalLattice(1e-3, 1e-4, 1.0);
  EXPECT_EQ(tiny.around, 3);
  EXPECT_EQ(tiny.intervals, 1);
}

TEST(MembraneMesh, NodesTrianglesAndLinksOfTheStaggeredRings) {
  for (int axis = 0; axis < 3; ++axis) {
    const Membrane m = cylindricalMembrane(radius, height, axis, centre, spacing, sheetStiffness);
    const CylindricalLattice l = cylindricalLattice(radius, height, spacing);
    const std::size_t n = l.around, rings = l.intervals + 1;
    ASSERT_EQ(m.node.size(), n * rings);
    ASSERT_EQ(m.triangle.size(), 2 * n * l.intervals);
    // an open cylinder: V - E + F = 0
    ASSERT_EQ(m.edge.size(), m.node.size() + m.triangle.size());
    EXPECT_EQ(m.stiffness, sheetStiffness);

    // every node on the cylinder, at its ring's height, turned by half a spacing per ring
    for (std::size_t i = 0; i < m.node.size(); ++i) {
      const std::size_t j = i / n, k = i % n;
      EXPECT_NEAR(distanceFromAxis(m.node[i], axis), radius, 1e-15);
      EXPECT_NEAR(heightOf(m.node[i], axis), -0.5 * height + j * l.ringSpacing, 1e-15);
      const Vec3 r = m.node[i] - centre;
      const double angle = std::atan2(component(r, (axis + 2) % 3), component(r, (axis + 1) % 3));
      const double expected = (2.0 * k + j) * std::numbers::pi / n;
      EXPECT_NEAR(std::remainder(angle - expected, 2 * std::numbers::pi), 0, 1e-12);
    }

    // triangles outward: the normal points away from the axis and has positive area
    for (const auto& t : m.triangle) {
      const Vec3 normal = cross(m.node[t[1]] - m.node[t[0]], m.node[t[2]] - m.node[t[0]]);
      Vec3 outward = (m.node[t[0]] + m.node[t[1]] + m.node[t[2]]) * (1.0 / 3.0) - centre;
      component(outward, axis) = 0;
      EXPECT_GT(dot(normal, outward), 0.9 * norm(normal) * norm(outward));
    }

    // links: sorted, unique, a < b, exactly the triangles' edges, with their rest lengths
    EXPECT_TRUE(std::is_sorted(m.edge.begin(), m.edge.end()));
    EXPECT_EQ(std::adjacent_find(m.edge.begin(), m.edge.end()), m.edge.end());
    std::set<std::array<Index, 2>> fromTriangles;
    for (const auto& t : m.triangle)
      for (int e = 0; e < 3; ++e)
        fromTriangles.insert({std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])});
    const std::set<std::array<Index, 2>> links(m.edge.begin(), m.edge.end());
    EXPECT_EQ(links, fromTriangles);
    ASSERT_EQ(m.edgeRestLength.size(), m.edge.size());
    double shortest = 1e9, longest = 0;
    for (std::size_t e = 0; e < m.edge.size(); ++e) {
      EXPECT_LT(m.edge[e][0], m.edge[e][1]);
      EXPECT_EQ(m.edgeRestLength[e], norm(m.node[m.edge[e][1]] - m.node[m.edge[e][0]]));
      shortest = std::min(shortest, m.edgeRestLength[e]);
      longest = std::max(longest, m.edgeRestLength[e]);
    }
    // near-equilateral: every edge within 1 % of the chord
    EXPECT_NEAR(shortest / l.chord, 1, 0.01);
    EXPECT_NEAR(longest / l.chord, 1, 0.01);
    EXPECT_EQ(m.nodeRadius, 0.5 * shortest);
  }
}

TEST(MembraneMesh, EndRingsRunOutwardAboutTheirCaps) {
  const int axis = 1;
  const Membrane m = cylindricalMembrane(radius, height, axis, centre, spacing, sheetStiffness);
  const std::size_t n = cylindricalLattice(radius, height, spacing).around;
  for (int end = 0; end < 2; ++end) {
    const std::vector<Index>& ring = m.endRing[end];
    ASSERT_EQ(ring.size(), n);
    EXPECT_EQ(std::set<Index>(ring.begin(), ring.end()).size(), n);
    // the cap's outward normal: -axis at the low end, +axis at the high end
    const Vec3 outward = axisVector(axis) * (end == 0 ? -1.0 : 1.0);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& a = m.node[ring[k]];
      const Vec3& b = m.node[ring[(k + 1) % n]];
      EXPECT_NEAR(heightOf(a, axis), (end == 0 ? -0.5 : 0.5) * height, 1e-15);
      // consecutive nodes neighbours, counter-clockwise about the cap's outward normal
      EXPECT_GT(dot(cross(a - centre, b - centre), outward), 0);
      EXPECT_NEAR(norm(b - a), cylindricalLattice(radius, height, spacing).chord, 1e-15);
    }
  }
}

TEST(MembraneMesh, RefusesWhatIsNoCylinder) {
  EXPECT_THROW(cylindricalMembrane(0, height, 2, centre, spacing, sheetStiffness),
               std::invalid_argument);
  EXPECT_THROW(cylindricalMembrane(radius, -1, 2, centre, spacing, sheetStiffness),
               std::invalid_argument);
  EXPECT_THROW(cylindricalMembrane(radius, height, 3, centre, spacing, sheetStiffness),
               std::invalid_argument);
  EXPECT_THROW(cylindricalMembrane(radius, height, 2, centre, 0, sheetStiffness),
               std::invalid_argument);
  EXPECT_THROW(cylindricalMembrane(radius, height, 2, centre, spacing, 0), std::invalid_argument);
  EXPECT_THROW(cylindricalMembrane(radius, height, 2, centre, std::nan(""), sheetStiffness),
               std::invalid_argument);
}

}  // namespace
}  // namespace demcrete::test
