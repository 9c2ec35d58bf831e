#include "protocol/run_outputs.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace demcrete {

namespace {

constexpr const char* plateNames[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};

std::string columnName(InteractionState s) {
  std::string n = "n_" + std::string(name(s));
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

template <class T>
void put(nlohmann::ordered_json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}

}  // namespace

std::string curveCsv(const Protocol& protocol, const RunLog& log) {
  std::string out =
      "step,time,stage,eps1,eps2,eps3,ev,ev_sum,s1,s2,s3,p,q,eps1_in,eps2_in,eps3_in,ev_in";
  for (InteractionState s : allInteractionStates)
    if (s != InteractionState::broken) out += fmt::format(",{}", columnName(s));
  out += ",n_broken,unbalanced,rate_factor";
  for (const char* plate : plateNames) out += fmt::format(",{}_position", plate);
  for (const char* plate : plateNames) out += fmt::format(",{}_force", plate);
  out += '\n';
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const MacroState& m = log.rows[k];
    out += fmt::format("{},{:.9g},{}", m.step, m.time, protocol.stages[log.rowStage[k]].name);
    for (double v : m.strain) out += fmt::format(",{:.9g}", v);
    out += fmt::format(",{:.9g},{:.9g}", m.ev, m.evSum);
    for (double v : m.stress) out += fmt::format(",{:.9g}", v);
    out += fmt::format(",{:.9g},{:.9g}", m.p, m.q);
    for (double v : m.interiorStrain) out += fmt::format(",{:.9g}", v);
    out += fmt::format(",{:.9g}", m.evInterior);
    for (InteractionState s : allInteractionStates)
      if (s != InteractionState::broken) out += fmt::format(",{}", m.counts[std::size_t(s)]);
    out += fmt::format(",{},{:.6g},{:.6g}", m.broken, m.unbalanced, log.rowRateFactor[k]);
    for (double v : m.platePosition) out += fmt::format(",{:.12g}", v);
    for (double v : m.plateForce) out += fmt::format(",{:.9g}", v);
    out += '\n';
  }
  return out;
}

nlohmann::ordered_json resultsJson(const Protocol& protocol, const RunLog& log,
                                   const TestResults& r) {
  nlohmann::ordered_json j;
  j["protocol"] = protocol.config.type;
  put(j, "young", r.young);
  put(j, "poisson", r.poisson);
  put(j, "young_platens", r.youngPlatens);
  if (!r.modulusBasis.empty()) j["modulus_basis"] = r.modulusBasis;
  put(j, "sigma_c", r.sigma_c);
  put(j, "sigma_t", r.sigma_t);
  put(j, "peak_s1", r.peak_s1);
  put(j, "peak_q", r.peak_q);
  put(j, "eps1_at_peak", r.eps1_at_peak);
  put(j, "peak_found", r.peak_found);
  put(j, "confinement", r.confinement);
  put(j, "p_reached", r.p_reached);
  put(j, "ev_at_p_reached", r.ev_at_p_reached);
  put(j, "transition_p", r.transition_p);
  put(j, "transition_q", r.transition_q);
  put(j, "transition_ev", r.transition_ev);
  put(j, "transition_eps1", r.transition_eps1);
  put(j, "transition_found", r.transition_found);

  double sum = 0, most = 0;
  for (const MacroState& m : log.rows) {
    sum += m.unbalanced;
    most = std::max(most, m.unbalanced);
  }
  j["unbalanced_mean"] = log.rows.empty() ? 0.0 : sum / double(log.rows.size());
  j["unbalanced_highest"] = most;
  j["rate_factor_lowest"] = log.rateFactorLowest;
  j["held_spheres"] = log.heldSpheres;
  j["interior_spheres"] = log.reference.interior.size();
  j["max_steps_reached"] = log.maxStepsReached;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const StageLog& s : log.stages)
    stages.push_back({{"name", s.name}, {"steps", s.steps}, {"stopped_by", s.stoppedBy}});
  j["stages"] = stages;
  return j;
}

}  // namespace demcrete
