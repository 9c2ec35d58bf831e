#pragma once
// The results of a lab test: curve.csv (one row per recorded step) and the summary JSON
// (SPEC section 9). Both are built in memory and written atomically by the caller.
#include <string>

#include <nlohmann/json.hpp>

#include "protocol/analysis.hpp"
#include "protocol/runner.hpp"

namespace demcrete {

// header and rows: step,time,stage,eps1,eps2,eps3,ev,ev_sum,s1,s2,s3,p,q,eps1_in,eps2_in,
// eps3_in,ev_in, one n_<state> column per interaction state (n_broken: links broken so
// far), unbalanced, rate_factor, and each plate's position and normal force
std::string curveCsv(const Protocol& protocol, const RunLog& log);

// the test's results and stages; the caller adds the run's facts (sizes, dt, timing)
nlohmann::ordered_json resultsJson(const Protocol& protocol, const RunLog& log,
                                   const TestResults& results);

}  // namespace demcrete
