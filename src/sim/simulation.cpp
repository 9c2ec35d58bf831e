#include "sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "boundary/body_motion.hpp"
#include "boundary/held_layer.hpp"
#include "boundary/specimen_bodies.hpp"
#include "boundary/specimen_geometry.hpp"
#include "detect/link_detection.hpp"
#include "detect/membrane_detection.hpp"
#include "detect/spatial_order.hpp"
#include "laws/material_laws.hpp"
#include "sim/body_loop.hpp"
#include "sim/gather.hpp"
#include "sim/integrator.hpp"
#include "sim/interaction_loop.hpp"
#include "sim/link_loop.hpp"
#include "sim/membrane_loop.hpp"
#include "sim/migration.hpp"
#include "sim/sphere_record.hpp"

namespace demcrete {

namespace {

Particles particlesOf(const Sample& sample, const std::vector<Index>& order, double density) {
  Particles p;
  p.sampleIndex = order;
  const std::size_t n = sample.size();
  p.position = sample.position;
  p.radius = sample.radius;
  p.velocity.assign(n, {});
  p.spin.assign(n, {});
  p.force.assign(n, {});
  p.torque.assign(n, {});
  p.densityScale.assign(n, 1.0);
  p.heldBy.assign(n, -1);
  for (double r : sample.radius) {
    const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    p.mass.push_back(m);
    p.inertia.push_back(0.4 * m * r * r);
  }
  return p;
}

// the links of SPEC section 3; none for a granular material (material.links = false)
Links linksOf(const Sample& sample, const Material& material) {
  Links links;
  if (material.links) {
    // the pairs go before the states come (memory: docs/PERFORMANCE.md)
    const std::vector<IndexPair> pairs = linkPairs(sample, material.interaction_range);
    links.a.reserve(pairs.size());
    links.b.reserve(pairs.size());
    for (const IndexPair& pair : pairs) {
      links.a.push_back(pair.a);
      links.b.push_back(pair.b);
    }
  }
  links.state.resize(links.size());
  for (std::size_t k = 0; k < links.size(); ++k)
    links.state.set(
        k, LinkLaw::newState(norm(sample.position[links.b[k]] - sample.position[links.a[k]])));
  links.results.resize(links.size());
  return links;
}

}  // namespace

Simulation::StoredSample Simulation::store(Sample sample, const SimulationSettings& settings,
                                           const Material& material) {
  StoredSample stored;
  if (settings.spatialOrder) {
    stored.order = mortonOrder(sample);
  } else {
    stored.order.resize(sample.size());
    for (std::size_t i = 0; i < sample.size(); ++i) stored.order[i] = Index(i);
  }
  stored.skin =
      settings.skinFraction *
      (sample.size() ? *std::min_element(sample.radius.begin(), sample.radius.end()) : 0.0);
  Domain& d = stored.domain;
  d.ranks = settings.ranks;
  d.firstGid = evenSplit(sample.size(), d.ranks->size());
  if (d.several() && sample.size() < linkBlockSize * std::size_t(d.ranks->size()))
    throw std::invalid_argument(
        fmt::format("a sample of {} spheres on {} ranks: allowed: at least {} spheres per rank",
                    sample.size(), d.ranks->size(), linkBlockSize));
  if (!d.several()) {
    stored.sample = reordered(sample, stored.order);
    d.gid.resize(sample.size());
    for (std::size_t i = 0; i < sample.size(); ++i) d.gid[i] = std::uint32_t(i);
    d.ownedEnd = Index(sample.size());
    return stored;
  }
  // the halo of the first links and candidates (refreshHalo draws it again at once)
  Sample all = reordered(sample, stored.order);
  sample = Sample{};
  const double largest = *std::max_element(all.radius.begin(), all.radius.end());
  const double halo =
      (2.0 * largest * std::max(1.0, material.interaction_range) + stored.skin) * 1.01;
  d.gid = localSpheres(all.position, d.firstGid, d.ranks->rank(), halo);
  std::vector<Index> local(d.gid.begin(), d.gid.end()), order;
  for (const Index g : local) order.push_back(stored.order[g]);
  stored.order = std::move(order);
  stored.sample = reordered(all, local);
  const std::uint32_t first = d.firstGid[std::size_t(d.ranks->rank())];
  const std::uint32_t last = d.firstGid[std::size_t(d.ranks->rank()) + 1];
  d.ownedBegin = Index(std::lower_bound(d.gid.begin(), d.gid.end(), first) - d.gid.begin());
  d.ownedEnd = Index(std::lower_bound(d.gid.begin(), d.gid.end(), last) - d.gid.begin());
  return stored;
}

Simulation::Simulation(const Sample& sample, const Material& material,
                       const SimulationSettings& settings)
    : Simulation(store(sample, settings, material), material, settings) {}

Simulation::Simulation(Sample&& sample, const Material& material,
                       const SimulationSettings& settings)
    : Simulation(store(std::move(sample), settings, material), material, settings) {}

Simulation::Simulation(StoredSample&& stored, const Material& material,
                       const SimulationSettings& settings)
    : particles(particlesOf(stored.sample, stored.order, material.density)),
      links(linksOf(stored.sample, material)),
      linkLaw_(linkLawOf(material)),
      contactLaw_(contactLawOf(material)),
      detection_(stored.skin),
      damping_(material.damping),
      safety_(settings.timeStepSafety),
      rebalanceThreshold_(settings.rebalanceThreshold),
      simdPath_(settings.simdPath),
      timeStepCheckInterval_(
          settings.timeStep > 0 || settings.densityScaling ? 0 : settings.timeStepCheckInterval) {
  stored.sample = Sample{};  // the particles hold it now (memory: docs/PERFORMANCE.md)
  domain_ = std::move(stored.domain);
  removedPerSphere_.assign(particles.size(), 0);
  if (domain_.several()) {
    keepOwnLinks(domain_, links);
    refreshHalo(domain_, particles, links, contacts, bodyContacts, removedPerSphere_,
                haloWidth(particles, links, detection_.skin(), *domain_.ranks));
    detection_.setRanks(*domain_.ranks, domain_.ownedBegin, domain_.ownedEnd);
  }
  initialLinks_ = std::size_t(domain_.ranks->sum(std::int64_t(ownLinks())));
  detection_.rebuild(particles, links, contacts, bodies, meshes_, bodyContacts);
  // a granular packing may not touch yet: its first estimate counts every candidate
  std::vector<double> critical =
      material.links ? criticalTimeSteps(particles, links, contacts, linkLaw_, contactLaw_)
                     : contactTimeSteps(particles, contacts, contactLaw_);
  if (critical.empty()) throw std::runtime_error("the sample has no sphere");
  criticalTimeStep_ = domain_.ranks->min(*std::min_element(critical.begin(), critical.end()));
  if (settings.timeStep > 0) {
    dt_ = settings.timeStep;
  } else if (settings.densityScaling) {
    double target = settings.targetTimeStep;
    if (target <= 0)
      target = settings.timeStepSafety *
               medianTimeStep(critical, domain_.ownedBegin, domain_.ownedEnd, *domain_.ranks);
    scaling_ = scaleDensity(particles, critical, settings.timeStepSafety, target,
                            domain_.ownedBegin, domain_.ownedEnd, *domain_.ranks);
    // (the ghosts' masses from their owners)
    for (std::vector<double>* v : {&particles.mass, &particles.inertia, &particles.densityScale})
      exchangeGhostValues(domain_, *v);
    dt_ = target;
  } else {
    dt_ = settings.timeStepSafety * criticalTimeStep_;
    if (settings.maxTimeStep > 0) dt_ = std::min(dt_, settings.maxTimeStep);
  }
  if (!(dt_ > 0) || dt_ == std::numeric_limits<double>::infinity())
    throw std::runtime_error("no interaction in the sample: no time step can be estimated");
}

void Simulation::step() {
  // a shorter step once compaction has stiffened the links
  if (timeStepCheckInterval_ > 0 && steps_ > 0 && steps_ % timeStepCheckInterval_ == 0)
    checkTimeStep();

  // refresh the contact candidates once spheres, bodies or membrane nodes moved more than
  // half the skin (a free body's motion: its contacts with the spheres)
  const Staleness stale =
      detection_.staleness(particles, bodies, membrane ? membraneMoved(*membrane) : 0.0);
  if (stale == Staleness::all) {
    removedLinkStates_.clear();
    compactBrokenLinks(links, particles, &removedPerSphere_, &removedLinkStates_);
    std::int64_t removed = 0;  // each counted by the rank of its sphere a
    for (const RemovedLink& r : removedLinkStates_) removed += domain_.owned(r.a);
    removedLinks_ += std::size_t(domain_.ranks->sum(removed));
    retireLinks(energy_, removedLinkStates_, linkLaw_, particles, share());
    if (domain_.several()) {
      rebalance();
      refreshHalo(domain_, particles, links, contacts, bodyContacts, removedPerSphere_,
                  haloWidth(particles, links, detection_.skin(), *domain_.ranks),
                  membrane ? &membrane->contacts : nullptr);
      detection_.setRanks(*domain_.ranks, domain_.ownedBegin, domain_.ownedEnd);
    }
    rebuildContacts();
  } else if (stale == Staleness::bodies) {
    detection_.rebuildBodies(particles, bodies, meshes_, bodyContacts);
  }

  // forces: every interaction writes its own result (and what it dissipated), then every
  // sphere gathers its own
  DissipationSums dissipated;
  evaluateLinks(links, linkLaw_, particles, dt_, simdPath_, &dissipated, domain_.ownedBegin);
  evaluatePairs(contacts, contactLaw_, particles, dt_, &dissipated, domain_.ownedBegin);
  meshContactGeometry(bodyContacts, bodies, meshes_, particles, meshGeometry_);
  evaluateBodyContacts(bodyContacts, bodies, contactLaw_, particles, dt_, meshGeometry_, bodySums_,
                       &dissipated);
  if (membrane) {
    evaluateMembraneContacts(*membrane, contactLaw_, particles, dt_, &dissipated);
    collectNodeLoads(*membrane, domain_);
  }
  gatherForces(particles, contacts, bodyContacts);
  if (membrane) gatherMembraneContacts(particles, membrane->contacts);
  if (anyHeld_)
    addHeldLayerForces(bodies, particles, domain_.ownedBegin, domain_.ownedEnd,
                       [&](std::size_t n, const Vec3& force, const Vec3& torque, double normal) {
                         bodySums_[n].addForce(force);
                         bodySums_[n].addTorque(torque);
                         if (normal != 0) bodySums_[n].normalForce.add(normal);
                       });
  applyBodyLoads(bodies, bodySums_, *domain_.ranks);
  bodyLoads(bodies, bodyLoads_);
  // the energy balance starts from the first step's forces (sim/energy.hpp)
  const bool first = !energy_.started;
  if (first) startEnergyBalance();
  // the membrane: its pressure from its control, its nodes' forces
  if (membrane) {
    setMembranePressure();
    membraneNodeForces(*membrane, bodies, loadingAxis_, contactLaw_);
  }

  // boundaries: the servo sets each driven body's velocity from its measured stress, the
  // spheres' load each free body's
  updateServo(bodies, bodyControls, servoResponse, servo, dt_);
  accelerateFreeBodies(bodies, dt_);

  // motion: spheres, membrane nodes (the end rings with their platens), then bodies; the
  // energy balance counts the damping's and the boundaries' work over it
  ExactSum damping, ahead;
  ExactSum work = bodyWork(bodyLoads_, bodies, dt_, ahead, first);
  integrate(particles, bodies, damping_, dt_, simdPath_, &damping, domain_.ownedBegin,
            domain_.ownedEnd);
  exchangeGhosts(domain_, particles);
  if (membrane) {
    nodeVelocity_ = membrane->velocity;
    integrateMembrane(*membrane, bodies, damping_, dt_);
    work.add(membraneWork(*membrane, nodeVelocity_, dt_, ahead, first));
  }
  moveBodies(bodies, dt_);
  if (membrane) updateMembraneBody(*membrane, bodies, loadingAxis_);
  // (the first step's law dissipation came of motions before the balance's start)
  recordEnergy(first ? DissipationSums{} : dissipated, damping, work, ahead.value());
  time_ += dt_;
  ++steps_;
}

// what the balance starts from: the energy stored after the first step's forces (and what
// the links' histories hold, counted in compaction and softening), with the velocities
// before its motion
void Simulation::startEnergyBalance() {
  const StoredEnergy e =
      storedEnergy(particles, bodies, links, contacts, bodyContacts,
                   membrane ? &*membrane : nullptr, linkLaw_, contactLaw_, 0.5 * dt_, share());
  energy_.initial = e.kinetic + e.elastic + e.compaction + e.softening;
  energy_.started = true;
}

// the step's terms into the ledger (the first step set what the balance starts from: the
// energy stored after its forces, with the velocities before its motion)
void Simulation::recordEnergy(const DissipationSums& law, const ExactSum& damping,
                              const ExactSum& work, double workAhead) {
  energy_.law.add(law);
  energy_.damping.add(damping);
  energy_.work.add(work);
  energy_.workAhead = workAhead;
  const double in = work.value();
  if (in > 0) energy_.workIn.add(in);
}

EnergyBalance Simulation::energy() const {
  return energyBalance(energyLedger(), storedEnergy(particles, bodies, links, contacts,
                                                    bodyContacts, membrane ? &*membrane : nullptr,
                                                    linkLaw_, contactLaw_, -0.5 * dt_, share()));
}

void Simulation::rebuildContacts() {
  detection_.rebuild(particles, links, contacts, bodies, meshes_, bodyContacts);
  if (membrane)
    rebuildMembraneContacts(particles, detection_.skin(), *membrane, domain_.ownedBegin,
                            domain_.ownedEnd);
}

// the cuts moved when the ranks' work is uneven beyond the threshold (a collective, at a
// rebuild: the halo is drawn next)
void Simulation::rebalance() {
  if (!(rebalanceThreshold_ > 0) ||
      !(workImbalance(domain_, links, contacts) > rebalanceThreshold_))
    return;
  const std::vector<std::uint32_t> cut = balancedSplit(domain_, links, contacts);
  if (cut == domain_.firstGid) return;
  domain_.migratedSpheres += migrate(domain_, cut, particles, links, contacts, bodyContacts,
                                     removedPerSphere_, membrane ? &membrane->contacts : nullptr);
  ++domain_.rebalances;
}

// stress: the target, at once (no servo); removed: no pressure; fixed: the pressure stays
void Simulation::setMembranePressure() {
  const BodyControl& control = bodyControls[membrane->body];
  if (!bodies[membrane->body].active)
    membrane->pressure = 0;
  else if (control.mode == BodyControl::Mode::stress)
    membrane->pressure = control.target;
  else if (control.mode == BodyControl::Mode::velocity)
    throw std::runtime_error(
        "a membrane takes a lateral stress, hold or ratio goal (or fixed, removed), not a "
        "strain rate");
}

void Simulation::attachMembrane(Membrane sheet, int body, double friction) {
  const PlanePair platens = planePair(bodies, loadingAxis_);
  if (!platens.complete() || body < 0 || std::size_t(body) >= bodies.size() ||
      bodies[body].shape != BodyShape::membrane)
    throw std::invalid_argument(
        "a membrane needs its body of shape membrane and two platens along the loading axis");
  const double largest =
      domain_.ranks->max(*std::max_element(particles.radius.begin(), particles.radius.end()));
  membrane = membraneBoundary(std::move(sheet), friction, body, {platens.lo, platens.hi},
                              contactLaw_, largest, dt_);
  rebuildContacts();
  collectNodeLoads(*membrane, domain_);
  updateMembraneBody(*membrane, bodies, loadingAxis_);
  if (timeStepCheckInterval_ > 0) checkTimeStep();
}

void Simulation::checkTimeStep() {
  std::optional<SphereStiffness> extra;
  if (membrane) extra = membraneSphereStiffness(*membrane, particles, contactLaw_);
  const std::vector<double> critical = criticalTimeSteps(
      particles, links, contacts, linkLaw_, contactLaw_, bodyContacts, extra ? &*extra : nullptr);
  criticalTimeStep_ = domain_.ranks->min(*std::min_element(critical.begin(), critical.end()));
  if (safety_ * criticalTimeStep_ < dt_) {
    dt_ = safety_ * criticalTimeStep_;
    ++timeStepReductions_;
  }
}

Index Simulation::addMesh(TriangleMesh mesh) {
  meshes_.emplace_back(std::move(mesh));
  return Index(meshes_.size() - 1);
}

std::vector<Vec3> Simulation::triangleForces(Index body) const {
  if (body >= bodies.size() || bodies[body].shape != BodyShape::mesh)
    throw std::invalid_argument("triangleForces: not a mesh body");
  const BodyMesh& mesh = meshes_[bodies[body].mesh];
  if (!domain_.several()) return meshTriangleForces(bodyContacts, body, mesh);
  // each contact's triangle and force, to rank 0 in gid order (a rank's body contacts are
  // its own spheres', sorted by sphere)
  std::string mine;
  for (std::size_t k = 0; k < bodyContacts.size(); ++k)
    if (bodyContacts.b[k] == body) {
      putRaw(mine, std::uint32_t(featureTriangle(mesh, meshFeatureOf(bodyContacts.feature[k]))));
      putRaw(mine, bodyContacts.results.forceOnB[k]);
    }
  std::vector<Vec3> force(domain_.ranks->root() ? mesh.local().triangle.size() : 0);
  std::string carry;  // a record split between two pieces
  domain_.ranks->gatherToRoot(mine, [&](std::string_view piece) {
    carry.append(piece);
    constexpr std::size_t record = sizeof(std::uint32_t) + sizeof(Vec3);
    std::size_t at = 0;
    for (; at + record <= carry.size();) {
      const auto t = takeRaw<std::uint32_t>(carry, at);
      force[t] += takeRaw<Vec3>(carry, at);
    }
    carry.erase(0, at);
  });
  return force;
}

void Simulation::setBodies(std::vector<Body> next, int loadingAxis) {
  // a glued sphere names its body in an int8 (particles.heldBy)
  if (next.size() > std::size_t(std::numeric_limits<std::int8_t>::max()))
    throw std::invalid_argument("more than 127 bodies: allowed: 127 at most");
  for (const Body& b : next)
    if (b.shape == BodyShape::mesh && b.mesh >= meshes_.size())
      throw std::invalid_argument("a mesh body refers to mesh " + std::to_string(b.mesh) +
                                  ": only " + std::to_string(meshes_.size()) + " were added");
  bodies = std::move(next);
  loadingAxis_ = loadingAxis;
  bodyControls.assign(bodies.size(), BodyControl{});
  servoResponse.assign(bodies.size(), ServoResponse{});
  membrane.reset();
  detection_.rebuild(particles, links, contacts, bodies, meshes_, bodyContacts);
}

void Simulation::addBoxPlates(const Box& box, double lateralFriction, double platenFriction,
                              int loadingAxis) {
  setBodies(boxPlanes(box, lateralFriction, platenFriction, loadingAxis), loadingAxis);
}

std::size_t Simulation::holdEndLayer(int body, double thickness) {
  // the own spheres held, on every rank
  const auto total = std::size_t(domain_.ranks->sum(std::int64_t(
      holdLayer(particles, bodies, body, thickness, domain_.ownedBegin, domain_.ownedEnd))));
  anyHeld_ = anyHeld_ || total > 0;
  return total;
}

std::size_t Simulation::ownLinks() const {
  std::size_t own = 0;
  for (std::size_t k = 0; k < links.size(); ++k) own += domain_.owned(links.a[k]);
  return own;
}

std::vector<std::uint32_t> Simulation::brokenLinksPerSphere() const {
  std::vector<std::uint32_t> count = removedPerSphere_;
  count.resize(particles.size(), 0);
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links.state.broken(k)) {
      ++count[links.a[k]];
      ++count[links.b[k]];
    }
  return count;
}

std::size_t Simulation::brokenLinks() const {
  std::int64_t broken = 0;
  for (std::size_t k = 0; k < links.size(); ++k)
    broken += links.state.broken(k) && domain_.owned(links.a[k]);
  return removedLinks_ + std::size_t(domain_.ranks->sum(broken));
}

}  // namespace demcrete
