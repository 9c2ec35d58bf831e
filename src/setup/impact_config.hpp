#pragma once
// The shot of `[protocol] type = "impact"` (docs/IMPACT.md): a rigid projectile
// ([protocol.projectile], model/projectile.hpp) fired at the specimen, free under the
// spheres' load on it. Keys, with their defaults:
//   [protocol]  velocity (the striking speed, toward the target, required), face ("y_hi":
//               the face struck), impact_point ([x, y, z] on that face: its centre),
//               angle (0 deg: the obliquity, the shot line tilted from the face's inward
//               normal toward the next axis: x for a y face, y for an x face, x for a z
//               face), standoff (from the nose's tip to the face at the start: the smallest
//               sphere radius), duration (the simulated time at most, required),
//               damping (0: none; Cundall's local damping is not physical in a wave
//               problem), residual_window ("0.1 ms": the residual velocity's mean),
//               stopped_fraction (0.01) and stopped_time ("0.1 ms"): the projectile has
//               stopped once its speed stays under that fraction of the striking speed that
//               long; max_travel (0.05: the time step at most so short that the projectile
//               moves this share of the smallest sphere radius a step at the striking speed)
//   [protocol.projectile]  nose ("ogive" | "hemispherical" | "flat"), diameter,
//               shank_length, crh (ogive: >= 0.5), mass (all required), freedom ("axial":
//               along its axis only | "all": six degrees of freedom), friction (0, with the
//               spheres), axial_inertia and transverse_inertia (about its centre of mass:
//               a uniform solid's); nose = "stl": a closed triangle mesh from `file`
//               (relative to the config's folder, as [[body]] meshes), `scale` (the file's
//               unit in metres: 1), `axis` (toward the nose in the file's frame: [0, 1, 0])
//               and mass (required), instead of diameter, shank_length and crh
//   [protocol]  yaw (0 deg, [0, 90): the projectile's axis tilted from the shot line by
//               that angle, toward the same axis as `angle`; its velocity stays along the
//               line; freedom = "all" only)
// Errors are ConfigErrors naming the key, the value and what is allowed.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <toml++/toml.h>

#include "core/vec3.hpp"
#include "model/body.hpp"
#include "model/sample.hpp"
#include "model/triangle_mesh.hpp"

namespace demcrete {

class TableReader;

// an impact re-estimates the critical step this often [steps]: compaction under the nose
// stiffens the links within a few hundred steps (a quasi-static test checks every 1,000)
inline constexpr std::int64_t impactTimeStepCheckInterval = 20;
// an impact's time_step_safety unless [simulation] gives one: 1.6, the quasi-static tests',
// let a sphere struck at 150 m/s blow up within 200 steps (1,200 spheres, 30 mm slab); at
// 1.0 the same shot closes its energy balance to 3e-4, and 0.8 changes its residual
// velocity by 1 % (docs/IMPACT.md)
inline constexpr double impactTimeStepSafety = 1.0;
// an impact's Verlet skin unless [simulation] gives one, in R_min (the lab tests' 0.2): the
// spheres the nose throws aside move half of 0.2 in a step or two, and every such move
// rebuilds the whole list (docs/PERFORMANCE.md, "Impact": 1.34 times faster than 0.2, and
// faster than 0.5 or 2, over the first 0.2 ms of a shot through the Hanchak slab)
inline constexpr double impactSkinFraction = 1.0;
// the debris of an impact moves up to this many times the projectile's travel in a step; the
// skin must leave the blow-up guard room for it (setup/run_config.cpp)
inline constexpr double impactDebrisTravel = 2.0;

// an STL projectile's triangles as read and scaled, compared by value
struct ProjectileMesh {
  TriangleMesh mesh;
  bool operator==(const ProjectileMesh& o) const {
    return mesh.vertex == o.mesh.vertex && mesh.triangle == o.mesh.triangle;
  }
};

struct ImpactConfig {
  std::string nose = "ogive";
  double diameter = 0, shank_length = 0, crh = 0;  // [m], [m], [-]
  std::string file;                                // nose = "stl": as resolved
  double scale = 1;                                // [m per file unit]
  Vec3 axis{0, 1, 0};                              // unit, in the file's frame [-]
  ProjectileMesh mesh;                             // [m], in the file's frame
  double mass = 0;                                 // [kg]
  std::string freedom = "axial";
  double friction = 0;
  std::optional<double> axial_inertia, transverse_inertia;  // [kg m^2]
  double velocity = 0;                                      // [m/s]
  std::string face = "y_hi";
  std::optional<Vec3> impact_point;  // [m]
  double angle = 0;                  // [deg]
  double yaw = 0;                    // [deg]
  std::optional<double> standoff;    // [m]
  double duration = 0;               // [s]
  double damping = 0;                // Cundall's coefficient [-]
  double residual_window = 1e-4;     // [s]
  double stopped_fraction = 0.01;    // [-]
  double stopped_time = 1e-4;        // [s]
  double max_travel = 0.05;          // [R_min per step]
  bool operator==(const ImpactConfig&) const = default;
};

// the impact keys of the [protocol] table `r` reads, and its [protocol.projectile] (an STL
// file relative to `configDir`)
ImpactConfig readImpact(TableReader& r, const std::filesystem::path& configDir = {});
// the same keys into the resolved [protocol] table
void insertImpact(toml::table& protocol, const ImpactConfig& c);

// a uniform solid projectile's volume, its centre of mass behind the tip and its moments
// of inertia about it per unit mass (the nose integrated by Simpson's rule)
struct ProjectileMass {
  double volume = 0;                 // [m^3]
  double tipDistance = 0;            // [m]
  double axial = 0, transverse = 0;  // [m^2]
};
ProjectileMass projectileMass(const ProjectileNose& nose, double radius, double shank);

// the projectile as a free body named "projectile": its shape, mass and inertia, its axis
// along +y at the origin, at rest. An STL projectile is a mesh body (its `mesh` index still
// to be set: Simulation::addMesh) in projectileMesh's frame: the solid's centre of mass at
// the origin, `axis` along +y (setup/mesh_solid.hpp: a uniform solid). Its `normal` is the
// axis, nose.tipDistance its farthest vertex along it, axialInertia the moment about it and
// transverseInertia the mean of the moments about two perpendicular axes across it (the
// same mean for any two): the free body's motion takes a body symmetric about its axis
// (boundary/body_motion.hpp)
Body projectileBody(const ImpactConfig& c);
// an STL projectile's triangles in its body's frame, wound outward (none for the analytic
// noses)
TriangleMesh projectileMesh(const ImpactConfig& c);

// the shot at a box specimen: the struck face (its plane body's index among the six:
// boxPlaneNames), the unit direction of flight and the point struck
// and the projectile's axis (the direction turned by the yaw toward the same axis)
struct Shot {
  int face = 3;
  Vec3 direction, point, axis;
};
// ConfigErrors: an impact point off the face, an angle of 90 deg or more
Shot shotAt(const ImpactConfig& c, const Box& box);

// the largest of dot(x - position, n) over the projectile's points x (its support along
// the unit n); `mesh`: an STL projectile's triangles in its frame (projectileMesh)
double projectileReach(const Body& projectile, const Vec3& n, const TriangleMesh* mesh = nullptr);

// the projectile on the shot line, its axis along shot.axis and its velocity along the
// line, `standoff` along the line from the face: from its tip with no yaw (its axis on
// the line), else the travel along the line before its lowest point toward the face
// reaches the face's plane; `mesh`: an STL projectile's triangles in its frame
void aimProjectile(Body& projectile, const Shot& shot, double standoff, double velocity,
                   const TriangleMesh* mesh = nullptr);

}  // namespace demcrete
