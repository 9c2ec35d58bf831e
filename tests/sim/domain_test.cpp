// A rank's part of a run (sim/domain.hpp) in one process: the gid split, the halo's spheres
// against every pair within its width, the dissipation counted by the rank of sphere a
// only, and the exact reductions of one rank (core/ranks.hpp). The runs on several ranks
// are ctest cli.ranks (tests/regression/ranks_cli.sh).
#include <algorithm>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "core/ranks.hpp"
#include "laws/contact_law.hpp"
#include "model/link_states.hpp"
#include "sim/domain.hpp"
#include "sim/interaction_loop.hpp"

namespace demcrete {
namespace {

TEST(Domain, TheSplitIsRunsOfGidsOfEqualSize) {
  for (const int ranks : {1, 2, 3, 4, 7}) {
    const std::vector<std::uint32_t> first = evenSplit(1000, ranks);
    ASSERT_EQ(first.size(), std::size_t(ranks) + 1);
    EXPECT_EQ(first.front(), 0u);
    EXPECT_EQ(first.back(), 1000u);
    for (int r = 0; r < ranks; ++r) {
      // whole blocks of the damping's sums, but the last run's end
      EXPECT_EQ(first[std::size_t(r)] % linkBlockSize, 0u);
      const std::uint32_t n = first[std::size_t(r) + 1] - first[std::size_t(r)];
      EXPECT_GE(n + linkBlockSize, 1000u / std::uint32_t(ranks));
      EXPECT_LE(n, 1000u / std::uint32_t(ranks) + linkBlockSize);
    }
    Domain d;
    d.firstGid = first;
    for (std::uint32_t g = 0; g < 1000; ++g) {
      const int r = d.ownerOf(g);
      EXPECT_TRUE(g >= first[std::size_t(r)] && g < first[std::size_t(r) + 1]) << g;
    }
  }
}

// every sphere within the halo of an own sphere is local, the own ones are, all in gid order
TEST(Domain, TheHaloHoldsEveryPartnerWithinItsWidth) {
  Random random(5);
  std::vector<Vec3> x(2000);
  for (Vec3& p : x) p = {random.uniform(0, 1), random.uniform(0, 2), random.uniform(0, 1)};
  // in slabs along y, as a space-filling curve would split them
  std::sort(x.begin(), x.end(), [](const Vec3& a, const Vec3& b) { return a.y < b.y; });
  const std::vector<std::uint32_t> first = evenSplit(x.size(), 4);
  const double halo = 0.08;
  for (int rank = 0; rank < 4; ++rank) {
    const std::vector<std::uint32_t> local = localSpheres(x, first, rank, halo);
    EXPECT_TRUE(std::is_sorted(local.begin(), local.end()));
    EXPECT_LT(local.size(), x.size());  // a halo, not everything
    auto has = [&](std::uint32_t g) { return std::binary_search(local.begin(), local.end(), g); };
    for (std::uint32_t i = first[std::size_t(rank)]; i < first[std::size_t(rank) + 1]; ++i) {
      EXPECT_TRUE(has(i));
      for (std::uint32_t j = 0; j < x.size(); ++j)
        if (norm(x[j] - x[i]) <= halo) {
          EXPECT_TRUE(has(j)) << i << " " << j;
        }
    }
  }
}

// a contact whose sphere a is below countedFrom is evaluated (its forces are the rank's
// spheres' too) but its dissipation is another rank's
TEST(Domain, AnInteractionsDissipationIsCountedByTheRankOfItsSphereA) {
  Particles p;
  for (int i = 0; i < 4; ++i) {
    p.position.push_back({0.0019 * (i % 2), 0.01 * (i / 2), 0});  // two pairs, the same
    p.velocity.push_back({0, 0, i % 2 ? 1.0 : -1.0});
    p.spin.push_back({});
    p.force.push_back({});
    p.torque.push_back({});
    p.radius.push_back(0.001);
  }
  Contacts list;
  list.a = {0, 2};
  list.b = {1, 3};
  list.state.resize(2);
  list.results.resize(2);
  ContactLaw law;
  law.stiffness = {3e10 * 1.4, 0.3, 0.1};
  law.tanPhi = 0.2;
  const double dt = 1e-4;  // sliding at once: the friction dissipates
  DissipationSums all, mine;
  Contacts again = list;
  evaluatePairs(list, law, p, dt, &all);
  evaluatePairs(again, law, p, dt, &mine, 2);
  ASSERT_GT(all.friction.value(), 0);
  EXPECT_EQ(list.results.forceOnB, again.results.forceOnB);  // both evaluated
  // the second pair's alone: half of the two equal ones
  EXPECT_EQ(mine.friction.value(), 0.5 * all.friction.value());
}

TEST(Ranks, OneRankKeepsItsOwnValues) {
  const Ranks& one = Ranks::self();
  EXPECT_EQ(one.size(), 1);
  EXPECT_TRUE(one.root());
  std::array<ExactSum, 2> sums;
  sums[0].add(0.1);
  sums[1].add(-3.0);
  const std::array<ExactSum, 2> before = sums;
  one.sum(sums);
  EXPECT_EQ(sums[0], before[0]);
  EXPECT_EQ(sums[1], before[1]);
  EXPECT_EQ(one.sum(std::int64_t(7)), 7);
  EXPECT_EQ(one.max(2.5), 2.5);
  EXPECT_EQ(one.min(-1.5), -1.5);
  EXPECT_EQ(one.exchange({"abc"}), std::vector<std::string>{"abc"});
  std::string gathered;
  one.gatherToRoot("pieces", [&](std::string_view s) { gathered += s; });
  EXPECT_EQ(gathered, "pieces");
}

}  // namespace
}  // namespace demcrete
