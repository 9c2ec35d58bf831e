// Cost of one law evaluation (kinematics in, forces and updated state out), by branch.
// Run: build/release/bench/law_bench   (numbers in docs/PERFORMANCE.md)
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "laws/material_laws.hpp"

namespace demcrete {
namespace {

constexpr double radius = 1.5e-3;

// n pairs with random normals and small random motions around strain `eps`
struct Batch {
  std::vector<PairKinematics> kinematics;
  std::vector<LinkState> links;
  std::vector<TangentialState> contacts;
};

Batch makeBatch(double eps, std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Batch b;
  const double dEq = 3.2e-3;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 dir{u(rng), u(rng), u(rng)};
    dir *= 1.0 / norm(dir);
    PairKinematics k;
    k.normal = dir;
    k.distance = dEq * (1.0 - eps * (1.0 + 0.01 * u(rng)));
    k.radiusA = radius * (1.0 + 0.3 * u(rng));
    k.radiusB = radius * (1.0 + 0.3 * u(rng));
    k.armA = armOfA(k.distance, k.radiusA, k.radiusB);
    k.armB = k.distance - k.armA;
    k.shearIncrement = tangentialPart(Vec3{u(rng), u(rng), u(rng)}, dir) * 1e-10;
    k.rotationIncrement = Vec3{u(rng), u(rng), u(rng)} * 1e-7;
    k.twistAngle = 1e-7 * u(rng);
    b.kinematics.push_back(k);
    b.links.push_back(LinkLaw::newState(dEq));
    b.contacts.emplace_back();
  }
  return b;
}

void linkLaw(benchmark::State& state, double eps) {
  const LinkLaw law = linkLawOf(Material{});
  Batch b = makeBatch(eps, 4096);
  for (auto _ : state) {
    for (std::size_t i = 0; i < b.links.size(); ++i) {
      const LawResult r = law(b.kinematics[i], b.links[i]);
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(b.links.size()));
}

void contactLaw(benchmark::State& state) {
  const ContactLaw law = contactLawOf(Material{});
  Batch b = makeBatch(0.0, 4096);
  for (auto& k : b.kinematics) k.distance = k.radiusA + k.radiusB - 1e-6;
  for (auto _ : state) {
    for (std::size_t i = 0; i < b.contacts.size(); ++i) {
      const LawResult r = law(b.kinematics[i], b.contacts[i]);
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(b.contacts.size()));
}

BENCHMARK_CAPTURE(linkLaw, compression_linear, 0.001);
BENCHMARK_CAPTURE(linkLaw, compression_hardening, 0.02);
BENCHMARK_CAPTURE(linkLaw, tension, -0.0003);
BENCHMARK(contactLaw);

}  // namespace
}  // namespace demcrete

BENCHMARK_MAIN();
