#include "protocol/macro_state.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

#include "boundary/axis_control.hpp"
#include "boundary/specimen_geometry.hpp"
#include "protocol/interior_strain.hpp"
#include "sim/interaction_forces.hpp"
#include "sim/migration.hpp"

namespace demcrete {

namespace {

// the rank's interactions (those whose sphere a is its own)
template <class List>
void addForces(const List& list, const Domain& d, ExactSum& sum, std::int64_t& count) {
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!d.owned(list.a[k])) continue;
    const double n = norm(forceOnB(list, k));
    if (n > 0) {
      sum.add(n);
      ++count;
    }
  }
}

}  // namespace

MacroReference referenceOf(const Simulation& sim, double margin) {
  MacroReference ref;
  const auto& bodies = sim.bodies;
  const int loading = sim.loadingAxis();
  ref.axes = {loading, loading == 0 ? 1 : 0, loading == 2 ? 1 : 2};
  for (int d = 0; d < 3; ++d) {
    const int axis = ref.axes[d];
    ref.length0[d] = specimenLength(bodies, axis);
    if (!(ref.length0[d] > 0))
      throw std::runtime_error(fmt::format(
          "a lab test needs bodies that bound the specimen along {}: none do", "xyz"[axis]));
    bool active = false, all = true;
    for (const Body& b : bodies)
      if (drivenAlong(b, axis, loading)) {
        active = true;
        all = all && b.active;
      }
    ref.fromPlates[d] = active && all;
  }
  const Domain& d = sim.domain();
  const std::vector<Vec3>& x = sim.particles.position;
  ref.position0.assign(x.begin() + long(d.ownedBegin), x.begin() + long(d.ownedEnd));
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i) {
    bool far = true;
    for (const Body& body : bodies) far = far && surfaceOf(body, x[i]).distance > margin;
    if (far && sim.particles.heldBy[i] < 0) ref.interior.push_back(i - d.ownedBegin);
  }
  ref.interiorSpheres = std::size_t(d.ranks->sum(std::int64_t(ref.interior.size())));
  ref.firstGid = d.firstGid;
  return ref;
}

void followCuts(MacroReference& ref, const Simulation& sim) {
  const Domain& d = sim.domain();
  if (ref.firstGid == d.firstGid) return;
  ref.position0 = moveOwnValues(*d.ranks, ref.firstGid, d.firstGid, ref.position0);
  std::vector<std::uint8_t> interior(ref.firstGid[std::size_t(d.ranks->rank()) + 1] -
                                     ref.firstGid[std::size_t(d.ranks->rank())]);
  for (const Index i : ref.interior) interior[i] = 1;
  interior = moveOwnValues(*d.ranks, ref.firstGid, d.firstGid, interior);
  ref.interior.clear();
  for (std::size_t i = 0; i < interior.size(); ++i)
    if (interior[i]) ref.interior.push_back(Index(i));
  ref.firstGid = d.firstGid;
}

PlateReading readPlates(const Simulation& sim, const MacroReference& ref) {
  PlateReading r;
  const std::vector<Body>& bodies = sim.bodies;
  for (int d = 0; d < 3; ++d) {
    const int axis = ref.axes[d];
    r.strain[d] = (ref.length0[d] - specimenLength(bodies, axis)) / ref.length0[d];
    // the mean of the two planes', or the wall's
    const PlanePair pair = planePair(bodies, axis);
    const int wall = radialWall(bodies);
    r.stress[d] = pair.complete()
                      ? 0.5 * (bodyStress(bodies, pair.lo) + bodyStress(bodies, pair.hi))
                      : (wall >= 0 ? bodyStress(bodies, wall) : 0.0);
  }
  r.p = (r.stress[0] + r.stress[1] + r.stress[2]) / 3.0;
  r.q = r.stress[0] - 0.5 * (r.stress[1] + r.stress[2]);
  return r;
}

double unbalancedForceRatio(const Simulation& sim) {
  const Particles& p = sim.particles;
  const Domain& d = sim.domain();
  std::array<ExactSum, 2> sums;  // over the spheres, over the interactions
  std::int64_t spheres = 0, pairs = 0;
  for (Index i = d.ownedBegin; i < d.ownedEnd; ++i) {
    if (p.heldBy[i] >= 0) continue;
    sums[0].add(norm(p.force[i]));
    ++spheres;
  }
  addForces(sim.links, d, sums[1], pairs);
  addForces(sim.contacts, d, sums[1], pairs);
  addForces(sim.bodyContacts, d, sums[1], pairs);
  d.ranks->sum(sums);
  spheres = d.ranks->sum(spheres);
  pairs = d.ranks->sum(pairs);
  if (pairs == 0 || spheres == 0) return 0;
  return (sums[0].value() / double(spheres)) / (sums[1].value() / double(pairs));
}

MacroState measure(const Simulation& sim, const MacroReference& ref) {
  MacroState m;
  m.step = sim.steps();
  m.time = sim.time();
  const PlateReading plates = readPlates(sim, ref);
  m.stress = plates.stress;
  m.p = plates.p;
  m.q = plates.q;

  const Domain& domain = sim.domain();
  if (ref.interiorSpheres >= 4) {
    const Mat3 e = compressiveStrain(
        displacementGradient(ref.position0.data(), &sim.particles.position[domain.ownedBegin],
                             ref.interior, *domain.ranks));
    for (int d = 0; d < 3; ++d) m.interiorStrain[d] = e[ref.axes[d]][ref.axes[d]];
  }
  m.evInterior = m.interiorStrain[0] + m.interiorStrain[1] + m.interiorStrain[2];

  double volumeRatio = 1;
  for (int d = 0; d < 3; ++d) {
    m.strain[d] = ref.fromPlates[d] || d == 0 ? plates.strain[d] : m.interiorStrain[d];
    volumeRatio *= 1.0 - m.strain[d];
  }
  m.ev = 1.0 - volumeRatio;
  m.evSum = m.strain[0] + m.strain[1] + m.strain[2];

  // (each interaction counted by the rank of its sphere a)
  for (std::size_t k = 0; k < sim.links.size(); ++k)
    if (domain.owned(sim.links.a[k])) ++m.counts[std::size_t(sim.links.results.state[k])];
  for (std::size_t k = 0; k < sim.contacts.size(); ++k)
    if (domain.owned(sim.contacts.a[k])) ++m.counts[std::size_t(sim.contacts.results.state[k])];
  for (std::size_t& count : m.counts) count = std::size_t(domain.ranks->sum(std::int64_t(count)));
  m.broken = sim.brokenLinks();
  m.unbalanced = unbalancedForceRatio(sim);
  m.energy = sim.energy();
  m.bodies.reserve(sim.bodies.size());
  for (const Body& b : sim.bodies)
    m.bodies.push_back({b.position, b.velocity, b.force, b.torque, b.normalForce, b.radius});
  return m;
}

}  // namespace demcrete
