// The time loop: hand-computed forces and accelerations, energy and momentum balance of an
// undamped elastic assembly, the critical time step against a measured instability,
// contact detection against all pairs, and bitwise reproducibility across thread counts.
#include <omp.h>

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "detect/cell_grid.hpp"
#include "lattice.hpp"
#include "sim/integrator.hpp"
#include "sim/simulation.hpp"
#include "sim/state_hash.hpp"

namespace demcrete::test {
namespace {

// spheres kept in sample order, so that tests can name them by index
SimulationSettings settings(double safety = 0.3) {
  SimulationSettings s;
  s.timeStepSafety = safety;
  s.spatialOrder = false;
  return s;
}

void randomMotion(Simulation& sim, double speed, double spin, std::uint64_t seed = 3) {
  std::uint64_t state = seed;
  auto u = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * 0x1.0p-52 - 1.0;
  };
  for (std::size_t i = 0; i < sim.particles.size(); ++i) {
    sim.particles.velocity[i] = {speed * u(), speed * u(), speed * u()};
    sim.particles.spin[i] = {spin * u(), spin * u(), spin * u()};
  }
}

// elastic energy stored in the links (linear branches): Fn^2/2Kn + |Fs|^2/2Ks + |M|^2/2Kr
double elasticEnergy(const Simulation& sim) {
  double e = 0;
  for (std::size_t k = 0; k < sim.links.size(); ++k) {
    const PairConstants c =
        pairConstants(sim.linkLaw().stiffness, sim.particles.radius[sim.links.a[k]],
                      sim.particles.radius[sim.links.b[k]]);
    const TangentialState t = sim.links.state.get(k).tangential;
    const double fn = sim.links.results.normalForce[k];
    e += 0.5 * fn * fn / c.kn + 0.5 * squaredNorm(t.shear) / c.ks;
    if (c.kr > 0) e += 0.5 * (squaredNorm(t.bending) + t.twisting * t.twisting) / c.kr;
  }
  return e;
}

// kinetic energy at the integer step from the half-step velocities around it, in the form
// leapfrog conserves exactly for a linear system: 1/2 m v(n-1/2) . v(n+1/2)
double kineticEnergy(const Particles& p, const std::vector<Vec3>& v0, const std::vector<Vec3>& w0) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * p.mass[i] * dot(v0[i], p.velocity[i]) + 0.5 * p.inertia[i] * dot(w0[i], p.spin[i]);
  return e;
}

TEST(TimeLoop, CompressedFreePairHandForcesAndAccelerations) {
  Sample s;
  const double r = 1e-3, d = 2.2e-3, delta = 1e-6;
  s.position = {{0, 0, 0}, {d, 0, 0}};
  s.radius = {r, r};
  Material m = elasticMaterial();
  Simulation sim(s, m, settings());
  ASSERT_EQ(sim.links.size(), 1u);
  sim.particles.position[1].x -= delta;  // compress by delta
  sim.step();
  const double kn = m.alpha * m.young * r, mass = m.density * 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(sim.particles.force[1].x, kn * delta, 1e-9 * kn * delta);
  EXPECT_NEAR(sim.particles.force[0].x, -kn * delta, 1e-9 * kn * delta);
  EXPECT_EQ(sim.particles.force[0].y, 0.0);
  // leapfrog from rest: v = dt F / m, x moved by dt v
  EXPECT_NEAR(sim.particles.velocity[1].x, sim.timeStep() * kn * delta / mass, 1e-12);
  EXPECT_NEAR(sim.particles.position[1].x - (d - delta),
              sim.timeStep() * sim.particles.velocity[1].x,
              1e-12 * sim.timeStep() * sim.particles.velocity[1].x);
}

// compaction stiffens a link (the envelope tangent grows): the periodic check shortens dt
TEST(TimeLoop, TimeStepShortensWhenCompactionStiffensTheLinks) {
  Sample s;
  const double r = 1e-3, d = 2.0e-3;
  s.position = {{0, 0, 0}, {d, 0, 0}};
  s.radius = {r, r};
  Material m = elasticMaterial();
  m.eps_max = 0.002;  // the paper's compaction branch
  m.damping = 0.9;
  SimulationSettings set = settings(0.5);
  set.timeStepCheckInterval = 10;
  Simulation sim(s, m, set);
  const double dt0 = sim.timeStep();
  sim.particles.position[1].x = d * (1 - 0.15);  // eps = 15 %: tangent ~ 5 Kn
  for (int i = 0; i < 11; ++i) {  // held in place: the law sees eps = 15 % every step
    for (auto& v : sim.particles.velocity) v = {};
    sim.particles.position = {{0, 0, 0}, {d * (1 - 0.15), 0, 0}};
    sim.step();
  }
  EXPECT_EQ(sim.timeStepReductions(), 1u);
  EXPECT_LT(sim.timeStep(), 0.6 * dt0);
  EXPECT_DOUBLE_EQ(sim.timeStep(), 0.5 * sim.criticalTimeStep());
  // the hand value: sqrt(m / (tangent Kn)) on the translation, the smaller one here
  const double x = 0.15 - m.eps_max;
  const double tangent = m.zeta1 * std::exp(m.zeta2 * x) * (1 + m.zeta2 * x) + m.zeta3;
  const double mass = m.density * 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(sim.criticalTimeStep(), std::sqrt(mass / (tangent * m.alpha * m.young * r)),
              1e-9 * sim.criticalTimeStep());
}

// Cundall's local damping, by hand: each component loses d |F| in the direction of motion
TEST(TimeLoop, CundallDampingByHand) {
  Particles p;
  p.position = {{0, 0, 0}};
  p.velocity = {{1.0, 1.0, -2.0}};
  p.spin = {{0.0, -3.0, 1.0}};
  p.force = {{2.0, -3.0, 0.0}};
  p.torque = {{1e-3, 1e-3, -1e-3}};
  p.radius = {1e-3};
  p.mass = {2.0};
  p.inertia = {0.5};
  p.densityScale = {1.0};
  const double d = 0.3, dt = 0.01;
  integrate(p, {}, d, dt);
  EXPECT_DOUBLE_EQ(p.velocity[0].x, 1.0 + dt / 2.0 * (2.0 - d * 2.0));   // along v: reduced
  EXPECT_DOUBLE_EQ(p.velocity[0].y, 1.0 + dt / 2.0 * (-3.0 - d * 3.0));  // against v: raised
  EXPECT_DOUBLE_EQ(p.velocity[0].z, -2.0);                               // no force
  EXPECT_DOUBLE_EQ(p.spin[0].x, dt / 0.5 * 1e-3);                        // at rest: undamped
  EXPECT_DOUBLE_EQ(p.spin[0].y, -3.0 + dt / 0.5 * (1e-3 + d * 1e-3));
  EXPECT_DOUBLE_EQ(p.spin[0].z, 1.0 + dt / 0.5 * (-1e-3 - d * 1e-3));
  EXPECT_DOUBLE_EQ(p.position[0].x, dt * p.velocity[0].x);  // x moves with the new v
}

TEST(TimeLoop, SphereChainHandForces) {
  Sample s;
  const double r = 1e-3, d = 2.1e-3;
  s.position = {{0, 0, 0}, {d, 0, 0}, {2 * d, 0, 0}};
  s.radius = {r, r, r};
  Material m = elasticMaterial();
  m.interaction_range = 1.1;  // links 0-1 and 1-2 only
  Simulation sim(s, m, settings());
  ASSERT_EQ(sim.links.size(), 2u);
  // the middle sphere moved by u along x and w sideways (y)
  const double u = 2e-7, w = 1e-7;
  sim.particles.position[1] += Vec3{u, w, 0};
  sim.step();
  const double kn = m.alpha * m.young * r;
  // link 0-1: stretched; n = (d+u, w)/D; Fn = Kn (D_eq - D) on b (sphere 1) along n
  const Vec3 b01{d + u, w, 0}, b12{d - u, -w, 0};
  const double D01 = norm(b01), D12 = norm(b12);
  const Vec3 onMiddle = (kn * (d - D01) / D01) * b01 - (kn * (d - D12) / D12) * b12;
  // shear from the sideways displacement appears only from the next step's increments
  EXPECT_NEAR(sim.particles.force[1].x, onMiddle.x, 1e-9 * norm(onMiddle));
  EXPECT_NEAR(sim.particles.force[1].y, onMiddle.y, 1e-9 * norm(onMiddle));
  EXPECT_NEAR(norm(sim.particles.force[0] + sim.particles.force[1] + sim.particles.force[2]), 0.0,
              1e-12 * norm(onMiddle));
}

TEST(TimeLoop, SmallBlockUnderAffineStrainHandForces) {
  const Sample s = lattice(2, 1e-3, 2.05e-3, 0.0);  // a 2x2x2 cube
  Material m = elasticMaterial();
  Simulation sim(s, m, settings());
  // 12 edges and 12 face diagonals within 1.5 (R_a + R_b); not the 4 body diagonals
  ASSERT_EQ(sim.links.size(), 24u);
  const double e = 1e-4;  // compress along x
  for (auto& p : sim.particles.position) p.x *= 1.0 - e;
  sim.step();
  const double kn = m.alpha * m.young * 1e-3;
  for (std::size_t i = 0; i < 8; ++i) {
    Vec3 expected;
    for (std::size_t j = 0; j < 8; ++j) {
      const Vec3 x0 = s.position[j] - s.position[i];
      if (j == i || norm(x0) > m.interaction_range * 2e-3) continue;
      Vec3 x = x0;
      x.x *= 1.0 - e;
      expected -= (kn * (norm(x0) - norm(x)) / norm(x)) * x;  // compression pushes i away
    }
    EXPECT_LT(norm(sim.particles.force[i] - expected), 1e-9 * norm(expected)) << i;
  }
}

// links pass through tension as the block vibrates, where the law caps the rolling moment
// at zero (eta Fn R_avg): that dissipates, so the conservation check runs without rolling
// springs; the moment's elastic branch is checked by the two-particle tests
TEST(TimeLoop, UndampedEnergyAndMomentumBalance) {
  Material m = elasticMaterial();
  m.rolling_stiffness = 0;
  Simulation sim(lattice(6), m, settings(0.2));
  ASSERT_GT(sim.links.size(), 1000u);
  randomMotion(sim, 2e-3, 2.0);
  std::vector<Vec3> v0, w0;
  double e0 = 0, eMax = 0, elasticMax = 0, drift = 0;
  Vec3 p0, l0;
  for (int step = 0; step < 10000; ++step) {
    v0 = sim.particles.velocity;
    w0 = sim.particles.spin;
    sim.step();
    const double elastic = elasticEnergy(sim);
    const double total = elastic + kineticEnergy(sim.particles, v0, w0);
    // momentum from the arrays after the step (x_{n+1} x v_{n+1/2}: exact for leapfrog)
    Vec3 p, l;
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
      const Particles& q = sim.particles;
      p += q.mass[i] * q.velocity[i];
      l += q.mass[i] * cross(q.position[i], q.velocity[i]) + q.inertia[i] * q.spin[i];
    }
    if (step == 0) {
      e0 = total;
      p0 = p;
      l0 = l;
    }
    elasticMax = std::max(elasticMax, elastic);
    eMax = std::max(eMax, std::abs(total));
    drift = std::max(drift, std::abs(total - e0));
    EXPECT_LT(norm(p - p0), 1e-12 * 2e-3 * 216 * sim.particles.mass[0]) << step;
    EXPECT_LT(norm(l - l0), 1e-11 * norm(l0) + 1e-24) << step;
  }
  ASSERT_GT(elasticMax, 0.1 * e0);  // energy really went through the springs
  EXPECT_LT(drift, 1e-4 * elasticMax);
}

// the largest stable step measured on an undamped block, against the estimate
TEST(TimeLoop, CriticalTimeStepEstimateIsSafeAndNotFarOff) {
  auto blowsUp = [](double safety) {
    Simulation sim(lattice(3), elasticMaterial(), settings(safety));
    randomMotion(sim, 1e-3, 1.0);
    auto energy = [&]() {
      double k = 0;
      for (std::size_t j = 0; j < sim.particles.size(); ++j)
        k += sim.particles.mass[j] * squaredNorm(sim.particles.velocity[j]) +
             sim.particles.inertia[j] * squaredNorm(sim.particles.spin[j]);
      return k;
    };
    const double k0 = energy();
    for (int i = 0; i < 3000; ++i) {
      sim.step();
      if (!(energy() < 1e6 * k0)) return true;  // grew a million-fold, or not finite
    }
    return false;
  };
  EXPECT_FALSE(blowsUp(1.0));  // stable at the estimate itself
  // bisect the measured limit between 1 and 8 times the estimate
  double lo = 1.0, hi = 8.0;
  ASSERT_TRUE(blowsUp(hi));
  for (int i = 0; i < 6; ++i) {
    const double mid = 0.5 * (lo + hi);
    (blowsUp(mid) ? hi : lo) = mid;
  }
  EXPECT_GT(lo, 1.0);
  EXPECT_LT(lo, 4.0) << "the estimate is more than 4x too cautious";
  RecordProperty("measured_critical_over_estimate", std::to_string(lo));
}

TEST(ContactDetection, CandidatesAreTheUnlinkedPairsWithinTheSkin) {
  Material m = elasticMaterial();
  m.interaction_range = 1.02;  // few links, so contacts have room
  Sample s = lattice(5, 1e-3, 1.99e-3, 0.08, 11);
  Simulation sim(s, m, settings());
  const double skin = sim.detection().skin();
  std::vector<IndexPair> expected;
  for (Index i = 0; i < s.size(); ++i)
    for (Index j = i + 1; j < s.size(); ++j) {
      const double gap = norm(s.position[j] - s.position[i]) - s.radius[i] - s.radius[j];
      const bool linked = norm(s.position[j] - s.position[i]) <= 1.02 * (s.radius[i] + s.radius[j]);
      if (gap <= skin && !linked) expected.push_back({i, j});
    }
  ASSERT_GT(expected.size(), 10u);
  std::vector<IndexPair> found;
  for (std::size_t k = 0; k < sim.contacts.size(); ++k)
    found.push_back({sim.contacts.a[k], sim.contacts.b[k]});
  EXPECT_EQ(found, expected);
}

TEST(ContactDetection, HistoryCrossesRebuilds) {
  Sample s;
  s.position = {{0, 0, 0}, {2.5e-3, 0, 0}};
  s.radius = {1e-3, 1e-3};
  Material m = elasticMaterial();
  m.interaction_range = 1.0;  // no link: the pair will meet as a contact
  m.friction_angle_contact = 45;
  SimulationSettings set = settings();
  set.timeStep = 1e-8;  // no interaction yet to estimate one from
  Simulation sim(s, m, set);
  ASSERT_EQ(sim.links.size(), 0u);
  // bring them into contact, then shear them while the whole pair drifts (forcing rebuilds)
  sim.particles.position[1] = {1.999e-3, 0, 0};
  const Vec3 drift{50.0, 30.0, 0.0};  // 1 mm over the run: rebuilds every 0.1 mm
  for (auto& v : sim.particles.velocity) v = drift;
  sim.particles.velocity[1].y += 1e-4;
  const std::size_t before = sim.detection().rebuilds();
  double shear = 0;
  for (int i = 0; i < 2000; ++i) {
    // prescribed motion: the spheres are free, so hold their spins and their distance
    for (std::size_t j = 0; j < 2; ++j) {
      sim.particles.velocity[j] = drift;
      sim.particles.spin[j] = {};
    }
    sim.particles.velocity[1].y += 1e-4;
    sim.step();
    sim.particles.position[1].x = sim.particles.position[0].x + 1.999e-3;
    ASSERT_EQ(sim.contacts.state.size(), 1u);
    shear = norm(sim.contacts.state[0].shear);
  }
  EXPECT_GT(sim.detection().rebuilds(), before + 5);
  // the shear force kept growing across the rebuilds: Ks * (2000 steps of 1e-4 m/s)
  const double ks = m.beta * m.alpha * m.young * 1e-3;
  EXPECT_NEAR(shear, ks * 2000 * 1e-4 * sim.timeStep(), 1e-3 * shear);
}

std::uint64_t runHash(int threads, SimdPath path = activeSimdPath(), int steps = 400) {
  omp_set_num_threads(threads);
  Material m;  // the paper's law: links soften and break under this shaking
  m.interaction_range = 1.5;
  m.damping = 0.0;
  SimulationSettings s = settings(0.4);
  s.simdPath = path;
  Simulation sim(lattice(14), m, s);  // enough pairs for threads to split
  randomMotion(sim, 10.0, 500.0);
  for (int i = 0; i < steps; ++i) sim.step();
  EXPECT_GT(sim.brokenLinks(), 0u);
  return stateHash(sim);
}

TEST(Reproducibility, SameBitsOnEverySimdPath) {
  // links soften, break and become contacts: every group of links meets the scalar law
  // and the lanes, on one and two threads
  const std::uint64_t reference = runHash(1, SimdPath::scalar, 150);
  for (SimdPath path : availableSimdPaths())
    for (int threads : {1, 2})
      EXPECT_EQ(runHash(threads, path, 150), reference) << name(path) << ", " << threads;
  omp_set_num_threads(omp_get_num_procs());
}

TEST(Reproducibility, SameRunSameBitsAcrossThreadCounts) {
  const std::uint64_t one = runHash(1), again = runHash(1), two = runHash(2);
  EXPECT_EQ(one, again);
  EXPECT_EQ(one, two);
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
}  // namespace demcrete::test
