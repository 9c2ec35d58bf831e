#pragma once
// The link law (laws/link_law.hpp) on laneCount links at once, for the common case: the
// link is intact, it has a frame from the previous step, unloading is `plastic`, and it
// neither ruptures nor breaks in shear during the step. Every expression repeats its scalar
// counterpart in pairKinematics, pairConstants, advanceTangential, LinkNormal, capShear,
// capMoment and pairForces operation for operation, so each lane has the scalar law's bits
// (tests/sim/link_loop_test.cpp compares them). A link on the compaction envelope runs the
// scalar LinkNormal in its lane (one exp). When a lane leaves the common case, the caller
// evaluates the group with the scalar law instead.
#include <numbers>

#include "core/lane_vec3.hpp"
#include "laws/link_law.hpp"
#include "model/interaction_state.hpp"

namespace demcrete {

struct LaneKinematics {  // PairKinematics, lane by lane
  LaneVec3 normal;
  Lanes distance, radiusA, radiusB, armA, armB;
  LaneVec3 shearIncrement, rotationIncrement;
  Lanes twistAngle;
};

struct LaneLinkState {  // LinkState of intact links, lane by lane
  Lanes dEq, dMin, dRef, unloadRatio, maxOpening;
  LaneVec3 shear, bending;
  Lanes twisting;
  LaneVec3 normal;
};

struct LaneLinkResult {  // LawResult and PairForces, lane by lane
  Lanes normalForce;
  LaneVec3 forceOnB, torqueOnA, torqueOnB;
  LaneMask state;  // InteractionState values
};

// pairKinematics
[[gnu::always_inline]] inline LaneKinematics laneKinematics(
    const LaneVec3& posA, const LaneVec3& velA, const LaneVec3& spinA, Lanes radiusA,
    const LaneVec3& posB, const LaneVec3& velB, const LaneVec3& spinB, Lanes radiusB, double dt) {
  LaneKinematics k;
  const LaneVec3 branch = posB - posA;
  k.distance = sqrt(dot(branch, branch));
  k.normal = (1.0 / k.distance) * branch;
  k.radiusA = radiusA;
  k.radiusB = radiusB;
  k.armA = select(lessEqual(k.distance, radiusA + radiusB), 0.5 * (k.distance + radiusA - radiusB),
                  k.distance * radiusA / (radiusA + radiusB));
  k.armB = k.distance - k.armA;
  const LaneVec3 relative = velB - velA - cross(k.armA * spinA + k.armB * spinB, k.normal);
  k.shearIncrement = (relative - dot(relative, k.normal) * k.normal) * dt;
  k.rotationIncrement = (spinB - spinA) * dt;
  k.twistAngle = 0.5 * dot(spinA + spinB, k.normal) * dt;
  return k;
}

// the law on the lanes of s (updated); false when a lane ruptures or breaks in shear, and
// then s and out are to be discarded. A division or square root whose every lane would be
// discarded by its select is skipped.
[[gnu::always_inline]] inline bool linkLawLanes(const LinkLaw& law, const LaneKinematics& k,
                                                LaneLinkState& s, LaneLinkResult& out) {
  // pairConstants
  const Lanes rAvg = 0.5 * (k.radiusA + k.radiusB);
  const Lanes kn = law.stiffness.alphaYoung * rAvg;
  const Lanes ks = law.stiffness.beta * kn;
  const Lanes rMin = min(k.radiusA, k.radiusB);
  const Lanes kr = law.stiffness.alphaR * ks * rAvg * rAvg;
  const Lanes area = std::numbers::pi * rMin * rMin;

  // advanceTangential, with TangentRotation from the previous normal
  const LaneVec3& n = k.normal;
  {
    const LaneVec3 sum = s.normal + n;
    const Lanes inverse = 1.0 / (1.0 + dot(s.normal, n));
    const Lanes t = 0.5 * k.twistAngle, t2 = t * t;
    const LaneMask smallSpin = lessThan(t2, broadcast(TangentRotation::smallSpin));
    Lanes scale = 1.0 - t2 + t2 * t2;
    if (!all(smallSpin)) scale = select(smallSpin, scale, 1.0 / (1.0 + t2));
    const Lanes keep = scale * (1.0 - t2), mix = scale * 2.0 * t;
    auto carry = [&](const LaneVec3& v) {
      const LaneVec3 r = v - (dot(v, n) * inverse) * sum;
      return keep * r + mix * cross(n, r);
    };
    s.shear = carry(s.shear);
    s.bending = carry(s.bending);
  }
  s.normal = n;
  s.shear = s.shear - ks * k.shearIncrement;
  const Lanes twist = dot(k.rotationIncrement, n);
  s.bending = s.bending - kr * (k.rotationIncrement - twist * n);
  s.twisting = s.twisting - kr * twist;

  // LinkNormal, plastic unloading
  const LinkNormal& normal = law.normalLaw;
  const Lanes d = k.distance;
  const LaneMask loading = lessEqual(d, s.dMin);
  const Lanes linearEnd = s.dEq * (1.0 - normal.envelope.epsMax);
  const LaneMask onEnvelope = loading & ~greaterEqual(d, linearEnd);
  const LaneMask unloadingLine = ~loading & lessEqual(d, s.dRef);
  const LaneMask opening = ~loading & ~unloadingLine;
  const Lanes u = d - s.dRef;
  const Lanes uPeak = normal.tensileStrength * area / kn;
  const Lanes uRupture = uPeak * (1.0 + normal.softening);
  if (any(opening & greaterThan(u, uRupture))) return false;
  const Lanes maxOpening = select(opening & greaterThan(u, s.maxOpening), u, s.maxOpening);
  const LaneMask beforePeak = lessEqual(maxOpening, uPeak);
  Lanes tension = -kn * u;
  if (!all(beforePeak))
    tension = select(beforePeak, tension,
                     (maxOpening - uRupture) * kn / normal.softening * (u / maxOpening));
  Lanes fn = select(loading, kn * (s.dEq - d),
                    select(unloadingLine, kn * s.unloadRatio * (s.dRef - d), tension));
  s.dMin = select(loading, d, s.dMin);
  s.maxOpening = maxOpening;
  if (any(onEnvelope)) {
    for (int l = 0; l < laneCount; ++l) {
      if (!onEnvelope[l]) continue;
      LinkNormalState one{s.dEq[l], s.dMin[l], s.dRef[l], s.unloadRatio[l], s.maxOpening[l]};
      fn[l] = normal(d[l], kn[l], area[l], one).force;
      s.dRef[l] = one.dRef;
      s.unloadRatio[l] = one.unloadRatio;
    }
  }

  // LinkLaw::shearLimit and capShear
  const Lanes friction = fn * law.tanPhi, ca = law.cohesion * area;
  Lanes limit = select(lessThan(friction, (law.lambda - 1.0) * ca), friction + ca, law.lambda * ca);
  limit = max(limit, broadcast(0.0));
  const Lanes s2 = dot(s.shear, s.shear);
  const LaneMask sheared = ~lessEqual(s2, limit * limit);
  if (law.shearFailure == LinkShearFailure::breakLink && any(sheared)) return false;
  if (any(sheared)) {
    const Lanes scale = select(greaterThan(s2, broadcast(0.0)), limit / sqrt(s2), broadcast(0.0));
    s.shear = select(sheared, s.shear * scale, s.shear);
  }

  // capMoment
  const Lanes momentLimit = law.rollingPlasticity * max(fn, broadcast(0.0)) * rAvg;
  const Lanes m2 = dot(s.bending, s.bending) + s.twisting * s.twisting;
  const LaneMask rolled = ~lessEqual(m2, momentLimit * momentLimit);
  if (any(rolled)) {
    const Lanes scale =
        select(greaterThan(m2, broadcast(0.0)), momentLimit / sqrt(m2), broadcast(0.0));
    s.bending = select(rolled, s.bending * scale, s.bending);
    s.twisting = select(rolled, s.twisting * scale, s.twisting);
  }

  // momentOf, pairForces and LinkLaw::intactState
  const LaneVec3 moment = s.bending + s.twisting * n;
  const LaneVec3 nxs = cross(n, s.shear);
  out.normalForce = fn;
  out.forceOnB = fn * n + s.shear;
  out.torqueOnA = -k.armA * nxs - moment;
  out.torqueOnB = -k.armB * nxs + moment;
  // the InteractionState of each lane, as LinkLaw::intactState decides it
  static_assert(int(InteractionState::tension) == 0 && int(InteractionState::softening) == 1 &&
                int(InteractionState::compressionLinear) == 2 &&
                int(InteractionState::compressionHardening) == 3);
  const LaneMask pulled = lessThan(fn, broadcast(0.0));
  const LaneMask softened = greaterThan(s.maxOpening, uPeak) & 1;
  const LaneMask hardened = lessThan(d, linearEnd) & 1;
  out.state = (pulled & softened) | (~pulled & (hardened + 2));
  return true;
}

}  // namespace demcrete
