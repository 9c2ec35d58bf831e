#include "detect/body_detection.hpp"

#include "detect/cell_grid.hpp"

namespace demcrete {

void rebuildBodyContacts(const Particles& particles, const std::vector<Body>& bodies, double skin,
                         BodyContacts& contacts) {
  BodyContacts next;
  std::size_t c = 0;  // cursor in the old list, sorted like the new one
  for (Index i = 0; i < particles.size(); ++i)
    for (Index k = 0; k < bodies.size(); ++k) {
      const Body& body = bodies[k];
      if (!body.active || body.shape == BodyShape::membrane) continue;  // its nodes touch
      const Vec3& x = particles.position[i];
      if (surfaceOf(body, x).distance - particles.radius[i] > skin || !withinLength(body, x))
        continue;
      while (c < contacts.size() && IndexPair{contacts.a[c], contacts.b[c]} < IndexPair{i, k}) ++c;
      const bool known = c < contacts.size() && contacts.a[c] == i && contacts.b[c] == k;
      next.a.push_back(i);
      next.b.push_back(k);
      next.state.push_back(known ? contacts.state[c] : TangentialState{});
    }
  next.results.resize(next.size());
  next.incidence = bodyIncidence(particles.size(), next.a);
  contacts = std::move(next);
}

Incidence bodyIncidence(std::size_t particles, const std::vector<Index>& spheres) {
  Incidence incidence;
  incidence.offsets.assign(particles + 1, 0);
  for (Index i : spheres) ++incidence.offsets[i + 1];
  for (std::size_t i = 0; i < particles; ++i) incidence.offsets[i + 1] += incidence.offsets[i];
  incidence.entries.resize(spheres.size());
  for (std::size_t k = 0; k < spheres.size(); ++k) incidence.entries[k] = Index(2 * k);
  return incidence;
}

}  // namespace demcrete
