#include "protocol/interior_strain.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace demcrete {

namespace {

// the inverse of a symmetric positive definite 3x3 matrix, by cofactors
Mat3 inverse(const Mat3& m) {
  Mat3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[j][i] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];  // adjugate
    }
  const double det = m[0][0] * c[0][0] + m[0][1] * c[1][0] + m[0][2] * c[2][0];
  const double scale = m[0][0] + m[1][1] + m[2][2];
  if (!(std::abs(det) > 1e-12 * scale * scale * scale))
    throw std::runtime_error("interior strain: the interior spheres do not span 3 dimensions");
  for (auto& row : c)
    for (double& v : row) v /= det;
  return c;
}

}  // namespace

Mat3 displacementGradient(const Vec3* x0, const Vec3* x, const std::vector<Index>& which,
                          const Ranks& ranks) {
  const auto n = double(ranks.sum(std::int64_t(which.size())));
  if (n < 4) throw std::runtime_error("interior strain: fewer than 4 spheres far from the plates");
  // centred reference positions X and displacements u; G = (sum u X^T)(sum X X^T)^-1
  std::array<ExactSum, 6> means;
  for (Index i : which)
    for (int r = 0; r < 3; ++r) {
      means[std::size_t(r)].add(component(x0[i], r));
      means[std::size_t(3 + r)].add(component(x[i] - x0[i], r));
    }
  ranks.sum(means);
  const Vec3 meanX = (1.0 / n) * Vec3{means[0].value(), means[1].value(), means[2].value()};
  const Vec3 meanU = (1.0 / n) * Vec3{means[3].value(), means[4].value(), means[5].value()};
  std::array<ExactSum, 18> sums;  // X X^T, then u X^T, row after row
  for (Index i : which) {
    const Vec3 X = x0[i] - meanX, u = x[i] - x0[i] - meanU;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        sums[std::size_t(3 * r + c)].add(component(X, r) * component(X, c));
        sums[std::size_t(9 + 3 * r + c)].add(component(u, r) * component(X, c));
      }
  }
  ranks.sum(sums);
  Mat3 xx{}, ux{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      xx[r][c] = sums[std::size_t(3 * r + c)].value();
      ux[r][c] = sums[std::size_t(9 + 3 * r + c)].value();
    }
  const Mat3 inv = inverse(xx);
  Mat3 g{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) g[r][c] += ux[r][k] * inv[k][c];
  return g;
}

Mat3 compressiveStrain(const Mat3& g) {
  Mat3 e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e[r][c] = -0.5 * (g[r][c] + g[c][r]);
  return e;
}

}  // namespace demcrete
