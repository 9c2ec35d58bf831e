#include "sim/motion_check.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sim/time_step.hpp"

namespace demcrete {

namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// the smallest finite critical step of the spheres now [s] (infinity when none is finite)
double criticalNow(const Simulation& sim) {
  const std::vector<double> critical = criticalTimeSteps(
      sim.particles, sim.links, sim.contacts, sim.linkLaw(), sim.contactLaw(), sim.bodyContacts);
  double lowest = std::numeric_limits<double>::infinity();
  for (double c : critical)
    if (std::isfinite(c) && c < lowest) lowest = c;
  return lowest;
}

}  // namespace

std::optional<std::string> checkMotion(const Simulation& sim) {
  const Particles& p = sim.particles;
  const double dt = sim.timeStep(), limit = blowUpSkinFraction * sim.detection().skin();
  std::string what;
  std::size_t sphere = 0;
  // the rank's own spheres (a ghost's force is not its whole force); any rank's blow-up
  // stops every rank
  const Domain& d = sim.domain();
  for (std::size_t i = d.ownedBegin; i < d.ownedEnd && what.empty(); ++i) {
    sphere = i;
    if (!finite(p.position[i]) || !finite(p.velocity[i]))
      what = "has a position or velocity that is not a finite number";
    else if (!finite(p.force[i]) || !finite(p.torque[i]))
      what = "has a force or torque that is not a finite number";
    else if (const double moved = dt * norm(p.velocity[i]); moved > limit)
      what = fmt::format("moved {:.3g} m in one step, more than {:g} of the skin ({:.3g} m)", moved,
                         blowUpSkinFraction, sim.detection().skin());
  }
  if (!d.ranks->any(!what.empty())) return std::nullopt;
  if (what.empty()) return fmt::format("blow-up at step {} on another rank", sim.steps());
  // above the largest safety a step may take on the estimate now (links stiffened faster
  // than the step was shortened), the step is to blame; within it, the loading
  const double critical = criticalNow(sim);
  const std::string cause =
      dt > maxTimeStepSafety * critical
          ? fmt::format(
                "the time step (dt {:.3g} s is above {:g} x the critical step estimated now, "
                "{:.3g} s: lower [simulation] time_step_safety)",
                dt, maxTimeStepSafety, critical)
          : fmt::format(
                "the loading rate (dt {:.3g} s is within {:g} x the critical step estimated "
                "now, {:.3g} s: lower the protocol's strain_rate or stress_rate, or set "
                "unbalanced_max)",
                dt, maxTimeStepSafety, critical);
  return fmt::format("blow-up at step {}: sphere {} (sample index {}) {}; likely cause: {}",
                     sim.steps(), d.gid[sphere], p.sampleIndex[sphere], what, cause);
}

}  // namespace demcrete
