#pragma once
// Interior strain (SPEC section 7): the least-squares affine fit u = G X + c of the
// displacements of the spheres far from every plate, which leaves out the soft boundary
// layer that plate-based strains include. Small-strain, compression positive.
#include <array>
#include <vector>

#include "core/ranks.hpp"
#include "core/vec3.hpp"
#include "model/interactions.hpp"

namespace demcrete {

using Mat3 = std::array<std::array<double, 3>, 3>;

// G[r][c] = d u_r / d X_c over the spheres `which` (at least 4, not coplanar), from their
// reference positions x0 to x; throws when the spheres do not span three dimensions. Its sums
// are exact: the same bits in any order, and over the spheres of every rank of `ranks`
// (each passing its own: x0[i] and x[i] for i in `which`)
Mat3 displacementGradient(const Vec3* x0, const Vec3* x, const std::vector<Index>& which,
                          const Ranks& ranks = Ranks::self());
inline Mat3 displacementGradient(const std::vector<Vec3>& x0, const std::vector<Vec3>& x,
                                 const std::vector<Index>& which) {
  return displacementGradient(x0.data(), x.data(), which);
}

// the small strain of G, compression positive: eps = -(G + G^T) / 2
Mat3 compressiveStrain(const Mat3& g);

}  // namespace demcrete
