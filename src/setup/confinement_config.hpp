#pragma once
// How a cylinder specimen is confined (docs/CONFIG.md, [specimen]): by the rigid wall whose
// radius a radial servo drives (M0, "rigid", the default) or by a fluid pressure through a
// membrane (M1, "membrane": model/membrane_boundary.hpp), which then replaces the wall as the
// lateral body "membrane". Keys:
//   confinement = "rigid" | "membrane"
//   node_spacing (length; default 0.6 times the smallest sphere diameter, the design note's)
//   membrane_stiffness (E_m t, a number in N/m; default defaultMembraneStiffness below)
//   membrane_gap (length, >= 0: the nodes' surfaces this far outside the specimen's radius;
//   0: the nodes at the specimen's radius plus their radius)
//   membrane_friction (Coulomb coefficient with the spheres, >= 0; 0)
// The membrane keys are refused with "rigid". Errors are ConfigErrors naming the key, the
// value and what is allowed.
#include <optional>
#include <vector>

#include <toml++/toml.h>

#include "model/body.hpp"
#include "model/membrane.hpp"
#include "model/sample.hpp"

namespace demcrete {

// node spacing over the smallest sphere diameter by default [-]
inline constexpr double defaultNodeSpacingPerDiameter = 0.6;
// the default E_m t: stiff enough that a node's pressure load p s^2 (about) carried by its
// links stretches them by no more than `membraneBridgingStrain`: E_m t = p s / strain. The
// design note's softer bound (tension adding < 0.5 % of p at 10 % hoop strain: E_m t <
// 0.05 p R) lets the nodes through the pores of the specimen's surface on the test samples
// (measured: at 0.025 p R and 1 p s the tiny cylinder leaks and blows up at 10 MPa), so the
// tension it adds, E_m t eps_theta / R = (s / R) (eps_theta / strain) p, is measured
// instead (tests/protocol/membrane_run_test.cpp)
inline constexpr double membraneBridgingStrain = 0.1;  // [-]
// the pressure the default stiffness is taken at when the test names none [Pa]
inline constexpr double membraneReferencePressureMin = 1e6;

struct ConfinementConfig {
  bool membrane = false;              // "membrane"; false: "rigid"
  std::optional<double> nodeSpacing;  // [m]
  std::optional<double> stiffness;    // E_m t [N/m]
  double gap = 0;                     // [m]
  double friction = 0;                // [-]
};

// reads [specimen] (absent: rigid)
ConfinementConfig readSpecimenTable(const toml::table* specimen);

// the table that reads back as it (config.resolved.toml); the spacing and stiffness where
// given (their defaults follow from the sample and the test)
toml::table specimenTable(const ConfinementConfig& c);

// E_m t [N/m] for a membrane of node `spacing` [m] at the test's pressure [Pa] (at least
// membraneReferencePressureMin)
double defaultMembraneStiffness(double pressure, double spacing);

// a membrane needs a cylinder sample along the loading axis y: a ConfigError otherwise (what
// a config can tell from its [pack] before anything is packed)
void checkConfinementShape(const ConfinementConfig& c, const SampleShape& shape);

// the membrane of a cylinder specimen and its body in `bodies`, in place of the radial wall
struct SpecimenMembrane {
  Membrane membrane;
  int body = -1;
  double nodeSpacing = 0;  // as used [m]
};
// the membrane around `sample` (a cylinder along `loadingAxis`) with its ends at the
// platens, at the config's spacing and stiffness (`pressure`: the test's, for the default);
// `bodies` gets the body "membrane" in place of the radial wall. A sample of another shape is
// a ConfigError.
SpecimenMembrane specimenMembrane(const Sample& sample, std::vector<Body>& bodies,
                                  const ConfinementConfig& c, double pressure, int loadingAxis);

}  // namespace demcrete
