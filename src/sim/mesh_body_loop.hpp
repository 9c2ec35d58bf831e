#pragma once
// The step's geometry of sphere-mesh contacts (detect/body_mesh.hpp): each mesh body's
// vertices placed at its pose (only when it moved), then for each sphere the seam rule
// (detect/mesh_contact.hpp) on its candidate triangles, the ids of its face slots, among the
// features that touch it (gap at most 0). A slot whose feature the rule keeps gets the
// distance to the feature's point and the normal toward it; the others do not touch this
// step (sim/body_loop.hpp: they write nothing and forget their history, so that a feature
// touched again, or touched for the first time since the last detection, starts afresh).
// Working lists are kept between steps: no allocation once they have grown.
#include <cstdint>
#include <vector>

#include "detect/body_mesh.hpp"
#include "model/body.hpp"
#include "model/particles.hpp"

namespace demcrete {

struct MeshContactGeometry {
  std::vector<BodySurface> surface;    // per body contact (mesh bodies' only)
  std::vector<std::uint8_t> touching;  // per body contact: its feature kept this step
  // working lists
  std::vector<Index> candidates;
  MeshContactScratch scratch;
  std::vector<MeshContact> found;
};

inline void meshContactGeometry(const BodyContacts& list, const std::vector<Body>& bodies,
                                std::vector<BodyMesh>& meshes, const Particles& p,
                                MeshContactGeometry& g) {
  bool any = false;
  for (const Body& body : bodies)
    if (body.shape == BodyShape::mesh && body.active) {
      meshes[body.mesh].place(body);
      any = true;
    }
  if (!any) return;
  g.surface.resize(list.size());
  g.touching.resize(list.size());
  std::size_t k = 0;
  while (k < list.size()) {
    const Body& body = bodies[list.b[k]];
    if (body.shape != BodyShape::mesh) {
      ++k;
      continue;
    }
    // the slots of one sphere with this mesh, [k, end), faces first
    std::size_t end = k;
    g.candidates.clear();
    for (; end < list.size() && list.a[end] == list.a[k] && list.b[end] == list.b[k]; ++end) {
      const MeshFeature f = meshFeatureOf(list.feature[end]);
      if (f.kind == MeshFeatureKind::face) g.candidates.push_back(f.id);
    }
    const BodyMesh& mesh = meshes[body.mesh];
    const Index i = list.a[k];
    sphereMeshContacts(mesh.placed(), mesh.topology(), p.position[i], p.radius[i], g.candidates,
                       0.0, g.scratch, g.found);
    // both sorted by feature: every kept feature is a slot
    std::size_t f = 0;
    for (std::size_t s = k; s < end; ++s) {
      const std::uint64_t key = list.feature[s];
      while (f < g.found.size() && meshFeatureKey(g.found[f].feature) < key) ++f;
      const bool kept = f < g.found.size() && meshFeatureKey(g.found[f].feature) == key;
      g.touching[s] = kept;
      g.surface[s] = kept ? BodySurface{g.found[f].distance, g.found[f].normal} : BodySurface{};
    }
    k = end;
  }
}

// the force of the spheres on each triangle of mesh body `body` this step: each contact's
// on the triangle of its feature (a face's own; an edge's or a vertex's lowest-id triangle)
inline std::vector<Vec3> meshTriangleForces(const BodyContacts& list, Index body,
                                            const BodyMesh& mesh) {
  std::vector<Vec3> force(mesh.local().triangle.size());
  for (std::size_t k = 0; k < list.size(); ++k)
    if (list.b[k] == body)
      force[featureTriangle(mesh, meshFeatureOf(list.feature[k]))] += list.results.forceOnB[k];
  return force;
}

}  // namespace demcrete
