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

// the lowest of dot(x, n) over the projectile's points x (its tip and its shank's two rims)
double lowestAlong(const Body& projectile, const Vec3& n);

// the projectile of the shot at the sample, aimed (setup/impact_config.hpp); ConfigErrors: a
// sample that is not a box, a projectile that overlaps spheres at the start, a duration
// that ends before it reaches the face
Body impactProjectile(const ImpactConfig& c, const Sample& sample);

struct RunLog;
// the summary's "impact": the striking and residual velocities (the mean along the shot line
// over the last residual_window of rows), whether it perforated, the penetration depth, the
// projectile's travel per step in smallest radii, and the links broken by depth from the
// struck face (in tenths of the target's thickness along its normal)
nlohmann::ordered_json impactJson(const ImpactConfig& c, const Sample& sample, const RunLog& log,
                                  const ImpactWatch& watch, const Body& projectile, double dt,
                                  const std::vector<BrokenLink>& broken);

}  // namespace demcrete
