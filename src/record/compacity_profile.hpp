#pragma once
// The compacity profile of a sample: the solid volume fraction in layers by depth, the
// distance to the nearest wall (a box's six faces; a cylinder's curved wall, measured
// radially, and its two end planes), against the bulk deeper in. A random packing is
// looser next to a wall (the wall effect); the report says by how much (docs/SAMPLE.md).
//
// Each sphere's volume deeper than a depth t is integrated exactly slice by slice: a slice
// across the slicing axis (z for a box, the axis of a cylinder) is a disc, and its area
// inside the region deeper than t (a rectangle, or a circle for a cylinder) has a closed
// form; the slices' areas are integrated along the axis by Gauss-Legendre between their
// kinks (where a slice's circle touches an edge or a corner), 1e-9 relative on the tests'
// hand-derived volumes.
#include <vector>

#include "model/sample.hpp"

namespace demcrete {

struct CompacityProfile {
  double binWidth = 0;           // layer thickness [m]
  std::vector<double> edges;     // depths of the layers' bounds [m], from 0 at the wall
  std::vector<double> fraction;  // solid volume / layer volume, per layer
  double bulkDepth = 0;          // the bulk lies deeper than this [m]
  double bulk = 0;  // its solid fraction (0: the shape has no such core, or it is empty)
  // (fraction - bulk) / bulk for the layers shallower than bulkDepth, and the one of them
  // farthest from 0 (signed)
  std::vector<double> deviation;
  double worstDeviation = 0;
};

// the volume of a sphere (centre, radius) deeper than `depth` inside the shape [m^3]
double sphereVolumeDeeperThan(const Box& box, const SampleShape& shape, const Vec3& centre,
                              double radius, double depth);

// the volume of the shape deeper than `depth` [m^3]
double shapeVolumeDeeperThan(const Box& box, const SampleShape& shape, double depth);

// layers of binWidth from the wall to the deepest point; the last one may be thinner
CompacityProfile compacityProfile(const Sample& sample, double binWidth, double bulkDepth);

}  // namespace demcrete
