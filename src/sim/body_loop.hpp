#pragma once
// Sphere-body contacts (SPEC section 3): the contact law with R_avg = R of the sphere, at
// rest at D = R (the sphere's centre at its radius from the body's surface), Coulomb
// friction with the body's coefficient, no rolling moment. Each contact writes its own
// result slot; each body then sums its contacts exactly (BodyLoadSums): its force, its torque
// about its position, its normal force and the stiffness it pushes on. A mesh's contacts take
// their geometry from the step's seam rule (sim/mesh_body_loop.hpp): the distance to the
// feature's point and the normal toward it; a slot whose feature does not touch this step
// writes nothing and forgets its history.
#include <array>
#include <vector>

#include "core/exact_sum.hpp"
#include "core/ranks.hpp"
#include "detect/body_detection.hpp"
#include "laws/contact_law.hpp"
#include "model/body.hpp"
#include "model/particles.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/mesh_body_loop.hpp"

namespace demcrete {

// s: where the sphere's centre stands to the body's surface (surfaceOf, or a mesh feature's)
inline PairKinematics bodyKinematics(const Particles& p, Index i, const Body& body,
                                     const BodySurface& s, double dt) {
  PairKinematics k;
  k.normal = s.normal;  // from the sphere toward the body
  k.distance = s.distance;
  k.radiusA = k.radiusB = p.radius[i];
  k.armA = k.distance;
  k.armB = 0;
  const Vec3 atSphere = p.velocity[i] + cross(p.spin[i], k.armA * k.normal);
  const Vec3 atBody = bodyVelocityAt(body, p.position[i] + k.armA * k.normal);
  k.shearIncrement = tangentialPart(atBody - atSphere, k.normal) * dt;
  k.rotationIncrement = -dt * p.spin[i];
  k.twistAngle = 0.5 * dot(p.spin[i], k.normal) * dt;
  return k;
}

inline PairKinematics bodyKinematics(const Particles& p, Index i, const Body& body, double dt) {
  return bodyKinematics(p, i, body, surfaceOf(body, p.position[i]), dt);
}

// where the sphere of body contact k stands to its body's surface this step
inline BodySurface contactSurface(const BodyContacts& list, std::size_t k, const Body& body,
                                  const Particles& p, const MeshContactGeometry& mesh) {
  return body.shape == BodyShape::mesh ? mesh.surface[k] : surfaceOf(body, p.position[list.a[k]]);
}

// A body's load of the step, summed exactly over its contacts and its held spheres: the same
// bits in any order, on any number of ranks (each rank its own spheres', then the ranks'
// sums added: applyBodyLoads)
struct BodyLoadSums {
  std::array<ExactSum, 3> force, torque;
  ExactSum normalForce, stiffness;
  void addForce(const Vec3& f) { addVec(force, f); }
  void addTorque(const Vec3& t) { addVec(torque, t); }

 private:
  static void addVec(std::array<ExactSum, 3>& s, const Vec3& v) {
    if (v.x != 0) s[0].add(v.x);
    if (v.y != 0) s[1].add(v.y);
    if (v.z != 0) s[2].add(v.z);
  }
};

// each body's force, torque, normal force and stiffness: the sums of every rank
inline void applyBodyLoads(std::vector<Body>& bodies, std::vector<BodyLoadSums>& sums,
                           const Ranks& ranks) {
  std::vector<ExactSum> flat;
  flat.reserve(8 * sums.size());
  for (const BodyLoadSums& s : sums) {
    flat.insert(flat.end(), s.force.begin(), s.force.end());
    flat.insert(flat.end(), s.torque.begin(), s.torque.end());
    flat.push_back(s.normalForce);
    flat.push_back(s.stiffness);
  }
  ranks.sum(flat);
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    const ExactSum* s = &flat[8 * n];
    bodies[n].force = {s[0].value(), s[1].value(), s[2].value()};
    bodies[n].torque = {s[3].value(), s[4].value(), s[5].value()};
    bodies[n].normalForce = s[6].value();
    bodies[n].stiffness = s[7].value();
  }
}

// mesh: the mesh contacts' geometry of this step (meshContactGeometry); each body's load
// into `sums` (from zero)
inline void evaluateBodyContacts(BodyContacts& list, std::vector<Body>& bodies,
                                 const ContactLaw& sphereLaw, const Particles& p, double dt,
                                 const MeshContactGeometry& mesh, std::vector<BodyLoadSums>& sums,
                                 DissipationSums* dissipated = nullptr) {
  InteractionResults& out = list.results;
  for (std::size_t k = 0; k < list.size(); ++k) {
    Body& body = bodies[list.b[k]];
    // removed since the last rebuild, a mesh feature that does not touch this step, or a
    // sphere beyond a bounded cylinder's end: it pushes on nothing and carries nothing
    if (!body.active || (body.shape == BodyShape::mesh && !mesh.touching[k]) ||
        !withinLength(body, p.position[list.a[k]])) {
      // what its springs held goes: the history as when a contact opens (laws/tangential.hpp),
      // and the normal spring of its last step to friction too, but for a mesh feature the
      // sphere left for its neighbour (whose contact takes the overlap on)
      if (dissipated && (list.state[k].normal != Vec3{} || out.normalForce[k] != 0)) {
        const PairConstants c =
            pairConstants(sphereLaw.stiffness, p.radius[list.a[k]], p.radius[list.a[k]]);
        Dissipation released = releasedOnOpening(c, list.state[k], list.state[k]);
        if (!body.active || body.shape != BodyShape::mesh)
          released.friction += 0.5 * out.normalForce[k] * out.normalForce[k] / c.kn;
        dissipated->add(released);
      }
      out.forceOnB[k] = out.torqueOnA[k] = out.torqueOnB[k] = {};
      out.normalForce[k] = 0;
      out.state[k] = InteractionState::none;
      list.state[k] = {};
      continue;
    }
    ContactLaw law = sphereLaw;
    law.tanPhi = body.friction;
    law.rollingPlasticity = 0;
    const PairKinematics kin =
        bodyKinematics(p, list.a[k], body, contactSurface(list, k, body, p, mesh), dt);
    const PairConstants c = pairConstants(law.stiffness, kin.radiusA, kin.radiusB);
    advanceTangential(kin, c, list.state[k]);
    const LawResult r = law.settle(kin, c, list.state[k], kin.radiusA);
    if (dissipated) dissipated->add(r.dissipated);
    const PairForces f = pairForces(kin, r);
    out.forceOnB[k] = f.forceOnB;
    out.torqueOnA[k] = f.torqueOnA;
    out.torqueOnB[k] = {};
    out.normalForce[k] = r.normalForce;
    out.state[k] = r.state;
  }
  // each body's force and torque: its contacts, exactly
  sums.assign(bodies.size(), BodyLoadSums{});
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Body& body = bodies[list.b[k]];
    BodyLoadSums& load = sums[list.b[k]];
    const Index i = list.a[k];
    load.addForce(out.forceOnB[k]);
    if (!body.active) continue;  // nothing written
    const BodySurface s = contactSurface(list, k, body, p, mesh);
    load.addTorque(cross(p.position[i] + s.distance * s.normal - body.position, out.forceOnB[k]));
    if (out.normalForce[k] != 0) load.normalForce.add(out.normalForce[k]);
    if (out.normalForce[k] > 0)
      load.stiffness.add(pairConstants(sphereLaw.stiffness, p.radius[i], p.radius[i]).kn);
  }
}

}  // namespace demcrete
