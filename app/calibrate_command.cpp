// demcrete calibrate CALIBRATION.toml [--out DIR] [--jobs N]: the local parameters from
// macroscopic targets, stage by stage in the paper's order (SPEC section 8,
// calibrate/calibration_stages.hpp), each stage a bounded minimisation
// (calibrate/optimiser.hpp) over simulations of its own tests, later stages keeping the
// earlier results. Writes DIR/calibrated.toml ([material], loadable by run and campaign),
// DIR/calibration.json and DIR/report.html.
//
// demcrete targets CALIBRATION.toml [--out DIR]: the same tests run with the config's
// [material] as the truth; writes DIR/targets.toml, DIR/hydrostatic.csv and
// DIR/triaxial.csv, the targets a calibration must then recover (identifiability).
//
// Every simulation is a `demcrete run` process in DIR/evaluations/TEST-HASH/, HASH of its
// config and sample: a folder with a summary.json is done, so a calibration run again
// (after an interruption) takes those from disk and goes on from where it stopped.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/child_runs.hpp"
#include "app/commands.hpp"
#include "calibrate/calibration_config.hpp"
#include "calibrate/calibration_stages.hpp"
#include "calibrate/optimiser.hpp"
#include "calibrate/parameters.hpp"
#include "record/atomic_file.hpp"
#include "setup/config_reader.hpp"
#include "setup/material_config.hpp"
#include "setup/packing.hpp"
#include "setup/sample_file.hpp"

namespace demcrete {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::uint64_t fnv1a(std::string_view text, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string lastLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// the [material] a run reads: gamma left out unless the calibration's start gives it, so
// that every sample solves it for its own mean link count
toml::table runMaterialTable(const Material& m, bool interactionRangeGiven) {
  toml::table t = materialTable(m);
  if (!interactionRangeGiven) t.erase("interaction_range");
  return t;
}

struct Job {
  std::string test;  // calibrationTestNames
  Material material;
};

// runs the jobs of one iteration as parallel `demcrete run` processes, from the cache when
// a job was run before
class Evaluator {
 public:
  Evaluator(const CalibrationConfig& c, fs::path dir, int cores)
      : c_(c), dir_(std::move(dir)), cores_(cores) {}

  // a sample for the runs: its file, the hash of its bytes, and the links per sphere gamma
  // is solved for
  void useSample(const fs::path& file, double meanLinks) {
    sampleFile_ = fs::absolute(file);
    sampleHash_ = fnv1a(fileText(sampleFile_));
    meanLinks_ = meanLinks;
  }

  // outcome per job, in order; `cached[i]` when job i was on disk; `wall` the batch's time
  std::vector<TestOutcome> run(const std::vector<Job>& jobs, std::vector<bool>& cached,
                               std::vector<std::string>& folders, double& wall) {
    std::vector<ChildRun> children;
    std::vector<std::size_t> childJob;
    cached.assign(jobs.size(), false);
    folders.assign(jobs.size(), "");
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const std::string name = fmt::format("{}-{:016x}", jobs[i].test, key(jobs[i]));
      const fs::path folder = dir_ / "evaluations" / name;
      folders[i] = fs::path("evaluations") / name;
      if (fs::exists(folder / "summary.json")) {
        cached[i] = true;
        continue;
      }
      // the same simulation twice in one batch runs once
      if (std::any_of(childJob.begin(), childJob.end(),
                      [&](std::size_t j) { return folders[j] == folders[i]; }))
        continue;
      const std::string text = configText(jobs[i]);
      fs::create_directories(folder);
      writeFileAtomically(folder / "config.toml", text);
      children.push_back({{}, folder / "run.json", folder / "run.log"});
      childJob.push_back(i);
    }
    const int parallel = std::min<int>(cores_, std::max<int>(1, int(children.size())));
    const int threads = std::max(1, cores_ / parallel);
    for (std::size_t k = 0; k < children.size(); ++k) {
      const fs::path folder = dir_ / folders[childJob[k]];
      children[k].args = {
          selfExecutable(), "run",       (folder / "config.toml").string(), "--out",
          folder.string(),  "--threads", std::to_string(threads),           "--no-plot"};
    }
    wall = 0;
    runChildren(
        children, parallel, [](std::size_t) {},
        [&](std::size_t k) { wall = std::max(wall, children[k].wall); });
    std::vector<TestOutcome> out(jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const fs::path folder = dir_ / folders[i];
      TestOutcome& o = out[i];
      if (fs::exists(folder / "summary.json")) {
        o.ok = true;
        std::ifstream in(folder / "summary.json");
        o.summary = nlohmann::json::parse(in);
        o.curveFile = (folder / "curve.csv").string();
      } else {
        o.error = fmt::format("{} failed: {}", folders[i], lastLine(folder / "run.log"));
      }
    }
    return out;
  }

 private:
  // what a run reads, but the sample's path
  toml::table runTable(const Job& job) const {
    toml::table root{{"sample", toml::table{{"mean_links", meanLinks_}}},
                     {"material", runMaterialTable(job.material, interactionRangeGiven())},
                     {"protocol", testProtocol(job.test, c_)},
                     {"output", toml::table{{"snapshots", false}}}};
    if (!c_.simulationTable.empty()) root.insert("simulation", c_.simulationTable);
    return root;
  }
  // the cache key: the run's tables, the sample's bytes and this program's bytes (a rebuilt
  // demcrete runs again), not where any of them lie
  std::uint64_t key(const Job& job) const {
    std::ostringstream s;
    s << runTable(job);
    return fnv1a(s.str(), sampleHash_ ^ programHash());
  }
  std::string configText(const Job& job) const {
    toml::table root = runTable(job);
    root["sample"].as_table()->insert("file", sampleFile_.string());
    std::ostringstream s;
    s << "# a simulation of demcrete calibrate " << c_.file.string() << "\n" << root << "\n";
    return s.str();
  }
  static std::uint64_t programHash() {
    static const std::uint64_t h = fnv1a(fileText(selfExecutable()));
    return h;
  }
  bool interactionRangeGiven() const { return c_.materialTable.contains("interaction_range"); }

  const CalibrationConfig& c_;
  fs::path dir_;
  int cores_;
  fs::path sampleFile_;
  std::uint64_t sampleHash_ = 0;
  double meanLinks_ = defaultMeanLinks;
};

// the sample of a [pack] (generated, bitwise the same each time: the simulations' cache
// holds the hash of its bytes) or the [sample] file
fs::path prepareSample(const CalibrationConfig& c, const fs::path& dir) {
  if (!c.pack) return c.sampleFile;
  const fs::path file = dir / "sample.sample";
  writeSample(file, generatePacking(c.pack->settings));  // the same bits for the same [pack]
  return file;
}

// the check's sample: a file, or generated from [check.pack] or [pack] with n_particles
fs::path prepareCheckSample(const CalibrationConfig& c, const fs::path& dir) {
  if (!c.checkFile.empty()) return c.checkFile;
  PackSettings s = c.checkPack ? c.checkPack->settings : c.pack->settings;
  if (c.checkParticles) s.n_particles = *c.checkParticles;
  const fs::path file = dir / "sample.sample";
  writeSample(file, generatePacking(s));
  return file;
}

std::string quantityText(const std::string& name, double v) {
  if (name == "young") return fmt::format("{:.3f} GPa", v / 1e9);
  if (name == "poisson") return fmt::format("{:.4f}", v);
  if (name == "hydrostatic_rms") return fmt::format("{:.2f} %", 100 * v);
  if (name == "transition_eps1") return fmt::format("{:.3f} %", 100 * v);
  return fmt::format("{:.3f} MPa", v / 1e6);
}

std::string parameterText(const std::string& key, double v) {
  if (key == "tensile_strength" || key == "cohesion") return fmt::format("{:.4g} MPa", v / 1e6);
  return fmt::format("{:.4g}", v);
}

Json toJson(const std::map<std::string, double>& m) {
  Json j = Json::object();
  for (const auto& [k, v] : m) j[k] = v;
  return j;
}

// the tests whose targets exist, for the verification at the calibrated material
std::vector<std::string> verificationTests(const Targets& t) {
  std::vector<std::string> tests;
  if (t.young || t.poisson || t.sigma_c) tests.push_back("compression");
  if (t.sigma_t) tests.push_back("tension");
  if (!t.hydrostatic.p.empty()) tests.push_back("hydrostatic");
  if (t.transition) tests.push_back("triaxial");
  return tests;
}

struct Verification {
  Achieved achieved;
  Json folders = Json::object();
  std::int64_t links = 0;  // the sample's links, as its runs counted them
};

Verification verify(Evaluator& evaluator, const CalibrationConfig& c, const Material& m) {
  std::vector<Job> jobs;
  for (const std::string& t : verificationTests(c.targets)) jobs.push_back({t, m});
  std::vector<bool> cached;
  std::vector<std::string> folders;
  double wall = 0;
  const std::vector<TestOutcome> out = evaluator.run(jobs, cached, folders, wall);
  Verification v;
  std::map<std::string, TestOutcome> runs;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    runs[jobs[i].test] = out[i];
    v.folders[jobs[i].test] = folders[i];
    if (out[i].ok && out[i].summary.contains("n_links"))
      v.links = out[i].summary["n_links"].get<std::int64_t>();
    if (!out[i].ok) std::fprintf(stderr, "calibrate: verification: %s\n", out[i].error.c_str());
  }
  v.achieved = achievedValues(c.targets, runs, c.checkTolerance, c.curveTolerance);
  return v;
}

Json achievedJson(const Achieved& a) {
  Json j;
  j["achieved"] = toJson(a.values);
  j["errors"] = toJson(a.errors);
  Json met = Json::object();
  for (const auto& [k, v] : a.met) met[k] = v;
  j["met"] = met;
  return j;
}

// the achieved values a calibration must meet (the transition's p and eps1 are read only)
bool isMatched(const std::string& name) {
  return name != "transition_p" && name != "transition_eps1";
}

// how far the verification is from meeting its matched targets: the sum of the squared
// errors beyond tolerance (ln for scalars, the RMS for the curve); 0 when all are met
double missed(const Achieved& a) {
  double sum = 0;
  for (const auto& [name, target] : a.targets) {
    if (!isMatched(name)) continue;
    if (!a.values.contains(name)) return HUGE_VAL;
    if (a.met.contains(name) && a.met.at(name)) continue;
    const double e = name == "hydrostatic_rms" ? a.errors.at(name)
                                               : std::log(std::max(1 + a.errors.at(name), 1e-3));
    sum += e * e;
  }
  return sum;
}

void printAchieved(const char* what, const Achieved& a) {
  for (const auto& [name, target] : a.targets) {
    if (!a.values.contains(name)) {
      std::fprintf(stderr, "calibrate: %s %-16s no value (its test failed)\n", what, name.c_str());
      continue;
    }
    const std::string err = name == "hydrostatic_rms"
                                ? fmt::format("RMS {:.2f} %", 100 * a.errors.at(name))
                                : fmt::format("{:+.2f} %", 100 * a.errors.at(name));
    std::fprintf(
        stderr, "calibrate: %s %-16s %s  (target %s, %s)%s\n", what, name.c_str(),
        quantityText(name, a.values.at(name)).c_str(),
        name == "hydrostatic_rms" ? "the curve" : quantityText(name, target).c_str(), err.c_str(),
        !isMatched(name) ? "  (read)" : (a.met.contains(name) && a.met.at(name) ? "" : "  MISSED"));
  }
}

// one stage of one pass: the minimisation, its path, and the sensitivity at its optimum
Json runStage(StageKind k, int pass, const CalibrationConfig& c, Evaluator& evaluator,
              Material& current) {
  StageSettings joint;
  joint.maxEvaluations = 0;
  if (k == StageKind::joint) {
    for (StageKind part : {StageKind::elastic, StageKind::strength}) {
      const StageSettings& s = c.stages.at(part);
      joint.free.insert(joint.free.end(), s.free.begin(), s.free.end());
      joint.maxEvaluations = std::max(joint.maxEvaluations, s.maxEvaluations);
    }
  }
  const StageSettings& settings = k == StageKind::joint ? joint : c.stages.at(k);
  const std::vector<std::string> tests = stageTests(k, c.targets, pass);
  Json stage;
  stage["name"] = stageName(k);
  stage["pass"] = pass;
  Json free = Json::array(), bounds = Json::object();
  for (const FreeParameter& p : settings.free) {
    free.push_back(p.key);
    bounds[p.key] = {p.lower, p.upper};
  }
  stage["free"] = free;
  stage["bounds"] = bounds;
  if (tests.empty() || settings.free.empty()) {
    std::string why;
    switch (k) {
      case StageKind::elastic: why = "no young or poisson target"; break;
      case StageKind::strength: why = "no sigma_t or sigma_c target"; break;
      case StageKind::compaction:
        why = "no hydrostatic target curve ([targets] hydrostatic)";
        break;
      case StageKind::lambda: why = "no triaxial target curve ([targets] triaxial)"; break;
      case StageKind::joint: why = "no elastic or strength target"; break;
    }
    if (!tests.empty()) why = fmt::format("stages.{}.free is empty", stageName(k));
    stage["status"] = "skipped";
    stage["message"] = fmt::format("skipped: {}; its parameters keep their given values", why);
    std::fprintf(stderr, "calibrate: %s stage %s\n", stageName(k),
                 stage["message"].get<std::string>().c_str());
    return stage;
  }
  std::fprintf(stderr, "calibrate: pass %d, %s stage: %zu parameter(s), tests %s\n", pass,
               stageName(k), settings.free.size(),
               fmt::format("{}", fmt::join(tests, ", ")).c_str());

  // after the first pass E and nu come from tests with damage, whose values scatter by about
  // 1 % from one point to the next: those passes stop at half the check tolerance
  const double tolerance = pass == 1 ? c.tolerance : std::max(c.tolerance, 0.5 * c.checkTolerance);
  stage["tolerance"] = tolerance;
  auto materialAt = [&](const std::vector<double>& values) {
    Material m = current;
    for (std::size_t i = 0; i < values.size(); ++i)
      parameterValue(m, settings.free[i].key) = values[i];
    return m;
  };
  auto evaluate = [&](const std::vector<Material>& points, std::vector<Score>& scores,
                      Json& records) {
    std::vector<Job> jobs;
    for (const Material& m : points)
      for (const std::string& t : tests) jobs.push_back({t, stageMaterial(k, m, pass)});
    std::vector<bool> cached;
    std::vector<std::string> folders;
    double wall = 0;
    const std::vector<TestOutcome> out = evaluator.run(jobs, cached, folders, wall);
    records = Json::array();
    scores.clear();
    for (std::size_t p = 0; p < points.size(); ++p) {
      std::map<std::string, TestOutcome> runs;
      Json where = Json::object();
      bool fromCache = true;
      for (std::size_t t = 0; t < tests.size(); ++t) {
        const std::size_t i = p * tests.size() + t;
        runs[tests[t]] = out[i];
        where[jobs[i].test] = folders[i];
        fromCache = fromCache && cached[i];
        if (!out[i].ok) std::fprintf(stderr, "calibrate:   %s\n", out[i].error.c_str());
      }
      scores.push_back(scoreStage(k, c.targets, runs, tolerance, c.curveTolerance));
      Json r;
      r["folders"] = where;
      r["cached"] = fromCache;
      r["wall_s"] = fromCache ? 0.0 : wall;
      records.push_back(r);
    }
  };

  Json evaluations = Json::array();
  std::vector<double> start;
  for (const FreeParameter& p : settings.free) start.push_back(parameterValue(current, p.key));
  int bestIndex = -1;
  double bestObjective = HUGE_VAL;
  Score bestScore;
  const MinimiseResult result = minimise(
      settings.free, start, settings.maxEvaluations,
      [&](const std::vector<double>& values, bool& stop) {
        std::vector<Score> scores;
        Json records;
        evaluate({materialAt(values)}, scores, records);
        const Score& s = scores[0];
        // a start that does not run will not teach the search anything: say why and stop
        if (s.failed && evaluations.empty())
          throw std::runtime_error(fmt::format(
              "calibrate: the {} stage's first simulation failed (see its run.log in {})",
              stageName(k), records[0]["folders"].dump()));
        Json e;
        e["index"] = evaluations.size();
        Json params = Json::object(), vals = Json::object(), errs = Json::object();
        std::string line;
        for (std::size_t i = 0; i < values.size(); ++i) {
          params[settings.free[i].key] = values[i];
          line += fmt::format(" {} {}", settings.free[i].key,
                              parameterText(settings.free[i].key, values[i]));
        }
        line += "  ->";
        for (std::size_t i = 0; i < s.names.size(); ++i) {
          vals[s.names[i]] = s.values[i];
          errs[s.names[i]] = s.errors[i];
          if (!s.matched[i]) continue;
          line += s.names[i] == "hydrostatic_rms"
                      ? fmt::format(" RMS {:.2f} %", 100 * s.errors[i])
                      : fmt::format(" {} {} ({:+.2f} %)", s.names[i],
                                    quantityText(s.names[i], s.values[i]), 100 * s.errors[i]);
        }
        e["parameters"] = params;
        e["values"] = vals;
        e["errors"] = errs;
        e["objective"] = s.objective;
        e["cached"] = records[0]["cached"];
        e["wall_s"] = records[0]["wall_s"];
        e["folders"] = records[0]["folders"];
        if (s.objective < bestObjective) {
          bestObjective = s.objective;
          bestIndex = int(evaluations.size());
          bestScore = s;
        }
        std::fprintf(stderr, "calibrate: %s %2zu/%d%s  objective %.3e  %s\n", stageName(k),
                     evaluations.size() + 1, settings.maxEvaluations, line.c_str(), s.objective,
                     e["cached"].get<bool>()
                         ? "[cached]"
                         : fmt::format("[{:.1f} s]", e["wall_s"].get<double>()).c_str());
        evaluations.push_back(e);
        stop = s.met;
        return s.residuals;
      });
  current = materialAt(result.best);
  stage["status"] = "done";
  stage["message"] = fmt::format("{} after {} simulations", result.stoppedBy, evaluations.size());
  stage["targets"] = Json::array();
  for (std::size_t i = 0; i < bestScore.names.size(); ++i)
    if (bestScore.matched[i]) stage["targets"].push_back(bestScore.names[i]);
  stage["evaluations"] = evaluations;
  stage["best"] = bestIndex;
  Json calibrated = Json::object();
  for (const FreeParameter& p : settings.free) calibrated[p.key] = parameterValue(current, p.key);
  stage["result"] = calibrated;
  std::fprintf(stderr, "calibrate: %s stage: %s\n", stageName(k),
               stage["message"].get<std::string>().c_str());

  // sensitivity: d ln(value) / d ln(parameter), one forward step per parameter (backward at
  // the upper bound), all in one parallel batch
  if (c.sensitivityStep > 0 && !bestScore.failed) {
    std::vector<Material> points;
    std::vector<double> logStep;
    for (const FreeParameter& p : settings.free) {
      const double v = parameterValue(current, p.key);
      double moved = v * (1 + c.sensitivityStep);
      if (moved > p.upper) moved = v * (1 - c.sensitivityStep);
      Material m = current;
      parameterValue(m, p.key) = moved;
      points.push_back(m);
      logStep.push_back(std::log(moved / v));
    }
    std::vector<Score> scores;
    Json records;
    evaluate(points, scores, records);
    Json matrix = Json::array();
    for (std::size_t i = 0; i < bestScore.sensitivityNames.size(); ++i) {
      Json row = Json::array();
      for (std::size_t j = 0; j < points.size(); ++j) {
        const double base = bestScore.sensitivity[i], moved = scores[j].sensitivity[i];
        const double d = (base > 0 && moved > 0) ? std::log(moved / base) / logStep[j] : NAN;
        row.push_back(std::isfinite(d) ? Json(d) : Json(nullptr));
      }
      matrix.push_back(row);
    }
    stage["sensitivity"] = {{"step", c.sensitivityStep},
                            {"parameters", free},
                            {"targets", bestScore.sensitivityNames},
                            {"matrix", matrix}};
  }
  return stage;
}

Json targetsJson(const Targets& t) {
  Json j = Json::object();
  if (t.young) j["young"] = *t.young;
  if (t.poisson) j["poisson"] = *t.poisson;
  if (t.sigma_c) j["sigma_c"] = *t.sigma_c;
  if (t.sigma_t) j["sigma_t"] = *t.sigma_t;
  if (!t.hydrostaticFile.empty()) j["hydrostatic_curve"] = t.hydrostaticFile.string();
  if (t.transition) {
    j["triaxial_curve"] = t.triaxialFile.string();
    j["transition_q"] = t.transition->q;
    j["transition_p"] = t.transition->p;
    j["transition_eps1"] = t.transition->eps1;
    j["confinement"] = t.transition->confinement;
  }
  return j;
}

Json materialJson(const Material& m) {
  Json j = Json::object();
  for (const auto& [key, value] : materialTable(m)) {
    if (const auto d = value.value<double>())
      j[std::string(key.str())] = *d;
    else if (const auto s = value.value<std::string>())
      j[std::string(key.str())] = *s;
  }
  return j;
}

int coresFor(int jobs) {
  if (jobs < 0) throw ConfigError(fmt::format("--jobs = {}: allowed: an integer > 0", jobs));
  return jobs > 0 ? jobs : usableCores();
}

}  // namespace

int runCalibrate(const std::string& file, const std::string& out, int jobs) {
  const CalibrationConfig c = readCalibrationConfig(file);
  checkTestProtocols(c);
  const fs::path dir = fs::absolute(out.empty() ? fs::path("out/calibration") : fs::path(out));
  fs::create_directories(dir);
  const int cores = coresFor(jobs > 0 ? jobs : c.jobs);
  Evaluator evaluator(c, dir, cores);
  const fs::path sampleFile = prepareSample(c, dir);
  evaluator.useSample(sampleFile, c.meanLinks);
  const Sample sample = readSample(sampleFile);
  std::fprintf(stderr, "calibrate: %zu spheres (%s), %d core(s); simulations in %s/evaluations\n",
               sample.radius.size(), sampleFile.string().c_str(), cores, dir.string().c_str());
  for (const auto& [name, where] : c.targets.source)
    std::fprintf(stderr, "calibrate: target %s from %s\n", name.c_str(), where.c_str());

  Material current = c.start;
  Json stages = Json::array();
  // the result: the verified point closest to the targets over the passes (a later stage
  // of a pass can move what an earlier one met)
  Material best = c.start;
  Verification v;
  double bestMiss = HUGE_VAL;
  int bestPass = 0;
  for (int pass = 1; pass <= c.passes; ++pass) {
    // after the first pass the elastic and strength stages run as one (they are coupled)
    std::vector<StageKind> order(stageOrder.begin(), stageOrder.end());
    if (pass > 1 && !c.stages.at(StageKind::elastic).free.empty() &&
        !c.stages.at(StageKind::strength).free.empty())
      order = {StageKind::joint, StageKind::compaction, StageKind::lambda};
    const toml::table before = materialTable(current);
    for (StageKind k : order) {
      Json s = runStage(k, pass, c, evaluator, current);
      if (pass == 1 || s["status"] == "done") stages.push_back(s);
    }
    const Verification now = verify(evaluator, c, current);
    printAchieved(fmt::format("pass {}:", pass).c_str(), now.achieved);
    const double miss = missed(now.achieved);
    if (miss < bestMiss) {
      bestMiss = miss;
      best = current;
      v = now;
      bestPass = pass;
    }
    if (miss == 0) break;
    if (pass > 1 && materialTable(current) == before) {
      std::fprintf(stderr, "calibrate: pass %d changed nothing: no further pass\n", pass);
      break;
    }
    if (pass < c.passes)
      std::fprintf(stderr,
                   "calibrate: a target is missed at the calibrated point: pass %d runs the "
                   "stages again from there, elastic and strength as one stage\n",
                   pass + 1);
  }
  if (bestMiss > 0)
    std::fprintf(stderr,
                 "calibrate: warning: not every target met after %d pass(es); the result is "
                 "pass %d's, the closest (calibration.json says which are missed)\n",
                 c.passes, bestPass);
  current = best;

  // the calibrated [material], loadable by run and campaign ([material] file = ...)
  std::ostringstream text;
  text << "# written by demcrete calibrate " << file << "\n"
       << "# on " << sample.radius.size() << " spheres; gamma (interaction_range) is solved for "
       << "each sample's mean link count unless given (docs/CALIBRATION.md)\n"
       << toml::table{{"material",
                       runMaterialTable(current, c.materialTable.contains("interaction_range"))}}
       << "\n";
  const std::string calibratedText = text.str();

  Json j;
  j["config"] = c.file.string();
  j["sample"] = {
      {"file", sampleFile.string()}, {"n_particles", sample.radius.size()}, {"n_links", v.links}};
  j["tolerance"] = c.tolerance;
  j["check_tolerance"] = c.checkTolerance;
  j["curve_tolerance"] = c.curveTolerance;
  j["targets"] = targetsJson(c.targets);
  Json sources = Json::object();
  for (const auto& [k, where] : c.targets.source) sources[k] = where;
  j["target_sources"] = sources;
  const Json a = achievedJson(v.achieved);
  j["achieved"] = a["achieved"];
  j["errors"] = a["errors"];
  j["met"] = a["met"];
  j["start_material"] = materialJson(c.start);
  j["calibrated_material"] = materialJson(current);
  j["stages"] = stages;
  j["verification"] = v.folders;
  j["result_pass"] = bestPass;
  // the result first: a check that fails later leaves it written
  writeFileAtomically(dir / "calibrated.toml", calibratedText);
  writeFileAtomically(dir / "calibration.json", j.dump(2) + "\n");

  // the calibrated material on a bigger sample: how the macro values move with its size
  if (c.checkParticles || c.checkPack || !c.checkFile.empty()) {
    const fs::path checkDir = dir / "check";
    fs::create_directories(checkDir);
    const fs::path checkSample = prepareCheckSample(c, checkDir);
    evaluator.useSample(checkSample, c.checkPack ? c.checkPack->mean_links : c.meanLinks);
    const std::size_t n = readSample(checkSample).radius.size();
    std::fprintf(stderr, "calibrate: check on %zu spheres (%s)\n", n, checkSample.string().c_str());
    const Verification check = verify(evaluator, c, current);
    printAchieved("check:", check.achieved);
    Json cj = achievedJson(check.achieved);
    cj["n_particles"] = n;
    cj["n_links"] = check.links;
    cj["sample"] = checkSample.string();
    cj["folders"] = check.folders;
    j["check"] = cj;
    writeFileAtomically(dir / "calibration.json", j.dump(2) + "\n");
  }
  // the report is a view of calibration.json: without it the results still stand
  try {
    makeCalibrationReport(dir.string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate: warning: no report.html: %s\n", e.what());
  }
  fmt::print("{}\n", (dir / "calibrated.toml").string());
  return 0;
}

int runTargets(const std::string& file, const std::string& out, int jobs) {
  CalibrationConfig c = readCalibrationConfig(file);
  c.targets = Targets{};  // the tests' defaults, not a target's extent
  checkTestProtocols(c);
  const fs::path dir = fs::absolute(out.empty() ? fs::path("out/targets") : fs::path(out));
  fs::create_directories(dir);
  Evaluator evaluator(c, dir, coresFor(jobs > 0 ? jobs : c.jobs));
  const fs::path sampleFile = prepareSample(c, dir);
  evaluator.useSample(sampleFile, c.meanLinks);
  std::vector<Job> jobList;
  for (const char* t : {"compression", "tension", "hydrostatic", "triaxial"})
    jobList.push_back({t, c.start});
  std::vector<bool> cached;
  std::vector<std::string> folders;
  double wall = 0;
  std::fprintf(stderr, "targets: compression, tension, hydrostatic and triaxial runs in %s\n",
               (dir / "evaluations").string().c_str());
  const std::vector<TestOutcome> runs = evaluator.run(jobList, cached, folders, wall);
  for (const TestOutcome& o : runs)
    if (!o.ok) throw std::runtime_error("targets: " + o.error);
  auto value = [&](std::size_t i, const char* key) {
    if (!runs[i].summary.contains(key) || !runs[i].summary[key].is_number())
      throw std::runtime_error(fmt::format("targets: {} gave no {}", folders[i], key));
    return runs[i].summary[key].get<double>();
  };
  std::ostringstream t;
  t << "# Targets from the model itself (demcrete targets " << c.file.string() << "):\n"
    << "# what a calibration started elsewhere must recover; the material is in material.toml\n"
    << fmt::format("[elastic]\nyoung = {:.17g}\npoisson = {:.17g}\n\n", value(0, "young"),
                   value(0, "poisson"))
    << fmt::format("[strength]\ncompressive = {:.17g}\ntensile = {:.17g}\n", value(0, "sigma_c"),
                   value(1, "sigma_t"));
  const CurveTable hydro = readCurveTable(runs[2].curveFile),
                   tri = readCurveTable(runs[3].curveFile);
  const HydrostaticCurve h = hydrostaticLoading(hydro);
  std::string hText = "# hydrostatic loading from the model (demcrete targets)\nev,p\n";
  for (std::size_t i = 0; i < h.ev.size(); ++i)
    hText += fmt::format("{:.9g},{:.9g}\n", h.ev[i], h.p[i]);
  const auto e1 = tri.column("eps1"), e2 = tri.column("eps2"), e3 = tri.column("eps3"),
             s1 = tri.column("s1"), s2 = tri.column("s2"), s3 = tri.column("s3");
  std::string tText =
      "# triaxial test from the model (demcrete targets)\neps1,eps2,s1,confinement\n";
  for (std::size_t i = 0; i < e1.size(); ++i)
    tText += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g}\n", e1[i], 0.5 * (e2[i] + e3[i]), s1[i],
                         0.5 * (s2[i] + s3[i]));
  std::ostringstream m;
  m << "# the material the targets were made with\n"
    << toml::table{{"material",
                    runMaterialTable(c.start, c.materialTable.contains("interaction_range"))}}
    << "\n";
  writeFileAtomically(dir / "hydrostatic.csv", hText);
  writeFileAtomically(dir / "triaxial.csv", tText);
  writeFileAtomically(dir / "material.toml", m.str());
  writeFileAtomically(dir / "targets.toml", t.str());
  fmt::print("{}\n", (dir / "targets.toml").string());
  return 0;
}

}  // namespace demcrete
