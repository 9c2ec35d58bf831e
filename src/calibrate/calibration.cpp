#include "calibrate/calibration.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <fmt/printf.h>
#include <nlohmann/json.hpp>

#include "calibrate/calibration_config.hpp"
#include "calibrate/calibration_stages.hpp"
#include "calibrate/evaluator.hpp"
#include "calibrate/stage_search.hpp"
#include "launch/child_runs.hpp"
#include "launch/launcher.hpp"
#include "launch/python_scripts.hpp"
#include "record/atomic_file.hpp"
#include "setup/config_reader.hpp"
#include "setup/launcher_config.hpp"
#include "setup/material_config.hpp"
#include "setup/packing.hpp"
#include "setup/sample_file.hpp"

namespace demcrete {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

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
  Json jobs = Json::object();  // the Slurm job of each test that ran through Slurm
  std::int64_t links = 0;      // the sample's links, as its runs counted them
};

Verification verify(Evaluator& evaluator, const CalibrationConfig& c, const Material& m,
                    const MessageLog& log) {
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
    if (!out[i].job.empty()) v.jobs[jobs[i].test] = out[i].job;
    if (out[i].ok && out[i].summary.contains("n_links"))
      v.links = out[i].summary["n_links"].get<std::int64_t>();
    if (!out[i].ok) log(fmt::sprintf("calibrate: verification: %s", out[i].error.c_str()));
  }
  v.achieved = achievedValues(c.targets, runs, c.checkTolerance, c.curveTolerance);
  return v;
}

Json achievedJson(const Achieved& a) {
  Json j;
  j["achieved"] = numbersJson(a.values);
  j["errors"] = numbersJson(a.errors);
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

void printAchieved(const char* what, const Achieved& a, const MessageLog& log) {
  for (const auto& [name, target] : a.targets) {
    if (!a.values.contains(name)) {
      log(fmt::sprintf("calibrate: %s %-16s no value (its test failed)", what, name.c_str()));
      continue;
    }
    const std::string err = name == "hydrostatic_rms"
                                ? fmt::format("RMS {:.2f} %", 100 * a.errors.at(name))
                                : fmt::format("{:+.2f} %", 100 * a.errors.at(name));
    log(fmt::sprintf(
        "calibrate: %s %-16s %s  (target %s, %s)%s", what, name.c_str(),
        quantityText(name, a.values.at(name)).c_str(),
        name == "hydrostatic_rms" ? "the curve" : quantityText(name, target).c_str(), err.c_str(),
        !isMatched(name) ? "  (read)"
                         : (a.met.contains(name) && a.met.at(name) ? "" : "  MISSED")));
  }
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

void checkJobs(int jobs) {
  if (jobs < 0) throw ConfigError(fmt::format("--jobs = {}: allowed: an integer > 0", jobs));
}

// the launcher of the config's [launcher] and the command line, checked before anything runs
LauncherSettings launcherFor(const CalibrationConfig& c, const CalibrationOptions& options,
                             const char* jobName) {
  LauncherSettings l = readLauncherTable(&c.launcherTable, options.launcher);
  l.slurm.jobName = jobName;
  checkLauncher(l);
  return l;
}

// where the simulations run, for the log
std::string whereText(const LauncherSettings& l, int jobs) {
  if (l.kind == LauncherKind::local)
    return fmt::format("{} core(s)", jobs > 0 ? jobs : usableCores());
  return fmt::format("Slurm jobs of {} CPU(s){}", l.slurm.cpusPerRun,
                     l.slurm.partition.empty() ? "" : " in partition " + l.slurm.partition);
}

fs::path calibrate(const CalibrationConfig& c, const CalibrationOptions& options) {
  const MessageLog& log = options.log;
  const std::string file = c.file.string();
  checkTestProtocols(c);
  checkJobs(options.jobs);
  const int jobs = options.jobs > 0 ? options.jobs : c.jobs;
  const LauncherSettings launcher = launcherFor(c, options, "demcrete-calibrate");
  const fs::path dir =
      fs::absolute(options.out.empty() ? fs::path("out/calibration") : options.out);
  fs::create_directories(dir);
  Evaluator evaluator(c, dir, jobs, launcher,
                      [&](const std::string& line) { log("calibrate: " + line); });
  const fs::path sampleFile = prepareSample(c, dir);
  evaluator.useSample(sampleFile, c.meanLinks);
  const Sample sample = readSample(sampleFile);
  log(fmt::sprintf("calibrate: %zu spheres (%s), %s; simulations in %s/evaluations",
                   sample.radius.size(), sampleFile.string().c_str(),
                   whereText(launcher, jobs).c_str(), dir.string().c_str()));
  for (const auto& [name, where] : c.targets.source)
    log(fmt::sprintf("calibrate: target %s from %s", name.c_str(), where.c_str()));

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
      Json s = runStage(k, pass, c, evaluator, current, log);
      if (pass == 1 || s["status"] == "done") stages.push_back(s);
    }
    const Verification now = verify(evaluator, c, current, log);
    printAchieved(fmt::format("pass {}:", pass).c_str(), now.achieved, log);
    const double miss = missed(now.achieved);
    if (miss < bestMiss) {
      bestMiss = miss;
      best = current;
      v = now;
      bestPass = pass;
    }
    if (miss == 0) break;
    if (pass > 1 && materialTable(current) == before) {
      log(fmt::sprintf("calibrate: pass %d changed nothing: no further pass", pass));
      break;
    }
    if (pass < c.passes)
      log(
          fmt::sprintf("calibrate: a target is missed at the calibrated point: pass %d runs the "
                       "stages again from there, elastic and strength as one stage",
                       pass + 1));
  }
  if (bestMiss > 0)
    log(
        fmt::sprintf("calibrate: warning: not every target met after %d pass(es); the result is "
                     "pass %d's, the closest (calibration.json says which are missed)",
                     c.passes, bestPass));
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
  if (!v.jobs.empty()) j["verification_jobs"] = v.jobs;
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
    log(fmt::sprintf("calibrate: check on %zu spheres (%s)", n, checkSample.string().c_str()));
    const Verification check = verify(evaluator, c, current, log);
    printAchieved("check:", check.achieved, log);
    Json cj = achievedJson(check.achieved);
    cj["n_particles"] = n;
    cj["n_links"] = check.links;
    cj["sample"] = checkSample.string();
    cj["folders"] = check.folders;
    if (!check.jobs.empty()) cj["jobs"] = check.jobs;
    j["check"] = cj;
    writeFileAtomically(dir / "calibration.json", j.dump(2) + "\n");
  }
  // the report is a view of calibration.json: without it the results still stand
  try {
    makeCalibrationReport(dir.string());
  } catch (const std::exception& e) {
    log(fmt::sprintf("calibrate: warning: no report.html: %s", e.what()));
  }
  return dir / "calibrated.toml";
}

fs::path modelTargets(CalibrationConfig c, const CalibrationOptions& options) {
  const MessageLog& log = options.log;
  c.targets = Targets{};  // the tests' defaults, not a target's extent
  checkTestProtocols(c);
  checkJobs(options.jobs);
  const int jobs = options.jobs > 0 ? options.jobs : c.jobs;
  const LauncherSettings launcher = launcherFor(c, options, "demcrete-targets");
  const fs::path dir = fs::absolute(options.out.empty() ? fs::path("out/targets") : options.out);
  fs::create_directories(dir);
  Evaluator evaluator(c, dir, jobs, launcher,
                      [&](const std::string& line) { log("targets: " + line); });
  const fs::path sampleFile = prepareSample(c, dir);
  evaluator.useSample(sampleFile, c.meanLinks);
  std::vector<Job> jobList;
  for (const char* t : {"compression", "tension", "hydrostatic", "triaxial"})
    jobList.push_back({t, c.start});
  std::vector<bool> cached;
  std::vector<std::string> folders;
  double wall = 0;
  log(fmt::sprintf("targets: compression, tension, hydrostatic and triaxial runs in %s (%s)",
                   (dir / "evaluations").string().c_str(), whereText(launcher, jobs).c_str()));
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
  return dir / "targets.toml";
}

}  // namespace

fs::path runCalibration(const fs::path& configFile, const CalibrationOptions& options) {
  return calibrate(readCalibrationConfig(configFile), options);
}

fs::path runCalibrationTable(const toml::table& root, const fs::path& configDir,
                             const std::string& source, const CalibrationOptions& options) {
  return calibrate(readCalibrationTable(root, configDir, source), options);
}

fs::path makeModelTargets(const fs::path& configFile, const CalibrationOptions& options) {
  return modelTargets(readCalibrationConfig(configFile), options);
}

fs::path makeModelTargetsTable(const toml::table& root, const fs::path& configDir,
                               const std::string& source, const CalibrationOptions& options) {
  return modelTargets(readCalibrationTable(root, configDir, source), options);
}

}  // namespace demcrete
