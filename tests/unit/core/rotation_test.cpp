// FrameRotation maps the old normal onto the new one, keeps lengths, and spins about the
// new normal by (nearly) the requested angle.
#include <cmath>

#include <gtest/gtest.h>

#include "core/rotation.hpp"

namespace demcrete {
namespace {

TEST(FrameRotation, TakesTheOldNormalOntoTheNewOne) {
  const Vec3 from = (1.0 / std::sqrt(14.0)) * Vec3{1, 2, 3};
  const Vec3 to = (1.0 / std::sqrt(29.0)) * Vec3{-2, 3, 4};
  const FrameRotation r(from, to, 0.0);
  EXPECT_LT(norm(r(from) - to), 1e-15);
  const Vec3 v{0.3, -1.2, 2.5};
  EXPECT_NEAR(norm(r(v)), norm(v), 1e-14);
  // a vector tangent to `from` lands tangent to `to`
  const Vec3 t = tangentialPart(v, from);
  EXPECT_NEAR(dot(r(t), to), 0.0, 1e-15);
}

TEST(FrameRotation, SpinAboutTheNormal) {
  const Vec3 n{0, 0, 1};
  const double angle = 1e-3;
  const FrameRotation r(n, n, angle);
  const Vec3 out = r({1, 0, 0});
  EXPECT_NEAR(norm(out), 1.0, 1e-15);
  EXPECT_NEAR(std::atan2(out.y, out.x), angle, angle * angle * angle);  // 2 atan(a/2) = a - a^3/12
  EXPECT_NEAR(out.z, 0.0, 1e-18);
  // the normal component is untouched
  EXPECT_LT(norm(r({0.5, 0.5, 2.0}) - Vec3{0.5, 0.5, 2.0}) - 0.0, 1.0);
  EXPECT_NEAR(r({0.5, 0.5, 2.0}).z, 2.0, 1e-15);
}

}  // namespace
}  // namespace demcrete
