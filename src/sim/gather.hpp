#pragma once
// Sums each sphere's interaction results into its force and torque, in the fixed order of
// the incidence lists (links, contacts, plate contacts): bitwise the same for any thread
// count.
#include "core/parallel.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

inline void addResults(const InteractionResults& r, const Incidence& inc, Index i, Vec3& force,
                       Vec3& torque) {
  for (Index e = inc.offsets[i]; e < inc.offsets[i + 1]; ++e) {
    const Index entry = inc.entries[e], k = entry >> 1;
    if (entry & 1u) {
      force += r.forceOnB[k];
      torque += r.torqueOnB[k];
    } else {
      force -= r.forceOnB[k];
      torque += r.torqueOnA[k];
    }
  }
}

inline void gatherForces(Particles& p, const Links& links, const Contacts& contacts,
                         const PlateContacts& plateContacts) {
  const long n = long(p.size());
#pragma omp parallel for schedule(static) if (n >= minParallelItems)
  for (long i = 0; i < n; ++i) {
    Vec3 force, torque;
    addResults(links.results, links.incidence, Index(i), force, torque);
    addResults(contacts.results, contacts.incidence, Index(i), force, torque);
    addResults(plateContacts.results, plateContacts.incidence, Index(i), force, torque);
    p.force[i] = force;
    p.torque[i] = torque;
  }
}

}  // namespace demcrete
