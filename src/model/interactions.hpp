#pragma once
// Links and Contacts: flat, persistent lists of pairs (a < b, sorted by (a, b)) with their
// law state and the per-interaction result of the last step. Contacts keep their forces
// in result slots, which a gather sums over a per-sphere incidence (CSR) in a fixed order;
// links add theirs to the spheres as they are evaluated, in link order (sim/link_loop.hpp),
// and keep only Fn and the state of the step. Data only.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "model/interaction_state.hpp"
#include "model/link_states.hpp"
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

using Contacts = PairList<TangentialState>;

// what a link's evaluation keeps of its step (its forces go straight to the spheres)
struct LinkResults {
  std::vector<double> normalForce;  // Fn [N], compression positive
  std::vector<InteractionState> state;

  void resize(std::size_t n) {
    normalForce.assign(n, 0.0);
    state.assign(n, InteractionState::none);
  }
};

// a link's contribution to a sphere: side b adds `force`, side a subtracts it; both add
// `torque`
struct QueuedForce {
  Index sphere;
  bool sideB;
  Vec3 force, torque;
};

// how the link loop splits the links into chunks, one per thread (sim/link_loop.cpp):
// chunk c is links [begin[c], begin[c + 1]); a sphere that the links of one chunk alone
// touch is owned by it (its forces are summed by that chunk's thread, in link order), the
// others (`notOwned`: shared by two chunks, or touched by none) are summed after the loop,
// in link order, from the chunks' queues. Derived from a and b for one chunk count; rebuilt
// when the count or the links change (a and b change only by compaction, which changes
// their count).
struct LinkPartition {
  static constexpr std::uint8_t notOwned = 255;
  int chunks = 0;
  std::size_t links = 0;
  const Index* a = nullptr;  // the a.data() it was built from
  std::vector<std::size_t> begin;
  std::vector<std::uint8_t> owner;        // per sphere: its chunk, or notOwned
  std::vector<Index> notOwnedSpheres;     // the spheres no chunk owns
  std::vector<std::uint8_t> blockShared;  // per block of linkBlockSize links: a sphere not
                                          // owned by the block's chunk
  // per chunk, its contributions to the spheres it does not own, in link order
  std::vector<std::vector<QueuedForce>> queues;
};

// links sum their forces in the order of their index (sim/link_loop.hpp): no incidence
struct Links {
  std::vector<Index> a, b;
  LinkStates state;
  LinkResults results;
  LinkPartition partition;

  std::size_t size() const { return a.size(); }
};

}  // namespace demcrete
