#pragma once
// Adds each sphere's contact and body-contact results to its force and torque, in the
// fixed order of the incidence lists, after the links' sums (which the link loop already
// put there, in the same order: sim/link_loop.hpp): bitwise the same for any thread count.
#include "core/parallel.hpp"
#include "model/body.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"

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

inline void gatherForces(Particles& p, const Contacts& contacts, const BodyContacts& bodyContacts) {
  if (contacts.size() == 0 && bodyContacts.size() == 0) return;
  const long n = long(p.size());
#pragma omp parallel for schedule(static) if (n >= minParallelItems)
  for (long i = 0; i < n; ++i) {
    Vec3 force = p.force[i], torque = p.torque[i];
    addResults(contacts.results, contacts.incidence, Index(i), force, torque);
    addResults(bodyContacts.results, bodyContacts.incidence, Index(i), force, torque);
    p.force[i] = force;
    p.torque[i] = torque;
  }
}

}  // namespace demcrete
