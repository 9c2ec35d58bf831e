#pragma once
// The energy balance (docs/LAW.md, "Energy"), as YADE's O.energy and LAMMPS' thermo output
// keep it, in every run:
//   initial + work = kinetic + elastic + friction + compaction + softening + rolling + damping
// Every term is taken at the last step's positions x_n, where the interactions' forces and
// states are, although the velocities are half a step on (leapfrog):
// - work: what the bodies (plates, walls, any rigid body) and the membrane's nodes did on
//   the spheres through their contacts: step n's force times the mean of the velocities
//   before and after it (the leapfrog's own work), less the half past x_n;
// - kinetic: the spheres' translation and rotation, 1/2 m v(n+1/2)^2 - dt/2 v(n+1/2) . F_n
//   (leapfrog's 1/2 m v(n-1/2) . v(n+1/2) without damping), with any density scaling (the
//   masses the time loop moves), not the spheres glued to a body; and the free bodies'
//   (a projectile), 1/2 m v^2 + 1/2 w . L - dt/2 (v . F + w . T) the same way: a free
//   body is part of the system, so the spheres' load on it is no work;
// - elastic: stored in links, contacts, body and membrane contacts (laws/law_energy.hpp);
// - friction, rolling, softening: as the law counted them (LawResult::dissipated), with
//   compaction and the softening of intact links as functions of their history;
// - damping: Cundall's local damping, F_d . (v_before + v_after) / 2 dt per sphere, counted
//   by the integrator (sim/integrator.hpp) in blocks of spheres.
// `initial` is kinetic + elastic (and what the links' histories hold) after the first step's
// forces. The error is what is left;
// relative to initial + the work put in, it is what the tests bound.
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/ranks.hpp"
#include "detect/contact_detection.hpp"
#include "laws/contact_law.hpp"
#include "laws/link_law.hpp"
#include "model/body.hpp"
#include "model/membrane_boundary.hpp"
#include "model/particles.hpp"
#include "sim/energy_ledger.hpp"

namespace demcrete {

struct EnergyBalance {
  double work = 0, workIn = 0;                         // [J]
  double initial = 0, kinetic = 0, elastic = 0;        // [J]
  double friction = 0, compaction = 0, softening = 0;  // [J]
  double rolling = 0, damping = 0;                     // [J]
  // every field, in the order above (a checkpoint's row)
  static constexpr std::array<double EnergyBalance::*, 10> fields = {
      &EnergyBalance::work,       &EnergyBalance::workIn,    &EnergyBalance::initial,
      &EnergyBalance::kinetic,    &EnergyBalance::elastic,   &EnergyBalance::friction,
      &EnergyBalance::compaction, &EnergyBalance::softening, &EnergyBalance::rolling,
      &EnergyBalance::damping};

  double dissipated() const { return friction + compaction + softening + rolling + damping; }
  // what the balance misses [J]
  double error() const { return kinetic + elastic + dissipated() - initial - work; }
  // over the energy that came in: the initial energy and the work put in [-]
  double relativeError() const {
    const double scale = initial + workIn;
    return scale > 0 ? error() / scale : 0.0;
  }
};

// what is stored now, as functions of the state: the kinetic energy and the elastic energy
// of every interaction, the compaction and softening the links' histories hold
struct StoredEnergy {
  double kinetic = 0, elastic = 0, compaction = 0, softening = 0;  // [J]
};
// a rank's share of the sums (sim/domain.hpp): the spheres [begin, end), the interactions
// whose sphere a is one of them, the bodies on rank 0; the totals over `ranks`
struct SphereShare {
  Index begin = 0, end = std::numeric_limits<Index>::max();
  const Ranks* ranks = &Ranks::self();
  bool has(Index i) const { return i >= begin && i < end; }
};
// `toForces`: -dt/2 after a step (the velocities are half a step past the forces' positions),
// +dt/2 before the first motion (half a step before them)
StoredEnergy storedEnergy(const Particles& p, const std::vector<Body>& bodies, const Links& links,
                          const Contacts& contacts, const BodyContacts& bodyContacts,
                          const MembraneBoundary* membrane, const LinkLaw& linkLaw,
                          const ContactLaw& contactLaw, double toForces,
                          const SphereShare& share = {});

EnergyBalance energyBalance(const EnergyLedger& ledger, const StoredEnergy& stored);

// links compacted away: what their histories held leaves the state for the ledger; the
// springs of a broken link whose spheres moved apart since its last step let go (friction
// and rolling, as an opening contact)
// (those whose sphere a the share holds: the rank's part of the ledger)
void retireLinks(EnergyLedger& ledger, const std::vector<RemovedLink>& removed, const LinkLaw& law,
                 const Particles& p, const SphereShare& share = {});

// the bodies as the servo found them: the spheres' load on each (before the membrane's nodes
// add theirs to the platens) and its velocities before the servo set the step's
struct BodyLoad {
  Vec3 force, torque;
  double radialForce = 0;  // along the radial direction, outward [N]
  Vec3 velocity, angularVelocity;
  double radialVelocity = 0;
};
void bodyLoads(const std::vector<Body>& bodies, std::vector<BodyLoad>& loads);
// the work of the bodies on the spheres over the step, after the servo, and its half past
// the step's positions (added to `ahead`); `afterOnly`: the half past them alone (the first
// step, whose positions the balance starts from); a free body does none (its kinetic
// energy is counted instead) [J]
ExactSum bodyWork(const std::vector<BodyLoad>& before, const std::vector<Body>& bodies, double dt,
                  ExactSum& ahead, bool afterOnly = false);
// the work of the membrane's nodes on the spheres, from the nodes' velocities before the
// step and after it, and its half past the step's positions (added to `ahead`) [J]
ExactSum membraneWork(const MembraneBoundary& m, const std::vector<Vec3>& velocityBefore, double dt,
                      ExactSum& ahead, bool afterOnly = false);

}  // namespace demcrete
