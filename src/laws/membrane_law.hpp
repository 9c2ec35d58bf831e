#pragma once
// MembraneLinkLaw: the membrane's links (model/membrane.hpp), linear springs along the
// triangles' edges that never break: the force on node b is -k_e (L - L0) (x_b - x_a) / L,
// tension for L > L0, compression too (a sheet of springs has no bending stiffness; what
// keeps it from folding is the pressure and the specimen behind it). [SI]
//
// Spring stiffness for a sheet of stiffness E_m t. An equilateral triangular lattice of
// springs k at spacing a, strained uniformly by eps, stretches a spring of direction u by
// a (u . eps u), storing k a^2 (u . eps u)^2 / 2. There are 3 springs per node and
// sqrt(3) a^2 / 2 of area per node, a third of them in each of the directions 0, 60 and 120
// degrees, so the energy per area is
//   W = (k / sqrt(3)) sum_u (u . eps u)^2 = (sqrt(3) k / 8) ((tr eps)^2 + 2 eps : eps),
// using sum_u u_i u_j u_k u_l = (3 / 8) (d_ij d_kl + d_ik d_jl + d_il d_jk) over the three
// directions. Against W = (lambda / 2) (tr eps)^2 + mu eps : eps of an isotropic sheet:
// lambda = mu = sqrt(3) k / 4, so the sheet is isotropic, with
//   E t = 4 mu (lambda + mu) / (lambda + 2 mu) = 2 k / sqrt(3),
//   nu = lambda / (lambda + 2 mu) = 1 / 3,
// whatever the spacing. Hence k_e = (sqrt(3) / 2) E_m t, and Poisson's ratio is the
// lattice's 1/3, not a parameter.
//
// The cylinder's lattice is near-equilateral (setup/membrane_mesh.hpp): hoop edges c, ring
// spacing h = H / m instead of the ideal h0 ~ (sqrt(3) / 2) c, and flat triangles on a
// curved surface. Under hoop tension with no axial load the hoop edges carry it all (the
// diagonals keep their length, but for an axial share O(pi^2 / (12 n^2)) of p R from the
// faceted triangles' tilt), and a node's equilibrium between its two hoop
// edges (tension k_e c eps_theta, resultant 2 k_e c eps_theta sin(pi / n)) and the pressure
// on its six triangles (p 2 h R sin(pi / n) (1 + 2 cos(pi / n)) / 3) gives
//   eps_theta = (p R / E_m t) (2 / sqrt(3)) (h / c) (1 + 2 cos(pi / n)) / 3,
// so the hoop strain is p R / (E_m t) to within the anisotropy h / h0 - 1 (at most
// 1 / (2 m)), h0 / c - sqrt(3) / 2 (about -(pi / 2n)^2 / 6 relative) and the faceting,
// -pi^2 / (3 n^2): +0.64 % for R = 50 mm, H = 100 mm, s = 5 mm (n = 63, m = 23; tested in
// tests/unit/boundary/membrane_relaxation_test.cpp), +0.43 % for R = 55 mm, H = 220 mm,
// s = 2.5 mm (n = 138, m = 101). With both ends held axially the sheet's plane stress gives
// eps_theta + nu eps_z = (1 - nu^2) p R / (E_m t), with the same errors; eps_z is small at
// mid-height but not zero (the end rings, with half a node's load on full hoop edges,
// stretch less and lengthen: eps_z = -0.7 % of eps_theta at mid-height for m = 23).
#include <numbers>
#include <span>

#include "core/vec3.hpp"
#include "model/membrane.hpp"

namespace demcrete {

// Poisson's ratio of a sheet of equal springs on an equilateral lattice [-]
inline constexpr double membraneLatticePoissonRatio = 1.0 / 3.0;
// k_e / (E_m t) for that lattice [-]
inline constexpr double membraneLinkStiffnessPerSheetStiffness = std::numbers::sqrt3 / 2.0;

struct MembraneLinkLaw {
  double kn = 0;  // k_e: every link's axial stiffness [N/m]

  // the law of the links of a sheet of stiffness E_m t [N/m]
  static MembraneLinkLaw forSheet(double sheetStiffness) {
    return {membraneLinkStiffnessPerSheetStiffness * sheetStiffness};
  }

  // the force on node b of the link from a to b of rest length l0 (a gets the opposite);
  // zero when the two nodes coincide (no direction)
  Vec3 operator()(const Vec3& xa, const Vec3& xb, double l0) const {
    const Vec3 d = xb - xa;
    const double l = norm(d);
    if (!(l > 0)) return {};
    return d * (-kn * (l - l0) / l);
  }
};

// adds every link's force to its two nodes' `force`, link after link in the membrane's
// order (deterministic); positions and forces one per node
inline void addMembraneLinkForces(const Membrane& membrane, const MembraneLinkLaw& law,
                                  std::span<const Vec3> position, std::span<Vec3> force) {
  for (std::size_t e = 0; e < membrane.edge.size(); ++e) {
    const auto [a, b] = membrane.edge[e];
    const Vec3 onB = law(position[a], position[b], membrane.edgeRestLength[e]);
    force[b] += onB;
    force[a] -= onB;
  }
}

}  // namespace demcrete
