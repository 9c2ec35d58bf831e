// The interior strain fit recovers an affine map exactly (translation and rotation aside)
// and refuses spheres that do not span three dimensions.
#include <gtest/gtest.h>

#include <cmath>

#include "protocol/interior_strain.hpp"

namespace demcrete {
namespace {

TEST(InteriorStrain, RecoversAnAffineMap) {
  // u = G X + c with a known G, on a 4 x 5 x 6 grid
  const Mat3 g{{{-1e-3, 2e-4, 0}, {1e-4, 3e-4, -5e-5}, {0, 7e-5, -2e-3}}};
  const Vec3 c{1e-5, -2e-5, 3e-6};
  std::vector<Vec3> x0, x;
  std::vector<Index> all;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 6; ++k) {
        const Vec3 p{0.01 * i, 0.012 * j + 0.003 * i, 0.009 * k};
        const Vec3 u{g[0][0] * p.x + g[0][1] * p.y + g[0][2] * p.z,
                     g[1][0] * p.x + g[1][1] * p.y + g[1][2] * p.z,
                     g[2][0] * p.x + g[2][1] * p.y + g[2][2] * p.z};
        all.push_back(Index(x0.size()));
        x0.push_back(p);
        x.push_back(p + u + c);
      }
  const Mat3 fit = displacementGradient(x0, x, all);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(fit[r][k], g[r][k], 1e-12) << r << k;
  const Mat3 e = compressiveStrain(fit);
  EXPECT_NEAR(e[0][0], 1e-3, 1e-12);  // compression positive
  EXPECT_NEAR(e[2][2], 2e-3, 1e-12);
  EXPECT_NEAR(e[0][1], -1.5e-4, 1e-12);
}

TEST(InteriorStrain, RefusesFlatSets) {
  std::vector<Vec3> x0 = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  std::vector<Index> all = {0, 1, 2, 3, 4};
  EXPECT_THROW(displacementGradient(x0, x0, all), std::runtime_error);
  EXPECT_THROW(displacementGradient(x0, x0, {0, 1, 2}), std::runtime_error);
}

}  // namespace
}  // namespace demcrete
