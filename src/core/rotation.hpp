#pragma once
// Rotation of interaction history (shear force, bending moment) from one step's frame to
// the next. The vectors carried are tangent to the interaction normal, which lets both
// rotations take a short closed form; both are orthogonal in exact arithmetic, so a pair
// turned as a rigid body keeps the magnitudes of its history to rounding. No
// trigonometric call.
#include "core/vec3.hpp"

namespace demcrete {

// Carries a vector tangent to the unit normal `from` into the plane tangent to the unit
// normal `to`: first the smallest rotation taking `from` onto `to`, which for v . from = 0
// is v' = v - (v . to) / (1 + from . to) (from + to) (Rodrigues' formula reduced to the
// tangent plane), then a spin by `angle` [rad] about `to`, in Cayley form with t = angle/2:
// v'' = keep v' + mix (to x v'), keep = (1 - t^2)/(1 + t^2), mix = 2t/(1 + t^2), an exact
// rotation by 2 atan(angle/2) (which differs from `angle` by angle^3/12, far below rounding
// for one step's spin). Requires from . to > -1: a normal never flips within one step.
struct TangentRotation {
  Vec3 sum;        // from + to
  double inverse;  // 1 / (1 + from . to)
  Vec3 normal;     // to
  double keep, mix;

  TangentRotation(const Vec3& from, const Vec3& to, double angle)
      : sum(from + to), inverse(1.0 / (1.0 + dot(from, to))), normal(to) {
    // 1 / (1 + t^2) by its series to t^4, exact to rounding for one step's spin
    const double t = 0.5 * angle, t2 = t * t;
    const double scale = t2 < smallSpin ? 1.0 - t2 + t2 * t2 : 1.0 / (1.0 + t2);
    keep = scale * (1.0 - t2);
    mix = scale * 2.0 * t;
  }

  // below this t^2 the series' first omitted term, t^6, is under 1e-24
  static constexpr double smallSpin = 1e-8;

  // v must be tangent to `from`; the result is tangent to `to`
  Vec3 operator()(const Vec3& v) const {
    const Vec3 r = v - (dot(v, normal) * inverse) * sum;
    return keep * r + mix * cross(normal, r);
  }
};

}  // namespace demcrete
