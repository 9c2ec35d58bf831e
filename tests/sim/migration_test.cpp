// Migration and rebalancing (sim/migration.hpp) in one process: a migration to the split it
// has gives back every field of every sphere, link, contact and body contact (their records'
// round trip), the work's weights are counted as documented, and values kept per own
// sphere stay. The runs on several ranks, with forced rebalances and resumes on another
// rank count, are ctest cli.ranks (tests/regression/ranks_cli.sh).
#include <gtest/gtest.h>

#include "core/random.hpp"
#include "sim/migration.hpp"

namespace demcrete {
namespace {

struct State {
  Domain domain;
  Particles particles;
  Links links;
  Contacts contacts;
  BodyContacts bodyContacts;
  std::vector<std::uint32_t> perSphere;
};

// 24 spheres, links (a, a + 1) with states of their own, contacts (a, a + 2), two body
// contacts per third sphere, every field set from a seeded generator
State someState() {
  Random random(11);
  auto value = [&] { return random.uniform(-1, 1); };
  auto vec = [&] { return Vec3{value(), value(), value()}; };
  State s;
  const std::uint32_t n = 24;
  s.domain.firstGid = {0, n};
  for (std::uint32_t i = 0; i < n; ++i) {
    s.domain.gid.push_back(i);
    Particles& p = s.particles;
    p.position.push_back(vec());
    p.velocity.push_back(vec());
    p.spin.push_back(vec());
    p.force.push_back(vec());
    p.torque.push_back(vec());
    p.radius.push_back(1 + value());
    p.mass.push_back(2 + value());
    p.inertia.push_back(3 + value());
    p.densityScale.push_back(1 + value() * value());
    p.sampleIndex.push_back(n - i);
    p.heldBy.push_back(std::int8_t(i % 3) - 1);
    s.perSphere.push_back(i % 5);
  }
  s.domain.ownedEnd = n;
  for (Index a = 0; a + 1 < n; ++a) {
    s.links.a.push_back(a);
    s.links.b.push_back(a + 1);
  }
  s.links.state.resize(s.links.size());
  s.links.results.resize(s.links.size());
  for (std::size_t k = 0; k < s.links.size(); ++k) {
    LinkState state;
    state.normal = {value(), value(), value(), value(), value(), value()};
    state.tangential = {vec(), vec(), value(), vec()};
    state.broken = k % 4 == 0;
    s.links.state.set(k, state);
    s.links.results.normalForce[k] = value();
    s.links.results.state[k] = allInteractionStates[k % allInteractionStates.size()];
  }
  auto fill = [&](auto& list) {
    list.results.resize(list.size());
    for (std::size_t k = 0; k < list.size(); ++k) {
      list.state.push_back({vec(), vec(), value(), vec()});
      list.results.forceOnB[k] = vec();
      list.results.torqueOnA[k] = vec();
      list.results.torqueOnB[k] = vec();
      list.results.normalForce[k] = value();
      list.results.state[k] = allInteractionStates[k % allInteractionStates.size()];
    }
  };
  for (Index a = 0; a + 2 < n; a += 2) {
    s.contacts.a.push_back(a);
    s.contacts.b.push_back(a + 2);
  }
  fill(s.contacts);
  for (Index a = 0; a < n; a += 3)
    for (Index body = 0; body < 2; ++body) {
      s.bodyContacts.a.push_back(a);
      s.bodyContacts.b.push_back(body);
      s.bodyContacts.feature.push_back(7 * body);
    }
  fill(s.bodyContacts);
  return s;
}

template <class List>
void expectSamePairs(const List& x, const List& y) {
  EXPECT_EQ(x.a, y.a);
  EXPECT_EQ(x.b, y.b);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_EQ(x.state[k].shear, y.state[k].shear);
    EXPECT_EQ(x.state[k].bending, y.state[k].bending);
    EXPECT_EQ(x.state[k].twisting, y.state[k].twisting);
    EXPECT_EQ(x.state[k].normal, y.state[k].normal);
  }
  EXPECT_EQ(x.results.forceOnB, y.results.forceOnB);
  EXPECT_EQ(x.results.torqueOnA, y.results.torqueOnA);
  EXPECT_EQ(x.results.torqueOnB, y.results.torqueOnB);
  EXPECT_EQ(x.results.normalForce, y.results.normalForce);
  EXPECT_EQ(x.results.state, y.results.state);
}

TEST(Migration, ToItsOwnSplitEveryFieldComesBack) {
  const State before = someState();
  State s = someState();
  EXPECT_EQ(migrate(s.domain, s.domain.firstGid, s.particles, s.links, s.contacts, s.bodyContacts,
                    s.perSphere),
            0u);
  const Particles &p = s.particles, &q = before.particles;
  EXPECT_EQ(p.position, q.position);
  EXPECT_EQ(p.velocity, q.velocity);
  EXPECT_EQ(p.spin, q.spin);
  EXPECT_EQ(p.force, q.force);
  EXPECT_EQ(p.torque, q.torque);
  EXPECT_EQ(p.radius, q.radius);
  EXPECT_EQ(p.mass, q.mass);
  EXPECT_EQ(p.inertia, q.inertia);
  EXPECT_EQ(p.densityScale, q.densityScale);
  EXPECT_EQ(p.sampleIndex, q.sampleIndex);
  EXPECT_EQ(p.heldBy, q.heldBy);
  EXPECT_EQ(s.perSphere, before.perSphere);
  EXPECT_EQ(s.domain.gid, before.domain.gid);
  EXPECT_EQ(s.domain.ownedBegin, 0u);
  EXPECT_EQ(s.domain.ownedEnd, 24u);
  EXPECT_EQ(s.links.a, before.links.a);
  EXPECT_EQ(s.links.b, before.links.b);
  for (std::size_t k = 0; k < s.links.size(); ++k) {
    const LinkState x = s.links.state.get(k), y = before.links.state.get(k);
    EXPECT_EQ(x.normal.dEq, y.normal.dEq);
    EXPECT_EQ(x.normal.peakOpening, y.normal.peakOpening);
    EXPECT_EQ(x.tangential.shear, y.tangential.shear);
    EXPECT_EQ(x.tangential.normal, y.tangential.normal);
    EXPECT_EQ(x.broken, y.broken) << k;
  }
  EXPECT_EQ(s.links.results.normalForce, before.links.results.normalForce);
  EXPECT_EQ(s.links.results.state, before.links.results.state);
  expectSamePairs(s.contacts, before.contacts);
  expectSamePairs(s.bodyContacts, before.bodyContacts);
  EXPECT_EQ(s.bodyContacts.feature, before.bodyContacts.feature);
  // the incidences are built again: sphere 2 is b of contact 0 and a of contact 1
  const Incidence& in = s.contacts.incidence;
  ASSERT_EQ(in.offsets.size(), 25u);
  EXPECT_EQ(
      std::vector<Index>(in.entries.begin() + in.offsets[2], in.entries.begin() + in.offsets[3]),
      (std::vector<Index>{2 * 0 + 1, 2 * 1 + 0}));
  EXPECT_EQ(s.bodyContacts.incidence.offsets.size(), 25u);
}

// one per sphere and one per end of an interaction on it: 24 + 2 (23 links + 11 contacts)
TEST(Migration, ARanksWorkIsItsSpheresAndTheEndsOfTheirInteractions) {
  const State s = someState();
  EXPECT_EQ(rankWork(s.domain, s.links, s.contacts), 24u + 2 * (23 + 11));
  EXPECT_EQ(workImbalance(s.domain, s.links, s.contacts), 1.0);
  EXPECT_EQ(balancedSplit(s.domain, s.links, s.contacts), (std::vector<std::uint32_t>{0, 24}));
}

TEST(Migration, OwnValuesStayWithTheirSpheres) {
  const std::vector<double> mine{1.5, -2.0, 3.25};
  EXPECT_EQ(moveOwnValues(Ranks::self(), {0, 3}, {0, 3}, mine), mine);
  EXPECT_THROW(moveOwnValues(Ranks::self(), {0, 3}, {0, 4}, mine), std::logic_error);
}

}  // namespace
}  // namespace demcrete
