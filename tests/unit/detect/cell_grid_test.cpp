// pairsWithin against an all-pairs search: the same pairs, in (i, j) order, for clouds of
// several shapes and densities, polydisperse radii, and several factors and margins, on any
// thread count.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include "core/random.hpp"
#include "detect/cell_grid.hpp"

namespace demcrete {
namespace {

struct Cloud {
  std::vector<Vec3> position;
  std::vector<double> radius;
};

// n spheres uniform in [0, size], radii uniform in [rMin, rMax]
Cloud randomCloud(std::uint64_t seed, std::size_t n, Vec3 size, double rMin, double rMax) {
  Random random(seed);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.position.push_back(
        {random.uniform(0, size.x), random.uniform(0, size.y), random.uniform(0, size.z)});
    c.radius.push_back(random.uniform(rMin, rMax));
  }
  return c;
}

std::vector<IndexPair> allPairsWithin(const Cloud& c, double factor, double margin) {
  std::vector<IndexPair> pairs;
  for (std::size_t i = 0; i < c.position.size(); ++i)
    for (std::size_t j = i + 1; j < c.position.size(); ++j) {
      const double reach = factor * (c.radius[i] + c.radius[j]) + margin;
      if (squaredNorm(c.position[j] - c.position[i]) <= reach * reach)
        pairs.push_back({Index(i), Index(j)});
    }
  return pairs;
}

TEST(PairsWithin, SameAsAllPairs) {
  struct Case {
    std::size_t n;
    Vec3 size;
    double rMin, rMax, factor, margin;
  };
  const Case cases[] = {
      {600, {1, 1, 1}, 0.02, 0.04, 1.0, 0.0},        // dense, contacts only
      {600, {1, 1, 1}, 0.02, 0.04, 1.37, 0.0},       // the paper's link range
      {600, {1, 2, 1}, 0.01, 0.05, 1.0, 0.03},       // wide polydispersity, Verlet skin
      {400, {3, 0.2, 0.2}, 0.005, 0.02, 2.0, 0.01},  // elongated
      {300, {10, 10, 10}, 0.1, 0.2, 1.0, 0.0},       // sparse: few pairs
      {500, {0.3, 0.3, 0.3}, 0.02, 0.06, 1.0, 0.0},  // overlapping everywhere
      {200, {1, 1, 1}, 0.0, 0.0, 1.0, 0.15},         // points: margin only
  };
  std::uint64_t seed = 1;
  for (const Case& k : cases) {
    const Cloud c = randomCloud(seed++, k.n, k.size, k.rMin, k.rMax);
    const std::vector<IndexPair> expected = allPairsWithin(c, k.factor, k.margin);
    EXPECT_EQ(pairsWithin(c.position, c.radius, k.factor, k.margin), expected)
        << "n " << k.n << " factor " << k.factor << " margin " << k.margin;
    EXPECT_GT(expected.size(), 0u);
  }
}

TEST(PairsWithin, TheSamePairsOnAnyThreadCount) {
  // enough spheres for the search to split over the threads: each thread's run of the cell
  // order must give the pairs of an all-pairs search, in (i, j) order
  const Cloud c = randomCloud(11, 3000, {1, 0.5, 1}, 0.01, 0.02);
  const std::vector<IndexPair> expected = allPairsWithin(c, 1.0, 0.004);
  ASSERT_GT(expected.size(), 1000u);
  const int threads = omp_get_max_threads();
  for (int t : {1, 2, 3, 4}) {
    omp_set_num_threads(t);
    EXPECT_EQ(pairsWithin(c.position, c.radius, 1.0, 0.004), expected) << t << " threads";
  }
  omp_set_num_threads(threads);
}

TEST(PairsWithin, PairsAtExactlyTheReachAreIn) {
  const std::vector<Vec3> position = {{0, 0, 0}, {0.25, 0, 0}, {0.75, 0, 0}};
  const std::vector<double> radius = {0.125, 0.125, 0.125};
  EXPECT_EQ(pairsWithin(position, radius, 1.0, 0.0), (std::vector<IndexPair>{{0, 1}}));
  EXPECT_EQ(pairsWithin(position, radius, 2.0, 0.0), (std::vector<IndexPair>{{0, 1}, {1, 2}}));
}

TEST(PairsWithin, FewerThanTwoSpheres) {
  EXPECT_TRUE(pairsWithin({}, {}, 1.0, 0.0).empty());
  EXPECT_TRUE(pairsWithin({{0, 0, 0}}, {1.0}, 1.0, 0.0).empty());
}

// a cloud spread along a line over 1e6 sphere diameters (as a run that blew up leaves it):
// the grid stays within its cell budget and still finds exactly the neighbours
TEST(PairsWithin, LongThinCloud) {
  std::vector<Vec3> position;
  std::vector<double> radius;
  for (int i = 0; i < 2000; ++i) {
    position.push_back({i * 1.5e-3, 0, 0});
    radius.push_back(1e-3);
  }
  position.push_back({1e3, 0, 0});  // one far away: extent 1e3 m for R = 1 mm
  radius.push_back(1e-3);
  const std::vector<IndexPair> pairs = pairsWithin(position, radius, 1.0, 0.0);
  ASSERT_EQ(pairs.size(), 1999u);
  for (Index i = 0; i < 1999; ++i) EXPECT_EQ(pairs[i], (IndexPair{i, i + 1}));
}

TEST(PairsWithin, NonFinitePositionIsAClearError) {
  std::vector<Vec3> position{{0, 0, 0}, {std::nan(""), 0, 0}};
  std::vector<double> radius{1e-3, 1e-3};
  EXPECT_THROW(pairsWithin(position, radius, 1.0, 0.0), std::runtime_error);
}

}  // namespace
}  // namespace demcrete
