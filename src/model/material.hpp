#pragma once
// Material: the local parameters of SPEC section 10, by their config names, in SI units
// (angles in degrees, as configs write them). Data only: the laws read it once, when a
// link or contact law is built. Defaults are the paper's Table 1, plus our choices where
// the paper gives none (documented in docs/LAW.md).
#include <string_view>

namespace demcrete {

enum class LinkShearFailure { slide, breakLink };  // config: "slide" | "break"
enum class CompactionUnloading { plastic, elastic };
// the rate law of a link's tensile strength (laws/tensile_rate.hpp): none (the paper's law)
// or fib MC2010's tension DIF
enum class TensileRateLaw { none, mc2010 };

struct Material {
  double young = 25e9;                              // E [Pa]
  double alpha = 1.0;                               // Kn = alpha E R_avg [-]
  double beta = 0.25;                               // Ks = beta Kn [-]
  double eps_max = 0.002;                           // end of the linear compression branch [-]
  double tensile_strength = 9e6;                    // T [Pa]
  double cohesion = 4e6;                            // C [Pa]
  double softening = 5.0;                           // zeta [-]
  double friction_angle_link = 30;                  // phi_i [deg]
  double friction_angle_contact = 30;               // phi_c [deg]
  double zeta1 = 0.2, zeta2 = 16.0, zeta3 = 0.275;  // compaction envelope [-]
  double lambda = 5.0;              // cap of the link shear strength, in C A_int [-]
  double interaction_range = 1.37;  // gamma [-]
  double rolling_plasticity = 0.1;  // eta [-] (choice)
  double rolling_stiffness = 1.0;   // alpha_r: Kr = alpha_r Ks R_avg^2 [-] (choice)
  double density = 2400;            // rho [kg/m^3]
  double damping = 0.3;             // Cundall local damping d [-]
  double platen_friction = 0.1;     // mu_platen [-] (choice)
  LinkShearFailure link_shear_failure = LinkShearFailure::slide;
  CompactionUnloading compaction_unloading = CompactionUnloading::plastic;
  TensileRateLaw tensile_rate_law = TensileRateLaw::none;
  double tensile_rate_reference = 1e-6;  // the rate law's r_ref: T's own, MC2010's static [1/s]

  // cohesive links; false: a granular material, the contact law alone (docs/CONFIG.md)
  bool links = true;
};

constexpr std::string_view name(LinkShearFailure f) {
  return f == LinkShearFailure::slide ? "slide" : "break";
}
constexpr std::string_view name(TensileRateLaw r) {
  return r == TensileRateLaw::none ? "none" : "mc2010";
}
constexpr std::string_view name(CompactionUnloading c) {
  return c == CompactionUnloading::plastic ? "plastic" : "elastic";
}

}  // namespace demcrete
