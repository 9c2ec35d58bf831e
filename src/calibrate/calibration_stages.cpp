#include "calibrate/calibration_stages.hpp"

#include <cmath>

#include <fmt/format.h>

#include "setup/config_reader.hpp"
#include "setup/protocol_config.hpp"

namespace demcrete {

namespace {

// far above any strength a calibration reaches: no link breaks or softens [Pa]
constexpr double elasticStrength = 1e15;
// how far beyond the target curve's top pressure the hydrostatic test goes [-]
constexpr double hydrostaticOvershoot = 1.1;
// the ratio of a value to its target below which the residual ln(ratio) is held
constexpr double minimumRatio = 1e-3;
// how far past the target curve's end the triaxial test goes: the transition of a softer
// model comes later
constexpr double triaxialOvershoot = 1.5;
// the modulus fit's strain range, and the elastic test's length in it
constexpr double modulusStrain = 1e-3, elasticLength = 2.0;

std::optional<double> number(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

}  // namespace

// every test loads at its preset's default rates (docs/QUASISTATIC.md: the fastest that keep
// E, nu, the strengths, the peaks and transitions within 1 % of quasi-static), so that the
// calibrated parameters give their targets in a lab test or campaign at those defaults
toml::table testProtocol(const std::string& test, const CalibrationConfig& c) {
  toml::table p;
  if (test == "elastic") {
    p = toml::table{{"type", "uniaxial-compression"},
                    {"modulus_strain", modulusStrain},
                    {"axial_strain_limit", elasticLength * modulusStrain}};
  } else if (test == "compression") {
    p = toml::table{
        {"type", "uniaxial-compression"}, {"peak_fraction", 0.8}, {"axial_strain_limit", 0.02}};
  } else if (test == "tension") {
    p = toml::table{{"type", "uniaxial-tension"}, {"peak_fraction", 0.8}};
  } else if (test == "hydrostatic") {
    // the paper's 650 MPa unless a target curve says how far to go
    double pMax = 650e6;
    if (!c.targets.hydrostatic.p.empty())
      pMax = hydrostaticOvershoot * c.targets.hydrostatic.p.back();
    p = toml::table{{"type", "hydrostatic"}, {"p_max", pMax}};
  } else if (test == "triaxial") {
    const Transition* t = c.targets.transition ? &*c.targets.transition : nullptr;
    p = toml::table{{"type", "triaxial"},
                    {"confinement", t ? t->confinement : 50e6},
                    {"axial_strain_limit", t ? triaxialOvershoot * t->deviatoricStrain : 0.03}};
  }
  if (c.testOverrides.contains(test))
    for (const auto& [key, value] : c.testOverrides.at(test)) p.insert_or_assign(key.str(), value);
  return p;
}

void checkTestProtocols(const CalibrationConfig& c) {
  for (const char* test : calibrationTestNames) {
    const toml::table p = testProtocol(test, c);
    try {
      readProtocolTable(&p);
    } catch (const ConfigError& e) {
      throw ConfigError(
          fmt::format("tests.{} (with the calibration's defaults): {}", test, e.what()));
    }
  }
}

std::vector<std::string> stageTests(StageKind k, const Targets& t, int pass) {
  switch (k) {
    case StageKind::elastic:
      if (!t.young && !t.poisson) return {};
      return {pass == 1 ? "elastic" : "compression"};
    case StageKind::strength: {
      std::vector<std::string> tests;
      if (t.sigma_t) tests.push_back("tension");
      if (t.sigma_c) tests.push_back("compression");
      return tests;
    }
    case StageKind::compaction:
      if (t.hydrostatic.p.empty()) return {};
      return {"hydrostatic"};
    case StageKind::lambda:
      if (!t.transition) return {};
      return {"triaxial"};
    case StageKind::joint: {
      std::vector<std::string> tests;
      if (t.sigma_t) tests.push_back("tension");
      if (t.young || t.poisson || t.sigma_c) tests.push_back("compression");
      return tests;
    }
  }
  return {};
}

Material stageMaterial(StageKind k, Material m, int pass) {
  if (k == StageKind::elastic && pass == 1) {
    m.tensile_strength = elasticStrength;
    m.cohesion = elasticStrength;
  }
  return m;
}

Transition runTransition(const std::string& curveFile) {
  const CurveTable run = readCurveTable(curveFile);
  const std::vector<double> e1 = run.column("eps1"), e2 = run.column("eps2"),
                            e3 = run.column("eps3"), s1 = run.column("s1"), s2 = run.column("s2"),
                            s3 = run.column("s3");
  CurveTable t{{"eps1", "eps2", "s1", "confinement"}, {}};
  for (std::size_t i = 0; i < e1.size(); ++i)
    t.rows.push_back({e1[i], 0.5 * (e2[i] + e3[i]), s1[i], 0.5 * (s2[i] + s3[i])});
  return triaxialTransition(t);
}

Score scoreStage(StageKind k, const Targets& t, const std::map<std::string, TestOutcome>& runs,
                 double tolerance, double curveTolerance) {
  Score s;
  auto add = [&](const std::string& name, std::optional<double> value, std::optional<double> target,
                 bool curve) {
    s.names.push_back(name);
    s.matched.push_back(target.has_value());
    s.values.push_back(value ? *value : NAN);
    s.errors.push_back(!value ? NAN : (curve ? *value : (target ? *value / *target - 1 : NAN)));
    if (target && !value) s.failed = true;
  };
  auto summary = [&](const char* test) -> const nlohmann::json* {
    const auto it = runs.find(test);
    if (it == runs.end() || !it->second.ok) return nullptr;
    return &it->second.summary;
  };
  static const nlohmann::json none = nlohmann::json::object();
  std::vector<double> curveResiduals;
  bool transitionFound = true;  // the model's ev falls after its transition
  switch (k) {
    case StageKind::elastic:
    case StageKind::joint: {
      const nlohmann::json* j = summary("elastic");
      if (!j) j = summary("compression");
      add("young", number(j ? *j : none, "young"), t.young, false);
      add("poisson", number(j ? *j : none, "poisson"), t.poisson, false);
      if (k == StageKind::elastic) break;
      [[fallthrough]];
    }
    case StageKind::strength: {
      if (t.sigma_t) {
        const nlohmann::json* j = summary("tension");
        add("sigma_t", number(j ? *j : none, "sigma_t"), t.sigma_t, false);
      }
      if (t.sigma_c) {
        const nlohmann::json* j = summary("compression");
        add("sigma_c", number(j ? *j : none, "sigma_c"), t.sigma_c, false);
      }
      break;
    }
    case StageKind::compaction: {
      std::optional<double> rms, mean;
      if (summary("hydrostatic")) {
        const HydrostaticCurve model =
            hydrostaticLoading(readCurveTable(runs.at("hydrostatic").curveFile));
        curveResiduals = hydrostaticResiduals(t.hydrostatic, model);
        rms = hydrostaticRmsError(t.hydrostatic, model);
        mean = meanPressureAt(t.hydrostatic, model);
      }
      add("hydrostatic_rms", rms, 0.0, true);
      add("mean_pressure", mean, std::nullopt, false);
      break;
    }
    case StageKind::lambda: {
      std::optional<Transition> tr;
      if (summary("triaxial")) tr = runTransition(runs.at("triaxial").curveFile);
      transitionFound = tr && tr->found;
      std::optional<double> target;
      if (t.transition) target = t.transition->q;
      add("transition_q", tr ? std::optional(tr->q) : std::nullopt, target, false);
      // p follows q at a fixed confinement, and eps1 is read off a flat top: read, not matched
      add("transition_p", tr ? std::optional(tr->p) : std::nullopt,
          t.transition ? std::optional(t.transition->p) : std::nullopt, false);
      s.matched.back() = false;
      add("transition_eps1", tr ? std::optional(tr->eps1) : std::nullopt,
          t.transition ? std::optional(t.transition->eps1) : std::nullopt, false);
      s.matched.back() = false;
      break;
    }
  }
  s.met = !s.failed;
  std::size_t count = 0;  // the residuals there are, failed or not
  for (std::size_t i = 0; i < s.names.size(); ++i) {
    if (!s.matched[i]) continue;
    const bool curve = s.names[i] == "hydrostatic_rms";
    count += curve ? t.hydrostatic.ev.size() : 1;
    if (std::isnan(s.errors[i])) continue;
    if (curve)
      s.residuals.insert(s.residuals.end(), curveResiduals.begin(), curveResiduals.end());
    else  // ln(value / target): power-law responses are close to linear in it (a value of
          // the wrong sign, as a negative nu, counts as a thousandth of the target)
      s.residuals.push_back(std::log(std::max(1 + s.errors[i], minimumRatio)));
    // a curve, and the transition read off one, are met at the curve tolerance
    const bool fromCurve = curve || s.names[i] == "transition_q";
    s.met = s.met && std::abs(s.errors[i]) <= (fromCurve ? curveTolerance : tolerance);
    if (s.names[i] == "transition_q") s.met = s.met && transitionFound;
  }
  if (s.failed) s.residuals.assign(count, failedResidual);
  for (double r : s.residuals) s.objective += r * r;
  for (std::size_t i = 0; i < s.names.size(); ++i) {
    if (s.names[i] == "hydrostatic_rms" || s.names[i] == "transition_p" ||
        s.names[i] == "transition_eps1")
      continue;
    s.sensitivityNames.push_back(s.names[i]);
    s.sensitivity.push_back(s.values[i]);
  }
  return s;
}

Achieved achievedValues(const Targets& t, const std::map<std::string, TestOutcome>& runs,
                        double checkTolerance, double curveTolerance) {
  Achieved a;
  auto put = [&](const std::string& name, const char* test, const char* key,
                 std::optional<double> target) {
    if (!target) return;
    a.targets[name] = *target;
    const auto it = runs.find(test);
    if (it == runs.end() || !it->second.ok) return;
    const std::optional<double> v = number(it->second.summary, key);
    if (!v) return;
    a.values[name] = *v;
    a.errors[name] = *v / *target - 1;
    a.met[name] = std::abs(a.errors[name]) <= checkTolerance;
  };
  put("young", "compression", "young", t.young);
  put("poisson", "compression", "poisson", t.poisson);
  put("sigma_c", "compression", "sigma_c", t.sigma_c);
  put("sigma_t", "tension", "sigma_t", t.sigma_t);
  if (!t.hydrostatic.p.empty()) {
    a.targets["hydrostatic_rms"] = 0;
    const auto it = runs.find("hydrostatic");
    if (it != runs.end() && it->second.ok) {
      const double rms = hydrostaticRmsError(
          t.hydrostatic, hydrostaticLoading(readCurveTable(it->second.curveFile)));
      a.values["hydrostatic_rms"] = rms;
      a.errors["hydrostatic_rms"] = rms;
      a.met["hydrostatic_rms"] = rms <= curveTolerance;
    }
  }
  if (t.transition) {
    a.targets["transition_q"] = t.transition->q;
    a.targets["transition_p"] = t.transition->p;
    a.targets["transition_eps1"] = t.transition->eps1;
    const auto it = runs.find("triaxial");
    if (it != runs.end() && it->second.ok) {
      const Transition tr = runTransition(it->second.curveFile);
      a.values["transition_q"] = tr.q;
      a.values["transition_p"] = tr.p;
      a.values["transition_eps1"] = tr.eps1;
      a.errors["transition_q"] = tr.q / t.transition->q - 1;
      a.errors["transition_p"] = tr.p / t.transition->p - 1;
      a.errors["transition_eps1"] = tr.eps1 / t.transition->eps1 - 1;
      a.met["transition_q"] = tr.found && std::abs(a.errors["transition_q"]) <= checkTolerance;
    }
  }
  return a;
}

}  // namespace demcrete
