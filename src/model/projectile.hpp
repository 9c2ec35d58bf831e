#pragma once
// A projectile's shape (docs/IMPACT.md): a cylinder of radius a with a nose, analytic, so
// that its surface is smooth (facets would give a bumpy nose and a false interlock):
// - an ogive (tangent ogive) of calibre-radius-head psi: the nose is the surface of
//   revolution of a circular arc of radius s = 2 a psi, tangent to the shank at the
//   shoulder, whose centre lies s - a from the axis on the far side; the nose is
//   l = sqrt(s^2 - (s - a)^2) = a sqrt(4 psi - 1) long (psi >= 1/2);
// - a hemisphere: psi = 1/2 (s = a, l = a);
// - a flat nose: psi = 0, l = 0.
// The shank runs L behind the nose and ends in a flat tail. The solid is convex. Its
// meridian half-plane has u, the distance back from the tip along the axis, and rho >= 0,
// the distance from the axis: the nose spans 0 <= u <= l, the shank l <= u <= l + L.
#include <algorithm>
#include <cmath>

namespace demcrete {

struct ProjectileNose {
  double crh = 0;          // psi [-]: 0 a flat nose, 1/2 a hemisphere, more an ogive
  double length = 0;       // l [m]
  double tipDistance = 0;  // from the centre of mass to the tip, along the axis [m]

  double arcRadius(double a) const { return 2.0 * a * crh; }
  bool operator==(const ProjectileNose&) const = default;
};

// the nose's length for radius a and calibre-radius-head psi (0: flat)
inline double noseLength(double a, double crh) {
  return crh > 0 ? a * std::sqrt(4.0 * crh - 1.0) : 0.0;
}

// the radius of the solid's section at u (0 outside 0 <= u <= l + L)
inline double projectileSection(const ProjectileNose& nose, double a, double shank, double u) {
  if (u < 0 || u > nose.length + shank) return 0;
  if (u >= nose.length) return a;
  const double s = nose.arcRadius(a), du = u - nose.length;
  return std::max(0.0, std::sqrt(std::max(0.0, s * s - du * du)) - (s - a));
}

// where a point (u, rho) of the meridian half-plane stands to the solid: its signed
// distance to the surface (negative inside) and the unit direction (du, drho) into the solid
// (toward the nearest surface point from outside; against the outward normal of the
// nearest face from inside)
struct MeridianSurface {
  double distance = 0;  // [m]
  double du = 0, drho = 0;
};

inline MeridianSurface projectileMeridian(const ProjectileNose& nose, double a, double shank,
                                          double u, double rho) {
  const double l = nose.length, back = l + shank, s = nose.arcRadius(a);
  auto toward = [](double du, double drho) {  // to a corner or the tip, from outside
    const double d = std::hypot(du, drho);
    return MeridianSurface{d, du / d, drho / d};
  };
  if (u < l && s > 0) {
    // the arc's centre at (l, -(s - a)); its points' directions from it run from the
    // shoulder (0, 1) to the tip (-l / s, (s - a) / s)
    const double cu = u - l, cr = rho + (s - a), r = std::hypot(cu, cr);
    if (cu * s >= -l * r) {
      // inside, a short shank's tail may be nearer than the arc
      if (r < s && u - back > r - s) return {u - back, -1, 0};
      return {r - s, -cu / r, -cr / r};
    }
    return toward(-u, -rho);  // beyond the tip: the tip is nearest
  }
  if (u < 0) {  // ahead of a flat nose
    if (rho <= a) return {-u, 1, 0};
    return toward(-u, a - rho);
  }
  if (u > back) {  // behind the tail
    if (rho <= a) return {u - back, -1, 0};
    return toward(back - u, a - rho);
  }
  if (rho >= a) return {rho - a, 0, -1};  // beside the shank
  // inside: the nearest of the side, the tail and a flat nose
  MeridianSurface m{rho - a, 0, -1};
  if (u - back > m.distance) m = {u - back, -1, 0};
  if (s == 0 && -u > m.distance) m = {-u, 1, 0};
  return m;
}

// the largest of u w_u + rho w_rho over the solid's meridian section, for w_rho >= 0: where
// a linear function is highest on it (the tip, the shoulder's and the tail's rims, or the
// nose's arc where the arc's outward normal is along w)
inline double projectileSupport(const ProjectileNose& nose, double a, double shank, double wu,
                                double wrho) {
  const double l = nose.length, back = l + shank, s = nose.arcRadius(a);
  double best = std::max({0.0, l * wu + a * wrho, back * wu + a * wrho});
  const double w = std::hypot(wu, wrho);
  // the arc's point along w from its centre (l, -(s - a)), if the arc holds that direction
  if (s > 0 && w > 0 && wu <= 0 && wu * s >= -l * w)
    best = std::max(best, l * wu - (s - a) * wrho + s * w);
  return best;
}

}  // namespace demcrete
