#pragma once
// Domain: one rank's part of a run on several (core/ranks.hpp). The spheres are numbered by
// their gid, their index in the one-rank storage order (the Morton order of the sample,
// detect/spatial_order.hpp); rank r owns the gids [firstGid[r], firstGid[r + 1]), a run of
// that order, which is a space-filling curve's split of the specimen. A rank holds its own
// spheres and, as ghosts, the other ranks' spheres within the halo of its own, all in gid
// order: so a sphere's links and contacts have the same order, and sum in the same order,
// on any number of ranks, and local index order is gid order.
//   - An interaction with at least one own sphere is on the rank; one across a boundary is
//     on both of its ranks, computed from the same bits on both, and its dissipation counted
//     by the owner of its sphere a.
//   - Every step, the owners send their ghosts' positions, velocities and spins
//     (exchangeGhosts); at every rebuild of the contacts the halo is drawn again from the
//     spheres' positions then (refreshHalo): the ghosts' records move, never a law state,
//     so that nothing but the copies can change. When the cuts move (rebalancing, a resume
//     on another rank count), the own spheres go to their new owners with their
//     interactions' law states: sim/migration.hpp.
// On one rank, every sphere is its own and the domain changes nothing.
#include <cstdint>
#include <string>
#include <vector>

#include "core/ranks.hpp"
#include "core/vec3.hpp"
#include "model/body.hpp"
#include "model/interactions.hpp"
#include "model/membrane_boundary.hpp"
#include "model/particles.hpp"

namespace demcrete {

struct Domain {
  const Ranks* ranks = &Ranks::self();
  std::vector<std::uint32_t> firstGid;  // ranks + 1 entries
  std::vector<std::uint32_t> gid;       // per local sphere, increasing
  Index ownedBegin = 0, ownedEnd = 0;   // the local indices of the own spheres
  double halo = 0;                      // the halo's width at the last refresh [m]
  // per rank: the own spheres it holds as ghosts (local indices, gid order), and the local
  // range of its spheres held here
  std::vector<std::vector<Index>> sendTo;
  std::vector<Index> receiveBegin, receiveEnd;
  // halo traffic since the start (docs/PERFORMANCE.md, "Scaling"): the ghosts' states of
  // every step, the spheres' records of the refreshes, and the wall time of both (the
  // waits for the other ranks included)
  std::uint64_t ghostBytesSent = 0, haloBytesSent = 0;
  double haloSeconds = 0;
  // the cuts moved so far (sim/migration.hpp), and the spheres that changed owner with them
  std::uint64_t rebalances = 0, migratedSpheres = 0;

  bool several() const { return ranks->size() > 1; }
  bool owned(Index i) const { return i >= ownedBegin && i < ownedEnd; }
  int ownerOf(std::uint32_t g) const;
  std::size_t spheres() const { return firstGid.empty() ? 0 : firstGid.back(); }
};

// the gid split of `spheres` among the ranks: runs of equal length, each starting at a
// multiple of linkBlockSize (the damping's blocks: sim/integrator.hpp)
std::vector<std::uint32_t> evenSplit(std::size_t spheres, int ranks);

// the local spheres of rank `ranks.rank()` among all the spheres at `position` (gid order):
// its own and those within `halo` of the box of its own, in gid order
std::vector<std::uint32_t> localSpheres(const std::vector<Vec3>& position,
                                        const std::vector<std::uint32_t>& firstGid, int rank,
                                        double halo);

// only the links with a sphere of the rank's own (after the links of its local spheres)
void keepOwnLinks(const Domain& d, Links& links);

// the halo's width: the farthest any sphere's partner can be at a rebuild (a link's length
// now, a contact candidate's reach 2 R_max + skin), the same on every rank [m]
double haloWidth(const Particles& p, const Links& links, double skin, const Ranks& ranks);

// the halo drawn again from the positions now, the spheres' records sent where they are
// needed, and every list renumbered: the links (each on the ranks of its spheres), the
// contacts (those with an own sphere; sorted as before), the body contacts and a membrane's
// contacts (all of own spheres), the per-sphere counts
void refreshHalo(Domain& d, Particles& p, Links& links, Contacts& contacts,
                 BodyContacts& bodyContacts, std::vector<std::uint32_t>& perSphere, double halo,
                 MembraneContacts* membraneContacts = nullptr);

// the ghosts' positions, velocities and spins from their owners
void exchangeGhosts(Domain& d, Particles& p);

// a value per local sphere: the ghosts' from their owners (a snapshot's point numbers, the
// masses of density scaling); `itemBytes` per sphere at `values`
void exchangeGhostBytes(const Domain& d, char* values, std::size_t itemBytes);
template <class T>
void exchangeGhostValues(const Domain& d, std::vector<T>& values) {
  exchangeGhostBytes(d, reinterpret_cast<char*>(values.data()), sizeof(T));
}

}  // namespace demcrete
