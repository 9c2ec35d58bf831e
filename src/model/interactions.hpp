#pragma once
// Links and Contacts: flat, persistent lists of pairs (a < b, sorted by (a, b)) with their
// law state, the per-interaction result of the last step, and a per-sphere incidence
// (CSR) through which the results are gathered in a fixed order. Data only.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "model/interaction_state.hpp"
#include "model/pair_state.hpp"

namespace demcrete {

using Index = std::uint32_t;

// what one step's law evaluations wrote, one slot per interaction
struct InteractionResults {
  std::vector<Vec3> forceOnB, torqueOnA, torqueOnB;  // a gets -forceOnB
  std::vector<double> normalForce;                   // Fn [N], compression positive
  std::vector<InteractionState> state;

  void resize(std::size_t n) {
    forceOnB.assign(n, {});
    torqueOnA.assign(n, {});
    torqueOnB.assign(n, {});
    normalForce.assign(n, 0.0);
    state.assign(n, InteractionState::none);
  }
};

// sphere -> its interactions: entries[offsets[i] .. offsets[i+1]) hold 2 * k + side for
// interaction k (side 0: the sphere is a, 1: it is b), in increasing k
struct Incidence {
  std::vector<Index> offsets;
  std::vector<Index> entries;
};

template <class State>
struct PairList {
  std::vector<Index> a, b;
  std::vector<State> state;
  InteractionResults results;
  Incidence incidence;

  std::size_t size() const { return a.size(); }
};

using Links = PairList<LinkState>;
using Contacts = PairList<TangentialState>;

}  // namespace demcrete
