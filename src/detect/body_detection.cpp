#include "detect/body_detection.hpp"

#include <algorithm>
#include <tuple>

#include "detect/cell_grid.hpp"

namespace demcrete {

namespace {

// a body contact's full key
using BodyContactKey = std::tuple<Index, Index, std::uint64_t>;

BodyContactKey keyOf(const BodyContacts& list, std::size_t c) {
  return {list.a[c], list.b[c], list.feature[c]};
}

}  // namespace

void rebuildBodyContacts(const Particles& particles, const std::vector<Body>& bodies,
                         std::vector<BodyMesh>& meshes, double skin, BodyContacts& contacts,
                         Index ownedBegin, Index ownedEnd) {
  // each active mesh body's sphere-triangle candidates, sorted by (sphere, triangle)
  std::vector<std::vector<SphereTriangle>> near(bodies.size());
  double largest = 0;
  for (double r : particles.radius) largest = std::max(largest, r);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const Body& body = bodies[k];
    if (body.shape != BodyShape::mesh || !body.active) continue;
    BodyMesh& mesh = meshes.at(body.mesh);
    mesh.place(body);
    near[k] = mesh.grid(largest + skin).candidates(particles.position, particles.radius, skin);
  }
  std::vector<std::size_t> cursor(bodies.size(), 0);  // in near[k], at the sphere under way
  std::vector<Index> triangles;
  std::vector<std::uint64_t> keys;

  BodyContacts next;
  std::size_t c = 0;  // cursor in the old list, sorted like the new one
  auto add = [&](Index i, Index k, std::uint64_t feature) {
    const BodyContactKey key{i, k, feature};
    while (c < contacts.size() && keyOf(contacts, c) < key) ++c;
    const bool known = c < contacts.size() && keyOf(contacts, c) == key;
    next.a.push_back(i);
    next.b.push_back(k);
    next.feature.push_back(feature);
    next.state.push_back(known ? contacts.state[c] : TangentialState{});
  };
  for (Index i = 0; i < particles.size(); ++i)
    for (Index k = 0; k < bodies.size(); ++k) {
      const Body& body = bodies[k];
      if (!body.active || body.shape == BodyShape::membrane) continue;  // its nodes touch
      const bool own = i >= ownedBegin && i < ownedEnd;  // else another rank's contact
      if (body.shape == BodyShape::mesh) {
        // every feature of the sphere's candidate triangles
        triangles.clear();
        for (std::size_t& n = cursor[k]; n < near[k].size() && near[k][n].sphere == i; ++n)
          triangles.push_back(near[k][n].triangle);
        if (triangles.empty() || !own) continue;
        featureSlots(meshes[body.mesh], triangles, keys);
        for (std::uint64_t feature : keys) add(i, k, feature);
        continue;
      }
      const Vec3& x = particles.position[i];
      if (!own) continue;
      if (surfaceOf(body, x).distance - particles.radius[i] > skin || !withinLength(body, x, skin))
        continue;
      add(i, k, 0);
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
