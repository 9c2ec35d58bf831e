#pragma once
// The results of a lab test: curve.csv (one row per recorded step) and the summary JSON
// (SPEC section 9). The curve is streamed a row at a time (protocol/lab_test.hpp), the summary
// built in memory and written atomically by the caller.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "protocol/analysis.hpp"
#include "protocol/runner.hpp"

namespace demcrete {

// header and rows: step,time,stage,eps1,eps2,eps3,ev,ev_sum,s1,s2,s3,p,q,eps1_in,eps2_in,
// eps3_in,ev_in, one n_<state> column per interaction state (n_broken: links broken so
// far), unbalanced, rate_factor, the energy balance (E_work, E_kinetic, E_elastic,
// D_friction, D_compaction, D_softening, D_rolling, D_damping [J], E_error: its error over
// the energy that came in [-]), and for each body NAME: NAME_x, _y, _z (position), NAME_vx,
// _vy, _vz (velocity), NAME_fx, _fy, _fz (the spheres' force on it), NAME_tx, _ty, _tz (their
// torque about its position), NAME_fn (its compressive normal force) and, for a cylinder or
// a sphere, NAME_radius
std::string curveCsv(const Protocol& protocol, const RunLog& log, const std::vector<Body>& bodies);
// its header line, and its line of row k: curve.csv is streamed a row at a time
std::string curveHeader(const std::vector<Body>& bodies);
std::string curveRow(const Protocol& protocol, const RunLog& log, std::size_t k,
                     const std::vector<Body>& bodies);

// one recorded row's columns (but the stage's name), in curve.csv's order: the name, the
// value, and the significant digits curve.csv writes (0: an integer)
struct CurveValue {
  std::string name;
  double value;
  int digits;
};
// (the bodies' columns for `bodies`: none for an empty list)
std::vector<CurveValue> curveValues(const MacroState& m, double rateFactor,
                                    const std::vector<Body>& bodies);

// the test's results, the stages they were read from, and each stage's name, steps, what
// stopped it, its cycle (in a repeated group) and its end state (the curve's columns at its
// last row); the caller adds the run's facts (sizes, dt, timing)
// the build record (core/build_info.hpp) as summary.json's "build": version, commit,
// compiler, build_type, simd_paths
nlohmann::ordered_json buildJson();

nlohmann::ordered_json resultsJson(const Protocol& protocol, const RunLog& log,
                                   const TestResults& results);

}  // namespace demcrete
