// The link loop (sim/link_loop.hpp) on every SIMD path this CPU runs (scalar, AVX2,
// AVX-512) against a reference built from the scalar law alone: the law on each link in
// turn, its forces in per-link result slots, then the gather over the incidence. For links
// on every branch (linear, envelope, unloading line, tension, softening, rupture, capped
// shear and moment, broken, first step), every state field, every result and every
// sphere's force and torque must have the same bits, over several steps, for each
// shear-failure mode and unloading rule, and for one to three threads.
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "detect/incidence.hpp"
#include "laws/material_laws.hpp"
#include "sim/gather.hpp"
#include "sim/link_chunk.hpp"
#include "sim/link_loop.hpp"

namespace demcrete {
// test names and failures print the path by name
inline void PrintTo(SimdPath path, std::ostream* os) { *os << name(path); }
}  // namespace demcrete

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

// link k joins sphere k / 3 (its side a, shared by three consecutive links as in a packing,
// whose links are sorted by a) and a sphere of its own (side b, after all the spheres a),
// at a distance the branch asks for
struct LinkSet {
  Particles particles;
  Links links;
};

LinkSet linkSet(const LinkLaw& law, std::size_t n, std::uint64_t seed, bool commonOnly) {
  Random u{seed};
  LinkSet set;
  Particles& p = set.particles;
  const double epsMax = law.normalLaw.envelope.epsMax;
  const std::size_t shared = (n + 2) / 3;
  std::vector<Vec3> ends;
  std::vector<double> endRadii;
  for (std::size_t k = 0; k < n; ++k) {
    if (k % 3 == 0) {
      p.position.push_back(u.vector(0.05));
      p.radius.push_back(radius * (1 + 0.3 * u()));
    }
    const double ra = p.radius.back(), rb = radius * (1 + 0.3 * u());
    const Vec3 centre = p.position.back();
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
      case 3:  // tension before the peak (under a rate law, up to twice the static one)
        distance = dEq + 0.5 * uPeak * (1 + u()) * (law.normalLaw.rate.on ? 2.0 : 1.0);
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
    ends.push_back(centre + distance * dir);
    endRadii.push_back(rb);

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
    set.links.a.push_back(Index(k / 3));
    set.links.b.push_back(Index(shared + k));
    set.links.state.push_back(s);
  }
  p.position.insert(p.position.end(), ends.begin(), ends.end());
  p.radius.insert(p.radius.end(), endRadii.begin(), endRadii.end());
  p.velocity.resize(p.position.size());
  p.spin.resize(p.position.size());
  p.force.resize(p.position.size());
  p.torque.resize(p.position.size());
  // the sphere b of every third link spins fast enough for the exact spin factor
  // 1 / (1 + t^2) (t^2 above TangentRotation::smallSpin), the others for its series
  for (std::size_t i = 0; i < p.position.size(); ++i) {
    p.velocity[i] = u.vector(0.1);
    p.spin[i] = u.vector(i >= shared && (i - shared) % 3 == 0 ? 3e4 : 50.0);
  }
  set.links.results.resize(n);
  return set;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expectSameBits(const Vec3& a, const Vec3& b, const char* what, std::size_t k) {
  EXPECT_EQ(bits(a.x), bits(b.x)) << what << ".x of " << k;
  EXPECT_EQ(bits(a.y), bits(b.y)) << what << ".y of " << k;
  EXPECT_EQ(bits(a.z), bits(b.z)) << what << ".z of " << k;
}

// one step of the reference: the scalar law link by link, results in slots, the gather
struct Reference {
  Links links;
  std::vector<Vec3> force, torque;

  void step(const LinkLaw& law, const Particles& p, double dt) {
    InteractionResults slots;
    slots.resize(links.size());
    for (std::size_t k = 0; k < links.size(); ++k) {
      const Index i = links.a[k], j = links.b[k];
      const PairKinematics kin =
          pairKinematics(p.position[i], p.velocity[i], p.spin[i], p.radius[i], p.position[j],
                         p.velocity[j], p.spin[j], p.radius[j], dt);
      LinkState s = links.state.get(k);
      const LawResult r = law(kin, s);
      links.state.set(k, s);
      const PairForces f = pairForces(kin, r);
      slots.forceOnB[k] = f.forceOnB;
      slots.torqueOnA[k] = f.torqueOnA;
      slots.torqueOnB[k] = f.torqueOnB;
      links.results.normalForce[k] = r.normalForce;
      links.results.state[k] = r.state;
    }
    force.assign(p.position.size(), {});
    torque.assign(p.position.size(), {});
    const Incidence incidence = buildIncidence(p.position.size(), links.a, links.b);
    for (std::size_t i = 0; i < p.position.size(); ++i)
      addResults(slots, incidence, Index(i), force[i], torque[i]);
  }
};

void expectSameBits(const Reference& ref, const Links& links, const Particles& p) {
  for (std::size_t k = 0; k < ref.links.size(); ++k) {
    const LinkState s = ref.links.state.get(k), l = links.state.get(k);
    EXPECT_EQ(bits(s.normal.dEq), bits(l.normal.dEq)) << "dEq of link " << k;
    EXPECT_EQ(bits(s.normal.dMin), bits(l.normal.dMin)) << "dMin of link " << k;
    EXPECT_EQ(bits(s.normal.dRef), bits(l.normal.dRef)) << "dRef of link " << k;
    EXPECT_EQ(bits(s.normal.unloadRatio), bits(l.normal.unloadRatio)) << "K_u of link " << k;
    EXPECT_EQ(bits(s.normal.maxOpening), bits(l.normal.maxOpening)) << "opening of link " << k;
    EXPECT_EQ(bits(s.normal.peakOpening), bits(l.normal.peakOpening)) << "peak of link " << k;
    expectSameBits(s.tangential.shear, l.tangential.shear, "shear of link", k);
    expectSameBits(s.tangential.bending, l.tangential.bending, "bending of link", k);
    EXPECT_EQ(bits(s.tangential.twisting), bits(l.tangential.twisting)) << "twist of " << k;
    expectSameBits(s.tangential.normal, l.tangential.normal, "normal of link", k);
    EXPECT_EQ(s.broken, l.broken) << "broken of link " << k;
    EXPECT_EQ(bits(ref.links.results.normalForce[k]), bits(links.results.normalForce[k]))
        << "Fn of link " << k;
    EXPECT_EQ(ref.links.results.state[k], links.results.state[k]) << "state of link " << k;
  }
  for (std::size_t i = 0; i < p.position.size(); ++i) {
    expectSameBits(ref.force[i], p.force[i], "force on sphere", i);
    expectSameBits(ref.torque[i], p.torque[i], "torque on sphere", i);
  }
}

int laneWidth(SimdPath path) {
  return path == SimdPath::avx512 ? 8 : (path == SimdPath::avx2 ? 4 : 1);
}

// steps of the reference and of the loop on `path` on copies of the same links, the
// spheres moving between steps
LinkLoopCounts compare(const LinkLaw& law, LinkSet set, int steps, SimdPath path,
                       std::vector<int>* seen = nullptr) {
  Reference ref{set.links, {}, {}};
  Links links = set.links;
  const double dt = 1e-7;
  LinkLoopCounts total;
  for (int step = 0; step < steps; ++step) {
    ref.step(law, set.particles, dt);
    const LinkLoopCounts counts = evaluateLinks(links, law, set.particles, dt, path);
    total.laneLinks += counts.laneLinks;
    total.scalarLinks += counts.scalarLinks;
    expectSameBits(ref, links, set.particles);
    if (seen)
      for (InteractionState st : links.results.state) ++(*seen)[std::size_t(st)];
    for (std::size_t i = 0; i < set.particles.position.size(); ++i)
      set.particles.position[i] += dt * set.particles.velocity[i];
  }
  EXPECT_EQ(total.laneLinks + total.scalarLinks, std::size_t(steps) * set.links.size());
  return total;
}

LinkLoopCounts compareLoops(const Material& material, std::size_t n, int steps, SimdPath path,
                            bool commonOnly = false, std::vector<int>* seen = nullptr) {
  const LinkLaw law = linkLawOf(material);
  return compare(law, linkSet(law, n, 7, commonOnly), steps, path, seen);
}

// every path this CPU runs; the lanes paths where the test machine has them
class LinkLoop : public ::testing::TestWithParam<SimdPath> {};

std::vector<SimdPath> pathsToTest() {
  std::vector<SimdPath> paths = availableSimdPaths();
  for (SimdPath p : {SimdPath::avx2, SimdPath::avx512})
    if (std::find(paths.begin(), paths.end(), p) == paths.end())
      std::printf("note: this CPU has no %s: that path is not tested here\n",
                  std::string(name(p)).c_str());
  return paths;
}

INSTANTIATE_TEST_SUITE_P(EverySimdPath, LinkLoop, ::testing::ValuesIn(pathsToTest()),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST_P(LinkLoop, GivesTheScalarLawsBitsOnEveryBranch) {
  const LinkLoopCounts counts = compareLoops(Material{}, 4001, 3, GetParam());
  // on a lanes path both parts ran: most links in lanes, the others (rupture, broken,
  // first step: in their place within their group) and the tail of 1 by the scalar law
  if (laneWidth(GetParam()) > 1) {
    EXPECT_GT(counts.laneLinks, 3u * 4001 * 3 / 4);
    EXPECT_GT(counts.scalarLinks, 3u * 4001 / 40);
  } else {
    EXPECT_EQ(counts.laneLinks, 0u);
  }
}

// from partnerPrefetchSpheres on, the loop asks for the partners ahead (sim/link_chunk.hpp):
// the same bits, and (in the sanitizers' build) no read outside the lists
TEST_P(LinkLoop, GivesTheScalarLawsBitsWhereItAsksForThePartnersAhead) {
  const LinkLaw law = linkLawOf(Material{});
  const LinkSet set = linkSet(law, 40001, 7, false);
  ASSERT_GE(set.particles.position.size(), partnerPrefetchSpheres);
  compare(law, set, 2, GetParam());
}

TEST_P(LinkLoop, IntactLinksOnEveryBranchRunInLanes) {
  std::vector<int> seen(allInteractionStates.size(), 0);
  const LinkLoopCounts counts = compareLoops(Material{}, 4001, 2, GetParam(), true, &seen);
  const std::size_t w = std::size_t(laneWidth(GetParam()));
  EXPECT_EQ(counts.laneLinks, w > 1 ? 2u * (4001 / w * w) : 0u);
  EXPECT_EQ(counts.scalarLinks, w > 1 ? 2u * (4001 % w) : 2u * 4001);
  for (InteractionState st :
       {InteractionState::tension, InteractionState::softening, InteractionState::compressionLinear,
        InteractionState::compressionHardening})
    EXPECT_GT(seen[std::size_t(st)], 100) << name(st);
}

// the kernel runs its stages over batches of groups (sim/link_kernel.hpp): a chunk with an
// odd number of groups (a last batch of one), and batches whose first or second group
// holds only broken links, give the scalar law's bits and the expected counts
TEST_P(LinkLoop, GivesTheScalarLawsBitsInEveryShapeOfBatch) {
  const LinkLaw law = linkLawOf(Material{});
  const std::size_t w = std::size_t(laneWidth(GetParam()));
  omp_set_num_threads(1);                 // one chunk: the groups below are the chunk's
  for (std::size_t n : {4004u, 4008u}) {  // 1001 groups of 4; 501 groups of 8
    LinkSet set = linkSet(law, n, 7, true);
    std::size_t broken = 0;
    for (auto [from, to] :
         {std::pair<std::size_t, std::size_t>{0, 8}, {16, 24}, {32, 36}, {44, 48}})
      for (std::size_t k = from; k < to; ++k, ++broken) {
        LinkState s = set.links.state.get(k);
        s.broken = true;
        set.links.state.set(k, s);
      }
    const LinkLoopCounts counts = compare(law, set, 2, GetParam());
    const std::size_t tail = w > 1 ? n % w : n;
    EXPECT_EQ(counts.laneLinks, w > 1 ? 2 * (n - broken - tail) : 0u) << n << " links";
    EXPECT_EQ(counts.scalarLinks, w > 1 ? 2 * (broken + tail) : 2 * n) << n << " links";
  }
}

TEST_P(LinkLoop, GivesTheScalarLawsBitsWhenLinksBreakInShear) {
  Material m;
  m.link_shear_failure = LinkShearFailure::breakLink;
  const LinkLoopCounts counts = compareLoops(m, 2002, 3, GetParam());
  if (laneWidth(GetParam()) > 1) {
    EXPECT_GT(counts.laneLinks, 0u);
  }
}

// under a rate law the links in tension run the scalar law (laws/link_law_lanes.hpp), the
// others in lanes; the spheres' speeds (0.1 m/s over 2 mm) open links at about 100 1/s, so
// that some reach a peak above the static one
TEST_P(LinkLoop, GivesTheScalarLawsBitsUnderATensileRateLaw) {
  Material m;
  m.tensile_rate_law = TensileRateLaw::mc2010;
  const LinkLaw law = linkLawOf(m);
  const LinkSet set = linkSet(law, 4001, 7, false);
  const LinkLoopCounts counts = compare(law, set, 3, GetParam());
  if (laneWidth(GetParam()) > 1) {
    EXPECT_GT(counts.laneLinks, 3u * 4001 / 3);
  }
  Reference ref{set.links, {}, {}};
  ref.step(law, set.particles, 1e-7);
  // links that pull beyond the static strength and are still before their peak
  int stronger = 0;
  for (std::size_t k = 0; k < ref.links.size(); ++k) {
    const PairConstants c = pairConstants(law.stiffness, set.particles.radius[ref.links.a[k]],
                                          set.particles.radius[ref.links.b[k]]);
    stronger += ref.links.results.state[k] == InteractionState::tension &&
                -ref.links.results.normalForce[k] > 1.01 * m.tensile_strength * c.area;
  }
  EXPECT_GT(stronger, 50);
}

TEST_P(LinkLoop, ElasticUnloadingRunsTheScalarLaw) {
  Material m;
  m.compaction_unloading = CompactionUnloading::elastic;
  const LinkLoopCounts counts = compareLoops(m, 1001, 2, GetParam());
  EXPECT_EQ(counts.laneLinks, 0u);
  EXPECT_EQ(counts.scalarLinks, 2u * 1001);
}

TEST_P(LinkLoop, MatchesWithoutMomentsAndWithSmallSpins) {
  Material m;
  m.rolling_stiffness = 0;
  m.softening = 0.5;
  const LinkLoopCounts counts = compareLoops(m, 1003, 4, GetParam());
  if (laneWidth(GetParam()) > 1) {
    EXPECT_GT(counts.laneLinks, 0u);
  }
}

// spheres with many links each, some of them far apart in index, so that with several
// threads some spheres' links fall to two threads and their forces take the queue
LinkSet sharedSet(const LinkLaw& law, std::size_t spheres) {
  Random u{11};
  LinkSet set;
  Particles& p = set.particles;
  for (std::size_t i = 0; i < spheres; ++i) {
    p.position.push_back(u.vector(0.01));
    p.radius.push_back(radius * (1 + 0.3 * u()));
    p.velocity.push_back(u.vector(0.1));
    p.spin.push_back(u.vector(50.0));
  }
  p.force.resize(spheres);
  p.torque.resize(spheres);
  for (std::size_t i = 0; i < spheres; ++i)
    for (std::size_t j : {i + 1, i + 2, i + 5, i + spheres / 3, i + spheres / 2}) {
      if (j >= spheres) continue;
      const Vec3 d = p.position[j] - p.position[i];
      LinkState s = LinkLaw::newState(norm(d) * (1 + 1e-4 * u()));
      const Vec3 n = (1.0 / norm(d)) * d;
      s.tangential.normal = n;
      s.tangential.shear = tangentialPart(u.vector(law.cohesion * 1e-7), n);
      set.links.a.push_back(Index(i));
      set.links.b.push_back(Index(j));
      set.links.state.push_back(s);
    }
  set.links.results.resize(set.links.size());
  return set;
}

TEST_P(LinkLoop, GivesTheSameBitsOnOneToThreeThreads) {
  const LinkLaw law = linkLawOf(Material{});
  const LinkSet set = sharedSet(law, 1200);
  ASSERT_GE(set.links.size(), std::size_t(minParallelItems));
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const LinkLoopCounts counts = compare(law, set, 2, GetParam());
    if (laneWidth(GetParam()) > 1) {
      EXPECT_GT(counts.laneLinks, set.links.size());
    }
    // the split the loop used left spheres shared between threads
    Links links = set.links;
    Particles p = set.particles;
    evaluateLinks(links, law, p, 1e-7, GetParam());
    const auto shared = std::count(links.partition.owner.begin(), links.partition.owner.end(),
                                   LinkPartition::notOwned);
    if (threads > 1) {
      EXPECT_GT(shared, 10) << threads << " threads";
    }
  }
  omp_set_num_threads(1);
}

TEST(LinkSet, ReachesTheRareCasesOfTheLanes) {
  // besides the plain branches: an unloading line steeper than Kn, a softened link in
  // compression, and spins past the series of the spin factor
  const LinkLaw law = linkLawOf(Material{});
  const LinkSet set = linkSet(law, 4001, 7, true);
  const Particles& p = set.particles;
  int steep = 0, softenedInCompression = 0, fastSpins = 0;
  for (std::size_t k = 0; k < set.links.size(); ++k) {
    const LinkNormalState s = set.links.state.get(k).normal;
    const Index a = set.links.a[k], b = set.links.b[k];
    const double distance = norm(p.position[b] - p.position[a]);
    const PairConstants c = pairConstants(law.stiffness, p.radius[a], p.radius[b]);
    const double uPeak = law.normalLaw.tensileStrength * c.area / c.kn;
    if (s.unloadRatio > 1 && distance > s.dMin && distance <= s.dRef) ++steep;
    if (s.maxOpening > uPeak && distance < s.dRef) ++softenedInCompression;
    const Vec3 n = (1.0 / distance) * (p.position[b] - p.position[a]);
    const double t = 0.25 * dot(p.spin[a] + p.spin[b], n) * 1e-7;  // dt of compare
    if (t * t > TangentRotation::smallSpin) ++fastSpins;
  }
  EXPECT_GT(steep, 100);
  EXPECT_GT(softenedInCompression, 100);
  EXPECT_GT(fastSpins, 100);
}

}  // namespace
}  // namespace demcrete::test
