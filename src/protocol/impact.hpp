#pragma once
// An impact's projectile as the runner watches it (docs/IMPACT.md): the free body fired at
// the specimen (setup/impact_config.hpp), the struck face and the rear face (the specimen's
// plane bodies, removed, where they stood), and what the stop tests and the summary read of
// it each step: its speed against the striking speed, how deep its tip is past the struck
// face, and whether all of it has passed the rear face.
#include <nlohmann/json.hpp>

#include "protocol/protocol.hpp"
#include "record/broken_link_csv.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

struct ImpactWatch {
  int projectile = -1, face = -1, rear = -1;  // body indices
  double striking = 0;                        // [m/s]
  double stoppedFraction = 0, stoppedTime = 0;
  double exitTime = 0;  // past the rear face it flies on this long: the residual velocity's
                        // window lies wholly beyond the target [s]
};

// the watch of the protocol's projectile (none: projectile = -1); a ConfigError when a stage
// stops on the projectile and there is none
ImpactWatch impactWatch(const Simulation& sim, const Protocol& protocol);

struct ProjectileReading {
  double speed = 0;  // [m/s]
  double depth = 0;  // of its tip past the struck face, along the face's inward normal [m]
  bool beyondRear = false;
};
ProjectileReading readProjectile(const Simulation& sim, const ImpactWatch& watch);

// the lowest of dot(x, n) over the projectile's points x, for a unit n (its support point:
// model/projectile.hpp; an STL projectile's lowest vertex, its triangles `mesh` in its frame)
double lowestAlong(const Body& projectile, const Vec3& n, const TriangleMesh* mesh = nullptr);

// the spheres of the sample that the projectile overlaps: their centres inside it or less
// than their radius from its surface (an STL projectile: from its triangles `mesh`, in its
// frame, by detect/mesh_contact's distance, inside by the winding number)
std::size_t spheresOverlapping(const Body& projectile, const Sample& sample,
                               const TriangleMesh* mesh = nullptr);

// the projectile of the shot at the sample, aimed (setup/impact_config.hpp); ConfigErrors: a
// sample that is not a box, a projectile that overlaps spheres at the start, a duration
// that ends before it reaches the face
Body impactProjectile(const ImpactConfig& c, const Sample& sample);

// The craters: a sphere is gone from the target once it has moved more than a mean
// diameter from where it started, beyond the target's own drift (the spheres' median
// displacement, component by component: a free slab takes the projectile's momentum), or
// has lost every link it had. The entry crater holds
// the gone spheres that started in the half of the target by the struck face, the exit
// crater the others. A crater's volume is its spheres' solid volume over the sample's
// compacity (the hole they leave); its diameter that of the circle of the area of their
// footprint on the face's plane (their discs at their starting places, on a grid of cells
// R_min / 4 wide).
struct Crater {
  std::size_t spheres = 0;
  double volume = 0, diameter = 0;  // [m^3], [m]
};
struct Craters {
  Crater entry, exit;
};
// `start`: each sphere's position at the start (the particles' order); `linksAtStart` and
// `linksNow`: its links then, and its intact links now
Craters cratersOf(const Particles& p, const std::vector<Vec3>& start,
                  const std::vector<std::uint32_t>& linksAtStart,
                  const std::vector<std::uint32_t>& linksNow, const Box& box, const Shot& shot);
// the same of a simulation, from the reference's positions
Craters cratersOf(const Simulation& sim, const std::vector<Vec3>& start, const Box& box,
                  const Shot& shot);

struct RunLog;
// the summary's "impact": the striking and residual velocities (the mean along the shot line
// over the last residual_window of rows), whether it perforated, the penetration depth, the
// projectile's travel per step in smallest radii, and the links broken by depth from the
// struck face (in tenths of the target's thickness along its normal), and the craters
nlohmann::ordered_json impactJson(const ImpactConfig& c, const Sample& sample, const RunLog& log,
                                  const ImpactWatch& watch, const Body& projectile, double dt,
                                  const std::vector<BrokenLink>& broken, const Craters& craters);

}  // namespace demcrete
