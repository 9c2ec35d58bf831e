#pragma once
// Plates: the rigid walls around the sample (SPEC section 7), each a plane normal to a
// coordinate axis that moves only along it, and the sphere-plate contacts. Data only.
#include <vector>

#include "model/interactions.hpp"

namespace demcrete {

struct Plate {
  int axis = 0;            // 0: x, 1: y, 2: z
  int side = 1;            // +1: the plate at the high end (its spheres lie below), -1: low end
  double position = 0;     // the plane's coordinate along the axis [m]
  double velocity = 0;     // along the axis [m/s]
  double friction = 0;     // Coulomb coefficient with the spheres [-]
  double normalForce = 0;  // compressive force of the spheres on it, this step [N]
                           // (negative only when it holds a glued layer in tension)
  Vec3 force;              // total force of the spheres on it, this step [N]
  double stiffness = 0;    // summed normal stiffness of its touching spheres [N/m]
  bool active = true;      // false: removed (no contact with spheres; stays put, and its
                           // position still bounds the other plates' areas)
};

// the n-th plate of the six around a box: x-, x+, y-, y+, z-, z+
constexpr int plateAxis(int n) { return n / 2; }
constexpr int plateSide(int n) { return n % 2 == 0 ? -1 : 1; }

// the plate's unit normal pointing out of the sample, and its velocity as a vector
inline Vec3 outwardNormal(const Plate& p) {
  Vec3 n;
  (p.axis == 0 ? n.x : (p.axis == 1 ? n.y : n.z)) = double(p.side);
  return n;
}
inline Vec3 plateVelocity(const Plate& p) {
  Vec3 v;
  (p.axis == 0 ? v.x : (p.axis == 1 ? v.y : v.z)) = p.velocity;
  return v;
}

// signed distance from a sphere's centre to a plate, along the plate's outward normal
inline double distanceToPlate(const Vec3& x, const Plate& p) {
  const double c = p.axis == 0 ? x.x : (p.axis == 1 ? x.y : x.z);
  return p.side * (p.position - c);
}

// contacts of spheres with plates: a = sphere, b = plate index; incidence over spheres
using PlateContacts = PairList<TangentialState>;

}  // namespace demcrete
