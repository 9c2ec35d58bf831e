#include "protocol/bench.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <utility>

#include <fmt/format.h>

#include "detect/link_detection.hpp"
#include "launch/slurm_tasks.hpp"
#include "setup/config_reader.hpp"
#include "setup/packing.hpp"
#include "setup/sample_file.hpp"
#include "sim/migration.hpp"
#include "sim/simulation.hpp"
#include "sim/state_hash.hpp"

namespace demcrete {

namespace {

using Clock = std::chrono::steady_clock;

// one-line errors naming the option, the value and what is allowed
void checkSettings(const BenchSettings& o) {
  auto fail = [](const std::string& option, const std::string& value, const char* allowed) {
    throw ConfigError(fmt::format("bench {} = {}: allowed: {}", option, value, allowed));
  };
  if (o.steps <= 0) fail("--steps", std::to_string(o.steps), "an integer > 0");
  if (o.threads < 0) fail("--threads", std::to_string(o.threads), "an integer > 0");
  if (o.particles <= 0) fail("--particles", std::to_string(o.particles), "an integer > 0");
  if (!(o.meanLinks > 0)) fail("--mean-links", fmt::format("{}", o.meanLinks), "a number > 0");
  if (o.interactionRange != 0 && !(o.interactionRange >= 1))
    fail("--interaction-range", fmt::format("{}", o.interactionRange), "a number >= 1");
  if (!std::isfinite(o.strainRate))
    fail("--strain-rate", fmt::format("{}", o.strainRate), "a finite number [1/s]");
  if (o.meshTriangles < 0)
    fail("--mesh-triangles", std::to_string(o.meshTriangles), "an integer >= 0");
  if (!(o.rebalanceThreshold == 0 || o.rebalanceThreshold >= 1))
    fail("--rebalance-threshold", fmt::format("{}", o.rebalanceThreshold), "0 (never) or >= 1");
  if (!o.sample.empty() && !o.importText.empty())
    fail("--import", o.importText, "either --sample or --import, not both");
}

// the sample: a file, an imported text, or the default packing
Sample benchSample(const BenchSettings& o) {
  if (!o.sample.empty()) return readSample(o.sample);
  if (!o.importText.empty()) return importSphereText(o.importText);
  PackSettings pack;
  pack.n_particles = o.particles;
  pack.seed = o.seed;
  return generatePacking(pack);
}

// n x n square cells of two triangles each, n^2 >= triangles / 2, over [lo, hi] in x and z
// at height y
TriangleMesh flatPlate(std::int64_t triangles, const Vec3& lo, const Vec3& hi, double y) {
  const auto n = std::int64_t(std::ceil(std::sqrt(double(triangles) / 2.0)));
  TriangleMesh m;
  for (std::int64_t i = 0; i <= n; ++i)
    for (std::int64_t j = 0; j <= n; ++j)
      m.vertex.push_back({lo.x + (hi.x - lo.x) * double(i) / double(n), y,
                          lo.z + (hi.z - lo.z) * double(j) / double(n)});
  auto id = [&](std::int64_t i, std::int64_t j) { return Index(i * (n + 1) + j); };
  for (std::int64_t i = 0; i < n; ++i)
    for (std::int64_t j = 0; j < n; ++j) {
      m.triangle.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.triangle.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  return m;
}

// the plate on the sample's top: just touching its highest sphere, a cell beyond its sides
// (the box of every rank's own spheres)
void addTopPlate(Simulation& sim, std::int64_t triangles) {
  const Particles& p = sim.particles;
  const Domain& d = sim.domain();
  Vec3 lo = p.position[d.ownedBegin], hi = p.position[d.ownedBegin];
  for (std::size_t i = d.ownedBegin; i < d.ownedEnd; ++i) {
    const Vec3& x = p.position[i];
    const double r = p.radius[i];
    lo = {std::min(lo.x, x.x - r), std::min(lo.y, x.y - r), std::min(lo.z, x.z - r)};
    hi = {std::max(hi.x, x.x + r), std::max(hi.y, x.y + r), std::max(hi.z, x.z + r)};
  }
  const Ranks& ranks = *d.ranks;
  lo = {ranks.min(lo.x), ranks.min(lo.y), ranks.min(lo.z)};
  hi = {ranks.max(hi.x), ranks.max(hi.y), ranks.max(hi.z)};
  const double margin = 0.05 * (hi.x - lo.x);
  const Vec3 grow{margin, 0, margin};
  Body plate;
  plate.name = "mesh";
  plate.shape = BodyShape::mesh;
  plate.mesh = sim.addMesh(flatPlate(triangles, lo - grow, hi + grow, hi.y));
  sim.setBodies({plate});
}

}  // namespace

nlohmann::json runBench(const BenchSettings& o) {
  const Ranks& ranks = Ranks::world();
  if (const std::string why = slurmTaskMismatch(ranks.size()); !why.empty()) throw ConfigError(why);
  checkSettings(o);
  if (o.threads > 0) omp_set_num_threads(o.threads);

  const auto t0 = Clock::now();
  Sample sample = benchSample(o);
  const double sampleSeconds = std::chrono::duration<double>(Clock::now() - t0).count();

  Material material;
  material.interaction_range =
      o.interactionRange > 0 ? o.interactionRange : interactionRangeFor(sample, o.meanLinks);
  SimulationSettings settings;
  settings.densityScaling = o.densityScaling;
  settings.ranks = &ranks;
  settings.rebalanceThreshold = o.rebalanceThreshold;
  // affine axial compression about the centre: v_y = -rate (y - y_centre)
  const double yCentre = 0.5 * (sample.box.lo.y + sample.box.hi.y);
  Simulation sim(std::move(sample), material, settings);  // the sample is freed once stored
  for (std::size_t i = 0; i < sim.particles.size(); ++i)
    sim.particles.velocity[i].y = -o.strainRate * (sim.particles.position[i].y - yCentre);
  if (o.meshTriangles > 0) addTopPlate(sim, o.meshTriangles);

  // the totals over the ranks (each interaction counted by the rank of its sphere a)
  const Domain& domain = sim.domain();
  auto total = [&](std::size_t mine) { return std::size_t(ranks.sum(std::int64_t(mine))); };
  auto own = [&](const std::vector<Index>& a) {
    std::size_t n = 0;
    for (const Index i : a) n += domain.owned(i);
    return n;
  };
  const std::size_t links = sim.initialLinks();
  const std::size_t spheres = domain.spheres();
  const double haloBefore = domain.haloSeconds;
  const std::uint64_t bytesBefore = domain.ghostBytesSent + domain.haloBytesSent;
  const auto t1 = Clock::now();
  const std::clock_t c1 = std::clock();
  for (std::int64_t s = 0; s < o.steps; ++s) sim.step();
  // the slowest rank's time
  const double wall = ranks.max(std::chrono::duration<double>(Clock::now() - t1).count());
  // the processor time of every thread of the process over the steps (on a loaded
  // machine, less disturbed than the wall time; with spinning threads it counts the spin)
  const double cpu = double(std::clock() - c1) / CLOCKS_PER_SEC;
  const std::size_t contacts = total(own(sim.contacts.a));
  const std::size_t bodyContacts = total(own(sim.bodyContacts.a));
  const std::size_t broken = sim.brokenLinks();
  const std::string stateHashText = fmt::format("{:016x}", stateHash(sim));
  const std::string particleHashText = fmt::format("{:016x}", particleHash(sim));
  const std::size_t ghosts = sim.particles.size() - (domain.ownedEnd - domain.ownedBegin);
  const double ghostShare = double(total(ghosts)) / double(spheres);
  const double ghostsMax = ranks.max(double(ghosts));
  // the links across a boundary, evaluated on both of their ranks
  const double twiceShare =
      double(total(sim.links.size())) / double(std::max<std::size_t>(1, total(own(sim.links.a)))) -
      1.0;
  const double imbalance = workImbalance(domain, sim.links, sim.contacts);
  const double haloBytes =
      double(total(std::size_t(domain.ghostBytesSent + domain.haloBytesSent - bytesBefore))) /
      double(o.steps);

  const double steps = double(o.steps);
  return {
      {"n_particles", spheres},
      {"n_links", links},
      {"n_contacts", contacts},
      {"n_mesh_triangles", sim.meshes().empty() ? 0 : sim.meshes()[0].local().triangle.size()},
      {"n_body_contacts", bodyContacts},
      {"steps", o.steps},
      {"ranks", ranks.size()},
      {"threads", omp_get_max_threads()},
      // on several ranks: the ghosts over the spheres, and the halo's bytes sent per step
      // (every rank's, the refreshes included)
      {"ghost_share", ghostShare},
      {"ghosts_per_rank_max", ghostsMax},
      {"links_twice_share", twiceShare},
      {"halo_bytes_per_step", haloBytes},
      // the slowest rank's time in the halo's exchanges (its waits for the others included)
      {"halo_s", ranks.max(domain.haloSeconds - haloBefore)},
      // the cuts' moves (sim/migration.hpp), the spheres that changed owner with them, and the
      // largest rank's work over the mean at the end
      {"rebalances", domain.rebalances},
      {"migrated_spheres", domain.migratedSpheres},
      {"work_imbalance", imbalance},
      {"simd_path", std::string(name(settings.simdPath))},
      {"wall_s", wall},
      {"cpu_s", cpu},
      {"steps_per_s", steps / wall},
      {"link_updates_per_s", double(links) * steps / wall},
      {"particle_steps_per_s", double(spheres) * steps / wall},
      {"dt", sim.timeStep()},
      {"critical_dt", sim.criticalTimeStep()},
      {"density_scaling", o.densityScaling},
      {"density_scale_max", sim.densityScaling().maxFactor},
      {"density_scale_mean", sim.densityScaling().meanFactor},
      {"interaction_range", material.interaction_range},
      {"mean_links", 2.0 * double(links) / double(spheres)},
      {"broken_links", broken},
      {"contact_rebuilds", sim.detection().rebuilds()},
      {"sample_s", sampleSeconds},
      {"state_hash", stateHashText},
      // positions and spins only: what state_hash was before checkpoints (docs/PERFORMANCE.md)
      {"particle_hash", particleHashText},
  };
}

}  // namespace demcrete
