// TangentRotation against an independent Rodrigues rotation computed with trigonometry:
// it carries tangent vectors of the old normal onto tangent vectors of the new one, keeps
// lengths, and spins about the new normal by (nearly) the requested angle.
#include <cmath>

#include <gtest/gtest.h>

#include "core/rotation.hpp"

namespace demcrete {
namespace {

Vec3 rodrigues(const Vec3& v, const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * cross(axis, v) + ((1 - c) * dot(axis, v)) * axis;
}

TEST(TangentRotation, IsTheSmallestRotationOntoTheNewNormal) {
  const Vec3 from = (1.0 / std::sqrt(14.0)) * Vec3{1, 2, 3};
  const Vec3 to = (1.0 / std::sqrt(29.0)) * Vec3{-2, 3, 4};
  const Vec3 axisRaw = cross(from, to);
  const Vec3 axis = (1.0 / norm(axisRaw)) * axisRaw;
  const double angle = std::acos(dot(from, to));
  ASSERT_LT(norm(rodrigues(from, axis, angle) - to), 1e-15);
  const TangentRotation r(from, to, 0.0);
  for (const Vec3& w : {Vec3{0.3, -1.2, 2.5}, Vec3{1, 0, 0}, Vec3{0, -4, 1}}) {
    const Vec3 v = tangentialPart(w, from);
    EXPECT_LT(norm(r(v) - rodrigues(v, axis, angle)), 1e-14 * norm(v));
    EXPECT_NEAR(norm(r(v)), norm(v), 1e-15 * norm(v));
    EXPECT_NEAR(dot(r(v), to), 0.0, 1e-15 * norm(v));
  }
}

TEST(TangentRotation, SpinAboutTheNormal) {
  const Vec3 n{0, 0, 1};
  for (double angle : {1e-6, 1e-3, 0.3}) {
    const TangentRotation r(n, n, angle);
    const Vec3 out = r({1, 0, 0});
    EXPECT_NEAR(norm(out), 1.0, 1e-15);
    // an exact rotation by 2 atan(angle / 2) = angle - angle^3/12 + ...
    EXPECT_NEAR(std::atan2(out.y, out.x), 2.0 * std::atan(0.5 * angle), 1e-15);
    EXPECT_NEAR(std::atan2(out.y, out.x), angle, angle * angle * angle / 10);
    EXPECT_EQ(out.z, 0.0);
  }
}

}  // namespace
}  // namespace demcrete
