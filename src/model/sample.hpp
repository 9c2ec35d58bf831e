#pragma once
// Sample: a packing of spheres in a box, a cylinder or a disc, as generated and saved; every
// test of a campaign starts from the same one. Data only, with the shape's geometry (its
// volume, whether a point is inside, a point's distance to the nearest wall). [m]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/vec3.hpp"

namespace demcrete {

struct Box {
  Vec3 lo, hi;  // opposite corners [m]
  Vec3 size() const { return hi - lo; }
  double volume() const {
    const Vec3 s = size();
    return s.x * s.y * s.z;
  }
};

// a cylinder is the experiments' specimen (axis along the axial y axis); a disc is a short
// cylinder for the splitting test (axis along z, so that the y platens load a diameter)
enum class ShapeKind { box, cylinder, disc };
inline const char* shapeName(ShapeKind kind) {
  return kind == ShapeKind::box ? "box" : kind == ShapeKind::cylinder ? "cylinder" : "disc";
}

// the specimen's shape; the sample's box is its bounding box, and a cylinder's axis runs
// through the box's centre
struct SampleShape {
  ShapeKind kind = ShapeKind::box;
  int axis = 1;         // the cylinder's axis: 0 x, 1 y, 2 z (unused for a box)
  double diameter = 0;  // cylinder or disc [m]
  double length = 0;    // along the axis: a cylinder's height, a disc's thickness [m]
  bool round() const { return kind != ShapeKind::box; }
  bool operator==(const SampleShape&) const = default;
};

struct Sample {
  Box box;  // the bounding box of the shape
  SampleShape shape;
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::uint64_t seed = 0;  // the RNG seed that made it (0: imported)
  std::size_t size() const { return radius.size(); }
};

// the volume inside the walls [m^3]
inline double shapeVolume(const Box& box, const SampleShape& shape) {
  if (!shape.round()) return box.volume();
  const double radius = 0.5 * shape.diameter;
  return std::numbers::pi * radius * radius * shape.length;
}

// a cylinder's distance from its axis to p [m]
inline double axisDistance(const Box& box, const SampleShape& shape, const Vec3& p) {
  const int a = (shape.axis + 1) % 3, b = (shape.axis + 2) % 3;
  const double da = component(p, a) - 0.5 * (component(box.lo, a) + component(box.hi, a));
  const double db = component(p, b) - 0.5 * (component(box.lo, b) + component(box.hi, b));
  return std::sqrt(da * da + db * db);
}

// the distance from p to the nearest wall, > 0 inside, < 0 outside [m]: the six faces of a
// box; the curved wall (radially) and the two end planes of a cylinder or disc
inline double wallDistance(const Box& box, const SampleShape& shape, const Vec3& p) {
  if (!shape.round()) {
    const Vec3 low = p - box.lo, high = box.hi - p;
    return std::min({low.x, low.y, low.z, high.x, high.y, high.z});
  }
  const double along = component(p, shape.axis);
  const double ends =
      std::min(along - component(box.lo, shape.axis), component(box.hi, shape.axis) - along);
  return std::min(ends, 0.5 * shape.diameter - axisDistance(box, shape, p));
}

inline double wallDistance(const Sample& sample, const Vec3& p) {
  return wallDistance(sample.box, sample.shape, p);
}

}  // namespace demcrete
