#pragma once
// Sphere-body contacts (SPEC section 3): the contact law with R_avg = R of the sphere, at
// rest at D = R (the sphere's centre at its radius from the body's surface), Coulomb
// friction with the body's coefficient, no rolling moment. Each contact writes its own
// result slot; each body then sums its contacts in list order: its force, its torque about
// its position, its normal force and the stiffness it pushes on.
#include <vector>

#include "detect/body_detection.hpp"
#include "laws/contact_law.hpp"
#include "model/body.hpp"
#include "model/particles.hpp"

namespace demcrete {

inline PairKinematics bodyKinematics(const Particles& p, Index i, const Body& body, double dt) {
  PairKinematics k;
  const BodySurface s = surfaceOf(body, p.position[i]);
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

inline void evaluateBodyContacts(BodyContacts& list, std::vector<Body>& bodies,
                                 const ContactLaw& sphereLaw, const Particles& p, double dt) {
  InteractionResults& out = list.results;
  for (std::size_t k = 0; k < list.size(); ++k) {
    Body& body = bodies[list.b[k]];
    if (!body.active) {  // removed since the last rebuild: it pushes on nothing
      out.forceOnB[k] = out.torqueOnA[k] = out.torqueOnB[k] = {};
      out.normalForce[k] = 0;
      out.state[k] = InteractionState::none;
      list.state[k] = {};
      continue;
    }
    ContactLaw law = sphereLaw;
    law.tanPhi = body.friction;
    law.rollingPlasticity = 0;
    const PairKinematics kin = bodyKinematics(p, list.a[k], body, dt);
    const PairConstants c = pairConstants(law.stiffness, kin.radiusA, kin.radiusB);
    advanceTangential(kin, c, list.state[k]);
    const LawResult r = law.settle(kin, c, list.state[k], kin.radiusA);
    const PairForces f = pairForces(kin, r);
    out.forceOnB[k] = f.forceOnB;
    out.torqueOnA[k] = f.torqueOnA;
    out.torqueOnB[k] = {};
    out.normalForce[k] = r.normalForce;
    out.state[k] = r.state;
  }
  // each body's force and torque: its contacts summed in list order
  for (Body& body : bodies) {
    body.force = {};
    body.torque = {};
    body.normalForce = 0;
    body.stiffness = 0;
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    Body& body = bodies[list.b[k]];
    const Index i = list.a[k];
    body.force += out.forceOnB[k];
    const BodySurface s = surfaceOf(body, p.position[i]);
    body.torque += cross(p.position[i] + s.distance * s.normal - body.position, out.forceOnB[k]);
    body.normalForce += out.normalForce[k];
    if (out.normalForce[k] > 0)
      body.stiffness += pairConstants(sphereLaw.stiffness, p.radius[i], p.radius[i]).kn;
  }
}

}  // namespace demcrete
