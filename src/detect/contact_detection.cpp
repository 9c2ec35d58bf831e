#include "detect/contact_detection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"
#include "detect/body_detection.hpp"
#include "detect/cell_grid.hpp"
#include "detect/incidence.hpp"

namespace demcrete {

double bodyMoved(const Body& b, const BodyPose& pose) {
  if (b.shape == BodyShape::membrane) return 0;  // its nodes count instead
  const double moved = norm(b.position - pose.position) + std::abs(b.radius - pose.radius) +
                       norm(b.normal - pose.normal) * pose.reach;
  if (b.shape != BodyShape::mesh) return moved;
  return moved + chordOfTurn(pose.orientation, b.orientation) * pose.reach;
}

double ContactDetection::spheresMoved(const Particles& particles) const {
  // (lists never built here: as if every sphere had moved; one max over the ranks)
  if (positionAtBuild_.size() != particles.size())
    return ranks_->max(std::numeric_limits<double>::infinity());
  const long n = long(particles.size());
  double moved2 = 0;  // a max reduction is exact: deterministic for any thread count
#pragma omp parallel for schedule(static) reduction(max : moved2) if (n >= minParallelItems)
  for (long i = 0; i < n; ++i)
    moved2 = std::max(moved2, squaredNorm(particles.position[i] - positionAtBuild_[i]));
  return ranks_->max(std::sqrt(moved2));
}

Staleness ContactDetection::staleness(const Particles& particles, const std::vector<Body>& bodies,
                                      double othersMoved) const {
  const double moved = spheresMoved(particles);
  if (moved == std::numeric_limits<double>::infinity()) return Staleness::all;
  if (bodyPoseAtBuild_.size() != bodies.size()) return Staleness::all;
  double bodiesMoved = othersMoved, anyBodyMoved = 0;
  bool putBack = false;  // a body active again since the body contacts' build
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    if (bodies[k].active && !bodyPoseAtBuild_[k].active) return Staleness::all;
    if (bodies[k].freedom == BodyFreedom::prescribed)
      bodiesMoved = std::max(bodiesMoved, bodyMoved(bodies[k], bodyPoseAtBuild_[k]));
    putBack = putBack || (bodies[k].active && !bodyPoseAtBodyBuild_[k].active);
    anyBodyMoved = std::max(anyBodyMoved, bodyMoved(bodies[k], bodyPoseAtBodyBuild_[k]));
  }
  if (2.0 * (moved + bodiesMoved) > skin_) return Staleness::all;
  if (putBack || 2.0 * (moved + spheresMovedAtBodyBuild_ + anyBodyMoved) > skin_)
    return Staleness::bodies;
  return Staleness::none;
}

std::vector<BodyPose> ContactDetection::posesOf(const Particles& particles,
                                                const std::vector<Body>& bodies) const {
  std::vector<BodyPose> poses;
  if (bodies.empty()) return poses;
  double largest = 0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    largest = std::max(largest, particles.radius[i]);
  for (const Body& b : bodies) {
    double farthest = 0;
    for (const Vec3& x : particles.position) farthest = std::max(farthest, norm(x - b.position));
    farthest = ranks_->max(farthest);
    poses.push_back(
        {b.position, b.normal, b.radius, farthest + ranks_->max(largest), b.orientation, b.active});
  }
  return poses;
}

void ContactDetection::rebuildBodies(const Particles& particles, const std::vector<Body>& bodies,
                                     std::vector<BodyMesh>& meshes, BodyContacts& bodyContacts) {
  rebuildBodyContacts(particles, bodies, meshes, skin_, bodyContacts, ownedBegin_, ownedEnd_);
  spheresMovedAtBodyBuild_ = spheresMoved(particles);
  bodyPoseAtBodyBuild_ = posesOf(particles, bodies);
}

void ContactDetection::rebuild(const Particles& particles, const Links& links, Contacts& contacts,
                               const std::vector<Body>& bodies, std::vector<BodyMesh>& meshes,
                               BodyContacts& bodyContacts) {
  const std::vector<IndexPair> near = pairsWithin(particles.position, particles.radius, 1.0, skin_);
  Contacts next;
  std::size_t l = 0, c = 0;  // cursors in the sorted link and old contact lists
  for (const IndexPair& p : near) {
    // skip pairs with a link
    while (l < links.size() && IndexPair{links.a[l], links.b[l]} < p) ++l;
    if (l < links.size() && links.a[l] == p.a && links.b[l] == p.b) continue;
    // another rank's pair alone
    if ((p.a < ownedBegin_ || p.a >= ownedEnd_) && (p.b < ownedBegin_ || p.b >= ownedEnd_))
      continue;
    // carry the history of a contact already known
    while (c < contacts.size() && IndexPair{contacts.a[c], contacts.b[c]} < p) ++c;
    const bool known = c < contacts.size() && contacts.a[c] == p.a && contacts.b[c] == p.b;
    next.a.push_back(p.a);
    next.b.push_back(p.b);
    next.state.push_back(known ? contacts.state[c] : TangentialState{});
  }
  next.results.resize(next.size());
  next.incidence = buildIncidence(particles.size(), next.a, next.b);
  contacts = std::move(next);
  rebuildBodyContacts(particles, bodies, meshes, skin_, bodyContacts, ownedBegin_, ownedEnd_);
  positionAtBuild_ = particles.position;
  bodyPoseAtBuild_ = posesOf(particles, bodies);
  bodyPoseAtBodyBuild_ = bodyPoseAtBuild_;
  spheresMovedAtBodyBuild_ = 0;
  ++rebuilds_;
}

std::size_t compactBrokenLinks(Links& links, const Particles& particles,
                               std::vector<std::uint32_t>* removedPerSphere,
                               std::vector<RemovedLink>* removed) {
  std::size_t kept = 0;
  const std::size_t n = links.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Index a = links.a[k], b = links.b[k];
    const double touching = particles.radius[a] + particles.radius[b];
    const bool apart =
        squaredNorm(particles.position[b] - particles.position[a]) > touching * touching;
    if (links.state.broken(k) && apart) {  // nothing left to carry
      if (removedPerSphere) {
        ++(*removedPerSphere)[a];
        ++(*removedPerSphere)[b];
      }
      if (removed) removed->push_back({a, b, links.state.get(k)});
      continue;
    }
    links.a[kept] = links.a[k];
    links.b[kept] = links.b[k];
    links.state.set(kept, links.state.get(k));
    ++kept;
  }
  if (kept == n) return 0;
  links.a.resize(kept);
  links.b.resize(kept);
  links.state.resize(kept);
  links.results.resize(kept);
  return n - kept;
}

}  // namespace demcrete
