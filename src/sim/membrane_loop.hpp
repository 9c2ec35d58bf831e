#pragma once
// The membrane in the time loop (model/membrane_boundary.hpp, sim/simulation.cpp):
//   - sphere-node contacts: the spheres' ContactLaw as a sphere-sphere contact (a = the
//     sphere, b = the node of radius r), the membrane's friction, no rolling moment (a node
//     takes no moment); each contact writes its own slot, the spheres gather theirs over the
//     incidence after their other interactions, the nodes sum theirs in list order;
//   - node forces: the membrane's links (laws/membrane_law.hpp), then the fluid pressure
//     (boundary/membrane_pressure.hpp), then the contacts;
//   - motion: leapfrog with Cundall damping (the material's), the end rings' nodes tied to
//     their platens (each step their velocity is the platen's);
//   - the membrane body: radius R = sqrt(V / (pi H)) - r (the inner surface), normal force
//     p 2 pi R H, so that its stress is p.
// Node masses: a node's stiffness bound K_j (its links' k_e plus `membraneNodeContactBound`
// contacts with the largest sphere) gives m_j = K_j (dt / membraneNodeStepRatio)^2, so that
// dt is membraneNodeStepRatio sqrt(m_j / K_j), well under leapfrog's limit of 2: the
// membrane never sets the time step. Everything runs in a fixed order: the same bits for any
// thread count.
#include <vector>

#include "laws/contact_law.hpp"
#include "laws/membrane_law.hpp"
#include "model/body.hpp"
#include "model/membrane_boundary.hpp"
#include "model/particles.hpp"
#include "sim/domain.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/time_step.hpp"

namespace demcrete {

// how many spheres a node is taken to touch at once in its mass (a node of radius 0.3 d_min
// on one side of a sheet touches at most four or five spheres of at least d_min) [-]
inline constexpr double membraneNodeContactBound = 6;
// dt over a node's sqrt(m / K) [-] (leapfrog is stable below 2)
inline constexpr double membraneNodeStepRatio = 1;

// the node state of a membrane around a specimen: nodes at rest at the membrane's reference
// positions, masses for the time step dt, the ends tied to the two platens
MembraneBoundary membraneBoundary(Membrane membrane, double friction, int body,
                                  std::array<int, 2> platens, const ContactLaw& contactLaw,
                                  double largestSphereRadius, double dt);

// (what the contacts dissipated is added to `dissipated`, when given)
void evaluateMembraneContacts(MembraneBoundary& m, const ContactLaw& sphereLaw, const Particles& p,
                              double dt, DissipationSums* dissipated = nullptr);

// adds each sphere's membrane contacts to its force and torque, in incidence order
void gatherMembraneContacts(Particles& p, const MembraneContacts& contacts);

// the step's forces of the contacts on the nodes (m.loads): on several ranks every rank's, in
// the order of one rank (each rank's contacts are its own spheres', in gid order), so that
// every rank moves the same nodes (a collective)
void collectNodeLoads(MembraneBoundary& m, const Domain& d);

// the radius of the cylinder of the membrane's enclosed volume V between the platens H
// apart, sqrt(V / (pi H)): the nodes' mid-surface [m]
double midSurfaceRadius(const MembraneBoundary& m, const std::vector<Body>& bodies,
                        int loadingAxis);
// a node radius less: the surface the spheres touch, the specimen's equivalent radius [m]
double innerSurfaceRadius(const MembraneBoundary& m, const std::vector<Body>& bodies,
                          int loadingAxis);

// the nodes' forces: links, pressure, contacts with the spheres (m.loads), contacts with the
// platens (in that order); the pressure acts on the mid-surface scaled by R_inner / R_mid, so that
// the specimen's surface takes p whatever the nodes' thickness
void membraneNodeForces(MembraneBoundary& m, std::vector<Body>& bodies, int loadingAxis,
                        const ContactLaw& contactLaw);

// the platens hold the free nodes back as they hold the spheres: a node nearer than its
// radius to a platen's face (or beyond it) is pushed back along the face's normal by the
// stiffness of a sphere-body contact of the node's radius, without friction; the platen
// takes the reaction in its force and torque, not in its normal force (the specimen's
// stress). Without it the fluid pressure folds the membrane next to its tied end rings over
// the platens' faces once the specimen has shrunk away from the rings (measured on the
// 7,854-sphere cylinder at 650 MPa: 152 free nodes beyond the platens, by up to 0.7 mm, at
// the end of the hydrostatic stage, 245 by up to 1.3 mm early in the deviatoric one, and the
// run blew up)
void addPlatenContacts(MembraneBoundary& m, std::vector<Body>& bodies, const ContactLaw& law);

// the nodes over a step, after the bodies' velocities are set and before the bodies move
void integrateMembrane(MembraneBoundary& m, const std::vector<Body>& bodies, double damping,
                       double dt);

// the membrane body's radius, normal force, force and stiffness from the nodes and the
// pressure, after the bodies moved
void updateMembraneBody(MembraneBoundary& m, std::vector<Body>& bodies, int loadingAxis);

// the stiffness the spheres take from the nodes they touch (for the time step)
SphereStiffness membraneSphereStiffness(const MembraneBoundary& m, const Particles& p,
                                        const ContactLaw& contactLaw);

// the smallest sqrt(m_j / K_j) of the nodes, K_j their links' and their touching contacts'
// current stiffness [s] (the contacts of this rank's spheres: on one rank, all of them)
double membraneNodeCriticalStep(const MembraneBoundary& m, const Particles& p,
                                const ContactLaw& contactLaw);

}  // namespace demcrete
