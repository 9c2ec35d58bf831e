#pragma once
// ContactDetection: the candidate contacts, a half Verlet list of every unlinked pair whose
// gap is under the skin, found on the cell grid. The list is rebuilt when some sphere has
// moved more than half the skin since the last build (then no pair can have closed the
// gap unseen); history is carried across rebuilds by a merge on (a, b). Pairs still in the
// link list (intact, or broken and still touching) are not candidates: their link carries
// their contact.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/ranks.hpp"
#include "core/vec3.hpp"
#include "detect/body_mesh.hpp"
#include "model/body.hpp"
#include "model/interactions.hpp"
#include "model/particles.hpp"

namespace demcrete {

// a body's pose at the last build, and the reach of its rotation: the farthest sphere
// centre from its position then, plus the largest radius [m]
struct BodyPose {
  Vec3 position, normal;
  double radius = 0, reach = 0;
  Quaternion orientation;  // counted for a mesh only (the others' normal says their turn)
  bool active = true;      // a body put back (removed, then active) needs its candidates
};

// how far any point of body b within `reach` of it may have moved since `pose` [m]
double bodyMoved(const Body& b, const BodyPose& pose);

// what the lists of the last builds miss
enum class Staleness { none, bodies, all };

class ContactDetection {
 public:
  explicit ContactDetection(double skin) : skin_(skin) {}

  // one rank's part of a run (sim/domain.hpp): the candidates are the pairs with a sphere of
  // [ownedBegin, ownedEnd), and each displacement is the largest over every rank
  void setRanks(const Ranks& ranks, Index ownedBegin, Index ownedEnd) {
    ranks_ = &ranks;
    ownedBegin_ = ownedBegin;
    ownedEnd_ = ownedEnd;
  }

  double skin() const { return skin_; }
  // all stale once the largest sphere displacement plus the largest displacement of a body
  // that is not free since the last build exceeds half the skin (then no gap can have
  // closed unseen); `othersMoved` is the largest displacement of other boundaries' points
  // (membrane nodes). Else the body contacts alone are stale once the spheres' and any
  // body's displacement since their last build does: a free body (a projectile at 1,000
  // m/s moves half the skin in a step or two) refreshes its contacts, not the spheres'.
  Staleness staleness(const Particles& particles, const std::vector<Body>& bodies,
                      double othersMoved = 0) const;
  bool stale(const Particles& particles, const std::vector<Body>& bodies,
             double othersMoved = 0) const {
    return staleness(particles, bodies, othersMoved) != Staleness::none;
  }
  // the sphere-sphere candidates and the sphere-body candidates (bodies may be empty; the
  // mesh bodies' triangles in `meshes`)
  void rebuild(const Particles& particles, const Links& links, Contacts& contacts,
               const std::vector<Body>& bodies, std::vector<BodyMesh>& meshes,
               BodyContacts& bodyContacts);
  // the sphere-body candidates alone
  void rebuildBodies(const Particles& particles, const std::vector<Body>& bodies,
                     std::vector<BodyMesh>& meshes, BodyContacts& bodyContacts);
  std::size_t rebuilds() const { return rebuilds_; }

  // what staleness is measured from (the positions at the last build), for checkpoints
  const std::vector<Vec3>& positionsAtBuild() const { return positionAtBuild_; }
  const std::vector<BodyPose>& bodyPosesAtBuild() const { return bodyPoseAtBuild_; }
  // and at the body contacts' last build, with the spheres' largest displacement since the
  // last build then
  const std::vector<BodyPose>& bodyPosesAtBodyBuild() const { return bodyPoseAtBodyBuild_; }
  double spheresMovedAtBodyBuild() const { return spheresMovedAtBodyBuild_; }
  // back to a saved build, without rebuilding (the lists are restored with it)
  void restore(std::vector<Vec3> positions, std::vector<BodyPose> bodyPoses,
               std::vector<BodyPose> bodyPosesAtBodyBuild, double spheresMovedAtBodyBuild,
               std::size_t rebuilds) {
    positionAtBuild_ = std::move(positions);
    bodyPoseAtBuild_ = std::move(bodyPoses);
    bodyPoseAtBodyBuild_ = std::move(bodyPosesAtBodyBuild);
    spheresMovedAtBodyBuild_ = spheresMovedAtBodyBuild;
    rebuilds_ = rebuilds;
  }

 private:
  double skin_;
  const Ranks* ranks_ = &Ranks::self();
  Index ownedBegin_ = 0, ownedEnd_ = std::numeric_limits<Index>::max();
  std::vector<Vec3> positionAtBuild_;
  std::vector<BodyPose> bodyPoseAtBuild_, bodyPoseAtBodyBuild_;
  double spheresMovedAtBodyBuild_ = 0;
  std::size_t rebuilds_ = 0;
  double spheresMoved(const Particles& particles) const;
  std::vector<BodyPose> posesOf(const Particles& particles, const std::vector<Body>& bodies) const;
};

// removes the links that broke and whose spheres no longer touch (D > R_a + R_b), keeping
// the order of the others; returns how many it removed. A broken link whose spheres still
// touch stays: it is their contact (at its own rest distance), so the pair never enters
// the contact list twice or with a jump of force.
// `removedPerSphere`, when given, counts each removed link at both its spheres; `removed`,
// when given, gets each removed link as it was (for the energy balance)
struct RemovedLink {
  Index a, b;
  LinkState state;
};
std::size_t compactBrokenLinks(Links& links, const Particles& particles,
                               std::vector<std::uint32_t>* removedPerSphere = nullptr,
                               std::vector<RemovedLink>* removed = nullptr);

}  // namespace demcrete
