#pragma once
// Rotations of vectors, used to carry interaction history (shear force, bending moment)
// from one step's frame to the next. Both maps are exactly orthogonal (no drift of
// magnitudes when a pair turns as a rigid body) and need no trigonometric call.
#include "core/vec3.hpp"

namespace demcrete {

// Carries vectors from the frame of unit normal `from` to the frame of unit normal `to`:
// first the smallest rotation taking `from` onto `to` (Rodrigues with the unnormalised axis
// c = from x to: v' = v cos + c x v + c (c.v)/(1 + cos)), then a spin by `angle` [rad] about
// `to` (Cayley form with t = angle/2: an exact rotation by 2 atan(angle/2), which differs
// from `angle` by angle^3/12, far below rounding for one step's spin).
// Requires from . to > -1: a normal never flips within one step.
struct FrameRotation {
  Vec3 axis;         // from x to
  double cosine;     // from . to
  double inverse;    // 1 / (1 + cosine)
  Vec3 normal;       // to
  double t;          // angle / 2
  double keep, mix;  // (1 - t^2) / (1 + t^2), 2 t / (1 + t^2)

  FrameRotation(const Vec3& from, const Vec3& to, double angle)
      : axis(cross(from, to)),
        cosine(dot(from, to)),
        inverse(1.0 / (1.0 + cosine)),
        normal(to),
        t(0.5 * angle) {
    const double scale = 1.0 / (1.0 + t * t);
    keep = scale * (1.0 - t * t);
    mix = scale * 2.0 * t;
  }

  Vec3 operator()(const Vec3& v) const {
    const Vec3 r = cosine * v + cross(axis, v) + (dot(axis, v) * inverse) * axis;
    if (t == 0.0) return r;
    const double along = dot(r, normal);
    const Vec3 perp = r - along * normal;
    return along * normal + keep * perp + mix * cross(normal, perp);
  }
};

}  // namespace demcrete
