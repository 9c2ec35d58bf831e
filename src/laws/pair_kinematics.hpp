#pragma once
// PairKinematics: what a law needs to know of a pair's geometry and of its motion over one
// step, and the forces and torques a law result puts on the two spheres. Sphere a is the
// lower index; the normal n points from a to b; every vector is in the global frame [SI].
#include "core/vec3.hpp"
#include "model/interaction_state.hpp"

namespace demcrete {

struct PairKinematics {
  Vec3 normal;                      // n, unit, from a to b
  double distance = 0;              // D_ab [m]
  double radiusA = 0, radiusB = 0;  // [m]
  double armA = 0, armB = 0;        // centre-to-contact-point distances along n [m]
  Vec3 shearIncrement;      // tangential displacement of b relative to a at the contact point [m]
  Vec3 rotationIncrement;   // rotation of b relative to a over the step [rad]
  double twistAngle = 0;    // common spin of the pair about n over the step [rad]
  double openingSpeed = 0;  // d D_ab / dt over the step, from the velocities [m/s]
};

// Contact point [choice, SPEC section 3]: midway on the overlap when the spheres touch,
// at the radius-weighted point of the gap otherwise; both give R_a at D = R_a + R_b.
constexpr double armOfA(double distance, double radiusA, double radiusB) {
  return distance <= radiusA + radiusB ? 0.5 * (distance + radiusA - radiusB)
                                       : distance * radiusA / (radiusA + radiusB);
}

// kinematics of two spheres from their positions, velocities and spins; the velocities are
// the ones that moved them over the step of length dt (leapfrog half-step values)
inline PairKinematics pairKinematics(const Vec3& posA, const Vec3& velA, const Vec3& spinA,
                                     double radiusA, const Vec3& posB, const Vec3& velB,
                                     const Vec3& spinB, double radiusB, double dt) {
  PairKinematics k;
  const Vec3 branch = posB - posA;
  k.distance = norm(branch);
  k.normal = (1.0 / k.distance) * branch;
  k.radiusA = radiusA;
  k.radiusB = radiusB;
  k.armA = armOfA(k.distance, radiusA, radiusB);
  k.armB = k.distance - k.armA;
  // relative velocity of the two material points at the contact point:
  // (vB + wB x (-armB n)) - (vA + wA x (armA n)) = vB - vA - (armA wA + armB wB) x n
  const Vec3 relative = velB - velA - cross(k.armA * spinA + k.armB * spinB, k.normal);
  k.shearIncrement = tangentialPart(relative, k.normal) * dt;
  k.openingSpeed = dot(relative, k.normal);
  k.rotationIncrement = (spinB - spinA) * dt;
  k.twistAngle = 0.5 * dot(spinA + spinB, k.normal) * dt;
  return k;
}

// what an interaction dissipated in one step, by the law's branch that did it (the energy
// balance: laws/law_energy.hpp) [J]
struct Dissipation {
  double friction = 0;   // shear slip, and the shear spring an opening contact lets go
  double rolling = 0;    // rolling and twisting plasticity, and the moment let go
  double softening = 0;  // what a link's break releases (the rest of its fracture energy,
                         // or its springs when it breaks in shear)
};

// LawResult: the law's answer for one pair and one step
struct LawResult {
  double normalForce = 0;  // Fn [N], compression positive
  Vec3 shearForce;         // Fs on b [N], tangential
  Vec3 moment;             // rolling + twisting moment on b [N m]; -moment acts on a
  InteractionState state = InteractionState::none;
  bool broke = false;  // the link broke during this step
  Dissipation dissipated;
};

// PairForces: force on b (a gets its opposite) and the torques on a and b
struct PairForces {
  Vec3 forceOnB, torqueOnA, torqueOnB;
};

inline PairForces pairForces(const PairKinematics& k, const LawResult& r) {
  const Vec3 nxs = cross(k.normal, r.shearForce);
  return {r.normalForce * k.normal + r.shearForce, -k.armA * nxs - r.moment,
          -k.armB * nxs + r.moment};
}

}  // namespace demcrete
