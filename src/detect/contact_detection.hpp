#pragma once
// ContactDetection: the candidate contacts, a half Verlet list of every unlinked pair whose
// gap is under the skin, found on the cell grid. The list is rebuilt when some sphere has
// moved more than half the skin since the last build (then no pair can have closed the
// gap unseen); history is carried across rebuilds by a merge on (a, b). Pairs still in the
// link list (intact, or broken and still touching) are not candidates: their link carries
// their contact.
#include <vector>

#include "core/vec3.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"

namespace demcrete {

class ContactDetection {
 public:
  explicit ContactDetection(double skin) : skin_(skin) {}

  double skin() const { return skin_; }
  bool stale(const Particles& particles) const;
  void rebuild(const Particles& particles, const Links& links, Contacts& contacts);
  std::size_t rebuilds() const { return rebuilds_; }

 private:
  double skin_;
  std::vector<Vec3> positionAtBuild_;
  std::size_t rebuilds_ = 0;
};

// removes the links that broke and whose spheres no longer touch (D > R_a + R_b), keeping
// the order of the others; returns how many it removed. A broken link whose spheres still
// touch stays: it is their contact (at its own rest distance), so the pair never enters
// the contact list twice or with a jump of force.
std::size_t compactBrokenLinks(Links& links, const Particles& particles);

}  // namespace demcrete
