#pragma once
// Sphere-plate contacts (SPEC section 3): the contact law with R_avg = R of the sphere, at
// rest at D = R, Coulomb friction with the plate's coefficient, no rolling moment. Each
// contact writes its own result slot; each plate then sums its contacts in list order.
#include <vector>

#include "detect/plate_detection.hpp"
#include "laws/contact_law.hpp"
#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

inline PairKinematics plateKinematics(const Particles& p, Index i, const Plate& plate, double dt) {
  PairKinematics k;
  Vec3 axis;
  (plate.axis == 0 ? axis.x : (plate.axis == 1 ? axis.y : axis.z)) = 1.0;
  k.normal = double(plate.side) * axis;  // from the sphere toward the plate
  k.distance = distanceToPlate(p.position[i], plate);
  k.radiusA = k.radiusB = p.radius[i];
  k.armA = k.distance;
  k.armB = 0;
  const Vec3 atSphere = p.velocity[i] + cross(p.spin[i], k.armA * k.normal);
  k.shearIncrement = tangentialPart(plate.velocity * axis - atSphere, k.normal) * dt;
  k.rotationIncrement = -dt * p.spin[i];
  k.twistAngle = 0.5 * dot(p.spin[i], k.normal) * dt;
  return k;
}

inline void evaluatePlateContacts(PlateContacts& list, std::vector<Plate>& plates,
                                  const ContactLaw& sphereLaw, const Particles& p, double dt) {
  InteractionResults& out = list.results;
  for (std::size_t k = 0; k < list.size(); ++k) {
    Plate& plate = plates[list.b[k]];
    if (!plate.active) {  // removed since the last rebuild: it pushes on nothing
      out.forceOnB[k] = out.torqueOnA[k] = out.torqueOnB[k] = {};
      out.normalForce[k] = 0;
      out.state[k] = InteractionState::none;
      list.state[k] = {};
      continue;
    }
    ContactLaw law = sphereLaw;
    law.tanPhi = plate.friction;
    law.rollingPlasticity = 0;
    const PairKinematics kin = plateKinematics(p, list.a[k], plate, dt);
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
  // each plate's force: its contacts summed in list order
  for (Plate& plate : plates) {
    plate.force = {};
    plate.normalForce = 0;
    plate.stiffness = 0;
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    Plate& plate = plates[list.b[k]];
    plate.force += out.forceOnB[k];
    plate.normalForce += out.normalForce[k];
    if (out.normalForce[k] > 0)
      plate.stiffness +=
          pairConstants(sphereLaw.stiffness, p.radius[list.a[k]], p.radius[list.a[k]]).kn;
  }
}

}  // namespace demcrete
