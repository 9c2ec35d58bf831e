#pragma once
// Migration (sim/domain.hpp): the ranks' runs of gids moved, and the spheres sent to their
// new owners with their interactions' law states. The bits do not depend on the cuts: a
// sphere keeps its gid, so its links and contacts keep their order on any split, and the
// cuts may move at any rebuild of the contacts.
//   - Rebalancing: a rank's work is its own spheres, each weighing one and one more per link
//     or contact of its; when the largest rank's work exceeds the mean by the threshold
//     (SimulationSettings::rebalanceThreshold), the cuts move to split the work evenly
//     along the gid order (a space-filling curve: the Morton order of the sample).
//   - A checkpoint is cut the same way into each rank's part (a resume on any number of
//     ranks): every rank reads the spheres of its run of an even split, their interactions
//     and those interactions' partners (sim/simulation_state.cpp), and migrates.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "model/body.hpp"
#include "model/interactions.hpp"
#include "model/membrane_boundary.hpp"
#include "model/particles.hpp"
#include "sim/domain.hpp"

namespace demcrete {

// the rank's work: its own spheres, and one per end of a link or contact on one of them
std::uint64_t rankWork(const Domain& d, const Links& links, const Contacts& contacts);

// the largest rank's work over the mean (a collective; 1: even)
double workImbalance(const Domain& d, const Links& links, const Contacts& contacts);

// the split whose runs hold even shares of the work, each starting at a multiple of
// linkBlockSize and at least one block long (a collective)
std::vector<std::uint32_t> balancedSplit(const Domain& d, const Links& links,
                                         const Contacts& contacts);

// Every own sphere sent to its owner under `firstGid` (its record, force, torque and
// per-sphere count), every interaction whose sphere a is the rank's own sent to the owners of
// its spheres (with its partner's record), every body contact (and membrane contact) to its
// sphere's owner. The rank
// then holds its new own spheres and their interactions' partners, in gid order, and
// `d.firstGid` is the new split; refreshHalo must draw the halo before the next step. `d` may
// hold any spheres beside its own (a checkpoint's part), as long as it holds every partner
// of its own. The lists given are emptied as soon as their parcels are made. Returns how many
// spheres changed owner, over every rank (a collective).
std::size_t migrate(Domain& d, const std::vector<std::uint32_t>& firstGid, Particles& p,
                    Links& links, Contacts& contacts, BodyContacts& bodyContacts,
                    std::vector<std::uint32_t>& perSphere,
                    MembraneContacts* membraneContacts = nullptr);

// the values kept per own sphere in gid order under the split `from`, at their owners under
// `to` (a collective): what a caller keeps of its own spheres moves with them
std::string moveOwnBytes(const Ranks& ranks, const std::vector<std::uint32_t>& from,
                         const std::vector<std::uint32_t>& to, std::string_view mine,
                         std::size_t itemBytes);
template <class T>
std::vector<T> moveOwnValues(const Ranks& ranks, const std::vector<std::uint32_t>& from,
                             const std::vector<std::uint32_t>& to, const std::vector<T>& mine) {
  const std::string moved = moveOwnBytes(
      ranks, from, to,
      std::string_view(reinterpret_cast<const char*>(mine.data()), mine.size() * sizeof(T)),
      sizeof(T));
  std::vector<T> out(moved.size() / sizeof(T));
  if (!out.empty()) std::memcpy(static_cast<void*>(out.data()), moved.data(), moved.size());
  return out;
}

}  // namespace demcrete
