#include "protocol/macro_state.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "boundary/axis_control.hpp"
#include "boundary/specimen_geometry.hpp"
#include "protocol/interior_strain.hpp"
#include "sim/interaction_forces.hpp"

namespace demcrete {

namespace {

template <class List>
void addForces(const List& list, double& sum, std::size_t& count) {
  for (std::size_t k = 0; k < list.size(); ++k) {
    const double n = norm(forceOnB(list, k));
    if (n > 0) {
      sum += n;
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
  ref.position0 = sim.particles.position;
  for (Index i = 0; i < sim.particles.size(); ++i) {
    bool far = true;
    for (const Body& body : bodies)
      far = far && surfaceOf(body, sim.particles.position[i]).distance > margin;
    if (far && sim.particles.heldBy[i] < 0) ref.interior.push_back(i);
  }
  return ref;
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
  double sphereSum = 0;
  std::size_t spheres = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.heldBy[i] >= 0) continue;
    sphereSum += norm(p.force[i]);
    ++spheres;
  }
  double pairSum = 0;
  std::size_t pairs = 0;
  addForces(sim.links, pairSum, pairs);
  addForces(sim.contacts, pairSum, pairs);
  addForces(sim.bodyContacts, pairSum, pairs);
  if (pairs == 0 || spheres == 0) return 0;
  return (sphereSum / double(spheres)) / (pairSum / double(pairs));
}

MacroState measure(const Simulation& sim, const MacroReference& ref) {
  MacroState m;
  m.step = sim.steps();
  m.time = sim.time();
  const PlateReading plates = readPlates(sim, ref);
  m.stress = plates.stress;
  m.p = plates.p;
  m.q = plates.q;

  if (ref.interior.size() >= 4) {
    const Mat3 e = compressiveStrain(
        displacementGradient(ref.position0, sim.particles.position, ref.interior));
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

  for (InteractionState s : sim.links.results.state) ++m.counts[std::size_t(s)];
  for (InteractionState s : sim.contacts.results.state) ++m.counts[std::size_t(s)];
  m.broken = sim.brokenLinks();
  m.unbalanced = unbalancedForceRatio(sim);
  m.energy = sim.energy();
  m.bodies.reserve(sim.bodies.size());
  for (const Body& b : sim.bodies)
    m.bodies.push_back({b.position, b.velocity, b.force, b.torque, b.normalForce, b.radius});
  return m;
}

}  // namespace demcrete
