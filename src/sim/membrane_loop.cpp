#include "sim/membrane_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>

#include "boundary/membrane_pressure.hpp"
#include "boundary/specimen_geometry.hpp"
#include "core/parallel.hpp"
#include "laws/pair_kinematics.hpp"
#include "sim/gather.hpp"
#include "sim/integrator.hpp"
#include "sim/interaction_loop.hpp"

namespace demcrete {

namespace {

ContactLaw nodeLaw(const ContactLaw& sphereLaw, double friction) {
  ContactLaw law = sphereLaw;
  law.tanPhi = friction;
  law.rollingPlasticity = 0;
  return law;
}

// each node's links' summed stiffness [N/m]
std::vector<double> linkStiffness(const Membrane& membrane) {
  const double ke = MembraneLinkLaw::forSheet(membrane.stiffness).kn;
  std::vector<double> k(membrane.size(), 0.0);
  for (const auto& [a, b] : membrane.edge) {
    k[a] += ke;
    k[b] += ke;
  }
  return k;
}

bool touching(const MembraneBoundary& m, const Particles& p, std::size_t c) {
  const Index i = m.contacts.a[c], j = m.contacts.b[c];
  const double reach = p.radius[i] + m.membrane.nodeRadius;
  return squaredNorm(m.position[j] - p.position[i]) <= reach * reach;
}

}  // namespace

MembraneBoundary membraneBoundary(Membrane membrane, double friction, int body,
                                  std::array<int, 2> platens, const ContactLaw& contactLaw,
                                  double largestSphereRadius, double dt) {
  MembraneBoundary m;
  m.position = membrane.node;
  m.velocity.assign(membrane.size(), {});
  m.force.assign(membrane.size(), {});
  m.tiedTo.assign(membrane.size(), -1);
  for (int end = 0; end < 2; ++end)
    for (const Index j : membrane.endRing[end]) m.tiedTo[j] = std::int8_t(end);
  const double contactK =
      pairConstants(contactLaw.stiffness, largestSphereRadius, membrane.nodeRadius).kn;
  const std::vector<double> links = linkStiffness(membrane);
  const double step = dt / membraneNodeStepRatio;
  for (std::size_t j = 0; j < membrane.size(); ++j)
    m.mass.push_back((links[j] + membraneNodeContactBound * contactK) * step * step);
  m.friction = friction;
  m.body = body;
  m.platen = platens;
  m.membrane = std::move(membrane);
  m.volume = enclosedVolume(m.membrane, m.position);
  return m;
}

void evaluateMembraneContacts(MembraneBoundary& m, const ContactLaw& sphereLaw, const Particles& p,
                              double dt, DissipationSums* dissipated) {
  const ContactLaw law = nodeLaw(sphereLaw, m.friction);
  MembraneContacts& list = m.contacts;
  InteractionResults& out = list.results;
  const double r = m.membrane.nodeRadius;
  forPairs(
      list.size(), dissipated,
      [&](std::size_t k) {
        const Index i = list.a[k], j = list.b[k];
        const PairKinematics kin =
            pairKinematics(p.position[i], p.velocity[i], p.spin[i], p.radius[i], m.position[j],
                           m.velocity[j], Vec3{}, r, dt);
        const LawResult res = law(kin, list.state[k]);
        const PairForces f = pairForces(kin, res);
        out.forceOnB[k] = f.forceOnB;
        out.torqueOnA[k] = f.torqueOnA;
        out.torqueOnB[k] = {};  // a node does not spin
        out.normalForce[k] = res.normalForce;
        out.state[k] = res.state;
        return res.dissipated;
      },
      [](std::size_t) { return true; });
}

void gatherMembraneContacts(Particles& p, const MembraneContacts& contacts) {
  if (contacts.size() == 0) return;
  const long n = long(p.size());
#pragma omp parallel for schedule(static) if (n >= minParallelItems)
  for (long i = 0; i < n; ++i) {
    Vec3 force = p.force[i], torque = p.torque[i];
    addResults(contacts.results, contacts.incidence, Index(i), force, torque);
    p.force[i] = force;
    p.torque[i] = torque;
  }
}

void collectNodeLoads(MembraneBoundary& m, const Domain& d) {
  const MembraneContacts& list = m.contacts;
  m.loads.clear();
  for (std::size_t k = 0; k < list.size(); ++k)
    m.loads.push_back({list.b[k], 0, list.results.forceOnB[k]});
  if (!d.several()) return;
  const std::string mine = m.loads.empty()
                               ? std::string()
                               : std::string(reinterpret_cast<const char*>(m.loads.data()),
                                             m.loads.size() * sizeof(NodeLoad));
  const std::vector<std::string> all =
      d.ranks->exchange(std::vector<std::string>(std::size_t(d.ranks->size()), mine));
  m.loads.clear();
  for (const std::string& part : all) {
    if (part.empty()) continue;
    const std::size_t old = m.loads.size();
    m.loads.resize(old + part.size() / sizeof(NodeLoad));
    std::memcpy(static_cast<void*>(m.loads.data() + old), part.data(), part.size());
  }
}

double midSurfaceRadius(const MembraneBoundary& m, const std::vector<Body>& bodies,
                        int loadingAxis) {
  return std::sqrt(m.volume / (std::numbers::pi * specimenLength(bodies, loadingAxis)));
}

double innerSurfaceRadius(const MembraneBoundary& m, const std::vector<Body>& bodies,
                          int loadingAxis) {
  return midSurfaceRadius(m, bodies, loadingAxis) - m.membrane.nodeRadius;
}

void addPlatenContacts(MembraneBoundary& m, std::vector<Body>& bodies, const ContactLaw& law) {
  const double r = m.membrane.nodeRadius;
  const double kn = pairConstants(law.stiffness, r, r).kn;
  for (const int n : m.platen) {
    Body& platen = bodies[n];
    if (!platen.active) continue;
    for (std::size_t j = 0; j < m.size(); ++j) {
      if (m.tiedTo[j] >= 0) continue;
      // the plane's normal points away from the specimen: a node closer than its radius to
      // the face, or beyond it, is pushed back
      const double overlap = dot(m.position[j] - platen.position, platen.normal) + r;
      if (overlap <= 0) continue;
      const Vec3 onNode = (-kn * overlap) * platen.normal;
      m.force[j] += onNode;
      platen.force -= onNode;
      platen.torque -= cross(m.position[j] + r * platen.normal - platen.position, onNode);
    }
  }
}

void membraneNodeForces(MembraneBoundary& m, std::vector<Body>& bodies, int loadingAxis,
                        const ContactLaw& contactLaw) {
  std::fill(m.force.begin(), m.force.end(), Vec3{});
  addMembraneLinkForces(m.membrane, MembraneLinkLaw::forSheet(m.membrane.stiffness), m.position,
                        m.force);
  // the nodes' thickness: the pressure on the mid-surface, scaled so that the specimen's
  // surface, a node radius inside it, takes p
  const double scale =
      innerSurfaceRadius(m, bodies, loadingAxis) / midSurfaceRadius(m, bodies, loadingAxis);
  addPressureForces(m.membrane, m.position, m.pressure * scale, m.force);
  for (const NodeLoad& l : m.loads) m.force[l.node] += l.force;
  addPlatenContacts(m, bodies, contactLaw);
}

void integrateMembrane(MembraneBoundary& m, const std::vector<Body>& bodies, double damping,
                       double dt) {
  for (std::size_t j = 0; j < m.size(); ++j) {
    if (m.tiedTo[j] >= 0) {
      m.velocity[j] = bodies[m.platen[m.tiedTo[j]]].velocity;
    } else {
      m.velocity[j] += (dt / m.mass[j]) * damped(m.force[j], m.velocity[j], damping);
    }
    m.position[j] += dt * m.velocity[j];
  }
}

void updateMembraneBody(MembraneBoundary& m, std::vector<Body>& bodies, int loadingAxis) {
  m.volume = enclosedVolume(m.membrane, m.position);
  Body& b = bodies[m.body];
  const double height = specimenLength(bodies, loadingAxis);
  b.radius = innerSurfaceRadius(m, bodies, loadingAxis);
  b.normalForce = m.pressure * 2.0 * std::numbers::pi * b.radius * height;
  b.force = {};
  for (const NodeLoad& l : m.loads) b.force += l.force;
  b.torque = {};
  b.stiffness = 0;
  b.radialVelocity = 0;
}

SphereStiffness membraneSphereStiffness(const MembraneBoundary& m, const Particles& p,
                                        const ContactLaw& contactLaw) {
  SphereStiffness k{std::vector<double>(p.size(), 0.0), std::vector<double>(p.size(), 0.0)};
  for (std::size_t c = 0; c < m.contacts.size(); ++c) {
    if (!touching(m, p, c)) continue;
    const Index i = m.contacts.a[c];
    const PairConstants pc =
        pairConstants(contactLaw.stiffness, p.radius[i], m.membrane.nodeRadius);
    const double distance = norm(m.position[m.contacts.b[c]] - p.position[i]);
    const double arm = armOfA(distance, p.radius[i], m.membrane.nodeRadius);
    k.translation[i] += std::max(pc.kn, pc.ks);
    k.rotation[i] += pc.ks * arm * arm;
  }
  return k;
}

double membraneNodeCriticalStep(const MembraneBoundary& m, const Particles& p,
                                const ContactLaw& contactLaw) {
  std::vector<double> k = linkStiffness(m.membrane);
  for (std::size_t c = 0; c < m.contacts.size(); ++c)
    if (touching(m, p, c))
      k[m.contacts.b[c]] +=
          pairConstants(contactLaw.stiffness, p.radius[m.contacts.a[c]], m.membrane.nodeRadius).kn;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < m.size(); ++j)
    if (m.tiedTo[j] < 0 && k[j] > 0) smallest = std::min(smallest, std::sqrt(m.mass[j] / k[j]));
  return smallest;
}

}  // namespace demcrete
