#pragma once
// Overlap relaxation: moves spheres of fixed radii inside a box or a cylinder until no two overlap
// by more than a tolerance and none overlaps a wall by more than it. It minimises the harmonic
// overlap energy E = 1/2 sum (overlap)^2 over sphere pairs and sphere-wall pairs with FIRE
// (Bitzek et al. 2006, Phys. Rev. Lett. 97, 170201; the semi-implicit Euler form of
// Guenole et al. 2020), unit masses and unit stiffness, so time and force are in units of
// length. Frictionless and serial: the same input gives the same bits. Pairs come from a
// Verlet list (`pairsWithin` with a skin), rebuilt when a sphere has moved more than half
// the skin since the last build.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "model/sample.hpp"

namespace demcrete {

struct RelaxationSettings {
  double tolerance = 0;  // converged when every overlap is below it [m]
  double skin = 0;       // Verlet-list skin [m]
  double maxStep = 0;    // largest move of a sphere in one iteration [m]
  std::int64_t maxIterations = 0;
  // jamming: give up when the largest overlap has not fallen by stallDecrease (a fraction)
  // over the last stallWindow iterations
  std::int64_t stallWindow = 0;
  double stallDecrease = 0;
};

struct RelaxationResult {
  bool converged = false;
  bool stalled = false;  // stopped because the overlaps no longer fell (jammed)
  std::int64_t iterations = 0;
  std::int64_t listBuilds = 0;
  double maxOverlap = 0;  // the largest sphere-sphere or sphere-wall overlap at the end [m]
};

// relaxes `position` in place; `walls` is the box the spheres must stay inside, or the
// bounding box of `shape` when it is round: a cylinder's curved wall pushes a
// sphere back radially by its overlap (r + its centre's distance to the axis - D/2), the two
// end planes as a box's walls
RelaxationResult relaxOverlaps(const Box& walls, const SampleShape& shape,
                               const std::vector<double>& radius, std::vector<Vec3>& position,
                               const RelaxationSettings& settings);

}  // namespace demcrete
