// Cost of one law evaluation (kinematics in, forces and updated state out), by branch, and of
// the cell grid's pair search.
// Run: build/release/bench/law_bench   (numbers in docs/PERFORMANCE.md)
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <omp.h>

#include "detect/cell_grid.hpp"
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

// the cell grid's pair search (detect/cell_grid.hpp) on n spheres in the random order a
// packing draws them, about 8 partners each at a Verlet skin: the search the packer and the
// contact detection run
void pairSearch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(3);
  const double side = std::cbrt(double(n)) * 2e-3;
  std::uniform_real_distribution<double> x(0, side), y(0, 0.3 * side), r(0.6e-3, 1.2e-3);
  std::vector<Vec3> position(n);
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    position[i] = {x(rng), y(rng), x(rng)};
    radius[i] = r(rng);
  }
  omp_set_num_threads(static_cast<int>(state.range(1)));
  std::size_t pairs = 0;
  for (auto _ : state) {
    const std::vector<IndexPair> found = pairsWithin(position, radius, 1.0, 0.3e-3);
    pairs = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["pairs"] = double(pairs);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(n));
}

BENCHMARK_CAPTURE(linkLaw, compression_linear, 0.001);
BENCHMARK_CAPTURE(linkLaw, compression_hardening, 0.02);
BENCHMARK_CAPTURE(linkLaw, tension, -0.0003);
BENCHMARK(contactLaw);
BENCHMARK(pairSearch)
    ->Args({100000, 1})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace demcrete

BENCHMARK_MAIN();
