#pragma once
// A bounded least-squares search over a stage's free parameters, in unit coordinates u in
// [0, 1] per parameter (log-scaled for the parameters that span decades):
//  1. the residuals at the start and one forward step per parameter: the Jacobian J;
//  2. a few damped Gauss-Newton steps on that linear model, J updated after each by
//     Broyden's secant, while each step at least halves |r|^2 (when the targets respond
//     smoothly, as E and nu do to alpha and beta, this is where a stage ends);
//  3. NLopt's BOBYQA (Powell's derivative-free quadratic trust region, bounds held) in
//     whitened coordinates y = R (u - u*), R^T R = J^T J plus a small ridge, from the last
//     accepted Gauss-Newton point u*: there |r|^2 has a Hessian near the identity.
// Plain BOBYQA in u creeps along the narrow valleys that coupled targets make (sigma_t and
// sigma_c both rise with T and with C): 18 simulations did not bring the strength stage of
// an 800-sphere sample within 1.5 %, where this takes 6 (docs/CALIBRATION.md).
// Deterministic: the same residuals give the same points, which is what lets an
// interrupted calibration resume from its cache.
#include <functional>
#include <string>
#include <vector>

#include "calibrate/calibration_config.hpp"

namespace demcrete {

double toUnit(const FreeParameter& p, double value);
double fromUnit(const FreeParameter& p, double u);

struct MinimiseResult {
  std::vector<double> best;  // parameter values
  double objective = 0;      // |residuals|^2 there
  int evaluations = 0;
  std::string stoppedBy;
};

// `residuals(values, stop)` gives the residuals at `values` (the same count at every
// point); setting `stop` ends the search after this point (the targets are met)
using Residuals = std::function<std::vector<double>(const std::vector<double>&, bool&)>;

// Broyden's rank-one secant update of a Jacobian (jt[i][m] = d r_m / d u_i) after a step
// du that changed the residuals by dr: afterwards J du = dr, and J is unchanged across du
void secantUpdate(std::vector<std::vector<double>>& jt, const std::vector<double>& du,
                  const std::vector<double>& dr);

MinimiseResult minimise(const std::vector<FreeParameter>& free, const std::vector<double>& start,
                        int maxEvaluations, const Residuals& residuals);

}  // namespace demcrete
