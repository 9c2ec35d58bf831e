#pragma once
// What a lab test's curve says (SPEC sections 7 and 8), read off the stages where it
// applies, for a preset or any path alike:
// - the loading stage: of the stages whose platens are driven (a strain rate, or a stress
//   other than the lateral one) while the lateral plates hold a stress or are removed,
//   the one that strained the sample most. E and nu from its initial slope, its peak
//   (sigma_c or sigma_t with the lateral plates removed), and, confined and in
//   compression, its confinement and the contraction-dilatancy transition (its largest
//   ev). E and nu use the interior strain (SPEC section 7: plate strains include the soft
//   boundary layer); the platen-based E is reported beside them;
// - without a loading stage, and where the test's highest p is reached on a hydrostatic
//   stage (every plate to one stress target; within the stress tolerance): the
//   hydrostatic stage that ended at the highest p, p and ev at its end.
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
  std::optional<std::size_t> loadingStage, hydrostaticStage;  // the stages read (indices)
};

// the slope of y on x by least squares; nullopt under 3 points or with no spread in x
std::optional<double> slope(const std::vector<double>& x, const std::vector<double>& y);

TestResults analyse(const Protocol& protocol, const RunLog& log);

}  // namespace demcrete
