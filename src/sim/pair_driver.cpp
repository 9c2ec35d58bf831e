#include "sim/pair_driver.hpp"

#include <cmath>

#include "laws/material_laws.hpp"

namespace demcrete {

namespace {

// exact rigid rotation of v by the rotation vector w (axis * angle) [rad]
Vec3 turned(const Vec3& v, const Vec3& w) {
  const double angle = norm(w);
  if (angle == 0.0) return v;
  const Vec3 axis = (1.0 / angle) * w;
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * cross(axis, v) + ((1.0 - c) * dot(axis, v)) * axis;
}

}  // namespace

std::vector<PairSample> drivePair(const Material& material, const PairSpec& pair,
                                  const std::vector<PathSegment>& path) {
  const LinkLaw linkLaw = linkLawOf(material);
  const ContactLaw contactLaw = contactLawOf(material);
  LinkState link = LinkLaw::newState(pair.distance);
  TangentialState contact;
  const double reference =
      pair.kind == PairKind::link ? pair.distance : pair.radius1 + pair.radius2;

  Vec3 n{1, 0, 0}, t{0, 1, 0}, b{0, 0, 1};
  double distance = pair.distance, us = 0, theta = 0;
  std::vector<PairSample> out;

  auto record = [&](std::int64_t step, const LawResult& r) {
    out.push_back({step, distance, (reference - distance) / reference, r.normalForce,
                   norm(r.shearForce), norm(r.moment), r.state, us, theta, dot(r.shearForce, t),
                   dot(r.moment, b), n, r.shearForce});
  };
  auto kinematics = [&](const Vec3& shearIncrement, const Vec3& rotationIncrement,
                        double twistAngle, double openingSpeed = 0) {
    PairKinematics k;
    k.normal = n;
    k.distance = distance;
    k.radiusA = pair.radius1;
    k.radiusB = pair.radius2;
    k.armA = armOfA(distance, pair.radius1, pair.radius2);
    k.armB = distance - k.armA;
    k.shearIncrement = shearIncrement;
    k.rotationIncrement = rotationIncrement;
    k.twistAngle = twistAngle;
    k.openingSpeed = openingSpeed;
    return k;
  };
  auto evaluate = [&](const PairKinematics& k) {
    return pair.kind == PairKind::link ? linkLaw(k, link) : contactLaw(k, contact);
  };

  // the state before any motion
  record(0, evaluate(kinematics({}, {}, 0.0)));

  std::int64_t step = 0;
  for (const PathSegment& seg : path) {
    const double steps = static_cast<double>(seg.steps);
    const Vec3 turn = (1.0 / steps) * seg.rotate;
    const double speed = seg.duration > 0 ? seg.normal / seg.duration : 0.0;
    for (std::int64_t i = 0; i < seg.steps; ++i) {
      // the frame turns rigidly, then the relative motion of the step happens in it
      n = turned(n, turn);
      t = turned(t, turn);
      b = turned(b, turn);
      distance += seg.normal / steps;
      us += seg.shear / steps;
      theta += seg.roll / steps;

      const LawResult r = evaluate(kinematics((seg.shear / steps) * t,
                                              (seg.roll / steps) * b + (seg.twist / steps) * n,
                                              dot(turn, n), speed));
      record(++step, r);
    }
  }
  return out;
}

}  // namespace demcrete
