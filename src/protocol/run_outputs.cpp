#include "protocol/run_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "core/build_info.hpp"

namespace demcrete {

namespace {

std::string columnName(InteractionState s) {
  std::string n = "n_" + std::string(name(s));
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

template <class T>
void put(nlohmann::ordered_json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}

// appends the value as curve.csv writes it
void append(std::string& out, const CurveValue& v) {
  auto to = std::back_inserter(out);
  switch (v.digits) {
    case 0: fmt::format_to(to, "{}", std::int64_t(v.value)); break;
    case 6: fmt::format_to(to, "{:.6g}", v.value); break;
    case 12: fmt::format_to(to, "{:.12g}", v.value); break;
    default: fmt::format_to(to, "{:.9g}", v.value); break;
  }
}

nlohmann::ordered_json stageRef(const RunLog& log, std::size_t k) {
  return {{"stage", k + 1}, {"name", log.stages[k].name}};
}

// the energy balance at the last row [J], its error there and the largest over the rows
// (relative to the energy that came in)
nlohmann::ordered_json energyJson(const RunLog& log) {
  const EnergyBalance e = log.rows.empty() ? EnergyBalance{} : log.rows.back().energy;
  double highest = 0;
  for (const MacroState& m : log.rows)
    highest = std::max(highest, std::abs(m.energy.relativeError()));
  return {{"work", e.work},
          {"work_in", e.workIn},
          {"initial", e.initial},
          {"kinetic", e.kinetic},
          {"elastic", e.elastic},
          {"friction", e.friction},
          {"compaction", e.compaction},
          {"softening", e.softening},
          {"rolling", e.rolling},
          {"damping", e.damping},
          {"error", e.error()},
          {"relative_error", e.relativeError()},
          {"relative_error_highest", highest}};
}

}  // namespace

std::vector<CurveValue> curveValues(const MacroState& m, double rateFactor,
                                    const std::vector<Body>& bodies) {
  std::vector<CurveValue> v = {{"step", double(m.step), 0}, {"time", m.time, 9}};
  const char* strains[3] = {"eps1", "eps2", "eps3"};
  for (int d = 0; d < 3; ++d) v.push_back({strains[d], m.strain[d], 9});
  v.push_back({"ev", m.ev, 9});
  v.push_back({"ev_sum", m.evSum, 9});
  const char* stresses[3] = {"s1", "s2", "s3"};
  for (int d = 0; d < 3; ++d) v.push_back({stresses[d], m.stress[d], 9});
  v.push_back({"p", m.p, 9});
  v.push_back({"q", m.q, 9});
  const char* interior[3] = {"eps1_in", "eps2_in", "eps3_in"};
  for (int d = 0; d < 3; ++d) v.push_back({interior[d], m.interiorStrain[d], 9});
  v.push_back({"ev_in", m.evInterior, 9});
  for (InteractionState s : allInteractionStates)
    if (s != InteractionState::broken)
      v.push_back({columnName(s), double(m.counts[std::size_t(s)]), 0});
  v.push_back({"n_broken", double(m.broken), 0});
  v.push_back({"unbalanced", m.unbalanced, 6});
  v.push_back({"rate_factor", rateFactor, 6});
  // the energy balance (sim/energy.hpp) [J], its error over the energy that came in [-]
  const EnergyBalance& e = m.energy;
  v.push_back({"E_work", e.work, 9});
  v.push_back({"E_kinetic", e.kinetic, 9});
  v.push_back({"E_elastic", e.elastic, 9});
  v.push_back({"D_friction", e.friction, 9});
  v.push_back({"D_compaction", e.compaction, 9});
  v.push_back({"D_softening", e.softening, 9});
  v.push_back({"D_rolling", e.rolling, 9});
  v.push_back({"D_damping", e.damping, 9});
  v.push_back({"E_error", e.relativeError(), 6});
  // each body: position, velocity, force, torque, normal force (and radius)
  for (std::size_t n = 0; n < bodies.size(); ++n) {
    const BodyReading b = n < m.bodies.size() ? m.bodies[n] : BodyReading{};
    const std::string& name = bodies[n].name;
    auto vector = [&](const char* what, const Vec3& x, int digits) {
      v.push_back({fmt::format("{}_{}x", name, what), x.x, digits});
      v.push_back({fmt::format("{}_{}y", name, what), x.y, digits});
      v.push_back({fmt::format("{}_{}z", name, what), x.z, digits});
    };
    vector("", b.position, 12);
    vector("v", b.velocity, 9);
    vector("f", b.force, 9);
    vector("t", b.torque, 9);
    v.push_back({fmt::format("{}_fn", name), b.normalForce, 9});
    if (bodies[n].shape != BodyShape::plane)
      v.push_back({fmt::format("{}_radius", name), b.radius, 12});
  }
  return v;
}

std::string curveHeader(const std::vector<Body>& bodies) {
  // the stage's name is the third column
  std::string out = "step,time,stage";
  const std::vector<CurveValue> names = curveValues(MacroState{}, 1, bodies);
  for (std::size_t i = 2; i < names.size(); ++i)
    fmt::format_to(std::back_inserter(out), ",{}", names[i].name);
  out += '\n';
  return out;
}

std::string curveRow(const Protocol& protocol, const RunLog& log, std::size_t k,
                     const std::vector<Body>& bodies) {
  std::string out;
  const std::vector<CurveValue> v = curveValues(log.rows[k], log.rowRateFactor[k], bodies);
  append(out, v[0]);
  out += ',';
  append(out, v[1]);
  fmt::format_to(std::back_inserter(out), ",{}", protocol.stages[log.rowStage[k]].name);
  for (std::size_t i = 2; i < v.size(); ++i) {
    out += ',';
    append(out, v[i]);
  }
  out += '\n';
  return out;
}

std::string curveCsv(const Protocol& protocol, const RunLog& log, const std::vector<Body>& bodies) {
  std::string out = curveHeader(bodies);
  for (std::size_t k = 0; k < log.rows.size(); ++k) out += curveRow(protocol, log, k, bodies);
  return out;
}

nlohmann::ordered_json buildJson() {
  const BuildInfo& b = buildInfo();
  return {{"version", b.version},
          {"commit", b.commit},
          {"compiler", b.compiler},
          {"build_type", b.buildType},
          {"simd_paths", b.simdPaths}};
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
  nlohmann::ordered_json analysed = nlohmann::ordered_json::object();
  if (r.loadingStage) analysed["loading"] = stageRef(log, *r.loadingStage);
  if (r.hydrostaticStage) analysed["hydrostatic"] = stageRef(log, *r.hydrostaticStage);
  j["analysed_stages"] = analysed;

  double sum = 0, most = 0;
  for (const MacroState& m : log.rows) {
    sum += m.unbalanced;
    most = std::max(most, m.unbalanced);
  }
  j["unbalanced_mean"] = log.rows.empty() ? 0.0 : sum / double(log.rows.size());
  j["unbalanced_highest"] = most;
  j["rate_factor_lowest"] = log.rateFactorLowest;
  j["energy"] = energyJson(log);
  j["held_spheres"] = log.heldSpheres;
  j["interior_spheres"] = log.reference.interiorSpheres;
  j["max_steps_reached"] = log.maxStepsReached;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < log.stages.size(); ++k) {
    const StageLog& s = log.stages[k];
    nlohmann::ordered_json e{{"name", s.name}, {"steps", s.steps}, {"stopped_by", s.stoppedBy}};
    if (k < protocol.stages.size() && protocol.stages[k].cycle > 0)
      e["cycle"] = protocol.stages[k].cycle;
    if (s.rows > 0) {
      const std::size_t last = s.firstRow + s.rows - 1;
      nlohmann::ordered_json end = nlohmann::ordered_json::object();
      for (const CurveValue& v : curveValues(log.rows[last], log.rowRateFactor[last], {}))
        if (v.digits == 0)
          end[v.name] = std::int64_t(v.value);
        else
          end[v.name] = v.value;
      e["end"] = end;
    }
    stages.push_back(e);
  }
  j["stages"] = stages;
  return j;
}

}  // namespace demcrete
