#pragma once
// Bodies: the rigid boundaries of a run (SPEC section 7 and beyond: plates, a cylinder wall,
// a rigid sphere), each a shape with a pose and a motion, and the sphere-body contacts.
// The six plates around a box are six plane bodies. Data only, with the geometry every
// floor above needs: the distance from a sphere's centre to a body's surface, the normal
// toward it, and the body's velocity at a point.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <limits>

#include "core/quaternion.hpp"
#include "model/interactions.hpp"
#include "model/projectile.hpp"

namespace demcrete {

enum class BodyShape : std::uint8_t {
  plane,       // `position` a point of it, `normal` its unit normal out of the specimen
  cylinder,    // `position` the centre of its axis, `normal` the unit axis, `radius`,
               // `length` (0: unbounded); the spheres inside it (`inside`) or outside
  sphere,      // `position` its centre, `radius`; the spheres outside it
  mesh,        // `position` and `orientation` its frame, `mesh` its triangles (the simulation's
               // meshes[mesh], in that frame: detect/body_mesh.hpp)
  membrane,    // a membrane (model/membrane_boundary.hpp) seen as a cylinder: `position` on
               // its axis, `normal` the axis, `radius` the equivalent one; no body contacts
  projectile,  // a cylinder with an ogive, hemispherical or flat nose (model/projectile.hpp):
               // `position` its centre of mass, `normal` its axis toward the nose, `radius`
               // and `length` its shank's, `nose` its nose; the spheres outside it
};
constexpr int bodyShapeCount = 6;

// how a body moves: as prescribed (or driven by its goal), or free under the spheres' load
// on it (its `mass` and moments of inertia): along its `normal` only, or with all six
// degrees of freedom
enum class BodyFreedom : std::uint8_t { prescribed, axial, all };
constexpr int bodyFreedomCount = 3;

// which goal of a loading path drives a body (model/stage.hpp): the goal of a coordinate
// axis (a plane normal to it), the lateral goal as a radial servo (a cylinder wall around
// the loading axis), or none (a body that moves as prescribed)
enum class BodyGoal : std::int8_t { none = -1, x = 0, y = 1, z = 2, radial = 3 };

struct Body {
  std::string name;  // its columns in curve.csv, its entry in the snapshots
  BodyShape shape = BodyShape::plane;
  BodyGoal goal = BodyGoal::none;
  Vec3 position;              // [m]
  Vec3 normal{0, 1, 0};       // unit [-]
  double radius = 0;          // [m]
  double length = 0;          // [m]
  bool inside = true;         // cylinder: the spheres lie inside it
  Index mesh = 0;             // mesh: its index in the simulation's meshes
  Quaternion orientation;     // of its frame, turned by angularVelocity (every shape; a
                              // plane's or cylinder's `normal` turns on its own) [-]
  Vec3 velocity;              // of `position` [m/s]
  Vec3 angularVelocity;       // about `position` [rad/s]
  double radialVelocity = 0;  // d radius / dt (cylinder, sphere) [m/s]
  double friction = 0;        // Coulomb coefficient with the spheres [-]
  bool active = true;         // false: removed (touches no sphere; stays put, and its
                              // position still bounds the other bodies' areas)
  ProjectileNose nose;        // projectile: its nose
  // free motion (freedom axial or all): its mass, its moments of inertia about `position`
  // (its centre of mass) along `normal` and across it (a body symmetric about its normal),
  // and its angular momentum about `position`
  BodyFreedom freedom = BodyFreedom::prescribed;
  double mass = 0;                                 // [kg]
  double axialInertia = 0, transverseInertia = 0;  // [kg m^2]
  Vec3 angularMomentum;                            // [kg m^2/s]
  // measured this step, of the spheres on it
  double normalForce = 0;  // compressive force [N] (negative only when it holds a glued
                           // layer in tension)
  Vec3 force;              // total force [N]
  Vec3 torque;             // about `position` [N m]
  double stiffness = 0;    // summed normal stiffness of its touching spheres [N/m]
};

// the n-th plane of the six around a box: x-, x+, y-, y+, z-, z+, and its name
constexpr int boxPlaneAxis(int n) { return n / 2; }
constexpr int boxPlaneSide(int n) { return n % 2 == 0 ? -1 : 1; }
constexpr const char* boxPlaneNames[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};

// where a sphere's centre x stands to a body: the distance from x to the body's surface
// (negative once x is past it) and the unit normal from x toward the surface
struct BodySurface {
  double distance = 0;  // [m]
  Vec3 normal;          // [-]
};

// a cylinder's or sphere's radial direction at x, and x's distance from the axis or centre
struct Radial {
  Vec3 direction;  // unit, away from the axis (centre) [-]
  double rho = 0;  // [m]
};
// a unit vector normal to the unit vector n
inline Vec3 anyPerpendicular(const Vec3& n) {
  const Vec3 t = tangentialPart(axisVector(std::abs(n.x) < 0.5 ? 0 : 1), n);
  return t * (1.0 / norm(t));
}
inline Radial radialAt(const Body& b, const Vec3& x) {
  Vec3 r = x - b.position;
  if (b.shape == BodyShape::cylinder || b.shape == BodyShape::membrane)
    r = tangentialPart(r, b.normal);
  const double rho = norm(r);
  // on the axis (or at the centre) every radial direction is as good as another
  if (!(rho > 0)) return {anyPerpendicular(b.normal), 0.0};
  return {r * (1.0 / rho), rho};
}

inline BodySurface surfaceOf(const Body& b, const Vec3& x) {
  switch (b.shape) {
    case BodyShape::plane: return {dot(b.position - x, b.normal), b.normal};
    case BodyShape::cylinder:
    case BodyShape::membrane: {
      const Radial r = radialAt(b, x);
      if (b.inside) return {b.radius - r.rho, r.direction};
      return {r.rho - b.radius, -r.direction};
    }
    case BodyShape::sphere: {
      const Radial r = radialAt(b, x);
      return {r.rho - b.radius, -r.direction};
    }
    // a mesh's surface is its triangles' (detect/mesh_contact.hpp): no analytic distance
    case BodyShape::mesh: return {std::numeric_limits<double>::infinity(), {}};
    case BodyShape::projectile: {
      // in its meridian plane: u back from the tip along the axis, rho from the axis
      const Vec3 tip = b.position + b.nose.tipDistance * b.normal;
      const Vec3 r = tangentialPart(x - tip, b.normal);
      const double rho = norm(r);
      const Vec3 radial = rho > 0 ? r * (1.0 / rho) : anyPerpendicular(b.normal);
      const MeridianSurface m =
          projectileMeridian(b.nose, b.radius, b.length, dot(tip - x, b.normal), rho);
      return {m.distance, (-m.du) * b.normal + m.drho * radial};
    }
  }
  return {};
}

// a bounded cylinder touches only the spheres beside its length (within `margin` beyond its
// ends: detection's candidates take the skin)
inline bool withinLength(const Body& b, const Vec3& x, double margin = 0) {
  return b.shape != BodyShape::cylinder || b.length <= 0 ||
         std::abs(dot(x - b.position, b.normal)) <= 0.5 * b.length + margin;
}

// the velocity of the body's material point at x (on its surface) [m/s]; a cylinder's or a
// sphere's radius rate moves its surface along its radial direction
inline Vec3 bodyVelocityAt(const Body& b, const Vec3& x) {
  Vec3 v = b.velocity;
  if (!(b.angularVelocity == Vec3{})) v += cross(b.angularVelocity, x - b.position);
  if (b.radialVelocity != 0 && (b.shape == BodyShape::cylinder || b.shape == BodyShape::sphere))
    v += b.radialVelocity * radialAt(b, x).direction;
  return v;
}

// contacts of spheres with bodies: a = sphere, b = body index, sorted by (a, b, feature);
// incidence over spheres. `feature` keys a mesh's contacts, one per face, edge or vertex
// (detect/body_mesh.hpp: meshFeatureKey); 0 for the analytic shapes, which touch a sphere
// once
struct BodyContacts : PairList<TangentialState> {
  std::vector<std::uint64_t> feature;
};

}  // namespace demcrete
