#include "detect/membrane_detection.hpp"

#include <algorithm>
#include <cmath>

#include "detect/body_detection.hpp"

namespace demcrete {

namespace {

// the nodes binned in cubic cells of side `cell` over their bounding box
struct NodeGrid {
  Vec3 lo;
  double cell = 0;
  std::array<long, 3> count{1, 1, 1};
  std::vector<Index> offsets, nodes;  // CSR: the nodes of each cell, in increasing id

  long coordinate(double x, double origin, int axis) const {
    return std::clamp(long(std::floor((x - origin) / cell)), 0L, count[axis] - 1);
  }
  long cellOf(const Vec3& x) const {
    return (coordinate(x.z, lo.z, 2) * count[1] + coordinate(x.y, lo.y, 1)) * count[0] +
           coordinate(x.x, lo.x, 0);
  }
};

NodeGrid binNodes(const std::vector<Vec3>& nodes, double cell) {
  NodeGrid g;
  g.cell = cell;
  Vec3 hi = nodes.front();
  g.lo = nodes.front();
  for (const Vec3& y : nodes) {
    g.lo = {std::min(g.lo.x, y.x), std::min(g.lo.y, y.y), std::min(g.lo.z, y.z)};
    hi = {std::max(hi.x, y.x), std::max(hi.y, y.y), std::max(hi.z, y.z)};
  }
  const Vec3 extent = hi - g.lo;
  g.count = {long(extent.x / cell) + 1, long(extent.y / cell) + 1, long(extent.z / cell) + 1};
  const std::size_t cells = std::size_t(g.count[0] * g.count[1] * g.count[2]);
  g.offsets.assign(cells + 1, 0);
  for (const Vec3& y : nodes) ++g.offsets[std::size_t(g.cellOf(y)) + 1];
  for (std::size_t c = 0; c < cells; ++c) g.offsets[c + 1] += g.offsets[c];
  g.nodes.resize(nodes.size());
  std::vector<Index> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (Index j = 0; j < nodes.size(); ++j) g.nodes[fill[std::size_t(g.cellOf(nodes[j]))]++] = j;
  return g;
}

}  // namespace

std::vector<IndexPair> sphereNodePairs(const Particles& particles, const std::vector<Vec3>& nodes,
                                       double nodeRadius, double skin, Index begin, Index end) {
  std::vector<IndexPair> pairs;
  if (nodes.empty() || particles.size() == 0) return pairs;
  const double largest = *std::max_element(particles.radius.begin(), particles.radius.end());
  // a cell as wide as the farthest reach: only the 27 cells around a sphere's can hold its
  // candidates
  const NodeGrid g = binNodes(nodes, largest + nodeRadius + skin);
  std::vector<Index> near;
  for (Index i = begin; i < std::min<std::size_t>(end, particles.size()); ++i) {
    const Vec3& x = particles.position[i];
    const double reach = particles.radius[i] + nodeRadius + skin;
    const long cx = long(std::floor((x.x - g.lo.x) / g.cell)),
               cy = long(std::floor((x.y - g.lo.y) / g.cell)),
               cz = long(std::floor((x.z - g.lo.z) / g.cell));
    near.clear();
    for (long z = std::max(0L, cz - 1); z <= std::min(g.count[2] - 1, cz + 1); ++z)
      for (long y = std::max(0L, cy - 1); y <= std::min(g.count[1] - 1, cy + 1); ++y)
        for (long xx = std::max(0L, cx - 1); xx <= std::min(g.count[0] - 1, cx + 1); ++xx) {
          const std::size_t c = std::size_t((z * g.count[1] + y) * g.count[0] + xx);
          for (Index e = g.offsets[c]; e < g.offsets[c + 1]; ++e) {
            const Index j = g.nodes[e];
            if (squaredNorm(nodes[j] - x) <= reach * reach) near.push_back(j);
          }
        }
    std::sort(near.begin(), near.end());
    for (const Index j : near) pairs.push_back({i, j});
  }
  return pairs;
}

void rebuildMembraneContacts(const Particles& particles, double skin, MembraneBoundary& m,
                             Index begin, Index end) {
  const std::vector<IndexPair> pairs =
      sphereNodePairs(particles, m.position, m.membrane.nodeRadius, skin, begin, end);
  MembraneContacts next;
  std::size_t c = 0;  // cursor in the old list, sorted like the new one
  const MembraneContacts& old = m.contacts;
  for (const IndexPair& p : pairs) {
    while (c < old.size() && IndexPair{old.a[c], old.b[c]} < p) ++c;
    const bool known = c < old.size() && old.a[c] == p.a && old.b[c] == p.b;
    next.a.push_back(p.a);
    next.b.push_back(p.b);
    next.state.push_back(known ? old.state[c] : TangentialState{});
  }
  next.results.resize(next.size());
  next.incidence = bodyIncidence(particles.size(), next.a);
  m.contacts = std::move(next);
  m.positionAtBuild = m.position;
}

double membraneMoved(const MembraneBoundary& m) {
  if (m.positionAtBuild.size() != m.position.size()) return INFINITY;
  double moved2 = 0;
  for (std::size_t j = 0; j < m.position.size(); ++j)
    moved2 = std::max(moved2, squaredNorm(m.position[j] - m.positionAtBuild[j]));
  return std::sqrt(moved2);
}

}  // namespace demcrete
