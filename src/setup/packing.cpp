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

void checkZone(const PackSettings& s);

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
  if (s.refine.given()) {
    checkZone(s);
    const std::int64_t inZone = refinedCount(s);
    if (inZone < 1 || inZone >= s.n_particles)
      fail(
          fmt::format("pack.refine would hold {} of the pack.n_particles = {} spheres; "
                      "allowed: a zone that holds at least one, with one outside it",
                      inZone, s.n_particles));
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

// a cylinder zone's bounding box in the sample's
Box zoneBounds(const RefinedZone& zone, const Box& sampleBox) {
  if (zone.kind != RefinedZone::Kind::cylinder) return sampleBox;
  Box b = sampleBox;
  for (int axis = 0; axis < 3; ++axis)
    if (axis != zone.axis) {
      component(b.lo, axis) = component(zone.centre, axis) - zone.radius;
      component(b.hi, axis) = component(zone.centre, axis) + zone.radius;
    }
  return b;
}

// the box clipped to the sample's
Box clipped(const Box& zone, const Box& sampleBox) {
  return {{std::max(zone.lo.x, sampleBox.lo.x), std::max(zone.lo.y, sampleBox.lo.y),
           std::max(zone.lo.z, sampleBox.lo.z)},
          {std::min(zone.hi.x, sampleBox.hi.x), std::min(zone.hi.y, sampleBox.hi.y),
           std::min(zone.hi.z, sampleBox.hi.z)}};
}

void checkZone(const PackSettings& s) {
  const RefinedZone& z = s.refine;
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("packing: pack.refine: " + what);
  };
  if (s.shape.round()) fail("not in a round sample; allowed: a box-shaped sample");
  if (s.explicitRadii()) fail("not with r_min and r_max; allowed: compacity and radius_ratio");
  if (!(z.radius_scale > 0 && z.radius_scale <= 1))
    fail(fmt::format("radius_scale = {}; allowed: a number in (0, 1]", z.radius_scale));
  const Box box = packingBox(s);
  if (z.kind == RefinedZone::Kind::cylinder) {
    if (z.axis < 0 || z.axis > 2) fail(fmt::format("axis {}; allowed: 0, 1 or 2", z.axis));
    const int b = (z.axis + 1) % 3, c = (z.axis + 2) % 3;
    const double cb = component(z.centre, b), cc = component(z.centre, c);
    if (!(z.radius > 0) || cb - z.radius < 0 || cc - z.radius < 0 ||
        cb + z.radius > component(box.hi, b) || cc + z.radius > component(box.hi, c))
      fail(fmt::format("radius = {} m; allowed: a cylinder inside the box", z.radius));
  } else if (!(z.volumeIn(box) > 0)) {
    fail("lo and hi give no volume in the box; allowed: a box overlapping it");
  }
}

// draws of one sphere's centre before the refined zone's room counts as none (a sliver);
// a draw lands in the zone's share of the volume, so a real zone takes a few
constexpr std::int64_t maxZoneTries = 1'000'000;

// the zone has room for its largest sphere, and leaves room outside it for the rest's
// largest: the box less that sphere's radius from each wall is not all in the zone
void checkZoneRoom(const RefinedZone& zone, const Box& box, const std::vector<double>& relative,
                   std::size_t outside, double rMin) {
  double zoneMax = 0, restMax = 0;  // the largest radii in and outside the zone
  for (std::size_t i = 0; i < relative.size(); ++i) {
    double& largest = i < outside ? restMax : zoneMax;
    largest = std::max(largest, rMin * relative[i]);
  }
  const bool cylinder = zone.kind == RefinedZone::Kind::cylinder;
  const Vec3 zoneSize = clipped(zone.box, box).size();
  if (cylinder ? !(zone.radius > zoneMax)
               : std::min({zoneSize.x, zoneSize.y, zoneSize.z}) <= 2 * zoneMax)
    throw std::invalid_argument(fmt::format(
        "packing: pack.refine: thinner than its largest sphere (radius {:.4g} m); allowed: a "
        "{} over {:.4g} m",
        zoneMax, cylinder ? "radius" : "side", cylinder ? zoneMax : 2 * zoneMax));
  const Vec3 inset{restMax, restMax, restMax};
  const Box room{box.lo + inset, box.hi - inset};
  // the zone is convex: the room is in it when its corners are
  bool allInside = true;
  for (int corner = 0; corner < 8; ++corner)
    allInside = allInside && zone.contains({corner & 1 ? room.hi.x : room.lo.x,
                                            corner & 2 ? room.hi.y : room.lo.y,
                                            corner & 4 ? room.hi.z : room.lo.z});
  if (allInside)
    throw std::invalid_argument(fmt::format(
        "packing: pack.refine leaves no room outside it for the rest's spheres (radius up to "
        "{:.4g} m); allowed: a zone that leaves part of the box that far from its walls",
        restMax));
}

}  // namespace

bool RefinedZone::contains(const Vec3& p) const {
  if (kind == Kind::box)
    return p.x >= box.lo.x && p.x <= box.hi.x && p.y >= box.lo.y && p.y <= box.hi.y &&
           p.z >= box.lo.z && p.z <= box.hi.z;
  if (kind != Kind::cylinder) return false;
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const double db = component(p, b) - component(centre, b);
  const double dc = component(p, c) - component(centre, c);
  return db * db + dc * dc <= radius * radius;
}

double RefinedZone::volumeIn(const Box& sampleBox) const {
  if (kind == Kind::cylinder)
    return std::numbers::pi * radius * radius * component(sampleBox.size(), axis);
  if (kind != Kind::box) return 0;
  const Vec3 e = clipped(box, sampleBox).size();
  return e.x > 0 && e.y > 0 && e.z > 0 ? e.x * e.y * e.z : 0;
}

std::int64_t refinedCount(const PackSettings& s) {
  if (!s.refine.given()) return 0;
  // counts per volume in the ratio 1 : 1 / scale^3 keep the compacity the same
  const double total = packingBox(s).volume();
  const double zone = s.refine.volumeIn(packingBox(s));
  const double denser = zone / std::pow(s.refine.radius_scale, 3);
  return std::llround(double(s.n_particles) * denser / (total - zone + denser));
}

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
  double cubes = 0;
  if (settings.explicitRadii()) {
    for (double& u : relative) u = random.uniform(1.0, settings.r_max / settings.r_min);
  } else {
    for (double& u : relative) {
      u = random.uniform(1.0, settings.radius_ratio);
      cubes += u * u * u;
    }
  }
  // the refined zone's spheres are the last ones, their radii scaled
  const RefinedZone& zone = settings.refine;
  const std::size_t outside = n - static_cast<std::size_t>(refinedCount(settings));
  const double smallest = zone.given() ? zone.radius_scale : 1.0;  // of the rest's R_min
  if (zone.given()) {
    cubes = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i >= outside) relative[i] *= zone.radius_scale;
      cubes += relative[i] * relative[i] * relative[i];
    }
  }
  if (!settings.explicitRadii())
    rMin = std::cbrt(settings.compacity * volume / (sphereVolumeFactor * cubes));
  const double rMax = rMin * *std::max_element(relative.begin(), relative.end());
  const double tolerance = settings.overlap_tolerance * rMin * smallest;
  const Vec3 size = box.size();
  if (std::min({size.x, size.y, size.z}) <= 2 * (rMax + tolerance))
    throw std::invalid_argument(
        fmt::format("packing: the {} {} x {} x {} m is smaller than a sphere of radius {:.4g} m",
                    shapeName(shape.kind), size.x, size.y, size.z, rMax));
  if (zone.given()) checkZoneRoom(zone, box, relative, outside, rMin);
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
    // outside the refined zone its spheres are redrawn until outside it; inside, until in
    // it (from its bounding box)
    const Box zoneBox =
        zone.kind == RefinedZone::Kind::box ? clipped(zone.box, box) : zoneBounds(zone, box);
    for (std::size_t i = 0; i < n; ++i) {
      const double r = rMin * relative[i];
      const bool inZone = i >= outside;
      const Box& from = inZone ? zoneBox : box;
      std::int64_t tries = 0;
      do {
        if (++tries > maxZoneTries)
          throw std::invalid_argument(fmt::format(
              "packing: pack.refine: no place {} the zone for a sphere of radius {:.4g} m in {} "
              "draws; allowed: a zone that leaves room {} it",
              inZone ? "inside" : "outside", r, maxZoneTries, inZone ? "inside" : "outside"));
        position[i].x =
            random.uniform(std::max(from.lo.x, box.lo.x + r), std::min(from.hi.x, box.hi.x - r));
        position[i].y =
            random.uniform(std::max(from.lo.y, box.lo.y + r), std::min(from.hi.y, box.hi.y - r));
        position[i].z =
            random.uniform(std::max(from.lo.z, box.lo.z + r), std::min(from.hi.z, box.hi.z - r));
      } while (zone.given() && zone.contains(position[i]) != inZone);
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
    relax.tolerance = lastStage ? tolerance : g.stageTolerance * scale * smallest;
    relax.skin = g.skin * scale * smallest;
    relax.maxStep = g.maxStep * scale * smallest;
    relax.maxIterations = g.maxIterationsPerStage;
    relax.stallWindow = g.stallWindow;
    relax.stallDecrease = g.stallDecrease;
    last = relaxOverlaps(walls, wallShape, radius, position, relax);
    done.iterations += last.iterations;
    done.listBuilds += last.listBuilds;
  }
  done.maxOverlap = last.maxOverlap / (rMin * smallest);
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
