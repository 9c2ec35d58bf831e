#include "setup/overlap_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detect/cell_grid.hpp"

namespace demcrete {
namespace {

// FIRE parameters of Bitzek et al. (2006), in time units of sqrt(mass / stiffness) = 1
constexpr double dtStart = 0.05;
// measured on 10,000-sphere packings at compacity 0.60-0.63: steps above about 0.65
// oscillate (the stiffest modes, spheres with 12-14 contacts, become unstable), 0.5 was the
// fastest safe value (docs/SAMPLE.md)
constexpr double dtMax = 0.5;
constexpr int minPositiveSteps = 5;
constexpr double dtGrowth = 1.1;
constexpr double dtShrink = 0.5;
constexpr double alphaStart = 0.1;
constexpr double alphaDecay = 0.99;

// a cylinder's walls: the curved one pushes radially, the end planes along the axis
double cylinderWallForces(const Box& walls, const SampleShape& shape,
                          const std::vector<double>& radius, const std::vector<Vec3>& position,
                          std::vector<Vec3>& force) {
  double maxOverlap = 0;
  const int a = shape.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const double centreB = 0.5 * (component(walls.lo, b) + component(walls.hi, b));
  const double centreC = 0.5 * (component(walls.lo, c) + component(walls.hi, c));
  const double wallRadius = 0.5 * shape.diameter;
  const double lo = component(walls.lo, a), hi = component(walls.hi, a);
  for (std::size_t i = 0; i < position.size(); ++i) {
    const Vec3& p = position[i];
    const double r = radius[i];
    Vec3 f;
    const double along = component(p, a);
    if (along - lo < r) {
      component(f, a) += r - (along - lo);
      maxOverlap = std::max(maxOverlap, r - (along - lo));
    }
    if (hi - along < r) {
      component(f, a) -= r - (hi - along);
      maxOverlap = std::max(maxOverlap, r - (hi - along));
    }
    const double db = component(p, b) - centreB, dc = component(p, c) - centreC;
    const double rho = std::sqrt(db * db + dc * dc);
    const double overlap = r + rho - wallRadius;
    // rho > 0 whenever it overlaps: every sphere is thinner than the cylinder
    if (overlap > 0 && rho > 0) {
      component(f, b) -= db * (overlap / rho);
      component(f, c) -= dc * (overlap / rho);
      maxOverlap = std::max(maxOverlap, overlap);
    }
    force[i] = f;
  }
  return maxOverlap;
}

// harmonic overlap forces (unit stiffness: force = overlap); returns the largest overlap
double overlapForces(const Box& walls, const SampleShape& shape, const std::vector<double>& radius,
                     const std::vector<Vec3>& position, const std::vector<IndexPair>& pairs,
                     std::vector<Vec3>& force) {
  double maxOverlap = 0;
  const std::size_t n = position.size();

  // walls
  if (shape.round()) maxOverlap = cylinderWallForces(walls, shape, radius, position, force);
  for (std::size_t i = 0; i < n && !shape.round(); ++i) {
    const Vec3& p = position[i];
    const double r = radius[i];
    Vec3 f;
    auto wall = [&](double gapLow, double gapHigh, double& component) {
      if (gapLow < r) {
        component += r - gapLow;
        maxOverlap = std::max(maxOverlap, r - gapLow);
      }
      if (gapHigh < r) {
        component -= r - gapHigh;
        maxOverlap = std::max(maxOverlap, r - gapHigh);
      }
    };
    wall(p.x - walls.lo.x, walls.hi.x - p.x, f.x);
    wall(p.y - walls.lo.y, walls.hi.y - p.y, f.y);
    wall(p.z - walls.lo.z, walls.hi.z - p.z, f.z);
    force[i] = f;
  }

  // sphere pairs of the Verlet list
  for (const IndexPair& pair : pairs) {
    const Vec3 d = position[pair.b] - position[pair.a];
    const double contact = radius[pair.a] + radius[pair.b];
    const double d2 = squaredNorm(d);
    if (d2 >= contact * contact) continue;
    const double distance = std::sqrt(d2);
    const double overlap = contact - distance;
    maxOverlap = std::max(maxOverlap, overlap);
    // coincident centres: push apart along x rather than divide by zero
    const Vec3 f = distance > 0 ? d * (overlap / distance) : Vec3{overlap, 0, 0};
    force[pair.a] -= f;
    force[pair.b] += f;
  }
  return maxOverlap;
}

}  // namespace

RelaxationResult relaxOverlaps(const Box& walls, const SampleShape& shape,
                               const std::vector<double>& radius, std::vector<Vec3>& position,
                               const RelaxationSettings& settings) {
  const std::size_t n = position.size();
  RelaxationResult result;
  std::vector<Vec3> velocity(n), force(n), listOrigin;
  std::vector<IndexPair> pairs;
  auto buildList = [&] {
    std::vector<IndexPair>().swap(pairs);  // the old list goes before the search (peak memory)
    pairs = pairsWithin(position, radius, 1.0, settings.skin);
    listOrigin = position;
    ++result.listBuilds;
  };
  buildList();
  const double rebuildDistance2 = 0.25 * settings.skin * settings.skin;
  const double maxStep2 = settings.maxStep * settings.maxStep;

  double dt = dtStart, alpha = alphaStart;
  int positiveSteps = 0;
  double best = std::numeric_limits<double>::infinity(), windowBest = best;
  for (;; ++result.iterations) {
    result.maxOverlap = overlapForces(walls, shape, radius, position, pairs, force);
    if (result.maxOverlap < settings.tolerance) {
      result.converged = true;
      break;
    }
    if (result.iterations >= settings.maxIterations) break;

    // jammed: the largest overlap no longer falls
    best = std::min(best, result.maxOverlap);
    if (settings.stallWindow > 0 && result.iterations > 0 &&
        result.iterations % settings.stallWindow == 0) {
      if (best > (1 - settings.stallDecrease) * windowBest) {
        result.stalled = true;
        break;
      }
      windowBest = best;
    }

    // FIRE: speed up while the power is positive, stop and restart when it is not
    double power = 0;
    for (std::size_t i = 0; i < n; ++i) power += dot(force[i], velocity[i]);
    if (power > 0) {
      if (++positiveSteps > minPositiveSteps) {
        dt = std::min(dt * dtGrowth, dtMax);
        alpha *= alphaDecay;
      }
    } else {
      positiveSteps = 0;
      dt *= dtShrink;
      alpha = alphaStart;
      std::fill(velocity.begin(), velocity.end(), Vec3{});
    }

    // semi-implicit Euler, then turn the velocity toward the force
    double v2 = 0, f2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      velocity[i] += force[i] * dt;
      v2 += squaredNorm(velocity[i]);
      f2 += squaredNorm(force[i]);
    }
    const double mix = f2 > 0 ? alpha * std::sqrt(v2 / f2) : 0;
    bool stale = false;
    for (std::size_t i = 0; i < n; ++i) {
      velocity[i] = velocity[i] * (1 - alpha) + force[i] * mix;
      Vec3 step = velocity[i] * dt;
      // a capped step keeps large initial overlaps from throwing spheres across the box
      const double step2 = squaredNorm(step);
      if (step2 > maxStep2) {
        const double shrink = settings.maxStep / std::sqrt(step2);
        step *= shrink;
        velocity[i] *= shrink;
      }
      position[i] += step;
      stale = stale || squaredNorm(position[i] - listOrigin[i]) > rebuildDistance2;
    }
    if (stale) buildList();
  }
  return result;
}

}  // namespace demcrete
