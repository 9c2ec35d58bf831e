#pragma once
// ContactDetection: the candidate contacts, a half Verlet list of every unlinked pair whose
// gap is under the skin, found on the cell grid. The list is rebuilt when some sphere has
// moved more than half the skin since the last build (then no pair can have closed the
// gap unseen); history is carried across rebuilds by a merge on (a, b). Pairs still in the
// link list (intact, or broken and still touching) are not candidates: their link carries
// their contact.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/vec3.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"
#include "model/plates.hpp"

namespace demcrete {

class ContactDetection {
 public:
  explicit ContactDetection(double skin) : skin_(skin) {}

  double skin() const { return skin_; }
  // stale once the largest sphere displacement plus the largest plate displacement since
  // the last build exceeds half the skin (then no gap can have closed unseen)
  bool stale(const Particles& particles, const std::vector<Plate>& plates) const;
  // the sphere-sphere candidates and the sphere-plate candidates (plates may be empty)
  void rebuild(const Particles& particles, const Links& links, Contacts& contacts,
               const std::vector<Plate>& plates, PlateContacts& plateContacts);
  std::size_t rebuilds() const { return rebuilds_; }

  // what staleness is measured from (the positions at the last build), for checkpoints
  const std::vector<Vec3>& positionsAtBuild() const { return positionAtBuild_; }
  const std::vector<double>& platePositionsAtBuild() const { return platePositionAtBuild_; }
  // back to a saved build, without rebuilding (the lists are restored with it)
  void restore(std::vector<Vec3> positions, std::vector<double> platePositions,
               std::size_t rebuilds) {
    positionAtBuild_ = std::move(positions);
    platePositionAtBuild_ = std::move(platePositions);
    rebuilds_ = rebuilds;
  }

 private:
  double skin_;
  std::vector<Vec3> positionAtBuild_;
  std::vector<double> platePositionAtBuild_;
  std::size_t rebuilds_ = 0;
};

// removes the links that broke and whose spheres no longer touch (D > R_a + R_b), keeping
// the order of the others; returns how many it removed. A broken link whose spheres still
// touch stays: it is their contact (at its own rest distance), so the pair never enters
// the contact list twice or with a jump of force.
// `removedPerSphere`, when given, counts each removed link at both its spheres
std::size_t compactBrokenLinks(Links& links, const Particles& particles,
                               std::vector<std::uint32_t>* removedPerSphere = nullptr);

}  // namespace demcrete
