#pragma once
// The settings of a simulation's time loop (sim/simulation.hpp): data only, so that the
// configs (setup/) can hold them without depending on the time loop.
#include <cstdint>

#include "core/ranks.hpp"
#include "core/simd_path.hpp"

namespace demcrete {

// the largest safety factor on the critical step estimate (sim/time_step.hpp) that a step
// may take: the estimate sqrt(m / K) over the summed stiffness lies under the
// central-difference limit by at least sqrt(2) (the highest frequency of a spring network is
// at most sqrt(2 K / m)), and the measured limit is 2-3 times the estimate
// (docs/QUASISTATIC.md)
inline constexpr double maxTimeStepSafety = 2.0;

// the widest Verlet skin a config may ask for, in R_min: beyond it the lists hold more
// pairs than a rebuild saves
inline constexpr double maxSkinFraction = 4.0;
// the blow-up guard (sim/motion_check.hpp) stops a run once a sphere has moved this share of
// the skin in one step: beyond half of it a gap can close between two detections unseen
inline constexpr double blowUpSkinFraction = 0.5;

// the rebalancing threshold unless a config says otherwise: a tenth over the mean costs a
// tenth of the run's speed, and a migration at 10^5 spheres costs about one step's time
inline constexpr double defaultRebalanceThreshold = 1.1;

struct SimulationSettings {
  double timeStepSafety = 0.5;  // dt = safety * min over spheres of sqrt(m / K) [-]
  double skinFraction = 0.2;    // Verlet skin of contact detection, in R_min [-]
  bool densityScaling = false;  // per-sphere mass scaling to a common target step
  double targetTimeStep = 0;    // with densityScaling [s]; 0: safety * median of dt_i
  double timeStep = 0;          // imposed step [s]; 0: from the estimate
  double maxTimeStep = 0;       // the estimate's step at most this [s] (an impact's: its
                                // projectile moves a set share of R_min a step); 0: no cap
  bool spatialOrder = true;     // store the spheres in Morton order (false: sample order)
  // re-estimate the critical step this often [steps] and shorten dt when compaction has
  // stiffened the links (never with an imposed step or density scaling); 0: never
  std::int64_t timeStepCheckInterval = 1000;
  // the build of the link loop and the integrator (core/simd_path.hpp); every path gives
  // the same bits
  SimdPath simdPath = activeSimdPath();
  // the ranks the run is split among (core/ranks.hpp, sim/domain.hpp); one: the whole sample
  // on this process
  const Ranks* ranks = &Ranks::self();
  // on several ranks, at a rebuild of the contacts the cuts move to even the ranks' work once
  // the largest exceeds the mean by this factor (sim/migration.hpp); 1: at every rebuild
  // whose work is uneven at all, 0: never. The bits do not depend on it.
  double rebalanceThreshold = defaultRebalanceThreshold;
};

}  // namespace demcrete
