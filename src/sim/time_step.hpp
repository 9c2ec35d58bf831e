#pragma once
// The critical time step of each sphere, sqrt(m / K) over its summed translational
// stiffness and sqrt(I / K_rot) over its rotational one (SPEC section 5), and density
// scaling: the per-sphere mass factor that makes every sphere stable at a target step.
#include <vector>

#include "core/ranks.hpp"

#include "laws/contact_law.hpp"
#include "laws/link_law.hpp"
#include "model/body.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"

namespace demcrete {

// stiffness that spheres take from interactions outside these lists (a membrane's nodes),
// per sphere: translational [N/m] and rotational [N m/rad]
struct SphereStiffness {
  std::vector<double> translation, rotation;
};

// dt_i for every sphere (no safety factor); a sphere with no interaction gets +infinity
std::vector<double> criticalTimeSteps(const Particles& p, const Links& links,
                                      const Contacts& contacts, const LinkLaw& linkLaw,
                                      const ContactLaw& contactLaw,
                                      const BodyContacts& bodyContacts = {},
                                      const SphereStiffness* extra = nullptr);

// the first estimate for a material without links (granular, docs/CONFIG.md): every contact
// candidate (a pair within the skin) counted as touching, and a sphere without one as
// touching one sphere of its own size, so that a packing whose spheres do not touch yet
// gets the step it needs once they do; never +infinity
std::vector<double> contactTimeSteps(const Particles& p, const Contacts& contacts,
                                     const ContactLaw& contactLaw);

struct DensityScaling {
  double maxFactor = 1, meanFactor = 1;
};

// multiplies mass and inertia of each sphere of [begin, end) (a rank's own: sim/domain.hpp)
// by max(1, (target / (safety dt_i))^2); the factors' largest and mean over every rank's (a
// collective: the mean's sum exact)
DensityScaling scaleDensity(Particles& p, const std::vector<double>& critical, double safety,
                            double target, Index begin, Index end, const Ranks& ranks);

// the median of every rank's critical steps [begin, end) (a collective: rank 0 finds it)
double medianTimeStep(const std::vector<double>& critical, Index begin, Index end,
                      const Ranks& ranks);

}  // namespace demcrete
