#include "calibrate/calibration_config.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "calibrate/parameters.hpp"
#include "setup/config_reader.hpp"
#include "setup/material_config.hpp"
#include "setup/run_config.hpp"

namespace demcrete {

namespace fs = std::filesystem;

const char* stageName(StageKind k) {
  switch (k) {
    case StageKind::elastic: return "elastic";
    case StageKind::strength: return "strength";
    case StageKind::compaction: return "compaction";
    case StageKind::lambda: return "lambda";
    case StageKind::joint: return "elastic+strength";
  }
  return "?";
}

namespace {

constexpr int lambdaEvaluations = 12;

// the keys each stage may set free (SPEC section 8)
std::vector<std::string> allowedFree(StageKind k) {
  switch (k) {
    case StageKind::elastic: return {"alpha", "beta", "rolling_stiffness"};
    case StageKind::strength:
      return {"tensile_strength", "softening", "cohesion", "friction_angle_link",
              "friction_angle_contact"};
    case StageKind::compaction: return {"eps_max", "zeta1", "zeta2", "zeta3"};
    case StageKind::lambda: return {"lambda"};
    case StageKind::joint: return {};
  }
  return {};
}

fs::path relativeTo(const fs::path& dir, const std::string& path) {
  fs::path p = path;
  if (p.is_relative()) p = dir / p;
  return fs::absolute(p).lexically_normal();
}

void readTargetsFile(const fs::path& file, Targets& t) {
  const toml::table root = parseConfigFile(file.string());
  auto take = [&](const char* table, const char* key, std::optional<double>& into,
                  const char* name) {
    const toml::node* n = root[table][key].node();
    if (!n) return;
    const auto v = n->value<double>();
    if (!v || !(*v > 0))
      throw ConfigError(fmt::format("{}: {}.{} = {}; allowed: a number > 0 (SI units)",
                                    file.string(), table, key, describe(*n)));
    into = *v;
    t.source[name] = fmt::format("{} [{}] {}", file.string(), table, key);
  };
  take("elastic", "young", t.young, "young");
  take("elastic", "poisson", t.poisson, "poisson");
  take("strength", "compressive", t.sigma_c, "sigma_c");
  take("strength", "tensile", t.sigma_t, "sigma_t");
}

Targets readTargets(const toml::table* table, const fs::path& dir) {
  Targets t;
  if (!table) return t;
  TableReader r(*table, "targets");
  if (r.has("file")) {
    const fs::path f = relativeTo(dir, r.text("file", ""));
    if (!fs::exists(f))
      throw ConfigError(fmt::format("targets.file = \"{}\": no such file", f.string()));
    readTargetsFile(f, t);
  }
  auto direct = [&](const char* key, Dimension d, std::optional<double>& into) {
    if (!r.has(key)) return;
    into = r.quantity(key, d, 0, positive());
    t.source[key] = "the calibration config [targets]";
  };
  direct("young", Dimension::stress, t.young);
  direct("poisson", Dimension::none, t.poisson);
  direct("sigma_c", Dimension::stress, t.sigma_c);
  direct("sigma_t", Dimension::stress, t.sigma_t);
  if (t.poisson && !(*t.poisson < 0.5))
    throw ConfigError(fmt::format("poisson = {} (from {}): allowed: a number in (0, 0.5)",
                                  *t.poisson, t.source["poisson"]));
  if (r.has("hydrostatic")) {
    t.hydrostaticFile = relativeTo(dir, r.text("hydrostatic", ""));
    const CurveTable c = readCurveTable(t.hydrostaticFile);
    if (!c.has("ev") || !c.has("p"))
      throw ConfigError(
          fmt::format("targets.hydrostatic = \"{}\": columns {}; allowed: a CSV "
                      "with the columns ev,p",
                      t.hydrostaticFile.string(), fmt::join(c.columns, ",")));
    t.hydrostatic = hydrostaticLoading(c);
    if (t.hydrostatic.p.size() < 2 || !(t.hydrostatic.p.back() > 0))
      throw ConfigError(
          fmt::format("targets.hydrostatic = \"{}\": its loading branch has {} "
                      "points up to p = {} Pa; allowed: at least 2, up to p > 0",
                      t.hydrostaticFile.string(), t.hydrostatic.p.size(),
                      t.hydrostatic.p.empty() ? 0.0 : t.hydrostatic.p.back()));
    t.source["hydrostatic_curve"] = t.hydrostaticFile.string();
  }
  if (r.has("triaxial")) {
    t.triaxialFile = relativeTo(dir, r.text("triaxial", ""));
    const CurveTable c = readCurveTable(t.triaxialFile);
    for (const char* col : {"eps1", "eps2", "s1", "confinement"})
      if (!c.has(col))
        throw ConfigError(
            fmt::format("targets.triaxial = \"{}\": columns {}; allowed: a CSV "
                        "with the columns eps1,eps2,s1,confinement",
                        t.triaxialFile.string(), fmt::join(c.columns, ",")));
    t.transition = triaxialTransition(c);
    if (!t.transition->found)
      throw ConfigError(
          fmt::format("targets.triaxial = \"{}\": ev rises to its last row, so the curve has no "
                      "contraction-dilatancy transition; allowed: a curve that goes past it",
                      t.triaxialFile.string()));
    t.source["triaxial_curve"] = t.triaxialFile.string();
  }
  r.finish();
  return t;
}

StageSettings readStage(StageKind k, const toml::table* table, int maxEvaluations) {
  StageSettings s;
  s.maxEvaluations = maxEvaluations;
  const std::vector<std::string> allowed = allowedFree(k);
  const std::string where = fmt::format("stages.{}", stageName(k));
  std::vector<std::string> keys;
  std::map<std::string, std::pair<double, double>> bounds;
  if (table) {
    TableReader r(*table, where);
    s.maxEvaluations = int(r.positiveInteger("max_evaluations", maxEvaluations));
    if (const toml::array* free = r.array("free")) {
      s.freeGiven = true;
      for (const toml::node& n : *free) {
        const auto key = n.value<std::string>();
        if (!key || std::find(allowed.begin(), allowed.end(), *key) == allowed.end())
          throw ConfigError(fmt::format("{}.free: {}; allowed: {}", where, describe(n),
                                        fmt::join(allowed, ", ")));
        keys.push_back(*key);
      }
    }
    if (const toml::table* b = r.subtable("bounds")) {
      for (const auto& [key, value] : *b) {
        const std::string k2(key.str());
        const ParameterInfo* info = findParameter(k2);
        const std::string name = fmt::format("{}.bounds.{}", where, k2);
        if (!info || std::find(allowed.begin(), allowed.end(), k2) == allowed.end())
          throw ConfigError(fmt::format("{} = {}: allowed keys: {}", name, describe(value),
                                        fmt::join(allowed, ", ")));
        const toml::array* pair = value.as_array();
        if (!pair || pair->size() != 2)
          throw ConfigError(fmt::format("{} = {}: allowed: [lower, upper]", name, describe(value)));
        double lu[2];
        for (std::size_t i = 0; i < 2; ++i) {
          const toml::node& n = *pair->get(i);
          std::optional<double> v = n.value<double>();  // integers too
          if (const auto text = n.value<std::string>()) v = parseQuantity(*text, info->dimension);
          if (!v || !std::isfinite(*v))
            throw ConfigError(fmt::format(
                "{} = {}: allowed: [lower, upper], numbers in {} or "
                "strings with a unit ({})",
                name, describe(value), baseUnit(info->dimension), unitsOf(info->dimension)));
          lu[i] = *v;
        }
        // inside what [material] accepts: angles below 90 degrees, lambda from 1
        const double floor = k2 == "lambda" ? 1.0 : 0.0;
        const double ceiling = info->dimension == Dimension::angle ? 90.0 : HUGE_VAL;
        if (!(lu[0] < lu[1]) || !(lu[0] >= floor) || !(lu[1] < ceiling) ||
            (info->logScale && !(lu[0] > 0)))
          throw ConfigError(fmt::format("{} = {}: allowed: lower < upper, {} <= lower{}{}", name,
                                        describe(value), floor, info->logScale ? ", lower > 0" : "",
                                        ceiling < HUGE_VAL ? ", upper < 90 deg" : ""));
        bounds[k2] = {lu[0], lu[1]};
      }
    }
    r.finish();
  }
  for (const std::string& key : keys) {
    const ParameterInfo* info = findParameter(key);
    FreeParameter p{key, info->lower, info->upper, info->logScale};
    if (bounds.contains(key)) std::tie(p.lower, p.upper) = bounds[key];
    s.free.push_back(p);
  }
  // bounds of the default free keys are applied once those are known (readCalibrationConfig)
  for (const auto& [key, b] : bounds)
    if (std::find(keys.begin(), keys.end(), key) == keys.end() && s.freeGiven)
      throw ConfigError(
          fmt::format("{}.bounds.{}: the key is not in {}.free; allowed: bounds of "
                      "the keys in free",
                      where, key, where));
  if (!s.freeGiven)
    for (const auto& [key, b] : bounds) {
      const ParameterInfo* info = findParameter(key);
      s.free.push_back({key, b.first, b.second, info->logScale});
    }
  return s;
}

}  // namespace

std::vector<std::string> defaultFreeParameters(StageKind k, const Targets& t) {
  std::vector<std::string> keys;
  switch (k) {
    case StageKind::elastic:
      if (t.young) keys.push_back("alpha");
      if (t.poisson) keys.push_back("beta");
      break;
    case StageKind::strength:
      if (t.sigma_t) keys.push_back("tensile_strength");
      if (t.sigma_c) keys.push_back("cohesion");
      break;
    case StageKind::compaction:
      if (!t.hydrostatic.p.empty()) keys = {"eps_max", "zeta1", "zeta2", "zeta3"};
      break;
    case StageKind::lambda:
      if (t.transition) keys.push_back("lambda");
      break;
    case StageKind::joint:
      keys = defaultFreeParameters(StageKind::elastic, t);
      for (const std::string& k2 : defaultFreeParameters(StageKind::strength, t))
        keys.push_back(k2);
      break;
  }
  return keys;
}

CalibrationConfig readCalibrationConfig(const fs::path& file) {
  const fs::path absolute = fs::absolute(file);
  return readCalibrationTable(parseConfigFile(file.string()), absolute.parent_path(),
                              absolute.string());
}

CalibrationConfig readCalibrationTable(const toml::table& root, const fs::path& dir,
                                       const std::string& name) {
  TableReader top(root, "");
  CalibrationConfig c;
  c.file = name;

  const SampleSource source = readSampleSource(top.subtable("sample"), top.subtable("pack"), dir);
  if (!source.file.empty()) c.sampleFile = fs::absolute(source.file).lexically_normal();
  c.pack = source.pack;
  c.meanLinks = source.meanLinks;
  c.materialTable = expandMaterialTable(top.subtable("material"), dir);
  c.start = readMaterial(&c.materialTable);
  // its targets (T, C, the compaction curve) are those of a cohesive material
  if (!c.start.links)
    throw ConfigError(
        "material.links = false: not for calibrate (its stages fit the link parameters); "
        "allowed: true");
  if (const toml::table* sim = top.subtable("simulation")) c.simulationTable = *sim;
  if (const toml::table* launcher = top.subtable("launcher")) c.launcherTable = *launcher;
  c.targets = readTargets(top.subtable("targets"), dir);

  int maxEvaluations = 30;
  if (const toml::table* cal = top.subtable("calibration")) {
    TableReader r(*cal, "calibration");
    c.tolerance = r.quantity("tolerance", Dimension::none, c.tolerance, halfOpen(1e-6, 0.5));
    c.curveTolerance =
        r.quantity("curve_tolerance", Dimension::none, c.curveTolerance, halfOpen(1e-6, 0.5));
    c.checkTolerance =
        r.quantity("check_tolerance", Dimension::none, c.checkTolerance, halfOpen(1e-6, 0.5));
    maxEvaluations = int(r.positiveInteger("max_evaluations", maxEvaluations));
    c.passes = int(r.positiveInteger("passes", c.passes));
    c.sensitivityStep =
        r.quantity("sensitivity_step", Dimension::none, c.sensitivityStep, halfOpen(0, 0.5));
    c.jobs = int(r.nonNegativeInteger("jobs", c.jobs));
    r.finish();
  }
  const toml::table* stages = top.subtable("stages");
  std::set<std::string> known;
  for (StageKind k : stageOrder) {
    known.insert(stageName(k));
    const toml::table* t = stages ? (*stages)[stageName(k)].as_table() : nullptr;
    // the lambda stage's triaxial tests are the longest, and its one target noisy
    const int stageDefault =
        k == StageKind::lambda ? std::min(maxEvaluations, lambdaEvaluations) : maxEvaluations;
    StageSettings s = readStage(k, t, stageDefault);
    if (!s.freeGiven) {
      std::vector<FreeParameter> withBounds = s.free;
      s.free.clear();
      for (const std::string& key : defaultFreeParameters(k, c.targets)) {
        const ParameterInfo* info = findParameter(key);
        FreeParameter p{key, info->lower, info->upper, info->logScale};
        for (const FreeParameter& b : withBounds)
          if (b.key == key) p = b;
        s.free.push_back(p);
      }
      for (const FreeParameter& b : withBounds)
        if (std::none_of(s.free.begin(), s.free.end(),
                         [&](const FreeParameter& p) { return p.key == b.key; }))
          throw ConfigError(fmt::format(
              "stages.{}.bounds.{}: the stage does not set {} free (its targets do not ask for "
              "it); allowed: bounds of its free keys, or stages.{}.free = [...] naming it",
              stageName(k), b.key, b.key, stageName(k)));
    }
    for (const FreeParameter& p : s.free) {
      const double v = parameterValue(c.start, p.key);
      if (v < p.lower || v > p.upper)
        throw ConfigError(fmt::format(
            "material.{} = {}: outside the bounds [{}, {}] of stages.{}; allowed: a start "
            "inside them (or wider stages.{}.bounds.{})",
            p.key, v, p.lower, p.upper, stageName(k), stageName(k), p.key));
    }
    c.stages[k] = s;
  }
  if (stages)
    for (const auto& [key, value] : *stages)
      if (!known.contains(std::string(key.str())) || !value.is_table())
        throw ConfigError(fmt::format(
            "stages.{}: allowed: tables elastic, strength, compaction, lambda", key.str()));
  if (const toml::table* tests = top.subtable("tests")) {
    for (const auto& [key, value] : *tests) {
      const std::string name(key.str());
      if (std::find_if(calibrationTestNames.begin(), calibrationTestNames.end(),
                       [&](const char* n) { return name == n; }) == calibrationTestNames.end() ||
          !value.is_table())
        throw ConfigError(fmt::format(
            "tests.{}: allowed: tables elastic, compression, tension, hydrostatic, triaxial",
            name));
      if (value.as_table()->contains("type"))
        throw ConfigError(
            fmt::format("tests.{}.type: set by the calibration; allowed: the other "
                        "[protocol] keys",
                        name));
      c.testOverrides[name] = *value.as_table();
    }
  }
  if (const toml::table* check = top.subtable("check")) {
    TableReader r(*check, "check");
    if (r.has("n_particles")) {
      if (!c.pack)
        throw ConfigError(
            "check.n_particles: needs a [pack] table; allowed with [sample]: check.file");
      c.checkParticles = r.positiveInteger("n_particles", 10000);
      if (c.pack->settings.r_min > 0)
        throw ConfigError(fmt::format(
            "check.n_particles = {}: [pack] gives r_min and r_max, so more spheres would not fit "
            "the box; allowed: [pack] with compacity, or a [check.pack] table",
            *c.checkParticles));
    }
    if (const toml::table* p = r.subtable("pack")) c.checkPack = readPackTable(p);
    if (r.has("file")) {
      c.checkFile = relativeTo(dir, r.text("file", ""));
      if (!fs::exists(c.checkFile))
        throw ConfigError(
            fmt::format("check.file = \"{}\": no such file; allowed: a demcrete "
                        "sample file",
                        c.checkFile.string()));
    }
    if (int(c.checkParticles.has_value()) + int(c.checkPack.has_value()) +
            int(!c.checkFile.empty()) >
        1)
      throw ConfigError("check: more than one of n_particles, [check.pack] and file; allowed: one");
    r.finish();
  }
  top.finish();
  return c;
}

}  // namespace demcrete
