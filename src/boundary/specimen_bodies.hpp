#pragma once
// The bodies a specimen comes with (docs/CONFIG.md, [[body]]): a box between six planes at
// its faces (x_lo, x_hi, y_lo, y_hi, z_lo, z_hi), each driven by the goal of its axis; a
// cylinder around the loading axis between two platens normal to it (y_lo, y_hi) inside a
// rigid wall whose radius a radial servo drives ("wall": the experiments' confinement as
// a rigid cylinder, M0). The platens carry platenFriction, the lateral bodies
// lateralFriction.
#include <vector>

#include "model/body.hpp"
#include "model/sample.hpp"

namespace demcrete {

inline std::vector<Body> boxPlanes(const Box& box, double lateralFriction, double platenFriction,
                                   int loadingAxis) {
  std::vector<Body> planes;
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  for (int n = 0; n < 6; ++n) {
    const int axis = boxPlaneAxis(n), side = boxPlaneSide(n);
    Body b;
    b.name = boxPlaneNames[n];
    b.shape = BodyShape::plane;
    b.goal = BodyGoal(axis);
    b.normal = double(side) * axisVector(axis);
    // the face's centre
    b.position = centre;
    component(b.position, axis) = component(side > 0 ? box.hi : box.lo, axis);
    b.friction = axis == loadingAxis ? platenFriction : lateralFriction;
    planes.push_back(b);
  }
  return planes;
}

// the cylinder's two platens and its wall; the cylinder's axis is the loading axis, through
// the box's centre, its diameter and height the box's extents
inline std::vector<Body> cylinderBodies(const Box& box, double diameter, double lateralFriction,
                                        double platenFriction, int loadingAxis) {
  std::vector<Body> bodies;
  for (const Body& b : boxPlanes(box, lateralFriction, platenFriction, loadingAxis))
    if (int(b.goal) == loadingAxis) bodies.push_back(b);
  Body wall;
  wall.name = "wall";
  wall.shape = BodyShape::cylinder;
  wall.goal = BodyGoal::radial;
  wall.position = 0.5 * (box.lo + box.hi);
  wall.normal = axisVector(loadingAxis);
  wall.radius = 0.5 * diameter;
  wall.length = 0;  // unbounded: the platens close the specimen
  wall.inside = true;
  wall.friction = lateralFriction;
  bodies.push_back(wall);
  return bodies;
}

// the specimen's own bodies: a cylinder along the loading axis gets the platens and the
// wall; a box, and a disc (a short cylinder across the loading axis, for the splitting test
// between the platens of its bounding box), the six planes
inline std::vector<Body> specimenBodies(const Sample& sample, double lateralFriction,
                                        double platenFriction, int loadingAxis) {
  if (sample.shape.kind == ShapeKind::cylinder && sample.shape.axis == loadingAxis)
    return cylinderBodies(sample.box, sample.shape.diameter, lateralFriction, platenFriction,
                          loadingAxis);
  return boxPlanes(sample.box, lateralFriction, platenFriction, loadingAxis);
}

}  // namespace demcrete
