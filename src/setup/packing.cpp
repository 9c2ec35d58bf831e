#include "setup/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/random.hpp"
#include "setup/overlap_relaxation.hpp"

namespace demcrete {
namespace {

constexpr double sphereVolumeFactor = 4.0 / 3.0 * std::numbers::pi;  // V = 4/3 pi R^3

void check(const PackSettings& s) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("packing: " + what); };
  if (s.n_particles <= 0) fail(fmt::format("n_particles = {}: must be > 0", s.n_particles));
  if (!(s.box.x > 0 && s.box.y > 0 && s.box.z > 0) || !std::isfinite(s.box.x + s.box.y + s.box.z))
    fail("every box side must be a finite length > 0");
  if (!(s.overlap_tolerance > 0) || !std::isfinite(s.overlap_tolerance))
    fail("overlap_tolerance must be > 0");
  if (s.explicitRadii()) {
    if (!(s.r_max >= s.r_min) || !std::isfinite(s.r_max))
      fail(fmt::format("r_min = {} > r_max = {}", s.r_min, s.r_max));
  } else {
    if (!(s.radius_ratio >= 1) || !std::isfinite(s.radius_ratio))
      fail(fmt::format("radius_ratio = {}: must be >= 1", s.radius_ratio));
    if (!(s.compacity > 0 && s.compacity <= maxCompacity))
      fail(fmt::format("compacity = {}: must be in (0, {}]", s.compacity, maxCompacity));
  }
}

}  // namespace

double expectedSolidVolume(std::int64_t n, double rMin, double rMax) {
  // the mean of R^3 for R uniform in [rMin, rMax]: (rMax^4 - rMin^4) / (4 (rMax - rMin))
  const double meanCube = rMax > rMin
                              ? (std::pow(rMax, 4) - std::pow(rMin, 4)) / (4 * (rMax - rMin))
                              : rMin * rMin * rMin;
  return double(n) * sphereVolumeFactor * meanCube;
}

Sample generatePacking(const PackSettings& settings, PackingLog* log) {
  check(settings);
  const auto n = static_cast<std::size_t>(settings.n_particles);
  const Box box{{0, 0, 0}, settings.box};
  Random random(settings.seed);

  // shapes: relative radii in [1, ratio], scaled so that the solid volume gives the
  // compacity (or the given bounds, with their compacity)
  std::vector<double> shape(n);
  double rMin = settings.r_min;
  if (settings.explicitRadii()) {
    for (double& u : shape) u = random.uniform(1.0, settings.r_max / settings.r_min);
  } else {
    double cubes = 0;
    for (double& u : shape) {
      u = random.uniform(1.0, settings.radius_ratio);
      cubes += u * u * u;
    }
    rMin = std::cbrt(settings.compacity * box.volume() / (sphereVolumeFactor * cubes));
  }
  const double rMax = rMin * *std::max_element(shape.begin(), shape.end());
  const double tolerance = settings.overlap_tolerance * rMin;
  const Vec3 size = box.size();
  if (std::min({size.x, size.y, size.z}) <= 2 * (rMax + tolerance))
    throw std::invalid_argument(
        fmt::format("packing: the box {} x {} x {} m is smaller than a sphere of radius {:.4g} m",
                    size.x, size.y, size.z, rMax));
  double solid = 0;
  for (double u : shape) solid += sphereVolumeFactor * std::pow(rMin * u, 3);
  const double compacity = solid / box.volume();
  if (settings.explicitRadii() && compacity > maxCompacity)
    throw std::invalid_argument(
        fmt::format("packing: these radii fill {:.4f} of the box; the method reaches {}", compacity,
                    maxCompacity));

  // positions uniform in the box, each sphere inside it at its final size
  std::vector<Vec3> position(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = rMin * shape[i];
    position[i].x = random.uniform(box.lo.x + r, box.hi.x - r);
    position[i].y = random.uniform(box.lo.y + r, box.hi.y - r);
    position[i].z = random.uniform(box.lo.z + r, box.hi.z - r);
  }

  // grow in equal compacity steps; the walls stand `tolerance` inside the box so that a
  // converged packing has no sphere crossing the real walls
  const GrowthSchedule& g = settings.growth;
  const Box walls{box.lo + Vec3{tolerance, tolerance, tolerance},
                  box.hi - Vec3{tolerance, tolerance, tolerance}};
  const double start = std::min(g.startCompacity, compacity);
  const int stages = compacity > g.startCompacity ? std::max(1, g.stages) : 1;
  std::vector<double> radius(n);
  PackingLog done;
  RelaxationResult last;
  for (int stage = 1; stage <= stages; ++stage) {
    const bool lastStage = stage == stages;
    const double stageCompacity = start + (compacity - start) * stage / stages;
    const double scale = lastStage ? rMin : rMin * std::cbrt(stageCompacity / compacity);
    for (std::size_t i = 0; i < n; ++i) radius[i] = scale * shape[i];
    RelaxationSettings relax;
    relax.tolerance = lastStage ? tolerance : g.stageTolerance * scale;
    relax.skin = g.skin * scale;
    relax.maxStep = g.maxStep * scale;
    relax.maxIterations = g.maxIterationsPerStage;
    relax.stallWindow = g.stallWindow;
    relax.stallDecrease = g.stallDecrease;
    last = relaxOverlaps(walls, radius, position, relax);
    done.iterations += last.iterations;
    done.listBuilds += last.listBuilds;
  }
  done.maxOverlap = last.maxOverlap / rMin;
  if (log) *log = done;
  if (!last.converged)
    throw std::runtime_error(fmt::format(
        "packing: {} at compacity {:.4f}: largest overlap {:.3g} R_min after {} iterations "
        "(allowed {}); a lower compacity relaxes (docs/SAMPLE.md: fewer spheres in the same "
        "box jam earlier)",
        last.stalled ? "jammed" : "no convergence", compacity, done.maxOverlap, last.iterations,
        settings.overlap_tolerance));

  Sample sample;
  sample.box = box;
  sample.position = std::move(position);
  sample.radius = std::move(radius);
  sample.seed = settings.seed;
  return sample;
}

}  // namespace demcrete
