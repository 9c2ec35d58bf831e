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
// from `angle` by angle^3/12, far below rounding for one step's spin). Both are orthogonal
// in exact arithmetic, so magnitudes drift only by rounding.
// Requires from . to > -1: a normal never flips within one step.
struct FrameRotation {
  // both rotations as matrices, built once per pair and applied to each carried vector
  double onto[3][3], spin[3][3];

  FrameRotation(const Vec3& from, const Vec3& to, double angle) {
    const Vec3 c = cross(from, to);
    const double cosine = dot(from, to), inverse = 1.0 / (1.0 + cosine);
    fill(onto, cosine, c, inverse, c);
    // Cayley: keep I + (1 - keep) n n^T + mix [n]x, keep = (1 - t^2)/(1 + t^2),
    // mix = 2t/(1 + t^2); 1/(1 + t^2) by its series to t^4, exact to rounding for one step
    const double t = 0.5 * angle, t2 = t * t;
    const double scale = t2 < smallSpin ? 1.0 - t2 + t2 * t2 : 1.0 / (1.0 + t2);
    const double keep = scale * (1.0 - t2), mix = scale * 2.0 * t;
    fill(spin, keep, mix * to, 1.0 - keep, to);
  }

  // below this t^2 the series' first omitted term, t^6, is under 1e-24
  static constexpr double smallSpin = 1e-8;

  Vec3 operator()(const Vec3& v) const { return apply(spin, apply(onto, v)); }

 private:
  // m = d I + [w]x + e u u^T
  static void fill(double (&m)[3][3], double d, const Vec3& w, double e, const Vec3& u) {
    m[0][0] = d + e * u.x * u.x;
    m[0][1] = -w.z + e * u.x * u.y;
    m[0][2] = w.y + e * u.x * u.z;
    m[1][0] = w.z + e * u.y * u.x;
    m[1][1] = d + e * u.y * u.y;
    m[1][2] = -w.x + e * u.y * u.z;
    m[2][0] = -w.y + e * u.z * u.x;
    m[2][1] = w.x + e * u.z * u.y;
    m[2][2] = d + e * u.z * u.z;
  }
  static Vec3 apply(const double (&m)[3][3], const Vec3& v) {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
};

}  // namespace demcrete
