#pragma once
// The force on sphere b of an interaction in the last step (a got its opposite), for the
// measures and outputs. Contacts keep it in their result slots; a link keeps Fn and its
// state, from which it follows with the bits the link loop added to the spheres:
// Fn n + Fs (laws/pair_kinematics.hpp pairForces), n and Fs as the law left them in the
// state (a broken link apart has n = Fs = 0 and Fn = 0: a zero force).
#include <cstddef>

#include "model/interactions.hpp"

namespace demcrete {

inline Vec3 forceOnB(const Links& links, std::size_t k) {
  const LinkState s = links.state.get(k);
  return links.results.normalForce[k] * s.tangential.normal + s.tangential.shear;
}

template <class State>
const Vec3& forceOnB(const PairList<State>& list, std::size_t k) {
  return list.results.forceOnB[k];
}

}  // namespace demcrete
