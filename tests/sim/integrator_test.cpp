// The integrator (sim/integrator.hpp) on every SIMD path this CPU runs against the scalar
// update of each sphere: the same bits for every position, velocity and spin, with signs
// of every kind (+, -, +0, -0) in the velocities, spheres glued to a body, a tail of
// spheres after the last whole block, and one or two threads.
#include <omp.h>

#include <bit>
#include <cstdint>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "sim/integrator.hpp"

namespace demcrete {
// test names and failures print the path by name
inline void PrintTo(SimdPath path, std::ostream* os) { *os << name(path); }
}  // namespace demcrete

namespace demcrete::test {
namespace {

Particles spheres(std::size_t n, bool withHeld) {
  std::uint64_t state = 5;
  auto u = [&]() {  // in [-1, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * 0x1.0p-52 - 1.0;
  };
  // a component that is sometimes exactly +0 or -0
  auto component = [&](double scale) {
    const double x = u();
    return x > 0.9 ? 0.0 : (x < -0.9 ? -0.0 : scale * u());
  };
  auto vec = [&](double scale) {
    return Vec3{component(scale), component(scale), component(scale)};
  };
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    p.position.push_back(vec(0.05));
    p.velocity.push_back(vec(0.1));
    p.spin.push_back(vec(50.0));
    p.force.push_back(vec(1.0));
    p.torque.push_back(vec(1e-3));
    p.radius.push_back(1e-3 * (1.5 + 0.5 * u()));
    p.mass.push_back(4e-5 * (1.5 + 0.5 * u()));
    p.inertia.push_back(4e-11 * (1.5 + 0.5 * u()));
    p.densityScale.push_back(1.0);
    if (withHeld) p.heldBy.push_back(i % 97 == 3 ? std::int8_t(i % 6) : std::int8_t(-1));
  }
  return p;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expectSameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(bits(a[i].x), bits(b[i].x)) << what << ".x of sphere " << i;
    EXPECT_EQ(bits(a[i].y), bits(b[i].y)) << what << ".y of sphere " << i;
    EXPECT_EQ(bits(a[i].z), bits(b[i].z)) << what << ".z of sphere " << i;
  }
}

class Integrator : public ::testing::TestWithParam<SimdPath> {};

INSTANTIATE_TEST_SUITE_P(EverySimdPath, Integrator, ::testing::ValuesIn(availableSimdPaths()),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST_P(Integrator, GivesTheScalarUpdatesBits) {
  std::vector<Body> bodies(6);
  for (int k = 0; k < 6; ++k) {
    bodies[k].normal = double(boxPlaneSide(k)) * axisVector(boxPlaneAxis(k));
    bodies[k].velocity = (0.01 * (k + 1)) * bodies[k].normal;
  }
  bodies[5].angularVelocity = {0, 0, 3.0};  // a held sphere of a turning body moves with it
  const double damping = 0.4, dt = 1e-7;
  for (bool withHeld : {false, true})
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      Particles expected = spheres(2051, withHeld), actual = expected;
      for (int step = 0; step < 3; ++step) {
        for (std::size_t i = 0; i < expected.size(); ++i)
          integrateSphere(expected, bodies, damping, dt, i);
        integrate(actual, bodies, damping, dt, GetParam());
      }
      expectSameBits(expected.position, actual.position, "position");
      expectSameBits(expected.velocity, actual.velocity, "velocity");
      expectSameBits(expected.spin, actual.spin, "spin");
    }
  omp_set_num_threads(1);
}

}  // namespace
}  // namespace demcrete::test
