#pragma once
// What a lab test's curve says (SPEC sections 7 and 8): E and nu from the initial slope of
// the loading stage, the peaks, and the contraction-dilatancy transition. E and nu use the
// interior strain (SPEC section 7: plate strains include the soft boundary layer); the
// platen-based E is reported beside them.
#include <optional>
#include <string>

#include "protocol/runner.hpp"

namespace demcrete {

struct TestResults {
  std::optional<double> young, poisson;    // interior strains [Pa], [-]
  std::optional<double> youngPlatens;      // platen strain [Pa]
  std::optional<double> sigma_c, sigma_t;  // uniaxial peaks, both positive [Pa]
  std::optional<double> peak_s1, peak_q, eps1_at_peak;
  std::optional<bool> peak_found;  // false: the largest load is the stage's last row
  std::optional<double> confinement;
  std::optional<double> p_reached, ev_at_p_reached;  // hydrostatic [Pa], [-]
  // contraction-dilatancy transition: the largest ev of the deviatoric stage
  std::optional<double> transition_p, transition_q, transition_ev, transition_eps1;
  std::optional<bool> transition_found;  // false: ev still rose at the stage's end
  std::string modulusBasis;              // what the fitted E and nu used
};

// the slope of y on x by least squares; nullopt under 3 points or with no spread in x
std::optional<double> slope(const std::vector<double>& x, const std::vector<double>& y);

TestResults analyse(const Protocol& protocol, const RunLog& log);

}  // namespace demcrete
