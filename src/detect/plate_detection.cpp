#include "detect/plate_detection.hpp"

#include "detect/cell_grid.hpp"

namespace demcrete {

void rebuildPlateContacts(const Particles& particles, const std::vector<Plate>& plates, double skin,
                          PlateContacts& contacts) {
  PlateContacts next;
  std::size_t c = 0;  // cursor in the old list, sorted like the new one
  for (Index i = 0; i < particles.size(); ++i)
    for (Index k = 0; k < plates.size(); ++k) {
      if (!plates[k].active) continue;
      if (distanceToPlate(particles.position[i], plates[k]) - particles.radius[i] > skin) continue;
      while (c < contacts.size() && IndexPair{contacts.a[c], contacts.b[c]} < IndexPair{i, k}) ++c;
      const bool known = c < contacts.size() && contacts.a[c] == i && contacts.b[c] == k;
      next.a.push_back(i);
      next.b.push_back(k);
      next.state.push_back(known ? contacts.state[c] : TangentialState{});
    }
  next.results.resize(next.size());
  // one-sided incidence: entry 2 k, the sphere is side a of contact k
  next.incidence.offsets.assign(particles.size() + 1, 0);
  for (Index i : next.a) ++next.incidence.offsets[i + 1];
  for (std::size_t i = 0; i < particles.size(); ++i)
    next.incidence.offsets[i + 1] += next.incidence.offsets[i];
  next.incidence.entries.resize(next.size());
  for (std::size_t k = 0; k < next.size(); ++k) next.incidence.entries[k] = Index(2 * k);
  contacts = std::move(next);
}

}  // namespace demcrete
