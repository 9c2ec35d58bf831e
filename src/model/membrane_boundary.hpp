#pragma once
// MembraneBoundary: the membrane (model/membrane.hpp) as a deformable boundary of a run, in
// the time loop (sim/membrane_loop.hpp): its nodes' state, the fluid pressure on it and its
// contacts with the specimen's spheres. The nodes are not particles: the specimen's arrays,
// counts, sample order, links and analyses stay the specimen's. Data only.
//
// The protocol sees the membrane as one body (`body`, of shape BodyShape::membrane and the
// radial goal): its radius is the equivalent radius sqrt(V / (pi H)) of the enclosed volume
// V between the platens H apart, its normal force p times its lateral area, so that its
// stress is the fluid pressure. Its two end rings are tied to the platens `platen[0]` (the
// low end) and `platen[1]`: they move with them.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "model/interactions.hpp"
#include "model/membrane.hpp"

namespace demcrete {

// contacts of spheres with membrane nodes: a = sphere, b = node; sorted by (a, b),
// incidence over spheres (as body contacts)
using MembraneContacts = PairList<TangentialState>;

// a contact's force on its node, as the nodes take them: every rank's contacts of the step, in
// the order of one rank (sim/membrane_loop.hpp)
struct NodeLoad {
  Index node;
  std::uint32_t padding = 0;  // (sent between ranks: no byte left unset)
  Vec3 force;                 // on the node [N]
};
static_assert(sizeof(NodeLoad) == 32);

struct MembraneBoundary {
  Membrane membrane;
  // per node, leapfrog: positions, velocities at the last half step, the step's force
  std::vector<Vec3> position, velocity, force;  // [m], [m/s], [N]
  std::vector<double> mass;                     // numerical, chosen for the time step [kg]
  std::vector<std::int8_t> tiedTo;              // the end ring it is on (0, 1), or -1
  double pressure = 0;                          // the fluid's, compression positive [Pa]
  double friction = 0;                          // Coulomb coefficient with the spheres [-]
  double volume = 0;                            // enclosed with the end caps, now [m^3]
  int body = -1;                                // its body in Simulation::bodies
  std::array<int, 2> platen{-1, -1};            // the bodies its end rings are tied to
  MembraneContacts contacts;                    // of the rank's own spheres (sim/domain.hpp)
  std::vector<NodeLoad> loads;                  // the contacts' forces of the step, every rank's
  std::vector<Vec3> positionAtBuild;            // the nodes at the last contact detection [m]

  std::size_t size() const { return position.size(); }
};

}  // namespace demcrete
