#pragma once
// The specimen as its bodies bound it (SPEC section 7): its extent along each coordinate
// axis and the area each driven body pushes on, from which a body's stress follows. A box
// is bounded by pairs of planes normal to the axes; a cylinder by a wall with a radial goal
// and a pair of planes (its platens) normal to its axis.
#include <numbers>
#include <vector>

#include "model/body.hpp"

namespace demcrete {

// the two planes driven along coordinate axis `axis`, low (normal toward -axis) and high;
// -1 where there is none
struct PlanePair {
  int lo = -1, hi = -1;
  bool complete() const { return lo >= 0 && hi >= 0; }
};
inline PlanePair planePair(const std::vector<Body>& bodies, int axis) {
  PlanePair pair;
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    const Body& b = bodies[n];
    if (b.shape != BodyShape::plane || int(b.goal) != axis) continue;
    (component(b.normal, axis) < 0 ? pair.lo : pair.hi) = int(n);
  }
  return pair;
}

// the cylinder wall with the radial goal, or -1
inline int radialWall(const std::vector<Body>& bodies) {
  for (std::size_t n = 0; n < bodies.size(); ++n)
    if (bodies[n].goal == BodyGoal::radial) return int(n);
  return -1;
}

// the coordinate axis a unit vector lies along (its largest component)
inline int dominantAxis(const Vec3& v) {
  const double x = std::abs(v.x), y = std::abs(v.y), z = std::abs(v.z);
  return x >= y && x >= z ? 0 : (y >= z ? 1 : 2);
}

// the specimen's extent along a coordinate axis: the distance between its two planes, else
// the wall's diameter across its axis, else the wall's length along it; 0 if unbounded
inline double specimenLength(const std::vector<Body>& bodies, int axis) {
  const PlanePair pair = planePair(bodies, axis);
  if (pair.complete())
    return component(bodies[pair.hi].position, axis) - component(bodies[pair.lo].position, axis);
  const int wall = radialWall(bodies);
  if (wall < 0) return 0;
  const Body& w = bodies[wall];
  return dominantAxis(w.normal) == axis ? w.length : 2.0 * w.radius;
}

// the area a driven body pushes on [m^2]: a plane, the specimen's cross-section normal to
// it (the product of the other two extents for a box, pi R^2 inside a wall); the wall, its
// lateral surface between the platens; 0 for an undriven body
inline double bodyArea(const std::vector<Body>& bodies, int n) {
  const Body& b = bodies[n];
  const int wall = radialWall(bodies);
  if (b.goal == BodyGoal::none) return 0;
  if (b.goal == BodyGoal::radial)
    return 2.0 * std::numbers::pi * b.radius * specimenLength(bodies, dominantAxis(b.normal));
  if (wall >= 0) return std::numbers::pi * bodies[wall].radius * bodies[wall].radius;
  const int axis = int(b.goal);
  double area = 1;
  for (int other = 0; other < 3; ++other)
    if (other != axis) area *= specimenLength(bodies, other);
  return area;
}

// a driven body's compressive stress [Pa]
inline double bodyStress(const std::vector<Body>& bodies, int n) {
  return bodies[n].normalForce / bodyArea(bodies, n);
}

}  // namespace demcrete
