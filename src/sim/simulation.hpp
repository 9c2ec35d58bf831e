#pragma once
// Simulation: spheres, their links and contacts, and the time loop that moves them.
// `step()` is the architecture: detection, forces (per interaction, then gathered per
// sphere), motion. The spheres are stored in Morton order of their initial positions
// (detect/spatial_order.hpp); particles.sampleIndex maps them back to the sample.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "boundary/servo.hpp"
#include "detect/contact_detection.hpp"
#include "laws/contact_law.hpp"
#include "laws/link_law.hpp"
#include "model/body.hpp"
#include "model/interactions.hpp"
#include "model/material.hpp"
#include "model/membrane_boundary.hpp"
#include "model/particles.hpp"
#include "model/sample.hpp"
#include "model/simulation_settings.hpp"
#include "sim/body_loop.hpp"
#include "sim/domain.hpp"
#include "sim/energy.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/mesh_body_loop.hpp"
#include "sim/time_step.hpp"

namespace demcrete {

class SectionWriter;
class SectionReader;

class Simulation {
 public:
  Simulation(const Sample& sample, const Material& material, const SimulationSettings& settings);
  // the same, freeing the sample's memory as soon as the spheres are stored
  Simulation(Sample&& sample, const Material& material, const SimulationSettings& settings);

  void step();

  // the bodies around the specimen, in place of any before, each fixed until controlled;
  // `loadingAxis` is the coordinate axis of the axial goal (its bodies are the platens)
  void setBodies(std::vector<Body> bodies, int loadingAxis = 1);
  // a mesh for mesh bodies (Body::mesh: the index returned), its triangles in the body's
  // frame; before the setBodies that refers to it
  Index addMesh(TriangleMesh mesh);
  const std::vector<BodyMesh>& meshes() const { return meshes_; }
  // the force of the spheres on each triangle of mesh body `body` at the last step
  // (sim/mesh_body_loop.hpp); on several ranks a collective whose whole result is rank 0's
  // (every rank's contacts added in gid order, as on one), the others' empty
  std::vector<Vec3> triangleForces(Index body) const;

  // six planes at the faces of `box` (x-, x+, y-, y+, z-, z+), each driven by the goal of
  // its axis; the two normal to `loadingAxis` (the platens) carry platenFriction, the
  // others lateralFriction
  void addBoxPlates(const Box& box, double lateralFriction, double platenFriction,
                    int loadingAxis = 1);

  // the membrane in place of the lateral body: `body` is its body (of shape
  // BodyShape::membrane, the radial goal) among `bodies`, its end rings tied to the platens
  // of the loading axis; node masses from the current time step (sim/membrane_loop.hpp),
  // the time step checked with its contacts; its friction with the spheres `friction`
  void attachMembrane(Membrane membrane, int body, double friction);

  // glue to body `body` the spheres within `thickness` of it (they move with it); returns
  // how many
  std::size_t holdEndLayer(int body, double thickness);

  Particles particles;
  Links links;
  Contacts contacts;
  std::vector<Body> bodies;                  // empty: a free sample
  std::vector<BodyControl> bodyControls;     // one per body
  std::vector<ServoResponse> servoResponse;  // one per body: what its servo has measured
  BodyContacts bodyContacts;
  std::optional<MembraneBoundary> membrane;  // a membrane around the specimen, if any
  ServoSettings servo;

  int loadingAxis() const { return loadingAxis_; }  // of the last setBodies
  double timeStep() const { return dt_; }
  double criticalTimeStep() const { return criticalTimeStep_; }
  double timeStepSafety() const { return safety_; }  // dt = safety x the critical estimate
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  const DensityScaling& densityScaling() const { return scaling_; }
  const ContactDetection& detection() const { return detection_; }
  // this rank's part of the run (sim/domain.hpp): on one rank, every sphere
  const Domain& domain() const { return domain_; }
  std::size_t timeStepReductions() const { return timeStepReductions_; }
  const LinkLaw& linkLaw() const { return linkLaw_; }
  const ContactLaw& contactLaw() const { return contactLaw_; }
  // links broken so far: flagged in the list plus those compacted away
  std::size_t brokenLinks() const;
  std::size_t initialLinks() const { return initialLinks_; }
  // each sphere's links compacted away so far (broken, its spheres apart)
  const std::vector<std::uint32_t>& removedLinksPerSphere() const { return removedPerSphere_; }
  // per sphere (storage order), its links broken so far
  std::vector<std::uint32_t> brokenLinksPerSphere() const;

  // the energy balance now (sim/energy.hpp): the ledger's sums and what the state stores
  EnergyBalance energy() const;
  // (on several ranks, the ranks' parts added: a collective)
  EnergyLedger energyLedger() const { return energy_.total(*domain_.ranks); }

  // The whole state as the sections of a checkpoint, field by field in storage order
  // (sim/simulation_state.cpp, docs/RELIABILITY.md): the time step, its reductions and the
  // counters; the bodies, their controls and the servo; every sphere at its half-step
  // velocities; every link, contact and body contact with its law state and last results;
  // detection's positions at the last build. Restored, the simulation steps on with the
  // same bits as one never saved.
  static const std::vector<std::string>& stateSections();
  void writeState(SectionWriter& out) const;
  // onto a simulation built from the same sample, material and settings, on any number of
  // ranks (each keeps its part: sim/migration.hpp); a section that does not fit it (another
  // sphere count, an index out of range) is a FormatError naming it.
  // It overwrites as it reads (a resume holds one state, not two): after a FormatError the
  // simulation is fit only for another readState.
  void readState(SectionReader& in);

 private:
  // the sample in storage order; order[k] = sample index of sphere k
  // on several ranks, this rank's own spheres and its ghosts (sim/domain.hpp)
  struct StoredSample {
    Sample sample;
    std::vector<Index> order;
    Domain domain;
    double skin = 0;  // the contacts' skin, from the smallest sphere of all
  };
  static StoredSample store(Sample sample, const SimulationSettings& settings,
                            const Material& material);
  Simulation(StoredSample&& stored, const Material& material, const SimulationSettings& settings);

  Domain domain_;
  LinkLaw linkLaw_;
  ContactLaw contactLaw_;
  ContactDetection detection_;
  std::vector<BodyMesh> meshes_;
  MeshContactGeometry meshGeometry_;
  void checkTimeStep();
  SphereShare share() const { return {domain_.ownedBegin, domain_.ownedEnd, domain_.ranks}; }
  std::size_t ownLinks() const;  // the links whose sphere a is the rank's own
  void rebuildContacts();
  void rebalance();  // sim/migration.hpp
  // a resume on several ranks (sim/simulation_state.cpp): the partners of the interactions
  // read, from the file, and every list numbered over the spheres held; then the interactions
  // sent to their partners' owners, and the halo drawn
  void holdPartners(SectionReader& in);
  void keepOwnPart();
  void setMembranePressure();

  bool anyHeld_ = false;
  int loadingAxis_ = 1;
  double damping_;
  double safety_;
  double rebalanceThreshold_;
  SimdPath simdPath_;
  std::int64_t timeStepCheckInterval_;
  std::size_t timeStepReductions_ = 0;
  double dt_ = 0, criticalTimeStep_ = 0, time_ = 0;
  std::int64_t steps_ = 0;
  std::size_t removedLinks_ = 0, initialLinks_ = 0;
  std::vector<std::uint32_t> removedPerSphere_;  // links compacted away, per sphere
  DensityScaling scaling_;
  EnergyLedger energy_;
  std::vector<RemovedLink> removedLinkStates_;  // of the last compaction
  std::vector<Vec3> nodeVelocity_;              // the membrane's, before its step
  std::vector<BodyLoad> bodyLoads_;             // the bodies' loads, before the servo
  std::vector<BodyLoadSums> bodySums_;          // their terms of the step
  void startEnergyBalance();
  void recordEnergy(const DissipationSums& law, const ExactSum& damping, const ExactSum& work,
                    double workAhead);
};

}  // namespace demcrete
