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
  if (s.shape.round()) {
    if (!(s.shape.diameter > 0 && s.shape.length > 0) ||
        !std::isfinite(s.shape.diameter + s.shape.length))
      fail("the diameter and the length must be finite lengths > 0");
    if (s.shape.axis < 0 || s.shape.axis > 2)
      fail(fmt::format("axis {}: must be 0, 1 or 2", s.shape.axis));
  } else if (!(s.box.x > 0 && s.box.y > 0 && s.box.z > 0) ||
             !std::isfinite(s.box.x + s.box.y + s.box.z)) {
    fail("every box side must be a finite length > 0");
  }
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

// positions uniform in a cylinder, each sphere inside it at its final size: the cross
// section by rejection from its square, then the axial coordinate
void drawInCylinder(const Box& box, const SampleShape& shape, const std::vector<double>& radius,
                    Random& random, std::vector<Vec3>& position) {
  const int a = shape.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const double centreB = 0.5 * (component(box.lo, b) + component(box.hi, b));
  const double centreC = 0.5 * (component(box.lo, c) + component(box.hi, c));
  for (std::size_t i = 0; i < position.size(); ++i) {
    const double r = radius[i];
    const double reach = 0.5 * shape.diameter - r;  // largest distance of the centre to the axis
    double db = 0, dc = 0;
    do {
      db = random.uniform(-reach, reach);
      dc = random.uniform(-reach, reach);
    } while (db * db + dc * dc > reach * reach);
    component(position[i], b) = centreB + db;
    component(position[i], c) = centreC + dc;
    component(position[i], a) = random.uniform(component(box.lo, a) + r, component(box.hi, a) - r);
  }
}

}  // namespace

Box packingBox(const PackSettings& s) {
  if (!s.shape.round()) return {{0, 0, 0}, s.box};
  Vec3 hi{s.shape.diameter, s.shape.diameter, s.shape.diameter};
  component(hi, s.shape.axis) = s.shape.length;
  return {{0, 0, 0}, hi};
}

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
  const Box box = packingBox(settings);
  const SampleShape& shape = settings.shape;
  const double volume = shapeVolume(box, shape);
  Random random(settings.seed);

  // relative radii in [1, ratio], scaled so that the solid volume gives the
  // compacity (or the given bounds, with their compacity)
  std::vector<double> relative(n);
  double rMin = settings.r_min;
  if (settings.explicitRadii()) {
    for (double& u : relative) u = random.uniform(1.0, settings.r_max / settings.r_min);
  } else {
    double cubes = 0;
    for (double& u : relative) {
      u = random.uniform(1.0, settings.radius_ratio);
      cubes += u * u * u;
    }
    rMin = std::cbrt(settings.compacity * volume / (sphereVolumeFactor * cubes));
  }
  const double rMax = rMin * *std::max_element(relative.begin(), relative.end());
  const double tolerance = settings.overlap_tolerance * rMin;
  const Vec3 size = box.size();
  if (std::min({size.x, size.y, size.z}) <= 2 * (rMax + tolerance))
    throw std::invalid_argument(
        fmt::format("packing: the {} {} x {} x {} m is smaller than a sphere of radius {:.4g} m",
                    shapeName(shape.kind), size.x, size.y, size.z, rMax));
  double solid = 0;
  for (double u : relative) solid += sphereVolumeFactor * std::pow(rMin * u, 3);
  const double compacity = solid / volume;
  if (settings.explicitRadii() && compacity > maxCompacity)
    throw std::invalid_argument(
        fmt::format("packing: these radii fill {:.4f} of the shape; the method reaches {}",
                    compacity, maxCompacity));

  // positions uniform in the shape, each sphere inside it at its final size
  std::vector<Vec3> position(n);
  if (shape.round()) {
    std::vector<double> finalRadius(n);
    for (std::size_t i = 0; i < n; ++i) finalRadius[i] = rMin * relative[i];
    drawInCylinder(box, shape, finalRadius, random, position);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const double r = rMin * relative[i];
      position[i].x = random.uniform(box.lo.x + r, box.hi.x - r);
      position[i].y = random.uniform(box.lo.y + r, box.hi.y - r);
      position[i].z = random.uniform(box.lo.z + r, box.hi.z - r);
    }
  }

  // grow in equal compacity steps; the walls stand `tolerance` inside the box so that a
  // converged packing has no sphere crossing the real walls
  const GrowthSchedule& g = settings.growth;
  const Box walls{box.lo + Vec3{tolerance, tolerance, tolerance},
                  box.hi - Vec3{tolerance, tolerance, tolerance}};
  SampleShape wallShape = shape;
  wallShape.diameter -= 2 * tolerance;
  const double start = std::min(g.startCompacity, compacity);
  const int stages = compacity > g.startCompacity ? std::max(1, g.stages) : 1;
  std::vector<double> radius(n);
  PackingLog done;
  RelaxationResult last;
  for (int stage = 1; stage <= stages; ++stage) {
    const bool lastStage = stage == stages;
    const double stageCompacity = start + (compacity - start) * stage / stages;
    const double scale = lastStage ? rMin : rMin * std::cbrt(stageCompacity / compacity);
    for (std::size_t i = 0; i < n; ++i) radius[i] = scale * relative[i];
    RelaxationSettings relax;
    relax.tolerance = lastStage ? tolerance : g.stageTolerance * scale;
    relax.skin = g.skin * scale;
    relax.maxStep = g.maxStep * scale;
    relax.maxIterations = g.maxIterationsPerStage;
    relax.stallWindow = g.stallWindow;
    relax.stallDecrease = g.stallDecrease;
    last = relaxOverlaps(walls, wallShape, radius, position, relax);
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
  sample.shape = shape;
  sample.position = std::move(position);
  sample.radius = std::move(radius);
  sample.seed = settings.seed;
  return sample;
}

}  // namespace demcrete
