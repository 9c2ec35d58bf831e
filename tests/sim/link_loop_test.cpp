// The link loop in lanes (sim/link_loop.hpp) against the scalar law (evaluatePairs): for
// links on every branch (linear, envelope, unloading line, tension, softening, rupture,
// capped shear and moment, broken, first step), every result and every state field must
// have the same bits, over several steps, for each shear-failure mode and unloading rule.
#include <bit>
#include <cstdint>

#include <gtest/gtest.h>

#include "core/lanes.hpp"
#include "laws/material_laws.hpp"
#include "sim/interaction_loop.hpp"
#include "sim/link_loop.hpp"

namespace demcrete::test {
namespace {

struct Random {
  std::uint64_t state;
  double operator()() {  // in [-1, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * 0x1.0p-52 - 1.0;
  }
  Vec3 vector(double scale) { return {scale * (*this)(), scale * (*this)(), scale * (*this)()}; }
};

constexpr double radius = 1e-3;  // [m]

// spheres in pairs: link k joins spheres 2k and 2k + 1, at a distance the branch asks for
struct LinkSet {
  Particles particles;
  Links links;
};

LinkSet linkSet(const LinkLaw& law, std::size_t n, std::uint64_t seed, bool commonOnly) {
  Random u{seed};
  LinkSet set;
  Particles& p = set.particles;
  const double epsMax = law.normalLaw.envelope.epsMax;
  for (std::size_t k = 0; k < n; ++k) {
    const double ra = radius * (1 + 0.3 * u()), rb = radius * (1 + 0.3 * u());
    const Vec3 centre = u.vector(0.05);
    Vec3 dir = u.vector(1.0);
    dir = (1.0 / norm(dir)) * dir;
    const double dEq = (ra + rb) * (1 + 0.2 * u());
    const PairConstants c = pairConstants(law.stiffness, ra, rb);
    const double uPeak = law.normalLaw.tensileStrength * c.area / c.kn;

    // the pre-history of the link, then the distance of this step
    LinkState s = LinkLaw::newState(dEq);
    double distance = dEq;
    // rupture and broken links are rarer, so that most groups of links run in lanes
    int branch = int(k % 10);
    if (branch == 5 && (commonOnly || k % 40 != 5)) branch = 4;
    if (branch == 6 && (commonOnly || k % 40 != 6)) branch = 7;
    auto load = [&](double d) { law.normalLaw(d, c.kn, c.area, s.normal); };
    switch (branch) {
      case 0:  // linear compression
        distance = dEq * (1 - 0.5 * epsMax * (1 + u()));
        break;
      case 1:  // loading on the compaction envelope
        distance = dEq * (1 - epsMax * (3 + u()));
        break;
      case 2:  // on the unloading line
        load(dEq * (1 - 4 * epsMax));
        distance = dEq * (1 - 3 * epsMax);
        break;
      case 3:  // tension before the peak
        distance = dEq + 0.5 * uPeak * (1 + u());
        break;
      case 4:  // softening
        load(dEq + 2 * uPeak);
        distance = dEq + (1.5 + u()) * uPeak;
        break;
      case 5:  // rupture
        distance = dEq + uPeak * (law.normalLaw.softening + 2);
        break;
      case 6:  // broken
        s.broken = true;
        distance = dEq * (1 - epsMax * u());
        break;
      case 8:  // deep on the envelope (tangent above 1), then back on the unloading line
        load(dEq * (1 - 0.08));
        distance = dEq * (1 - 0.075);
        break;
      case 9:  // softened in tension, then compressed again
        load(dEq + 2 * uPeak);
        distance = dEq * (1 - 0.5 * epsMax);
        break;
      default:  // compression
        distance = dEq * (1 - 0.5 * epsMax * (1 + u()));
        break;
    }
    p.position.push_back(centre);
    p.position.push_back(centre + distance * dir);
    p.radius.push_back(ra);
    p.radius.push_back(rb);

    // the frame of the previous step (none for some: their first step), and a history
    // near or past the caps
    if (commonOnly || k % 53 != 5) {
      const Vec3 previous = dir + u.vector(1e-3);
      s.tangential.normal = (1.0 / norm(previous)) * previous;
      const Vec3 n = s.tangential.normal;
      const double fs = law.cohesion * c.area * (1.5 + u()), m = 0.1 * fs * radius;
      s.tangential.shear = tangentialPart(u.vector(fs), n);
      s.tangential.bending = tangentialPart(u.vector(m), n);
      s.tangential.twisting = m * u();
    }
    set.links.a.push_back(Index(2 * k));
    set.links.b.push_back(Index(2 * k + 1));
    set.links.state.push_back(s);
  }
  p.velocity.resize(p.position.size());
  p.spin.resize(p.position.size());
  // the spheres of every third link spin fast enough for the exact spin factor
  // 1 / (1 + t^2) (t^2 above TangentRotation::smallSpin), the others for its series
  for (std::size_t i = 0; i < p.position.size(); ++i) {
    p.velocity[i] = u.vector(0.1);
    p.spin[i] = u.vector((i / 2) % 3 == 0 ? 3e4 : 50.0);
  }
  set.links.results.resize(n);
  return set;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expectSameBits(const Vec3& a, const Vec3& b, const char* what, std::size_t k) {
  EXPECT_EQ(bits(a.x), bits(b.x)) << what << ".x of link " << k;
  EXPECT_EQ(bits(a.y), bits(b.y)) << what << ".y of link " << k;
  EXPECT_EQ(bits(a.z), bits(b.z)) << what << ".z of link " << k;
}

void expectSameBits(const Links& scalar, const Links& lanes) {
  for (std::size_t k = 0; k < scalar.size(); ++k) {
    const LinkState &s = scalar.state[k], &l = lanes.state[k];
    EXPECT_EQ(bits(s.normal.dEq), bits(l.normal.dEq)) << "dEq of link " << k;
    EXPECT_EQ(bits(s.normal.dMin), bits(l.normal.dMin)) << "dMin of link " << k;
    EXPECT_EQ(bits(s.normal.dRef), bits(l.normal.dRef)) << "dRef of link " << k;
    EXPECT_EQ(bits(s.normal.unloadRatio), bits(l.normal.unloadRatio)) << "K_u of link " << k;
    EXPECT_EQ(bits(s.normal.maxOpening), bits(l.normal.maxOpening)) << "opening of link " << k;
    expectSameBits(s.tangential.shear, l.tangential.shear, "shear", k);
    expectSameBits(s.tangential.bending, l.tangential.bending, "bending", k);
    EXPECT_EQ(bits(s.tangential.twisting), bits(l.tangential.twisting)) << "twist of " << k;
    expectSameBits(s.tangential.normal, l.tangential.normal, "normal", k);
    EXPECT_EQ(s.broken, l.broken) << "broken of link " << k;
    const InteractionResults &rs = scalar.results, &rl = lanes.results;
    expectSameBits(rs.forceOnB[k], rl.forceOnB[k], "forceOnB", k);
    expectSameBits(rs.torqueOnA[k], rl.torqueOnA[k], "torqueOnA", k);
    expectSameBits(rs.torqueOnB[k], rl.torqueOnB[k], "torqueOnB", k);
    EXPECT_EQ(bits(rs.normalForce[k]), bits(rl.normalForce[k])) << "Fn of link " << k;
    EXPECT_EQ(rs.state[k], rl.state[k]) << "state of link " << k;
  }
}

// steps of both loops on copies of the same links, the spheres moving between steps
LinkLoopCounts compareLoops(const Material& material, std::size_t n, int steps,
                            bool commonOnly = false, std::vector<int>* seen = nullptr) {
  const LinkLaw law = linkLawOf(material);
  LinkSet set = linkSet(law, n, 7, commonOnly);
  Links scalar = set.links, lanes = set.links;
  const double dt = 1e-7;
  LinkLoopCounts total;
  for (int step = 0; step < steps; ++step) {
    evaluatePairs(scalar, law, set.particles, dt);
    const LinkLoopCounts counts = evaluateLinks(lanes, law, set.particles, dt, true);
    total.laneGroups += counts.laneGroups;
    total.scalarLinks += counts.scalarLinks;
    expectSameBits(scalar, lanes);
    if (seen)
      for (InteractionState st : lanes.results.state) ++(*seen)[std::size_t(st)];
    for (std::size_t i = 0; i < set.particles.position.size(); ++i)
      set.particles.position[i] += dt * set.particles.velocity[i];
  }
  return total;
}

TEST(LinkLoop, LanesGiveTheScalarLawsBitsOnEveryBranch) {
  const LinkLoopCounts counts = compareLoops(Material{}, 4001, 3);
  // both paths ran: most groups in lanes, the others (rupture, broken, first step) and
  // the tail of 1 by the scalar law
  EXPECT_GT(counts.laneGroups, 3 * 4001 / laneCount / 2);
  EXPECT_GT(counts.scalarLinks, 3u * 4001 / 20);
}

TEST(LinkLoop, IntactLinksOnEveryBranchRunInLanes) {
  std::vector<int> seen(allInteractionStates.size(), 0);
  const LinkLoopCounts counts = compareLoops(Material{}, 4001, 2, true, &seen);
  EXPECT_EQ(counts.laneGroups, 2u * (4001 / laneCount));
  EXPECT_EQ(counts.scalarLinks, 2u * (4001 % laneCount));
  for (InteractionState st :
       {InteractionState::tension, InteractionState::softening, InteractionState::compressionLinear,
        InteractionState::compressionHardening})
    EXPECT_GT(seen[std::size_t(st)], 100) << name(st);
}

TEST(LinkLoop, TheSetReachesTheRareCasesOfTheLanes) {
  // besides the plain branches: an unloading line steeper than Kn, a softened link in
  // compression, and spins past the series of the spin factor
  const LinkLaw law = linkLawOf(Material{});
  const LinkSet set = linkSet(law, 4001, 7, true);
  const Particles& p = set.particles;
  int steep = 0, softenedInCompression = 0, fastSpins = 0;
  for (std::size_t k = 0; k < set.links.size(); ++k) {
    const LinkNormalState& s = set.links.state[k].normal;
    const Index a = set.links.a[k], b = set.links.b[k];
    const double distance = norm(p.position[b] - p.position[a]);
    const PairConstants c = pairConstants(law.stiffness, p.radius[a], p.radius[b]);
    const double uPeak = law.normalLaw.tensileStrength * c.area / c.kn;
    if (s.unloadRatio > 1 && distance > s.dMin && distance <= s.dRef) ++steep;
    if (s.maxOpening > uPeak && distance < s.dRef) ++softenedInCompression;
    const Vec3 n = (1.0 / distance) * (p.position[b] - p.position[a]);
    const double t = 0.25 * dot(p.spin[a] + p.spin[b], n) * 1e-7;  // dt of compareLoops
    if (t * t > TangentRotation::smallSpin) ++fastSpins;
  }
  EXPECT_GT(steep, 100);
  EXPECT_GT(softenedInCompression, 100);
  EXPECT_GT(fastSpins, 100);
}

TEST(LinkLoop, LanesGiveTheScalarLawsBitsWhenLinksBreakInShear) {
  Material m;
  m.link_shear_failure = LinkShearFailure::breakLink;
  const LinkLoopCounts counts = compareLoops(m, 2002, 3);
  EXPECT_GT(counts.laneGroups, 0u);
}

TEST(LinkLoop, ElasticUnloadingRunsTheScalarLaw) {
  Material m;
  m.compaction_unloading = CompactionUnloading::elastic;
  const LinkLoopCounts counts = compareLoops(m, 1001, 2);
  EXPECT_EQ(counts.laneGroups, 0u);
  EXPECT_EQ(counts.scalarLinks, 2u * 1001);
}

TEST(LinkLoop, LanesMatchWithoutMomentsAndWithSmallSpins) {
  Material m;
  m.rolling_stiffness = 0;
  m.softening = 0.5;
  const LinkLoopCounts counts = compareLoops(m, 1003, 4);
  EXPECT_GT(counts.laneGroups, 0u);
}

}  // namespace
}  // namespace demcrete::test
