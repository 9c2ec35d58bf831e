#pragma once
// The link law (laws/link_law.hpp) on W links at once, for any lane width W (the
// Lanes<W> of core/lanes.hpp), for the common case: the
// link is intact, it has a frame from the previous step, unloading is `plastic`, and it
// neither ruptures nor breaks in shear during the step (nor, under a rate law, opens). Every
// expression repeats its scalar counterpart in pairKinematics, pairConstants, advanceTangential,
// LinkNormal, capShear, capMoment and pairForces operation for operation, so each lane has the
// scalar law's bits (tests/sim/link_loop_test.cpp compares them). A link on the compaction envelope
// runs the scalar LinkNormal in its lane (one exp). A lane that leaves the common case (broken,
// first step, rupture or shear break) is left to the scalar law by the caller. Compiled per
// instruction set, like core/lanes.hpp.
#include <numbers>

#include "core/lane_vec3.hpp"
#include "laws/link_law.hpp"
#include "model/interaction_state.hpp"

namespace demcrete::DEMCRETE_SIMD_NS {

template <class V>
struct LaneKinematics {  // PairKinematics, lane by lane
  LaneVec3<V> normal;
  V distance, radiusA, radiusB, armA, armB;
  LaneVec3<V> shearIncrement, rotationIncrement;
  V twistAngle;
};

template <class V>
struct LaneLinkState {  // LinkState of intact links, lane by lane
  V dEq, dMin, dRef, unloadRatio, maxOpening;
  LaneVec3<V> shear, bending;
  V twisting;
  LaneVec3<V> normal;
};

template <class V>
struct LaneLinkResult {  // LawResult and PairForces, lane by lane
  V normalForce;
  LaneVec3<V> forceOnB, torqueOnA, torqueOnB;
  MaskOf<V> pulled, softened, hardened;  // what LinkLaw::intactState decides from
  // which words of the normal state may have changed: dMin, maxOpening, dRef and K_u
  bool loaded, opened, enveloped;
  // Dissipation::friction and ::rolling, in the lanes that slid (rolled) when `slid`
  // (`rolled`); 0 in the others
  V friction, rolling;
  bool slid, rolled;
};

// pairKinematics
template <class V>
[[gnu::always_inline]] inline LaneKinematics<V> laneKinematics(
    const LaneVec3<V>& posA, const LaneVec3<V>& velA, const LaneVec3<V>& spinA, V radiusA,
    const LaneVec3<V>& posB, const LaneVec3<V>& velB, const LaneVec3<V>& spinB, V radiusB,
    double dt) {
  LaneKinematics<V> k;
  const LaneVec3<V> branch = posB - posA;
  k.distance = sqrt(dot(branch, branch));
  k.normal = (1.0 / k.distance) * branch;
  k.radiusA = radiusA;
  k.radiusB = radiusB;
  k.armA = select(lessEqual(k.distance, radiusA + radiusB), 0.5 * (k.distance + radiusA - radiusB),
                  k.distance * radiusA / (radiusA + radiusB));
  k.armB = k.distance - k.armA;
  const LaneVec3<V> relative = velB - velA - cross(k.armA * spinA + k.armB * spinB, k.normal);
  k.shearIncrement = (relative - dot(relative, k.normal) * k.normal) * dt;
  k.rotationIncrement = (spinB - spinA) * dt;
  k.twistAngle = 0.5 * dot(spinA + spinB, k.normal) * dt;
  return k;
}

// the law on the lanes of s (updated) that are `valid`; returns the valid lanes that
// rupture or break in shear during the step: their s and out are to be discarded, like
// those of the lanes that are not valid (whatever their words hold, they only cost time),
// and the scalar law is to evaluate them. A division or square root whose every valid lane
// would discard it is skipped.
template <class V>
[[gnu::always_inline]] inline MaskOf<V> linkLawLanes(const LinkLaw& law, const LaneKinematics<V>& k,
                                                     LaneLinkState<V>& s, LaneLinkResult<V>& out,
                                                     MaskOf<V> valid) {
  // pairConstants
  const V rAvg = 0.5 * (k.radiusA + k.radiusB);
  const V kn = law.stiffness.alphaYoung * rAvg;
  const V ks = law.stiffness.beta * kn;
  const V rMin = min(k.radiusA, k.radiusB);
  const V kr = law.stiffness.alphaR * ks * rAvg * rAvg;
  const V area = std::numbers::pi * rMin * rMin;

  // advanceTangential, with TangentRotation from the previous normal
  const LaneVec3<V>& n = k.normal;
  {
    const LaneVec3<V> sum = s.normal + n;
    const V inverse = 1.0 / (1.0 + dot(s.normal, n));
    const V t = 0.5 * k.twistAngle, t2 = t * t;
    const MaskOf<V> smallSpin = lessThan(t2, broadcast<V>(TangentRotation::smallSpin));
    V scale = 1.0 - t2 + t2 * t2;
    if (any(valid & ~smallSpin)) scale = select(smallSpin, scale, 1.0 / (1.0 + t2));
    const V keep = scale * (1.0 - t2), mix = scale * 2.0 * t;
    auto carry = [&](const LaneVec3<V>& v) {
      const LaneVec3<V> r = v - (dot(v, n) * inverse) * sum;
      return keep * r + mix * cross(n, r);
    };
    s.shear = carry(s.shear);
    s.bending = carry(s.bending);
  }
  s.normal = n;
  s.shear = s.shear - ks * k.shearIncrement;
  const V twist = dot(k.rotationIncrement, n);
  // the increments, kept for the caps' history before (historyBefore: trial + increment)
  const LaneVec3<V> bendingStep = kr * (k.rotationIncrement - twist * n);
  const V twistingStep = kr * twist;
  s.bending = s.bending - bendingStep;
  s.twisting = s.twisting - twistingStep;

  // LinkNormal, plastic unloading
  const LinkNormal& normal = law.normalLaw;
  const V d = k.distance;
  const MaskOf<V> loading = lessEqual(d, s.dMin);
  const V linearEnd = s.dEq * (1.0 - normal.envelope.epsMax);
  const MaskOf<V> onEnvelope = loading & ~greaterEqual(d, linearEnd);
  const MaskOf<V> unloadingLine = ~loading & lessEqual(d, s.dRef);
  const MaskOf<V> opening = ~loading & ~unloadingLine;
  const V u = d - s.dRef;
  const V uPeak = normal.tensileStrength * area / kn;
  const V uRupture = uPeak * (1.0 + normal.softening);
  MaskOf<V> broke = valid & opening & greaterThan(u, uRupture);
  // under a rate law, a link in tension is the scalar law's (its strength, a power of its rate)
  if (normal.rate.on) broke = broke | (valid & opening);
  const MaskOf<V> opened = opening & greaterThan(u, s.maxOpening);
  const V maxOpening = select(opened, u, s.maxOpening);
  const MaskOf<V> beforePeak = lessEqual(maxOpening, uPeak);
  V tension = -kn * u;
  if (any(valid & ~beforePeak))
    tension = select(beforePeak, tension,
                     (maxOpening - uRupture) * kn / normal.softening * (u / maxOpening));
  V fn = select(loading, kn * (s.dEq - d),
                select(unloadingLine, kn * s.unloadRatio * (s.dRef - d), tension));
  s.dMin = select(loading, d, s.dMin);
  s.maxOpening = maxOpening;
  out.loaded = any(valid & loading);
  out.opened = any(valid & opened);
  out.enveloped = any(valid & onEnvelope);
  if (out.enveloped) {
    for (unsigned bits = bitsOf(valid & onEnvelope); bits != 0; bits &= bits - 1) {
      const int l = __builtin_ctz(bits);
      LinkNormalState one{s.dEq[l], s.dMin[l], s.dRef[l], s.unloadRatio[l], s.maxOpening[l], 0.0};
      fn[l] = normal(d[l], kn[l], area[l], one).force;
      s.dRef[l] = one.dRef;
      s.unloadRatio[l] = one.unloadRatio;
    }
  }

  // LinkLaw::shearLimit and capShear
  const V friction = fn * law.tanPhi, ca = law.cohesion * area;
  V limit = select(lessThan(friction, (law.lambda - 1.0) * ca), friction + ca, law.lambda * ca);
  limit = max(limit, broadcast<V>(0.0));
  const V s2 = dot(s.shear, s.shear);
  const MaskOf<V> sheared = ~lessEqual(s2, limit * limit);
  if (law.shearFailure == LinkShearFailure::breakLink) broke = broke | (valid & sheared);
  const V zero = broadcast<V>(0.0);
  out.friction = out.rolling = zero;
  out.slid = any(valid & sheared);
  if (out.slid) {
    const V scale = select(greaterThan(s2, zero), limit / sqrt(s2), zero);
    const LaneVec3<V> trial = s.shear;
    s.shear = select(sheared, s.shear * scale, s.shear);
    // capShear's capDissipation, the history before from the trial as historyBefore has it;
    // the division only where some lane dissipated
    const V slip = select(sheared & greaterThan(ks, zero),
                          dot(trial - s.shear, s.shear + (trial + ks * k.shearIncrement)), zero);
    if (any(valid & ~equal(slip, zero)))
      out.friction = select(greaterThan(ks, zero), slip / (2.0 * ks), zero);
  }

  // capMoment
  const V momentLimit = law.rollingPlasticity * max(fn, broadcast<V>(0.0)) * rAvg;
  const V m2 = dot(s.bending, s.bending) + s.twisting * s.twisting;
  const MaskOf<V> rolled = ~lessEqual(m2, momentLimit * momentLimit);
  out.rolled = any(valid & rolled);
  if (out.rolled) {
    const V scale = select(greaterThan(m2, zero), momentLimit / sqrt(m2), zero);
    const LaneVec3<V> trialBending = s.bending;
    const V trialTwisting = s.twisting;
    // historyBefore
    const LaneVec3<V> bendingBefore = trialBending + bendingStep;
    const V twistingBefore = trialTwisting + twistingStep;
    s.bending = select(rolled, s.bending * scale, s.bending);
    s.twisting = select(rolled, s.twisting * scale, s.twisting);
    // capMoment's, the same way
    const V roll = select(rolled & greaterThan(kr, zero),
                          dot(trialBending - s.bending, s.bending + bendingBefore) +
                              (trialTwisting - s.twisting) * (s.twisting + twistingBefore),
                          zero);
    if (any(valid & ~equal(roll, zero)))
      out.rolling = select(greaterThan(kr, zero), roll / (2.0 * kr), zero);
  }

  // momentOf, pairForces and LinkLaw::intactState
  const LaneVec3<V> moment = s.bending + s.twisting * n;
  const LaneVec3<V> nxs = cross(n, s.shear);
  out.normalForce = fn;
  out.forceOnB = fn * n + s.shear;
  out.torqueOnA = -k.armA * nxs - moment;
  out.torqueOnB = -k.armB * nxs + moment;
  out.pulled = lessThan(fn, broadcast<V>(0.0));
  out.softened = greaterThan(s.maxOpening, uPeak);
  out.hardened = lessThan(d, linearEnd);
  return broke;
}

}  // namespace demcrete::DEMCRETE_SIMD_NS
