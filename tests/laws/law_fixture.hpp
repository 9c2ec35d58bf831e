#pragma once
// Shared set-up of the two-particle law tests: the paper's Table 1 material, two equal
// spheres, and hand-derived values written from SPEC section 4 independently of src/laws.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "model/material.hpp"
#include "sim/pair_driver.hpp"

namespace demcrete::test {

inline constexpr double relTol = 1e-9;

// |a - b| <= relTol * max(|b|, scale): relative error, with an absolute floor `scale`
inline ::testing::AssertionResult near(double actual, double expected, double scale) {
  const double err = std::abs(actual - expected);
  const double ref = std::max(std::abs(expected), scale);
  if (err <= relTol * ref) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "actual " << actual << " expected " << expected << " relative error " << err / ref;
}

struct Pair {
  Material m;
  double r = 1.5e-3;    // both radii [m]
  double dEq = 3.3e-3;  // link created across a gap [m]
  double kn() const { return m.alpha * m.young * r; }
  double ks() const { return m.beta * kn(); }
  double kr() const { return m.rolling_stiffness * ks() * r * r; }
  double area() const { return std::numbers::pi * r * r; }
  double tanDeg(double d) const { return std::tan(d * std::numbers::pi / 180.0); }

  // eq. (2) and (12)-(14) of the paper, written with D1 and Kn2
  double envelope(double d) const {
    const double d1 = dEq * (1.0 - m.eps_max);
    if (d >= d1) return kn() * (dEq - d);
    const double eps = (dEq - d) / dEq;
    const double kn2 = kn() * (m.zeta1 * std::exp(m.zeta2 * (eps - m.eps_max)) + m.zeta3);
    return kn() * (dEq - d1) + kn2 * (d1 - d);
  }
  // derivative of the envelope with respect to (D_eq - D), by hand
  double envelopeTangent(double d) const {
    const double x = (dEq - d) / dEq - m.eps_max;
    if (x <= 0) return kn();
    const double e = std::exp(m.zeta2 * x);
    return kn() * (m.zeta1 * e + m.zeta3 + m.zeta1 * m.zeta2 * x * e);
  }

  PairSpec link() const { return {r, r, dEq, PairKind::link}; }
  std::vector<PairSample> drive(const std::vector<PathSegment>& path, PairSpec spec) const {
    return drivePair(m, spec, path);
  }
  std::vector<PairSample> drive(const std::vector<PathSegment>& path) const {
    return drive(path, link());
  }
};

inline PathSegment normalBy(double dn, std::int64_t steps) {
  PathSegment s;
  s.steps = steps;
  s.normal = dn;
  return s;
}
inline PathSegment shearBy(double ds, std::int64_t steps) {
  PathSegment s;
  s.steps = steps;
  s.shear = ds;
  return s;
}

}  // namespace demcrete::test
