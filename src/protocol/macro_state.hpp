#pragma once
// The macroscopic state of a lab test (SPEC sections 7 and 9): strains from the plates'
// displacements (compression positive), the interior strain fit, stresses from the bodies'
// forces over the current areas (boundary/specimen_geometry.hpp), p, q, ev, the interaction-state
// counts and the unbalanced-force ratio. Index 0 of every triple is the axial direction (1 in
// reports), then the two lateral ones (2 and 3).
#include <array>
#include <cstdint>
#include <vector>

#include "model/interaction_state.hpp"
#include "sim/simulation.hpp"

namespace demcrete {

// what strains are measured from: the state at the start of the test
struct MacroReference {
  std::array<int, 3> axes{1, 0, 2};  // coordinate axis of report direction 1, 2, 3
  std::array<double, 3> length0{};   // plate-to-plate sample size along each [m]
  // the rank's own spheres (on one rank, every sphere; sim/domain.hpp): their positions [m],
  // and those farther than the margin from every plate, by their place among them
  std::vector<Vec3> position0;
  std::vector<Index> interior;
  std::size_t interiorSpheres = 0;      // over every rank
  std::vector<std::uint32_t> firstGid;  // the split they are laid out for (sim/domain.hpp)
  std::array<bool, 3> fromPlates{};     // the plate pair is active (else: interior strain)
};

// the reference of `sim` now; `margin` [m] is the interior's distance to every plate
MacroReference referenceOf(const Simulation& sim, double margin);

// the own spheres' lists laid out for the split of `sim` now: moved with their spheres when the
// cuts moved (sim/migration.hpp; a collective, every rank after the same step)
void followCuts(MacroReference& ref, const Simulation& sim);

// the plates' reading only: cheap enough for every step
struct PlateReading {
  std::array<double, 3> strain{};  // from plate positions [-]
  std::array<double, 3> stress{};  // mean of the two plates' stresses [Pa]
  double p = 0, q = 0;
};
PlateReading readPlates(const Simulation& sim, const MacroReference& ref);

// a body's pose, motion and load at a row
struct BodyReading {
  Vec3 position, velocity;  // [m], [m/s]
  Vec3 force, torque;       // of the spheres on it [N], about its position [N m]
  double normalForce = 0;   // compressive [N]
  double radius = 0;        // cylinder, sphere [m]
};

struct MacroState {
  std::int64_t step = 0;
  double time = 0;
  std::array<double, 3> strain{};          // eps1..3: plates (interior where a pair is removed)
  double ev = 0;                           // 1 - V / V0 of the plates' box (exact)
  double evSum = 0;                        // eps1 + eps2 + eps3
  std::array<double, 3> stress{};          // s1..3 [Pa]
  double p = 0, q = 0;                     // [Pa]
  std::array<double, 3> interiorStrain{};  // the affine fit's normal strains
  double evInterior = 0;                   // their sum
  std::array<std::size_t, allInteractionStates.size()> counts{};  // by InteractionState
  std::size_t broken = 0;                                         // links broken so far
  double unbalanced = 0;            // mean sphere force / mean interaction force
  std::vector<BodyReading> bodies;  // each body, in the simulation's order
  EnergyBalance energy;             // sim/energy.hpp
};

MacroState measure(const Simulation& sim, const MacroReference& ref);

// mean |resultant force| on the free spheres over the mean |force| of the interactions
// that carry one (SPEC section 5); 0 when no interaction carries a force
double unbalancedForceRatio(const Simulation& sim);

}  // namespace demcrete
