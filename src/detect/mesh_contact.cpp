#include "detect/mesh_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demcrete {

namespace {

bool contains(const std::array<Index, 3>& ids, Index id) {
  return ids[0] == id || ids[1] == id || ids[2] == id;
}

// the right-handed unit normal of triangle t
Vec3 triangleNormal(const TriangleMesh& mesh, Index t) {
  const auto& [i, j, k] = mesh.triangle[t];
  const Vec3 n = cross(mesh.vertex[j] - mesh.vertex[i], mesh.vertex[k] - mesh.vertex[i]);
  return n * (1.0 / norm(n));
}

// whether a centre whose nearest point on an edge (or vertex) feature is `point` lies in that
// feature's own region: for an edge, c - point points into none of the triangles on it (their
// in-plane directions away from the edge); for a vertex, along none of the edges from it. A
// feature whose point a sphere reaches only from beside it (a flat mesh's edge or vertex
// next to the face under the sphere, but not on that face) is not the surface's nearest point
// there, and gives no contact.
bool inFeatureRegion(const TriangleMesh& mesh, const MeshTopology& topology, const MeshFeature& f,
                     const Vec3& centre, const Vec3& point) {
  const Vec3 d = centre - point;
  const double length = norm(d);
  auto away = [&](const Vec3& direction) {
    return dot(d, direction) > featureTolerance * length * norm(direction);
  };
  if (f.kind == MeshFeatureKind::edge) {
    const Vec3& a = mesh.vertex[topology.edge[f.id][0]];
    const Vec3 ab = mesh.vertex[topology.edge[f.id][1]] - a;
    const MeshAdjacency& on = topology.edgeTriangles;
    for (Index e = on.offsets[f.id]; e < on.offsets[f.id + 1]; ++e) {
      const auto& ids = mesh.triangle[on.entries[e]];
      for (Index v : ids) {
        if (v == topology.edge[f.id][0] || v == topology.edge[f.id][1]) continue;
        const Vec3 w = mesh.vertex[v] - a;
        if (away(w - (dot(w, ab) / squaredNorm(ab)) * ab)) return false;
      }
    }
    return true;
  }
  if (f.kind == MeshFeatureKind::vertex) {
    const MeshAdjacency& around = topology.vertexTriangles;
    for (Index e = around.offsets[f.id]; e < around.offsets[f.id + 1]; ++e)
      for (Index v : mesh.triangle[around.entries[e]])
        if (v != f.id && away(mesh.vertex[v] - mesh.vertex[f.id])) return false;
  }
  return true;
}

}  // namespace

TriangleClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& v0, const Vec3& v1,
                                            const Vec3& v2) {
  const Vec3 v[3] = {v0, v1, v2};
  const Vec3 side[3] = {v1 - v0, v2 - v1, v0 - v2};
  const double length[3] = {norm(side[0]), norm(side[1]), norm(side[2])};
  const double tolerance = featureTolerance * std::max({length[0], length[1], length[2]});
  Vec3 n = cross(side[0], v2 - v0);
  n *= 1.0 / norm(n);

  // the face: p's projection lies farther than the tolerance inside every side's line
  // (cross(n, side) points into the triangle for counter-clockwise vertices)
  bool inside = true;
  for (int k = 0; k < 3 && inside; ++k)
    inside = dot(cross(n, side[k]), p - v[k]) > tolerance * length[k];
  if (inside) return {p - dot(p - v0, n) * n, MeshFeatureKind::face, 0};

  // otherwise the nearest point of the three sides (the lowest side on a tie)
  double nearest = std::numeric_limits<double>::infinity(), along = 0;
  int best = 0;
  Vec3 point;
  for (int k = 0; k < 3; ++k) {
    const double t = std::clamp(dot(p - v[k], side[k]) / (length[k] * length[k]), 0.0, 1.0);
    const Vec3 q = v[k] + t * side[k];
    const double d2 = squaredNorm(p - q);
    if (d2 < nearest) {
      nearest = d2;
      best = k;
      along = t;
      point = q;
    }
  }
  // a foot within the tolerance of a side's end is that vertex
  if (along * length[best] <= tolerance) return {v[best], MeshFeatureKind::vertex, best};
  if ((1.0 - along) * length[best] <= tolerance)
    return {v[(best + 1) % 3], MeshFeatureKind::vertex, (best + 1) % 3};
  return {point, MeshFeatureKind::edge, best};
}

double distanceToTriangle(const Vec3& p, const TriangleMesh& mesh, Index t) {
  const auto& [i, j, k] = mesh.triangle[t];
  return norm(closestPointOnTriangle(p, mesh.vertex[i], mesh.vertex[j], mesh.vertex[k]).point - p);
}

std::vector<MeshContact> sphereMeshContacts(const TriangleMesh& mesh, const MeshTopology& topology,
                                            const Vec3& centre, double radius,
                                            std::span<const Index> candidates, double maxGap) {
  MeshContactScratch scratch;
  std::vector<MeshContact> contacts;
  sphereMeshContacts(mesh, topology, centre, radius, candidates, maxGap, scratch, contacts);
  return contacts;
}

void sphereMeshContacts(const TriangleMesh& mesh, const MeshTopology& topology, const Vec3& centre,
                        double radius, std::span<const Index> candidates, double maxGap,
                        MeshContactScratch& scratch, std::vector<MeshContact>& contacts) {
  // each candidate's feature within reach, named by mesh-wide ids (point only, so far)
  using FoundFeature = MeshContact;
  std::vector<FoundFeature>& found = scratch.found;
  found.clear();
  for (Index t : candidates) {
    const auto& ids = mesh.triangle[t];
    const TriangleClosestPoint c = closestPointOnTriangle(centre, mesh.vertex[ids[0]],
                                                          mesh.vertex[ids[1]], mesh.vertex[ids[2]]);
    if (norm(c.point - centre) - radius > maxGap) continue;
    MeshFeature feature{c.kind, t};
    if (c.kind == MeshFeatureKind::edge) feature.id = topology.triangleEdge[t][c.local];
    if (c.kind == MeshFeatureKind::vertex) feature.id = ids[c.local];
    found.push_back({feature, t, c.point, {}, 0.0});
  }

  // the rule: an edge yields to a face on it, a vertex to a face or an edge through it
  auto faceOnEdge = [&](Index e) {
    return std::any_of(found.begin(), found.end(), [&](const FoundFeature& f) {
      return f.feature.kind == MeshFeatureKind::face &&
             contains(topology.triangleEdge[f.triangle], e);
    });
  };
  auto faceOrEdgeAtVertex = [&](Index v) {
    return std::any_of(found.begin(), found.end(), [&](const FoundFeature& f) {
      if (f.feature.kind == MeshFeatureKind::face) return contains(mesh.triangle[f.triangle], v);
      if (f.feature.kind == MeshFeatureKind::edge) {
        const auto& [a, b] = topology.edge[f.feature.id];
        return a == v || b == v;
      }
      return false;
    });
  };
  std::vector<FoundFeature>& kept = scratch.kept;
  kept.clear();
  for (const FoundFeature& f : found) {
    const bool keep =
        f.feature.kind == MeshFeatureKind::face ||
        (f.feature.kind == MeshFeatureKind::edge && !faceOnEdge(f.feature.id)) ||
        (f.feature.kind == MeshFeatureKind::vertex && !faceOrEdgeAtVertex(f.feature.id));
    if (keep && inFeatureRegion(mesh, topology, f.feature, centre, f.point)) kept.push_back(f);
  }
  // once per feature, from its lowest triangle, in feature order
  std::sort(kept.begin(), kept.end(), [](const FoundFeature& x, const FoundFeature& y) {
    return x.feature != y.feature ? x.feature < y.feature : x.triangle < y.triangle;
  });
  kept.erase(std::unique(kept.begin(), kept.end(),
                         [](const FoundFeature& x, const FoundFeature& y) {
                           return x.feature == y.feature;
                         }),
             kept.end());

  contacts.clear();
  for (const FoundFeature& f : kept) {
    Vec3 point = f.point;
    // an edge's point from its canonical direction, the same whichever triangle found it
    if (f.feature.kind == MeshFeatureKind::edge) {
      const Vec3& a = mesh.vertex[topology.edge[f.feature.id][0]];
      const Vec3 ab = mesh.vertex[topology.edge[f.feature.id][1]] - a;
      point = a + std::clamp(dot(centre - a, ab) / squaredNorm(ab), 0.0, 1.0) * ab;
    }
    const double distance = norm(point - centre);
    const Vec3 normal = distance <= featureTolerance * radius ? -triangleNormal(mesh, f.triangle)
                                                              : (point - centre) * (1.0 / distance);
    contacts.push_back({f.feature, f.triangle, point, normal, distance});
  }
}

}  // namespace demcrete
