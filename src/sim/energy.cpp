#include "sim/energy.hpp"

#include <array>
#include <cmath>

#include "core/parallel.hpp"
#include "laws/law_energy.hpp"

namespace demcrete {

namespace {

// the four state sums of one thread
struct StoredSums {
  ExactSum kinetic, elastic, compaction, softening;
  void add(const StoredSums& o) {
    kinetic.add(o.kinetic);
    elastic.add(o.elastic);
    compaction.add(o.compaction);
    softening.add(o.softening);
  }
};

// f(i, sums) for every i < n, on the threads; exact sums, so any split gives the same bits
template <class F>
void addOver(std::size_t n, StoredSums& total, F f) {
#pragma omp parallel if (long(n) >= minParallelItems)
  {
    StoredSums mine;
#pragma omp for schedule(static)
    for (long i = 0; i < long(n); ++i) f(std::size_t(i), mine);
#pragma omp critical(demcrete_energy)
    total.add(mine);
  }
}

// a contact's springs: the linear normal one and the tangential history
void addContact(ExactSum& elastic, const PairConstants& c, double fn, const TangentialState& t) {
  const double e = 0.5 * fn * fn / c.kn + tangentialStored(c, t);
  if (e != 0) elastic.add(e);
}

template <class List>
void addContacts(StoredSums& total, const List& list, const Particles& p,
                 const StiffnessCoefficients& k, double radiusB, const SphereShare& share) {
  addOver(list.size(), total, [&](std::size_t c, StoredSums& s) {
    if (!share.has(list.a[c])) return;
    const double rb = radiusB > 0 ? radiusB : p.radius[list.b[c]];
    addContact(s.elastic, pairConstants(k, p.radius[list.a[c]], rb), list.results.normalForce[c],
               list.state[c]);
  });
}

}  // namespace

StoredEnergy storedEnergy(const Particles& p, const std::vector<Body>& bodies, const Links& links,
                          const Contacts& contacts, const BodyContacts& bodyContacts,
                          const MembraneBoundary* membrane, const LinkLaw& linkLaw,
                          const ContactLaw& contactLaw, double toForces, const SphereShare& share) {
  StoredSums total;
  const bool anyHeld = !p.heldBy.empty();
  addOver(p.size(), total, [&](std::size_t i, StoredSums& s) {
    if (anyHeld && p.heldBy[i] >= 0) return;  // part of its body
    if (!share.has(Index(i))) return;
    const double e = 0.5 * p.mass[i] * squaredNorm(p.velocity[i]) +
                     0.5 * p.inertia[i] * squaredNorm(p.spin[i]) +
                     toForces * (dot(p.velocity[i], p.force[i]) + dot(p.spin[i], p.torque[i]));
    if (e != 0) s.kinetic.add(e);
  });
  for (const Body& b : bodies) {
    if (b.freedom == BodyFreedom::prescribed || !share.ranks->root()) continue;
    const double e = 0.5 * b.mass * squaredNorm(b.velocity) +
                     0.5 * dot(b.angularVelocity, b.angularMomentum) +
                     toForces * (dot(b.velocity, b.force) + dot(b.angularVelocity, b.torque));
    if (e != 0) total.kinetic.add(e);
  }
  const LinkNormal& normal = linkLaw.normalLaw;
  addOver(links.size(), total, [&](std::size_t k, StoredSums& s) {
    const Index a = links.a[k], b = links.b[k];
    if (!share.has(a)) return;
    const LinkState state = links.state.get(k);
    const PairConstants c = pairConstants(linkLaw.stiffness, p.radius[a], p.radius[b]);
    const double fn = links.results.normalForce[k];
    if (state.broken) {
      addContact(s.elastic, c, fn, state.tangential);
    } else {
      const double e =
          linkNormalStored(normal, c, state.normal, fn) + tangentialStored(c, state.tangential);
      if (e != 0) s.elastic.add(e);
    }
    const double compacted = compactionDissipated(normal, c, state.normal);
    if (compacted != 0) s.compaction.add(compacted);
    const double softened = softeningDissipated(normal, c, state.normal);
    if (softened != 0) s.softening.add(softened);
  });
  addContacts(total, contacts, p, contactLaw.stiffness, 0.0, share);
  // a body contact has the sphere's radius on both sides
  addOver(bodyContacts.size(), total, [&](std::size_t c, StoredSums& s) {
    if (!share.has(bodyContacts.a[c])) return;
    const double r = p.radius[bodyContacts.a[c]];
    addContact(s.elastic, pairConstants(contactLaw.stiffness, r, r),
               bodyContacts.results.normalForce[c], bodyContacts.state[c]);
  });
  if (membrane)
    addContacts(total, membrane->contacts, p, contactLaw.stiffness, membrane->membrane.nodeRadius,
                share);
  std::array<ExactSum, 4> sums{total.kinetic, total.elastic, total.compaction, total.softening};
  share.ranks->sum(sums);
  total = {sums[0], sums[1], sums[2], sums[3]};
  return {total.kinetic.value(), total.elastic.value(), total.compaction.value(),
          total.softening.value()};
}

EnergyBalance energyBalance(const EnergyLedger& ledger, const StoredEnergy& stored) {
  EnergyBalance e;
  e.work = ledger.work.value() - ledger.workAhead;
  e.workIn = ledger.workIn.value();
  e.initial = ledger.initial;
  e.kinetic = stored.kinetic;
  e.elastic = stored.elastic;
  e.friction = ledger.law.friction.value();
  ExactSum compaction = ledger.compactionRemoved, softening = ledger.softeningRemoved;
  compaction.add(stored.compaction);
  softening.add(stored.softening);
  softening.add(ledger.law.softening);
  e.compaction = compaction.value();
  e.softening = softening.value();
  e.rolling = ledger.law.rolling.value();
  e.damping = ledger.damping.value();
  return e;
}

void retireLinks(EnergyLedger& ledger, const std::vector<RemovedLink>& removed, const LinkLaw& law,
                 const Particles& p, const SphereShare& share) {
  EnergyLedger mine;
  for (const RemovedLink& r : removed) {
    if (!share.has(r.a)) continue;
    const PairConstants c = pairConstants(law.stiffness, p.radius[r.a], p.radius[r.b]);
    const double compacted = compactionDissipated(law.normalLaw, c, r.state.normal);
    if (compacted != 0) mine.compactionRemoved.add(compacted);
    const double softened = softeningDissipated(law.normalLaw, c, r.state.normal);
    if (softened != 0) mine.softeningRemoved.add(softened);
    mine.law.add(releasedOnOpening(c, r.state.tangential, r.state.tangential));
  }
  // (the rank's part: the ledger adds the ranks' parts when read, sim/energy_ledger.hpp)
  ledger.compactionRemoved.add(mine.compactionRemoved);
  ledger.softeningRemoved.add(mine.softeningRemoved);
  ledger.law.add(mine.law);
}

void bodyLoads(const std::vector<Body>& bodies, std::vector<BodyLoad>& loads) {
  loads.clear();
  for (const Body& b : bodies) {
    // the radial direction is the contact normal of a wall's inside, against it otherwise
    const bool outward = b.shape == BodyShape::cylinder && b.inside;
    loads.push_back({b.force, b.torque, outward ? b.normalForce : -b.normalForce, b.velocity,
                     b.angularVelocity, b.radialVelocity});
  }
}

ExactSum bodyWork(const std::vector<BodyLoad>& before, const std::vector<Body>& bodies, double dt,
                  ExactSum& ahead, bool afterOnly) {
  ExactSum w;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodyLoad& l = before[k];
    const Body& b = bodies[k];
    // a membrane's body only reads its nodes (whatever the servo gives it to move by): the
    // nodes' work is membraneWork's
    if (b.shape == BodyShape::membrane) continue;
    if (b.freedom != BodyFreedom::prescribed) continue;  // part of the system
    // the spheres push on the body with l.force: the body does minus that on them, over the
    // half step before the positions and the half after
    const double powerBefore = dot(l.force, l.velocity) + dot(l.torque, l.angularVelocity) +
                               l.radialForce * l.radialVelocity;
    const double powerAfter = dot(l.force, b.velocity) + dot(l.torque, b.angularVelocity) +
                              l.radialForce * b.radialVelocity;
    if (powerBefore != 0 && !afterOnly) w.add(-0.5 * dt * powerBefore);
    if (powerAfter != 0) {
      w.add(-0.5 * dt * powerAfter);
      ahead.add(-0.5 * dt * powerAfter);
    }
  }
  return w;
}

ExactSum membraneWork(const MembraneBoundary& m, const std::vector<Vec3>& velocityBefore, double dt,
                      ExactSum& ahead, bool afterOnly) {
  ExactSum w;
  // (every rank's contacts: the work is the same on every rank, sim/energy_ledger.hpp)
  for (const NodeLoad& l : m.loads) {
    const Index j = l.node;
    const double before = dot(l.force, velocityBefore[j]);
    const double after = dot(l.force, m.velocity[j]);
    if (before != 0 && !afterOnly) w.add(-0.5 * dt * before);
    if (after != 0) {
      w.add(-0.5 * dt * after);
      ahead.add(-0.5 * dt * after);
    }
  }
  return w;
}

}  // namespace demcrete
