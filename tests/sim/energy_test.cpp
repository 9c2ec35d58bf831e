// The energy balance in the time loop (sim/energy.hpp): an impact on an elastic target with
// no damping conserves energy within 1 %; the ledger's sums have the same bits on every
// thread count and SIMD path while friction, rolling and damping all dissipate; a
// checkpoint carries them.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

#include "boundary/specimen_bodies.hpp"
#include "lattice.hpp"
#include "record/binary_sections.hpp"
#include "sim/simulation.hpp"

namespace demcrete::test {
namespace {

SimulationSettings settings() {
  SimulationSettings s;
  s.timeStepSafety = 0.3;
  s.spatialOrder = false;
  return s;
}

// a 6^3 elastic lattice and, clear of its links, one sphere flying at its face
Simulation elasticTarget(double speed) {
  Sample s = lattice(6);
  s.position.push_back({-3.4e-3, 2.5 * 2.05e-3, 2.5 * 2.05e-3});
  s.radius.push_back(1e-3);
  Simulation sim(s, elasticMaterial(), settings());
  sim.particles.velocity.back() = {speed, 0, 0};
  return sim;
}

TEST(Energy, AnImpactOnAnElasticTargetWithoutDampingConservesIt) {
  Simulation sim = elasticTarget(20.0);
  const std::size_t links = sim.links.size();
  double mostElastic = 0, worst = 0;
  EnergyBalance e;
  for (int i = 0; i < 6000; ++i) {
    sim.step();
    if (i % 20 != 0) continue;
    e = sim.energy();
    mostElastic = std::max(mostElastic, e.elastic);
    worst = std::max(worst, std::abs(e.relativeError()));
  }
  ASSERT_EQ(sim.links.size(), links);  // nothing broke: the target stayed elastic
  std::printf("impact: initial %.4g J, most stored %.4g J, worst error %.3g, friction %.3g J\n",
              e.initial, mostElastic, worst, e.friction);
  EXPECT_GT(mostElastic, 0.1 * e.initial);  // the sphere struck and the target took it
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(e.damping, 0.0);
  EXPECT_EQ(e.work, 0.0);  // no body
}

// the lattice squeezed between plates with friction, spun so that its contacts roll
Simulation squeezed(SimdPath path) {
  Material m;
  m.damping = 0.3;
  m.interaction_range = 1.2;
  m.rolling_plasticity = 0.05;
  SimulationSettings s = settings();
  s.simdPath = path;
  const Sample sample = lattice(7);
  Simulation sim(sample, m, s);
  // plates just inside the outer spheres, the two of y closing in
  const double edge = 0.9e-3, far = 6 * 2.05e-3 + edge;
  sim.addBoxPlates({{-edge, -edge, -edge}, {far, far, far}}, 0.3, 0.3, 1);
  for (Vec3& w : sim.particles.spin) w = {300, -200, 100};
  for (int n : {2, 3}) sim.bodyControls[n] = {BodyControl::Mode::velocity, 2.0, 0.0};
  return sim;
}

std::array<std::array<std::int64_t, ExactSum::digits>, 4> digitsOf(const Simulation& sim) {
  const EnergyLedger& l = sim.energyLedger();
  return {l.law.friction.canonical(), l.law.rolling.canonical(), l.damping.canonical(),
          l.work.canonical()};
}

TEST(Energy, TheSumsHaveTheSameBitsOnEveryThreadCountAndSimdPath) {
  std::optional<std::array<std::array<std::int64_t, ExactSum::digits>, 4>> first;
  for (const SimdPath path : availableSimdPaths()) {
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      Simulation sim = squeezed(path);
      for (int i = 0; i < 1500; ++i) sim.step();
      const EnergyBalance e = sim.energy();
      ASSERT_GT(e.friction, 0.0);
      ASSERT_GT(e.rolling, 0.0);
      ASSERT_GT(e.damping, 0.0);
      ASSERT_GT(e.work, 0.0);
      if (!first)
        first = digitsOf(sim);
      else
        EXPECT_EQ(digitsOf(sim), *first) << name(path) << " " << threads << " threads";
    }
  }
  omp_set_num_threads(1);
}

TEST(Energy, ACheckpointCarriesTheLedger) {
  Simulation a = squeezed(SimdPath::scalar), b = squeezed(SimdPath::scalar);
  for (int i = 0; i < 400; ++i) a.step();
  SectionWriter out;
  a.writeState(out);
  const std::string file = out.file("TESTFILE", 1);
  SectionReader in(file, "TESTFILE", 1, Simulation::stateSections());
  b.readState(in);
  for (int i = 0; i < 400; ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(digitsOf(a), digitsOf(b));
  EXPECT_EQ(a.energy().relativeError(), b.energy().relativeError());
}

}  // namespace
}  // namespace demcrete::test
