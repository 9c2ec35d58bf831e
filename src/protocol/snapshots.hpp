#pragma once
// Snapshots for ParaView (SPEC section 9): at chosen steps, the spheres (radius,
// displacement since the start, velocity, broken links, sample index) and the
// interactions as lines between sphere centres (normal force, shear force, state, link or
// contact), optionally only in a thin slice; each series with a .pvd collection; and each
// body n (record/body_polydata.hpp: a mesh with the force on each triangle, the analytic
// shapes tessellated with their force), all of them one collection, a part per body (listing
// the bodies' files of every sphere snapshot; rewritten at each snapshot, so after a resume
// at the next one).
//   DIR/snapshots/spheres_<step>.vtp, DIR/snapshots/interactions_<step>.vtp,
//   DIR/snapshots/body<n>_<step>.vtp, DIR/spheres.pvd, DIR/interactions.pvd, DIR/bodies.pvd
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "protocol/macro_state.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

struct SliceSettings {
  int axis = -1;         // 0, 1, 2 for x, y, z; -1: the whole sample
  double position = 0;   // the slice's centre along the axis [m]
  double thickness = 0;  // [m]: spheres whose centre is within thickness / 2 of it
};

// the state code of the `state` cell array: the index in allInteractionStates
// (0 tension, 1 softening, 2 compression-linear, 3 compression-hardening, 4 contact,
// 5 broken, 6 none); every link is drawn (in the snapshot before the first step its state
// is none: not yet evaluated), contacts only while they touch
class Snapshots {
 public:
  // on several ranks (sim/domain.hpp), every rank takes each snapshot of its simulation and
  // rank 0 writes the files of one rank, gathered in gid order; `ranks` are the run's (rank 0
  // alone rewrites the collections at a restore)
  Snapshots(std::filesystem::path dir, SliceSettings slice, const Ranks& ranks = Ranks::self());

  // writes both files of this step and rewrites both collections
  void take(const Simulation& sim, const MacroReference& ref);
  std::size_t taken() const { return spheres_.size(); }

  // the collections' entries (time, file) so far, for checkpoints
  using Entries = std::vector<std::pair<double, std::string>>;
  const Entries& sphereEntries() const { return spheres_; }
  const Entries& interactionEntries() const { return interactions_; }
  // back to a checkpoint's entries, both collections rewritten with them (so that they list
  // no snapshot taken after it)
  void restore(Entries spheres, Entries interactions);
  // fsync of the snapshot files written since the last sync, DIR/snapshots and DIR, before a
  // checkpoint lists them: they survive a power cut after it (the collections need not: a
  // resume rewrites them); std::runtime_error naming the file
  void sync();

 private:
  std::filesystem::path dir_;
  SliceSettings slice_;
  const Ranks* ranks_;
  std::vector<std::pair<double, std::string>> spheres_, interactions_;
  std::vector<std::filesystem::path> unsynced_;
};

}  // namespace demcrete
